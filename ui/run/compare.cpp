#include "ui/run/compare.h"

#include <QCoreApplication>

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollArea>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/control/control_law.h"
#include "engine/paper/paper.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/verdict_banner.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/phrase_text.h"
#include "ui/widgets/wrap_button.h"

namespace kjosim::ui {

namespace {
/// A claim's sentence (the paper-claims table's) in the language installed.
QString claimWords(const char* claim) {
  return QCoreApplication::translate(kPhraseContext, claim);
}
}  // namespace

QString controllerLabel(const ControllerParams& p) {
  // sign, sat and tanh are the functions' names in every language (overlayLook reads them);
  // the pseudo-sign has words.
  static const char* switching[] = {QT_TRANSLATE_NOOP("CompareRunner", "pseudo-sign"), "sign",
                                    "sat", "tanh"};
  const ControlLawInfo& law = controlLaw(p.type);
  QString label = fieldText(law.label);
  if (law.uses("switching")) {
    label += ", " +
             QCoreApplication::translate("CompareRunner", switching[static_cast<int>(p.switching)]);
  }
  if (law.uses("regressor") && p.regressor == RegressorKind::Extended)
    label += ", " + QCoreApplication::translate("CompareRunner", "ext.", "extended regressor");
  return label;
}

CompareRunner::CompareRunner(QObject* parent)
    : QObject(parent), job_({{}, [this](Outcome done) { deliver(std::move(done)); }}) {}

CompareRunner::~CompareRunner() = default;  // job_ abandons the run: cancels and joins

bool CompareRunner::run(const Scenario& scenario, const QString& label) {
  if (job_.busy()) return false;
  label_ = label;
  return job_.start([scenario](Job::Context& job) {
    Outcome r;
    try {
      Simulation sim(scenario);
      r.history = std::make_shared<RunHistory>();
      while (!job.cancelled() && sim.advance()) r.history->append(sim.sample());
      r.metrics = sim.metrics();
      r.fault = sim.fault();
    } catch (const std::invalid_argument& e) {
      r.error = e.what();
    }
    return r;
  });
}

void CompareRunner::deliver(Outcome done) {
  CompareResult r;
  r.label = label_;
  r.history = std::move(done.history);
  r.metrics = std::move(done.metrics);
  r.fault = std::move(done.fault);
  r.error = QString::fromStdString(done.error);
  result_ = std::move(r);
  emit finished();
}

std::optional<CompareResult> CompareRunner::take() {
  std::optional<CompareResult> out;
  out.swap(result_);
  return out;
}

// ---------------------------------------------------------------------------------------------
ComparePanel::ComparePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(8, 8, 8, 8);
  layout->setSpacing(6);
  auto* title = new QLabel(tr("Compare controllers"), this);
  title->setObjectName("panelTitle");
  // The tab neither scrolls nor may grow past 1024x700, and a language 40 % longer than English
  // needed ~95 px more than it has: what the tab does is said on hover (it was two lines under
  // the title), words wrap rather than widen the tab (what is wider is cut), and so do the
  // buttons' (WrapButton).
  title->setWordWrap(true);
  title->setToolTip(
      tr("Reruns the same patient and exercise with another controller and draws it dashed over "
         "the charts, with the metrics side by side."));
  layout->addWidget(title);

  // The claim sentences and verdict words are the paper-claims table's (engine/paper/paper.h).
  auto* presets = new QLabel(tr("<b>Check two of the paper's claims</b>"), this);
  presets->setWordWrap(true);
  layout->addWidget(presets);
  fractional_vs_integer_ = new WrapButton(tr("Fractional vs integer order (add ITSMC)"), this);
  fractional_vs_integer_->setObjectName("compareItsmcPreset");
  fractional_vs_integer_->setToolTip(
      tr("Adds ITSMC (the β → 1 surface, same gains, reaching and adaptive laws) and judges on "
         "these two runs “%1” and “%2”: holds or does not hold, as in the paper-claims table.")
          .arg(claimWords(paper::kFractionalChatteringClaim),
               claimWords(paper::kFractionalTrackingClaim)));
  chattering_ = new WrapButton(tr("Without chattering avoidance (add sign(s))"), this);
  chattering_->setObjectName("compareSignPreset");
  chattering_->setToolTip(
      tr("Adds the same controller with sign(s) instead of the pseudo-sign (paper Fig. 7) and "
         "judges on these two runs “%1”: holds or does not hold, as in the paper-claims table.")
          .arg(claimWords(paper::kPseudoSignClaim)));
  layout->addWidget(fractional_vs_integer_);
  layout->addWidget(chattering_);

