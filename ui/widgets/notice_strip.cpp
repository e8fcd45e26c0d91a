#include "ui/widgets/notice_strip.h"

#include <QEvent>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QResizeEvent>
#include <algorithm>

#include "ui/widgets/problem_words.h"

namespace kjosim::ui {

namespace {
constexpr int kFramePadding_px = 2 * 6 + 2 * 1;  // the banners' padding and border (style sheet)
}

NoticeStrip::NoticeStrip(QWidget* parent) : QWidget(parent) {
  setObjectName("noticeStrip");
  layout_ = new QHBoxLayout(this);
  layout_->setContentsMargins(0, 0, 0, 0);
  layout_->setSpacing(6);
  idle_ = new QLabel(tr("No problems or notices."), this);
  idle_->setObjectName("hint");
  idle_->setContentsMargins(10, 0, 0, 0);
  layout_->addWidget(idle_, 1);
  ensurePolished();
  setFixedHeight(stripHeight(font()));
}

int NoticeStrip::stripHeight(const QFont& font) {
  QFont bold = font;
  bold.setBold(true);
  const QFontMetrics fm(bold);
  return kLines * fm.lineSpacing() + kFramePadding_px + 2;
}

void NoticeStrip::addNotice(QWidget* notice, int stretch) {
  notice->setParent(this);
  notice->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);  // the strip decides
  layout_->addWidget(notice, stretch);
  notices_.append(notice);
  notice->installEventFilter(this);
  updateIdle();
}

bool NoticeStrip::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::ShowToParent || event->type() == QEvent::HideToParent) updateIdle();
  return QWidget::eventFilter(watched, event);
}

void NoticeStrip::updateIdle() {
  const bool any = std::any_of(notices_.begin(), notices_.end(),
                               [](const QWidget* w) { return !w->isHidden(); });
  idle_->setVisible(!any);
}

// ---------------------------------------------------------------------------------------------
ProblemBanner::ProblemBanner(QWidget* parent) : QLabel(parent) {
  setObjectName("problemBanner");
  setTextFormat(Qt::RichText);
  setWordWrap(false);  // lines are elided to the width instead: the strip has kLines lines
  setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
}

void ProblemBanner::setProblems(const QStringList& problems) {
  problems_ = problems;
  QStringList lines;
  for (const QString& p : problems)
    lines << problemInWords(p) + "   [" + p.section(": ", 0, 0) + "]";
  full_ = tr("Start is disabled until this is fixed:\n%1").arg(lines.join("\n"));
  setToolTip(full_);
  relayoutText();
}

void ProblemBanner::resizeEvent(QResizeEvent* event) {
  QLabel::resizeEvent(event);
  relayoutText();
}

void ProblemBanner::relayoutText() {
  QFont bold = font();
  bold.setBold(true);
  const QFontMetrics fm(bold);  // measured bold: never wider than what is painted
  const int width = std::max(40, contentsRect().width() - 2);
  const QString head = tr("Start is disabled until this is fixed: ");
  QStringList words;
  for (const QString& p : problems_) words << QString::fromUtf8("⚠ ") + problemInWords(p);
  QStringList html;
  // Line 1: the head and the first problem; line 2: the next one, or "… and N more".
  const int n = static_cast<int>(words.size());
  if (n == 0) {
    setText({});
    return;
  }
  const int head_px = fm.horizontalAdvance(head);
  html
      << "<b>" + head.toHtmlEscaped() + "</b>" +
             fm.elidedText(words[0], Qt::ElideRight, std::max(20, width - head_px)).toHtmlEscaped();
  if (n >= 2) {
    const QString more = n > 2 ? tr("   … and %1 more (hover for the list)").arg(n - 2) : QString();
    const int more_px = fm.horizontalAdvance(more);
    html << fm.elidedText(words[1], Qt::ElideRight, std::max(20, width - more_px)).toHtmlEscaped() +
                more.toHtmlEscaped();
  }
  setText(html.join("<br>"));
}

}  // namespace kjosim::ui
