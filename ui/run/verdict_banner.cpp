#include "ui/run/verdict_banner.h"

#include <QApplication>
#include <QBuffer>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "engine/io/io.h"
#include "ui/run/engine_bridge.h"
#include "ui/run/suggestion_list.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/phrase_text.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

struct LevelLook {
  const char* symbol;
  const char* chip_bg;  // Okabe-Ito: bluish green, orange, vermillion (safe for colour blindness)
  const char* chip_fg;
  const char* band_bg;
};

LevelLook look(VerdictLevel level) {
  switch (level) {
    case VerdictLevel::Ok:
      return {"\u2714", "#009E73", "#FFFFFF", "#E6F5EF"};
    case VerdictLevel::Caution:
      return {"\u26A0", "#E69F00", "#1A1A1A", "#FFF4DC"};
    case VerdictLevel::NotOk:
      return {"\u2716", "#D55E00", "#FFFFFF", "#FDEBD9"};
  }
  return {"", "#E4E7EB", "#333333", "#F4F6F8"};
}

QString reasonLine(const VerdictReason& r) {
  return QString::fromUtf8(look(r.level).symbol) + " " + localText(r.phrase, r.text);
}

/// On the banner the time leads, so that it stays visible when the line is elided.
QString bannerLine(const VerdictReason& r) {
  return QString::fromUtf8(look(r.level).symbol) + " " + localArg(secondsArg(r.t_s)) + " \u00B7 " +
         localText(r.phrase, r.text);
}

}  // namespace

RunMetrics judgedMetrics(const EngineBridge& bridge) {
  RunMetrics m = bridge.metrics();
  if (bridge.state() == EngineBridge::State::Stopped) {
    m.verdict.final = true;
    if (bridge.emergencyStopped()) {
      m.verdict =
          withEmergencyStop(m.verdict, bridge.simTime_s(), bridge.scenario().run.continuous);
    }
  }
  return m;
}

QString verdictHeadline(const Verdict& v) {
  const QString words = localVerdictWords(v.level);
  const int n = static_cast<int>(v.reasons.size());
  QString why;
  if (n == 0) {
    why = v.judged_until_s > 0.0 || v.final ? VerdictBanner::tr("within every limit")
                                            : VerdictBanner::tr("nothing judged yet");
  } else {
    int not_ok = 0;
    for (const auto& r : v.reasons) not_ok += r.level == VerdictLevel::NotOk;
    why = VerdictBanner::tr("%n reason(s)", "the verdict's", n);
    if (not_ok > 0 && not_ok < n)
      why += " " + VerdictBanner::tr("(%1 not OK, %2 caution)").arg(not_ok).arg(n - not_ok);
  }
  if (v.final) return VerdictBanner::tr("Run verdict: %1 \u2014 %2").arg(words, why);
  return VerdictBanner::tr("Verdict so far (running): %1 \u2014 %2").arg(words, why);
}

QString verdictPlainText(const Verdict& v) {
  QString text = verdictHeadline(v);
  for (const auto& r : v.reasons) text += "\n" + reasonLine(r);
  if (!v.summary.empty()) text += "\n" + localText(v.summary_phrase, v.summary);
  return text;
}