  // Any other controller: no heading of its own ("Or choose"), whose line the table needed in
  // a longer language.
  auto* custom = new QGridLayout();
  custom->addWidget(new QLabel(tr("Controller"), this), 0, 0);
  type_ = new QComboBox(this);
  type_->setObjectName("compareController");
  // The law's name in the box ("STA"), its words ("  super-twisting (…)") on hover, as the
  // switching box below: whole, the pseudo locale's super-twisting label made the tab 609 px
  // wide in a 436 px column (its table cut at the right), and the default's was cut in the box.
  type_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  type_->setMinimumContentsLength(14);
  for (const ControlLawInfo& law : controlLaws()) {
    const QString token = QString::fromUtf8(law.token.data(), static_cast<int>(law.token.size()));
    const QString label = choiceLabel("type", token);
    type_->addItem(label.section("  ", 0, 0), token);
    type_->setItemData(type_->count() - 1, label, Qt::ToolTipRole);
  }
  custom->addWidget(type_, 0, 1);
  custom->addWidget(new QLabel(tr("Switching"), this), 1, 0);
  switching_ = new QComboBox(this);
  switching_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  switching_->setMinimumContentsLength(14);
  switching_->setObjectName("compareSwitching");
  for (auto name : kSwitchingNames) {
    const QString token = QString::fromUtf8(name.data(), static_cast<int>(name.size()));
    // The name in the box, its note ("  (chattering avoidance)") on hover: in this narrow
    // column the whole label was cut in a language 40 % longer than English.
    const QString label = choiceLabel("switching", token);
    switching_->addItem(label.section("  (", 0, 0), token);
    switching_->setItemData(switching_->count() - 1, label, Qt::ToolTipRole);
  }
  // A law without a switching function leaves the choice off rather than pretend to use it.
  auto switchingInUse = [this] {
    const ControlLawInfo* law = findControlLaw(type_->currentData().toString().toStdString());
    switching_->setEnabled(law && law->uses("switching"));
  };
  connect(type_, &QComboBox::currentIndexChanged, this, switchingInUse);
  switchingInUse();
  custom->addWidget(switching_, 1, 1);
  custom->setColumnStretch(1, 1);
  layout->addLayout(custom);
  auto* buttons = new QHBoxLayout();
  add_ = new WrapButton(tr("Add comparison run"), this);
  add_->setObjectName("compareAdd");
  add_->setToolTip(
      tr("Runs the same patient and exercise with the controller and switching "
         "chosen above and draws it over this run, dashed"));
  clear_ = new WrapButton(tr("Clear comparisons"), this);
  clear_->setObjectName("compareClear");
  clear_->setToolTip(tr("Removes every comparison run from the charts and the table"));
  buttons->addWidget(add_);
  buttons->addWidget(clear_);
  note_ = new QLabel(this);
  note_->setObjectName("hint");
  note_->setWordWrap(true);
  note_->setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  // Beside the buttons, two lines reserved: the note coming and going never moves the table
  // (issue 8 item 4), and at 1024x700 a row of its own left the table no room for its rows.
  note_->ensurePolished();
  note_->setFixedHeight(2 * note_->fontMetrics().lineSpacing() + 2);
  note_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  // Word wrap alone cut a third line off unmarked where a longer language's buttons leave it
  // little room: two lines, the second elided, the whole note on hover (fitNote()).
  note_->setWordWrap(false);
  // And room for a few words of it: the pseudo locale's buttons left it 0 px (they wrap now).
  note_->setMinimumWidth(14 * note_->fontMetrics().averageCharWidth());
  buttons->addWidget(note_, 1);
  layout->addLayout(buttons);

