#include "kjosim/ui/compare.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <stdexcept>

#include "kjosim/paper.h"
#include "kjosim/ui/labels.h"
#include "kjosim/ui/metrics_panel.h"

namespace kjosim::ui {

QString controllerLabel(const ControllerParams& p) {
  static const char* types[] = {"FFOASMC", "ITSMC", "ISMC"};
  static const char* switching[] = {"pseudo-sign", "sign", "sat", "tanh"};
  QString label = QString("%1, %2").arg(types[static_cast<int>(p.type)],
                                        switching[static_cast<int>(p.switching)]);
  if (p.regressor == RegressorKind::Extended) label += ", ext.";
  return label;
}

CompareRunner::CompareRunner(QObject* parent) : QObject(parent) {}

CompareRunner::~CompareRunner() {
  cancel_ = true;
  join();
}

void CompareRunner::join() {
  if (thread_.joinable()) thread_.join();
}

bool CompareRunner::run(const Scenario& scenario, const QString& label) {
  if (busy_) return false;
  join();
  busy_ = true;
  cancel_ = false;
  thread_ = std::thread([this, scenario, label] {
    CompareResult r;
    r.label = label;
    try {
      Simulation sim(scenario);
      r.history = std::make_shared<RunHistory>();
      while (!cancel_ && sim.advance()) r.history->append(sim.sample());
      r.metrics = sim.metrics();
      r.fault = sim.fault();
    } catch (const std::invalid_argument& e) {
      r.error = QString::fromStdString(e.what());
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = std::move(r);
    }
    busy_ = false;
    emit finished();  // queued to the UI thread
  });
  return true;
}

std::optional<CompareResult> CompareRunner::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<CompareResult> out;
  out.swap(result_);
  return out;
}

// ---------------------------------------------------------------------------------------------
ComparePanel::ComparePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(8, 8, 8, 8);
  layout->setSpacing(6);
  auto* title = new QLabel("Compare controllers", this);
  title->setObjectName("panelTitle");
  layout->addWidget(title);
  auto* intro = new QLabel(
      "Reruns the same patient and exercise with another controller and draws it dashed over the "
      "charts, with the metrics side by side.",
      this);
  intro->setWordWrap(true);
  layout->addWidget(intro);

  // The claim sentences and verdict words are the paper-claims table's (kjosim/paper.h).
  auto* presets = new QLabel("<b>Check two of the paper's claims</b>", this);
  layout->addWidget(presets);
  fractional_vs_integer_ = new QPushButton("Fractional vs integer order (add ITSMC)", this);
  fractional_vs_integer_->setToolTip(
      QString::fromUtf8("Adds ITSMC (the β → 1 surface, same gains, reaching and adaptive laws) "
                        "and judges on these two runs “%1” and “%2”: holds or does not hold, "
                        "as in the paper-claims table.")
          .arg(QString::fromUtf8(paper::kFractionalChatteringClaim),
               QString::fromUtf8(paper::kFractionalTrackingClaim)));
  chattering_ = new QPushButton("Without chattering avoidance (add sign(s))", this);
  chattering_->setToolTip(
      QString::fromUtf8("Adds the same controller with sign(s) instead of the pseudo-sign (paper "
                        "Fig. 7) and judges on these two runs “%1”: holds or does not hold, as in "
                        "the paper-claims table.")
          .arg(QString::fromUtf8(paper::kPseudoSignClaim)));
  layout->addWidget(fractional_vs_integer_);
  layout->addWidget(chattering_);

  auto* custom = new QGridLayout();
  custom->addWidget(new QLabel("<b>Or choose</b>", this), 0, 0, 1, 2);
  custom->addWidget(new QLabel("Controller", this), 1, 0);
  type_ = new QComboBox(this);
  for (auto name : kControllerTypeNames) {
    const QString token = QString::fromUtf8(name.data(), static_cast<int>(name.size()));
    type_->addItem(choiceLabel("type", token), token);
  }
  custom->addWidget(type_, 1, 1);
  custom->addWidget(new QLabel("Switching", this), 2, 0);
  switching_ = new QComboBox(this);
  switching_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  switching_->setMinimumContentsLength(14);
  for (auto name : kSwitchingNames) {
    const QString token = QString::fromUtf8(name.data(), static_cast<int>(name.size()));
    switching_->addItem(choiceLabel("switching", token), token);
  }
  custom->addWidget(switching_, 2, 1);
  custom->setColumnStretch(1, 1);
  layout->addLayout(custom);
  auto* buttons = new QHBoxLayout();
  add_ = new QPushButton("Add comparison run", this);
  clear_ = new QPushButton("Clear comparisons", this);
  buttons->addWidget(add_);
  buttons->addWidget(clear_);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  note_ = new QLabel(this);
  note_->setObjectName("hint");
  note_->setWordWrap(true);
  note_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  // Two lines reserved: the note coming and going never moves the table (issue 8 item 4).
  note_->ensurePolished();
  note_->setFixedHeight(2 * note_->fontMetrics().lineSpacing() + 4);
  layout->addWidget(note_);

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
  claim_verdicts_ = new QLabel(this);
  claim_verdicts_->setObjectName("claimVerdicts");
  claim_verdicts_->setWordWrap(true);
  claim_verdicts_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  claim_verdicts_->hide();
  layout->addWidget(claim_verdicts_);

  auto request = [this](ControllerType t, SwitchingFunction s) { emit compareRequested(t, s); };
  connect(fractional_vs_integer_, &QPushButton::clicked, this,
          [request] { request(ControllerType::Itsmc, SwitchingFunction::PseudoSign); });
  connect(chattering_, &QPushButton::clicked, this,
          [request] { request(ControllerType::Ffoasmc, SwitchingFunction::Sign); });
  connect(add_, &QPushButton::clicked, this, [this, request] {
    request(static_cast<ControllerType>(type_->currentIndex()),
            static_cast<SwitchingFunction>(switching_->currentIndex()));
  });
  connect(clear_, &QPushButton::clicked, this, &ComparePanel::clearRequested);
  setColumns({});
}