QImage withVerdictHeader(const QPixmap& charts, const Verdict& v, const QString& context) {
  const QImage body = charts.toImage();
  QFont font = QApplication::font();
  QFont bold = font;
  bold.setBold(true);
  const QFontMetrics fm(font), fmb(bold);
  const int pad = 10, width = std::max(body.width(), 480);
  const LevelLook lk = look(v.level);
  const QString chip = verdictChipText(v.level);
  const int chip_w = fmb.horizontalAdvance(chip) + 2 * pad;
  const int text_x = pad + chip_w + pad, text_w = width - text_x - pad;
  const QString headline = verdictHeadline(v) + (context.isEmpty() ? "" : "  ·  " + context);
  QStringList lines;
  for (const auto& r : v.reasons) lines << reasonLine(r);
  if (!v.summary.empty()) lines << localText(v.summary_phrase, v.summary);
  const QString details = lines.join("\n");
  const QRect head_rect = fmb.boundingRect(QRect(0, 0, text_w, 10000), Qt::TextWordWrap, headline);
  const QRect det_rect = fm.boundingRect(QRect(0, 0, text_w, 10000), Qt::TextWordWrap, details);
  const int band = pad + head_rect.height() + 4 + det_rect.height() + pad;

  QImage out(width, band + body.height(), QImage::Format_ARGB32_Premultiplied);
  out.fill(Qt::white);
  QPainter p(&out);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(QRect(0, 0, width, band), QColor(lk.band_bg));
  p.fillRect(QRect(0, band - 3, width, 3), QColor(lk.chip_bg));
  const QRect chip_rect(pad, pad, chip_w, fmb.height() + 8);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(lk.chip_bg));
  p.drawRoundedRect(chip_rect, 4, 4);
  p.setPen(QColor(lk.chip_fg));
  p.setFont(bold);
  p.drawText(chip_rect, Qt::AlignCenter, chip);
  p.setPen(QColor("#1A1A1A"));
  p.drawText(QRect(text_x, pad, text_w, head_rect.height()), Qt::TextWordWrap, headline);
  p.setFont(font);
  p.drawText(QRect(text_x, pad + head_rect.height() + 4, text_w, det_rect.height()),
             Qt::TextWordWrap, details);
  p.drawImage(0, band, body);
  p.end();
  return out;
}

bool saveWithVerdict(const QPixmap& charts, const EngineBridge* bridge, const QString& context,
                     const QString& path) {
  // Encoded in memory, then written by the project's writer: QPixmap::save would follow a link
  // planted at path and leave a half file on a full disk.
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  const bool encoded =
      bridge
          ? withVerdictHeader(charts, judgedMetrics(*bridge).verdict, context).save(&buffer, "PNG")
          : charts.save(&buffer, "PNG");
  std::string err;
  return encoded && writeFileAtomically(path.toStdString(), png.toStdString(), &err);
}

QString verdictStyleSheet(VerdictLevel level, const QString& frame) {
  const LevelLook lk = look(level);
  return QString(
             "QFrame#%4 { background: %1; border: 1px solid %2;"
             " border-left: 6px solid %2; border-radius: 4px; }"
             " QLabel { color: #1A1A1A; background: transparent; border: none; }"
             " QLabel#verdictChip { background: %2; color: %3; border-radius: 4px;"
             " padding: 2px 6px; }")
      .arg(lk.band_bg, lk.chip_bg, lk.chip_fg, frame);
}

QString verdictChipText(VerdictLevel level) {
  // The level's words in capitals: the chip is read at a glance, beside the sentence.
  return QString::fromUtf8(look(level).symbol) + " " + localVerdictWords(level).toUpper();
}

int widestVerdictChip_px(const QFontMetrics& fm) {
  int w = 0;
  for (const VerdictLevel l : {VerdictLevel::Ok, VerdictLevel::Caution, VerdictLevel::NotOk})
    w = std::max(w, fm.horizontalAdvance(verdictChipText(l)));
  return w;
}

VerdictColours verdictColours(VerdictLevel level) {
  const LevelLook lk = look(level);
  return {QColor(lk.chip_bg), QColor(lk.chip_fg), QColor(lk.band_bg)};
}

QLabel* makeVerdictChip(QWidget* parent) {
  auto* chip = new QLabel(parent);
  chip->setObjectName("verdictChip");
  chip->setAlignment(Qt::AlignCenter);
  QFont chip_font = chip->font();
  chip_font.setBold(true);
  chip_font.setPointSizeF(chip_font.pointSizeF() * 1.15);
  chip->setFont(chip_font);
  // Wide enough for the longest word, so the text beside it never shifts.
  chip->setFixedWidth(widestVerdictChip_px(QFontMetrics(chip_font)) + 24);
  return chip;
}