  table_ = new QTableWidget(this);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // Columns as wide as their values and a horizontal scroll bar when they do not fit: a
  // stretched column elided "not reached" to "not …" at 1024 px (issue 8 item 2).
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->setTextElideMode(Qt::ElideNone);
  table_->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
  table_->horizontalHeader()->setDefaultAlignment(Qt::AlignCenter);
  table_->setObjectName("compareTable");
  table_->setWordWrap(true);
  layout->addWidget(table_, 1);
  const QString better =
      tr("✓ in bold: the better run in each row. Lower is better for every row (errors, reaching "
         "time, current, time at the limit, chattering, ∫ i² dt, time at a stop; for the verdict "
         "OK < caution < not OK); the Ts bound is a promise, not a result, and is not compared.");
  table_->setToolTip(better);
  // At 1024x700 the table keeps its header and the verdict with two metrics in view, and the
  // verdicts on the claims scroll in at least three lines: their eight lines left the table
  // only its header.
  table_->ensurePolished();
  const int header_px =
      3 * table_->fontMetrics().lineSpacing() + 8;  // "FFOASMC/pseudo-sign/(main)"
  table_->setMinimumHeight(header_px + 3 * table_->verticalHeader()->defaultSectionSize() +
                           2 * table_->frameWidth() +
                           table_->style()->pixelMetric(QStyle::PM_ScrollBarExtent));
  claims_scroll_ = new QScrollArea(this);
  claims_scroll_->setWidgetResizable(true);
  claims_scroll_->setFrameShape(QFrame::NoFrame);
  claims_scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  claim_verdicts_ = new QLabel(claims_scroll_);
  claim_verdicts_->setObjectName("claimVerdicts");
  claim_verdicts_->setWordWrap(true);
  claim_verdicts_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  claim_verdicts_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  claims_scroll_->setWidget(claim_verdicts_);
  claims_scroll_->setMinimumHeight(3 * claim_verdicts_->fontMetrics().lineSpacing() + 4);
  claim_verdicts_->hide();
  claims_scroll_->hide();
  layout->addWidget(claims_scroll_);
  // One line under the table, the whole rule on hover: four lines of it left the table's rows
  // no room at 1024x700. Short enough to stay one line in a language 40 % longer.
  auto* legend = new QLabel(tr("✓ bold: the better run (hover for more)"), this);
  legend->setObjectName("hint");
  legend->setWordWrap(true);
  legend->setToolTip(better);
  layout->addWidget(legend);

  auto request = [this](ControllerType t, SwitchingFunction s) { emit compareRequested(t, s); };
  connect(fractional_vs_integer_, &QPushButton::clicked, this,
          [request] { request(ControllerType::Itsmc, SwitchingFunction::PseudoSign); });
  connect(chattering_, &QPushButton::clicked, this,
          [request] { request(ControllerType::Ffoasmc, SwitchingFunction::Sign); });
  connect(add_, &QPushButton::clicked, this, [this, request] {
    const ControlLawInfo* law = findControlLaw(type_->currentData().toString().toStdString());
    if (!law) return;
    request(law->type, static_cast<SwitchingFunction>(switching_->currentIndex()));
  });
  connect(clear_, &QPushButton::clicked, this, &ComparePanel::clearRequested);
  setColumns({});
}