void ComparePanel::setColumns(const QList<QPair<QString, RunMetrics>>& columns) {
  const QList<MetricRow> names = metricRows(RunMetrics{});
  table_->clear();
  table_->setRowCount(names.size());
  table_->setColumnCount(std::max<int>(1, columns.size()));
  QStringList headers;
  for (const auto& c : columns) {
    QString h = c.first;
    h.replace(", ", "\n");  // "FFOASMC\npseudo-sign": narrow columns, whole words
    h.replace(" (main)", "\n(main)");
    headers << h;
  }
  if (columns.isEmpty()) headers << "Main run";
  table_->setHorizontalHeaderLabels(headers);
  QStringList row_labels;
  for (const MetricRow& r : names) row_labels << r.label;
  table_->setVerticalHeaderLabels(row_labels);
  for (int c = 0; c < columns.size(); ++c) {
    const QList<MetricRow> rows = metricRows(columns[c].second);
    for (int r = 0; r < rows.size(); ++r) {
      auto* item = new QTableWidgetItem(rows[r].value);
      item->setToolTip(rows[r].help);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  }
  clear_->setEnabled(columns.size() > 1);
  showClaimVerdicts(columns);
}

void ComparePanel::showClaimVerdicts(const QList<QPair<QString, RunMetrics>>& columns) {
  // A claim is judged when the main run is FFOASMC with the pseudo-sign and a comparison
  // differs from it only in what the claim is about (the labels say so: controllerLabel()).
  QStringList lines;
  const QString fractional = "FFOASMC, pseudo-sign";
  if (!columns.isEmpty() && columns.front().first.startsWith(fractional)) {
    QString rest = columns.front().first.mid(fractional.size());  // ", ext." and " (main)"
    rest.chop(QString(" (main)").size());
    const RunMetrics& main = columns.front().second;
    for (int c = 1; c < columns.size(); ++c) {
      if (columns[c].first == "ITSMC, pseudo-sign" + rest) {
        lines << QString::fromStdString(paper::judgeFractionalVsInteger(main, columns[c].second));
      } else if (columns[c].first == "FFOASMC, sign" + rest) {
        lines << QString::fromStdString(paper::judgePseudoSignVsSign(main, columns[c].second));
      }
    }
  }
  lines.removeDuplicates();
  claim_verdicts_->setText(lines.join("\n"));
  claim_verdicts_->setVisible(!lines.isEmpty());
}

void ComparePanel::setBusy(bool busy, const QString& note) {
  for (QPushButton* b : {add_, fractional_vs_integer_, chattering_}) b->setEnabled(!busy);
  note_->setText(note);
}

}  // namespace kjosim::ui