// ---------------------------------------------------------------------------------------------
VerdictBanner::VerdictBanner(QWidget* parent) : QFrame(parent) {
  setObjectName("verdictBanner");
  auto* row = new QHBoxLayout(this);
  row_ = row;
  row->setContentsMargins(8, 4, 8, 4);
  row->setSpacing(10);
  chip_ = makeVerdictChip(this);
  chip_->setMinimumHeight(QFontMetrics(chip_->font()).height() + 10);
  row->addWidget(chip_, 0, Qt::AlignTop);
  auto* text = new QVBoxLayout();
  text->setContentsMargins(0, 0, 0, 0);
  text->setSpacing(1);
  headline_ = new QLabel(this);
  headline_->setObjectName("verdictHeadline");
  QFont bold = headline_->font();
  bold.setBold(true);
  headline_->setFont(bold);
  headline_->setTextFormat(Qt::PlainText);
  headline_->setFixedHeight(QFontMetrics(bold).height() + 2);
  details_ = new QLabel(this);
  details_->setObjectName("verdictDetails");
  details_->setTextFormat(Qt::PlainText);
  details_->setWordWrap(false);
  details_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  // Two lines, always: the height never depends on the verdict (nothing below moves).
  details_->setFixedHeight(2 * details_->fontMetrics().lineSpacing() + 2);
  // The labels may be narrower than their text (elided to fit): never widen the window.
  for (QLabel* l : {headline_, details_}) {
    l->setMinimumWidth(1);
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  }
  text->addWidget(headline_);
  text->addWidget(details_);
  row->addLayout(text, 1);
  details_button_ = new QToolButton(this);
  details_button_->setObjectName("verdictDetailsButton");
  details_button_->setText(tr("Details\u2026"));
  details_button_->setToolTip(tr("Every reason of the verdict in full"));
  details_button_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  row->addWidget(details_button_, 0, Qt::AlignVCenter);
  connect(details_button_, &QToolButton::clicked, this, &VerdictBanner::showDetails);
  next_button_ = new QToolButton(this);
  next_button_->setObjectName("verdictSuggestionsButton");
  next_button_->setText(tr("What to do &next\u2026"));
  next_button_->setToolTip(tr("Suggestions for each reason of the verdict (Alt+N)"));
  next_button_->setAccessibleName(tr("What to do next"));
  next_button_->setAccessibleDescription(
      tr("Suggestions for each reason of the verdict: apply one, or try it at once"));
  next_button_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  row->addWidget(next_button_, 0, Qt::AlignVCenter);
  connect(next_button_, &QToolButton::clicked, this, &VerdictBanner::showSuggestions);
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  clear(false);
}

void VerdictBanner::showDetails() {
  if (!details_popup_) {
    details_popup_ = new QFrame(this, Qt::Popup);
    details_popup_->setObjectName("verdictDetailsPopup");
    details_popup_->setFrameShape(QFrame::StyledPanel);
    auto* box = new QVBoxLayout(details_popup_);
    box->setContentsMargins(10, 8, 10, 8);
    details_full_ = new QLabel(details_popup_);
    details_full_->setObjectName("verdictDetailsText");
    details_full_->setTextFormat(Qt::PlainText);
    details_full_->setWordWrap(true);
    details_full_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->addWidget(details_full_);
  }
  details_full_->setText(toolTip());  // the full text, as the tooltip and the report have it
  const int width = std::max(360, this->width());
  details_popup_->ensurePolished();
  details_full_->ensurePolished();           // its font (heightForWidth) as it will be shown
  details_full_->setFixedWidth(width - 24);  // the popup's margins and frame
  details_full_->setFixedHeight(details_full_->heightForWidth(width - 24));
  details_popup_->adjustSize();
  details_popup_->move(mapToGlobal(QPoint(0, height())));
  details_popup_->show();
}