void ComparePanel::setColumns(const QList<QPair<QString, RunMetrics>>& columns) {
  // Row 0 is the verdict; the metric rows follow (metricRows(), the metrics panel's order).
  constexpr int kVerdictRow = 0, kFirstMetricRow = 1;
  const QList<MetricRow> names = metricRows(RunMetrics{});
  table_->clear();
  table_->setRowCount(kFirstMetricRow + names.size());
  table_->setColumnCount(std::max<int>(1, columns.size()));
  // A column's head is its label, a part a line ("FFOASMC\npseudo-sign\n(main)"): narrow
  // columns, whole words; the label in one line on hover.
  for (int c = 0; c < columns.size(); ++c) {
    QString label = columns[c].first;
    const bool main = label.endsWith(QLatin1String(" (main)"));  // the run controller's mark
    if (main) label.chop(7);
    QString head = QString(label).replace(", ", "\n");
    if (main) head += "\n" + tr("(main)"), label += " " + tr("(main)");
    auto* item = new QTableWidgetItem(head);
    item->setToolTip(label);
    table_->setHorizontalHeaderItem(c, item);
  }
  if (columns.isEmpty()) table_->setHorizontalHeaderItem(0, new QTableWidgetItem(tr("Main run")));
  QStringList row_labels{tr("Verdict")};
  for (const MetricRow& r : names) row_labels << r.label;
  // The names no wider than English's longest: a longer language elides them, the whole name
  // on hover (the pseudo locale's pushed the cells out of the page at 1024 px).
  for (int r = 0; r < row_labels.size(); ++r) {
    auto* head = new QTableWidgetItem(row_labels[r]);
    head->setToolTip(row_labels[r]);
    table_->setVerticalHeaderItem(r, head);
  }
  table_->verticalHeader()->setMaximumWidth(
      table_->verticalHeader()->fontMetrics().horizontalAdvance(
          QStringLiteral("Max |error| incl. start-up (not judged)")) +
      16);
  // Each row's numbers, to mark the better run (lower is better for every row).
  QVector<QVector<double>> numbers(kFirstMetricRow + names.size(), QVector<double>(columns.size()));
  for (int c = 0; c < columns.size(); ++c) {
    const Verdict& v = columns[c].second.verdict;
    // Words and a tint (never colour alone); the check mark is kept for "the better run".
    static const char* words[] = {QT_TR_NOOP("OK"), QT_TR_NOOP("Caution"), QT_TR_NOOP("Not OK")};
    static const char* tints[] = {"#E6F5EF", "#FFF4DC", "#FDEBD9"};
    auto* verdict = new QTableWidgetItem(tr(words[static_cast<int>(v.level)]));
    verdict->setToolTip(verdictPlainText(v));
    verdict->setBackground(QColor(tints[static_cast<int>(v.level)]));
    verdict->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->setItem(kVerdictRow, c, verdict);
    numbers[kVerdictRow][c] = static_cast<double>(v.level);
    const QList<MetricRow> rows = metricRows(columns[c].second);
    for (int r = 0; r < rows.size(); ++r) {
      auto* item = new QTableWidgetItem(rows[r].value);
      item->setToolTip(rows[r].help);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(kFirstMetricRow + r, c, item);
      numbers[kFirstMetricRow + r][c] = rows[r].number;
    }
  }
  for (int r = 0; r < numbers.size() && columns.size() > 1; ++r) {
    double best = std::numeric_limits<double>::quiet_NaN(), worst = best;
    for (double x : numbers[r]) {
      if (std::isnan(x)) continue;
      best = std::isnan(best) ? x : std::min(best, x);
      worst = std::isnan(worst) ? x : std::max(worst, x);
    }
    if (std::isnan(best) || best == worst) continue;  // nothing to choose between
    // Judged on what is shown: values that read the same are marked alike, and a row whose
    // values all read the same is not marked.
    QString best_text, worst_text;
    for (int c = 0; c < columns.size(); ++c) {
      if (numbers[r][c] == best) best_text = table_->item(r, c)->text();
      if (numbers[r][c] == worst) worst_text = table_->item(r, c)->text();
    }
    if (best_text == worst_text) continue;
    for (int c = 0; c < columns.size(); ++c) {
      QTableWidgetItem* item = table_->item(r, c);
      if (item->text() != best_text) continue;
      QFont bold = item->font();
      bold.setBold(true);
      item->setFont(bold);
      item->setText(QString::fromUtf8("✓ ") + item->text());
      item->setToolTip(item->toolTip() + "\n" +
                       tr("(the better value in this row: lower is better)"));
    }
  }
  clear_->setEnabled(columns.size() > 1);
  showClaimVerdicts(columns);
}

void ComparePanel::showClaimVerdicts(const QList<QPair<QString, RunMetrics>>& columns) {
  // A claim is judged when the main run is FFOASMC with the pseudo-sign and a comparison
  // differs from it only in what the claim is about (the labels say so: controllerLabel()).
  QStringList lines;
  // The labels as controllerLabel() writes them in the language installed.
  ControllerParams paper_run;  // FFOASMC with the pseudo-sign
  ControllerParams integer_run = paper_run, sign_run = paper_run;
  integer_run.type = ControllerType::Itsmc;
  sign_run.switching = SwitchingFunction::Sign;
  const QString fractional = controllerLabel(paper_run);
  if (!columns.isEmpty() && columns.front().first.startsWith(fractional)) {
    QString rest = columns.front().first.mid(fractional.size());  // ", ext." and " (main)"
    rest.chop(QString(" (main)").size());
    const RunMetrics& main = columns.front().second;
    for (int c = 1; c < columns.size(); ++c) {
      if (columns[c].first == controllerLabel(integer_run) + rest) {
        const Phrase p = paper::fractionalVsIntegerPhrase(main, columns[c].second);
        lines << localText(p, p.english());
      } else if (columns[c].first == controllerLabel(sign_run) + rest) {
        const Phrase p = paper::pseudoSignVsSignPhrase(main, columns[c].second);
        lines << localText(p, p.english());
      }
    }
  }
  lines.removeDuplicates();
  claim_verdicts_->setText(lines.join("\n"));
  claim_verdicts_->setVisible(!lines.isEmpty());
  claims_scroll_->setVisible(!lines.isEmpty());
}

void ComparePanel::setBusy(bool busy, const QString& note) {
  for (QPushButton* b : {add_, fractional_vs_integer_, chattering_}) b->setEnabled(!busy);
  note_->setToolTip(note);  // the whole note; fitNote() shows it in two lines
  fitNote();
}

void ComparePanel::fitNote() {
  const int width_px = std::max(40, note_->contentsRect().width());
  note_->setText(twoLines(note_->toolTip(), note_->fontMetrics(), width_px).join('\n'));
}

void ComparePanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  fitNote();
}

}  // namespace kjosim::ui
