#include "ui/rehearse/study_percentile_table.h"

#include <QHeaderView>
#include <cmath>

#include "engine/study/study_stats.h"
#include "ui/run/metrics_panel.h"

namespace kjosim::ui {

namespace {
std::size_t metricIndex(std::string_view name) {
  for (std::size_t k = 0; k < kStudyMetricNames.size(); ++k) {
    if (kStudyMetricNames[k] == name) return k;
  }
  return kStudyMetricNames.size();  // not reached: the names below are the engine's
}
bool endsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}
constexpr double kRadToDeg = 57.295779513082320876798;
}  // namespace

const std::vector<StudyMetricRow>& studyMetricRows() {
  static const std::vector<StudyMetricRow> rows = [] {
    // The metricRows() key of each column; the table is then put in metricRows() order.
    const std::vector<std::pair<const char*, const char*>> keys = {
        {"rms_error_rad", "rms_error"},
        {"rms_error_after_reach_rad", "rms_error_after_reach"},
        {"max_error_rad", "max_error"},
        {"reaching_time_s", "reaching_time"},
        {"ts_bound_s", "ts_bound"},
        {"peak_current_A", "peak_current"},
        {"saturation_time_s", "saturation_time"},
        {"saturation_events", "saturation_events"},
        {"chattering_index_A_per_s", "chattering"},
        {"current_sq_integral_A2s", "current_sq"},
        {"stop_contact_time_s", "stop_time"},
    };
    std::vector<StudyMetricRow> out;
    for (const MetricRow& r : metricRows(RunMetrics{})) {
      for (const auto& [column, key] : keys) {
        if (r.key == key) out.push_back({metricIndex(column), r.key});
      }
    }
    return out;
  }();
  return rows;
}

QString studyMetricLabel(std::size_t metric) {
  for (const StudyMetricRow& m : studyMetricRows()) {
    if (m.metric != metric) continue;
    for (const MetricRow& r : metricRows(RunMetrics{})) {
      if (r.key == m.row_key) return r.label;
    }
  }
  return QString::fromUtf8(kStudyMetricNames[metric].data(),
                           static_cast<int>(kStudyMetricNames[metric].size()));
}

QString studyMetricUnit(std::size_t metric) {
  const std::string_view n = kStudyMetricNames[metric];
  if (endsWith(n, "_rad")) return QString::fromUtf8("°");
  if (endsWith(n, "_A_per_s")) return "A/s";
  if (endsWith(n, "_A2s")) return QString::fromUtf8("A²·s");
  if (endsWith(n, "_A")) return "A";
  if (endsWith(n, "_s")) return "s";
  return QString();
}

double studyMetricDisplayValue(std::size_t metric, double value) {
  return endsWith(kStudyMetricNames[metric], "_rad") ? value * kRadToDeg : value;
}

StudyPercentileTable::StudyPercentileTable(QWidget* parent) : QTableWidget(parent) {
  setObjectName("studyPercentiles");
  setColumnCount(5);
  setHorizontalHeaderLabels({"", tr("p5"), tr("median"), tr("p95"), tr("max")});
  const QStringList tips = {
      "", tr("5th percentile over the runs (nearest rank): 95 % of the runs are at or above it"),
      tr("50th percentile (nearest rank): half of the runs are at or below it"),
      tr("95th percentile (nearest rank): 95 % of the runs are at or below it"),
      tr("The largest value of any run")};
  for (int c = 1; c < 5; ++c) horizontalHeaderItem(c)->setToolTip(tips[c]);
  setRowCount(static_cast<int>(studyMetricRows().size()));
  verticalHeader()->hide();
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionMode(QAbstractItemView::NoSelection);
  setFocusPolicy(Qt::NoFocus);
  setWordWrap(true);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  // The metric names wrap in a column that takes what the numbers leave; the numbers never wrap.
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  horizontalHeader()->setSectionResizeMode(Metric, QHeaderView::Stretch);
  horizontalHeader()->setMinimumSectionSize(40);
  verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  clearResults();
}

int StudyPercentileTable::rowOf(std::size_t metric) const {
  const auto& rows = studyMetricRows();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].metric == metric) return static_cast<int>(r);
  }
  return -1;
}

void StudyPercentileTable::setLabels(
    const std::array<std::size_t, kStudyMetricNames.size()>* counts, long long runs) {
  const auto& rows = studyMetricRows();
  const QList<MetricRow> labels = metricRows(RunMetrics{});
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (const MetricRow& m : labels) {
      if (m.key != rows[r].row_key) continue;
      QString text = m.label;
      const std::size_t n = counts ? (*counts)[rows[r].metric] : 0;
      QString tip = m.help;
      if (counts && n > 0 && n != static_cast<std::size_t>(runs))
        text += tr(" (%1 of %2 runs)").arg(n).arg(runs);
      if (counts && n == 0) tip += tr("\nNo run of the study has a value.");
      auto* item = new QTableWidgetItem(text);
      item->setToolTip(tip);
      item->setData(kValueRole, static_cast<double>(n));
      setItem(static_cast<int>(r), Metric, item);
    }
  }
}

void StudyPercentileTable::clearResults() {
  setLabels(nullptr, 0);
  for (int r = 0; r < rowCount(); ++r) {
    for (int c = P5; c <= Max; ++c) {
      auto* item = new QTableWidgetItem(QString::fromUtf8("—"));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      setItem(r, c, item);
    }
  }
}

void StudyPercentileTable::showResults(const Study& study,
                                       const std::vector<MemberResult>& results) {
  // One metrics row per percentile column, printed by metricRows() like a single run's metrics.
  std::array<std::array<double, kStudyMetricNames.size()>, 5> columns{};
  std::array<std::size_t, kStudyMetricNames.size()> counts{};
  for (std::size_t k = 0; k < kStudyMetricNames.size(); ++k) {
    const MetricPercentiles p = metricPercentiles(study, results, k);
    counts[k] = p.count;
    columns[P5][k] = p.p5;
    columns[P50][k] = p.p50;
    columns[P95][k] = p.p95;
    columns[Max][k] = p.max;
  }
  long long ran = 0;
  for (const MemberResult& r : results) ran += r.ran() ? 1 : 0;
  setLabels(&counts, ran);
  const auto& rows = studyMetricRows();
  for (int c = P5; c <= Max; ++c) {
    const QList<MetricRow> printed = metricRows(runMetricsOf(columns[static_cast<std::size_t>(c)]));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const std::size_t k = rows[r].metric;
      QString text = QString::fromUtf8("—");
      if (counts[k] > 0) {
        for (const MetricRow& m : printed) {
          if (m.key == rows[r].row_key) text = m.value;
        }
      }
      auto* item = new QTableWidgetItem(text);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      item->setData(kValueRole, columns[static_cast<std::size_t>(c)][k]);
      setItem(static_cast<int>(r), c, item);
    }
  }
  resizeRowsToContents();
}

}  // namespace kjosim::ui