void VerdictBanner::showSuggestions() {
  if (!has_verdict_ || !scenario_source_) return;
  if (!suggestions_popup_) {
    suggestions_popup_ = new QFrame(this, Qt::Popup);
    suggestions_popup_->setObjectName("verdictSuggestionsPopup");
    suggestions_popup_->setFrameShape(QFrame::StyledPanel);
    auto* box = new QVBoxLayout(suggestions_popup_);
    box->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(suggestions_popup_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    list_ = new SuggestionList(scroll);
    scroll->setWidget(list_);
    box->addWidget(scroll);
    // A click does its work and closes the list (the banner then shows what followed).
    auto close = [this] { suggestions_popup_->hide(); };
    connect(list_, &SuggestionList::applyRequested, this, [this, close](const Suggestion& s) {
      close();
      emit applyRequested(s);
    });
    connect(list_, &SuggestionList::tryRequested, this, [this, close](const Suggestion& s) {
      close();
      emit tryRequested(s);
    });
    connect(list_, &SuggestionList::tuneRequested, this, [this, close] {
      close();
      emit tuneRequested();
    });
  }
  list_->setVerdict(verdict_, scenario_source_());
  if (comparison_.isEmpty()) {
    list_->clearComparison();
  } else {
    list_->setComparison(comparison_, compared_before_, verdict_);
  }
  const int width = std::max(420, this->width());
  const QWidget* top = window();
  const int max_height = std::max(200, top->height() * 2 / 3);
  // The rows wrap: their height for the list's width (a scroll bar's room kept), not a hint.
  const int list_width = width - 4 - style()->pixelMetric(QStyle::PM_ScrollBarExtent);
  list_->setFixedWidth(list_width);
  list_->ensurePolished();
  const int wanted = list_->layout()->totalHeightForWidth(list_width);
  suggestions_popup_->resize(width, std::min(max_height, std::max(wanted, 60) + 8));
  suggestions_popup_->move(mapToGlobal(QPoint(0, height())));
  suggestions_popup_->show();
  list_->setFocus();
  if (auto* first = list_->findChild<QPushButton*>()) first->setFocus();
}

void VerdictBanner::beginTry(const QString& words) {
  try_before_ = verdict_;
  try_words_ = words;
}

void VerdictBanner::setReportAction(QAction* action) {
  if (!report_button_) {
    report_button_ = new QToolButton(this);
    report_button_->setObjectName("verdictReportButton");
    report_button_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    report_button_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    row_->addWidget(report_button_, 0, Qt::AlignVCenter);
  }
  report_button_->setDefaultAction(action);
}

namespace {
/// No verdict, or one of another setup: grey, so no colour claims anything about the setup shown.
QString neutralStyleSheet() {
  return "QFrame#verdictBanner { background: #F4F6F8; border: 1px solid #C9CFD6;"
         " border-left: 6px solid #C9CFD6; border-radius: 4px; }"
         " QLabel { color: #3A4148; background: transparent; border: none; }"
         " QLabel#verdictChip { background: #E4E7EB; color: #3A4148; border-radius: 4px;"
         " padding: 2px 6px; }";
}
}  // namespace

void VerdictBanner::showVerdict(const Verdict& verdict, const QString& context) {
  const bool restyle = !has_verdict_ || verdict.level != verdict_.level;
  if (try_before_ && verdict.final) {  // the run of a suggestion tried has ended
    compared_before_ = *try_before_;
    comparison_ = comparisonText(compared_before_, verdict, try_words_);
    compared_words_ = try_words_;
    try_before_.reset();
    if (list_) list_->setComparison(comparison_, compared_before_, verdict);
  }
  verdict_ = verdict;
  context_ = context;
  has_verdict_ = true;
  if (restyle && !stale_) {
    setStyleSheet(verdictStyleSheet(verdict.level, "verdictBanner"));
  }
  chip_->setText(verdictChipText(verdict.level));
  const QString full = comparison_.isEmpty() ? verdictPlainText(verdict)
                                             : comparison_ + ".\n" + verdictPlainText(verdict);
  setToolTip(full);
  setAccessibleName(tr("Run verdict"));
  setAccessibleDescription(full);
  layoutDetails();
}

void VerdictBanner::clear(bool run_started) {
  const QString text = run_started
                           ? tr("Running: the verdict so far appears here within a moment.")
                           : tr("No run yet: the verdict (OK / caution / not OK against the "
                                "patient's limits) appears here as soon as a run starts.");
  has_verdict_ = false;
  stale_ = false;
  verdict_ = Verdict{};
  if (!(run_started && try_before_)) {  // a run that is not a try: the comparison is over
    try_before_.reset();
    comparison_.clear();
    if (list_) list_->clearComparison();
  }
  context_.clear();
  setStyleSheet(neutralStyleSheet());
  chip_->setText(QString::fromUtf8("\u2014"));
  headline_->setText(tr("Run verdict"));
  setToolTip(text);
  setAccessibleName(tr("Run verdict"));
  setAccessibleDescription(text);
  layoutDetails();
}

QString VerdictBanner::staleWords() {
  return tr("From the previous setup \u2014 press Start");
}

void VerdictBanner::setStale(bool stale) {
  if (stale == stale_) return;
  stale_ = stale;
  if (!has_verdict_) return;
  setStyleSheet(stale_ ? neutralStyleSheet() : verdictStyleSheet(verdict_.level, "verdictBanner"));
  const QString full =
      stale_ ? staleWords() + ".\n" + verdictPlainText(verdict_) : verdictPlainText(verdict_);
  setToolTip(full);
  setAccessibleDescription(full);
  layoutDetails();
}

void VerdictBanner::resizeEvent(QResizeEvent* event) {
  QFrame::resizeEvent(event);
  layoutDetails();
}

void VerdictBanner::layoutDetails() {
  details_button_->setEnabled(has_verdict_);
  next_button_->setEnabled(has_verdict_ && (!verdict_.reasons.empty() || !comparison_.isEmpty()) &&
                           scenario_source_);
  const int width = std::max(40, details_->contentsRect().width());
  const QFontMetrics fm = details_->fontMetrics(), fmb = headline_->fontMetrics();
  if (!has_verdict_) {
    // The idle text (the banner's tooltip, whole) over the two lines, the second elided: word
    // wrap alone cut a longer language's third line off without a mark.
    details_->setWordWrap(false);
    details_->setText(twoLines(toolTip(), fm, width).join("\n"));
    headline_->setText(fmb.elidedText(tr("Run verdict"), Qt::ElideRight, width));
    return;
  }
  details_->setWordWrap(false);
  QString head = verdictHeadline(verdict_);
  if (!context_.isEmpty()) head += "  \u00B7  " + context_;
  if (!comparison_.isEmpty()) {
    // Before -> after first, so a narrow banner that elides the rest still shows both levels.
    head = tr("%1 \u2192 %2 \u00B7 tried \u201C%3\u201D")
               .arg(localVerdictWords(compared_before_.level), localVerdictWords(verdict_.level),
                    compared_words_);
  }
  if (stale_) head = staleWords() + ":  " + head;
  headline_->setText(fmb.elidedText(head, Qt::ElideRight, width));
  // One reason (or, when OK, the summary) gets both lines; two or more get a line each.
  QStringList lines;
  const int n = static_cast<int>(verdict_.reasons.size());
  if (n == 0) {
    lines = twoLines(localText(verdict_.summary_phrase, verdict_.summary), fm, width);
  } else if (n == 1) {
    lines = twoLines(bannerLine(verdict_.reasons[0]), fm, width);
  } else {
    lines << fm.elidedText(bannerLine(verdict_.reasons[0]), Qt::ElideRight, width);
    const QString more = n > 2 ? "  " + tr("(+%1 more)").arg(n - 2) : QString();
    lines << fm.elidedText(bannerLine(verdict_.reasons[1]), Qt::ElideRight,
                           width - fm.horizontalAdvance(more)) +
                 more;
  }
  details_->setText(lines.join("\n"));
}

QString VerdictBanner::chipText() const {
  return chip_->text();
}
QString VerdictBanner::headlineText() const {
  return headline_->text();
}
QString VerdictBanner::detailText() const {
  return details_->text();
}

}  // namespace kjosim::ui
