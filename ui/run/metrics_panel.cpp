#include "ui/run/metrics_panel.h"

#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/setup/engine_words.h"
#include "ui/widgets/phrase_text.h"

namespace kjosim::ui {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;
QString fixed(double v, int decimals) {
  return QLocale().toString(v, 'f', decimals);  // the language's decimal mark, no groups
}

/// A metric in the therapist's words: its name, and what it means for the patient.
struct PlainWords {
  const char* key;
  const char* name;
  const char* meaning;
};
constexpr PlainWords kPlainWords[] = {
    {"rms_error", QT_TRANSLATE_NOOP("MetricsPanel", "Typical tracking error"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "How far, on average, the knee was from where the exercise wanted it. Small values: the "
         "patient's knee follows the planned movement closely.")},
    {"rms_error_after_reach", QT_TRANSLATE_NOOP("MetricsPanel", "Typical error once locked on"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "The average distance from the planned movement once the controller has caught up with "
         "the exercise: the steady quality of the movement the patient feels.")},
    {"max_error", QT_TRANSLATE_NOOP("MetricsPanel", "Largest tracking error"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "The furthest the knee was from the planned movement, the first moments included. A large "
         "value early on is the device catching up; later it means the knee was pulled off "
         "course.")},
    {"reaching_time", QT_TRANSLATE_NOOP("MetricsPanel", "Time to lock on"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "How long after the start the controller needed to follow the exercise closely. Before it "
         "the movement may feel less smooth.")},
    {"ts_bound", QT_TRANSLATE_NOOP("MetricsPanel", "Lock-on time the theory promises"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "An engineering check of the controller's theory; it says nothing directly about the "
         "patient.")},
    {"peak_current", QT_TRANSLATE_NOOP("MetricsPanel", "Motor effort, peak (A)"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "How hard the motor had to work at its hardest moment. Near the drive's limit it has no "
         "reserve left to correct a push or a spasm.")},
    {"peak_effort", QT_TRANSLATE_NOOP("MetricsPanel", "Motor effort, peak"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "How hard the motor had to work at its hardest moment, as a share of what the drive can "
         "give. Near 100 % it has no reserve left to correct a push or a spasm.")},
    {"saturation_time", QT_TRANSLATE_NOOP("MetricsPanel", "Time at the motor's limit"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "How long the motor gave all it could. Then it cannot hold the planned movement: the knee "
         "lags behind or is pushed off course.")},
    {"saturation_events", QT_TRANSLATE_NOOP("MetricsPanel", "Times the motor hit its limit"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "How often the motor ran out of reserve. Each time the patient may feel the device give "
         "way for a moment.")},
    {"chattering", QT_TRANSLATE_NOOP("MetricsPanel", "Motor buzz (chattering)"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "The motor's current changes direction rapidly: the patient feels it as a buzz or "
         "vibration in the orthosis. Low values feel smooth.")},
    {"current_sq", QT_TRANSLATE_NOOP("MetricsPanel", "Motor heating"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "How much the motor's windings warm up and the battery drains: matters for long sessions "
         "and small devices, not for the movement.")},
    {"stop_time", QT_TRANSLATE_NOOP("MetricsPanel", "Time against an end stop"),
     QT_TRANSLATE_NOOP(
         "MetricsPanel",
         "How long the knee was pressed against the device's full-extension (0°) or flexion (120°) "
         "stop. Any time here is uncomfortable and worth avoiding.")},
};

const PlainWords& plainWords(const QString& key) {
  for (const PlainWords& w : kPlainWords) {
    if (key == QLatin1String(w.key)) return w;
  }
  static const PlainWords none{"", "", ""};
  return none;
}
}  // namespace

QList<MetricRow> metricRows(const RunMetrics& m) {
  auto deg = [](double rad) { return fixed(rad * kRadToDeg, 3) + QString::fromUtf8(" °"); };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  QList<MetricRow> rows;
  rows.append({"rms_error", MetricsPanel::tr("RMS error"), deg(m.rms_error_rad),
               MetricsPanel::tr("Root mean square of e = θd − θ over the run"), m.rms_error_rad});
  rows.append(
      {"rms_error_after_reach", MetricsPanel::tr("RMS error after reaching"),
       m.rms_error_after_reach_rad ? deg(*m.rms_error_after_reach_rad) : QString::fromUtf8("—"),
       MetricsPanel::tr("RMS of e from the measured reaching time on (steady tracking)"),
       m.rms_error_after_reach_rad.value_or(nan)});
  rows.append(
      {"max_error", MetricsPanel::tr("Max |error| incl. start-up (not judged)"),
       deg(m.max_error_rad),
       MetricsPanel::tr(
           "Largest |e| over the whole run, the start-up included; the verdict judges only\n"
           "after the start-up (see Judged from)"),
       m.max_error_rad});
  // Not reached counts as the worst reaching time.
  rows.append(
      {"reaching_time", MetricsPanel::tr("Reaching time (measured)"),
       m.reaching_time_s ? fixed(*m.reaching_time_s, 3) + " s" : MetricsPanel::tr("not reached"),
       MetricsPanel::tr("First time |s| fell below the tolerance and stayed there"),
       m.reaching_time_s.value_or(std::numeric_limits<double>::infinity())});
  rows.append(
      {"ts_bound", MetricsPanel::tr("Reaching time the theory promises"),
       m.ts_bound_s ? fixed(*m.ts_bound_s, 3) + " s" : MetricsPanel::tr("n/a", "not available"),
       MetricsPanel::tr(
           "Ts bound (paper Eq. 37): the longest time the paper's theory allows the controller "
           "to bring\n"
           "the sliding surface s to zero, under the paper's assumptions (matched model,\n"
           "bounded disturbance, no current limit). A promise of the theory: compare it with\n"
           "the measured reaching time above.\n") +
           runText(m.ts_bound_note),
       nan});
  rows.append({"peak_current", MetricsPanel::tr("Peak |current|"),
               fixed(m.peak_current_A, 2) + " A", MetricsPanel::tr("Largest applied |i|"),
               m.peak_current_A});
  // Time and count in two rows: "0.007 s (1×)" read as a speed (issue 8 item 9).
  rows.append({"saturation_time", MetricsPanel::tr("Time at the current limit"),
               fixed(m.saturation_time_s, 3) + " s",
               MetricsPanel::tr(
                   "Total time the commanded current exceeded ±i_max and the drive clipped it"),
               m.saturation_time_s});
  rows.append({"saturation_events", MetricsPanel::tr("Current-limit episodes"),
               QLocale().toString(m.saturation_events),
               MetricsPanel::tr("How many separate times the current was clipped at ±i_max\n"
                                "(one episode = from reaching the limit until leaving it)"),
               static_cast<double>(m.saturation_events)});
  rows.append({"chattering", MetricsPanel::tr("Chattering index"),
               fixed(m.chattering_index_A_per_s, 2) + " A/s",
               MetricsPanel::tr("Total variation of the current per second, Σ|i(n+1) − i(n)| / T"),
               m.chattering_index_A_per_s});
  rows.append(
      {"current_sq", QString::fromUtf8("∫ i² dt"),
       fixed(m.current_sq_integral_A2s, 2) + QString::fromUtf8(" A²·s"),
       MetricsPanel::tr("Integral of the squared current: proportional to the winding losses"),
       m.current_sq_integral_A2s});
  rows.append({"stop_time", MetricsPanel::tr("Time at a mechanical stop"),
               fixed(m.stop_contact_time_s, 3) + " s",
               MetricsPanel::tr("Time the knee touched the 0° or 120° stop"),
               m.stop_contact_time_s});
  for (MetricRow& row : rows) {
    const PlainWords& words = plainWords(row.key);
    row.plain = MetricsPanel::tr(words.name);
    row.meaning = MetricsPanel::tr(words.meaning);
  }
  return rows;
}

QList<MetricRow> clinicalMetricRows(const RunMetrics& m, double i_max_A) {
  const QList<MetricRow> all = metricRows(m);
  auto take = [&all](const char* key) {
    for (MetricRow row : all) {
      if (row.key == key) {
        row.help = row.meaning + "\n\n" + row.label + ": " + row.help;
        row.label = row.plain;
        return row;
      }
    }
    return MetricRow{};
  };
  QList<MetricRow> rows{take("rms_error"), take("max_error")};
  const PlainWords& effort = plainWords("peak_effort");
  const double percent = i_max_A > 0.0 ? 100.0 * m.peak_current_A / i_max_A : 0.0;
  rows.append({"peak_effort", MetricsPanel::tr(effort.name),
               i_max_A > 0.0 ? fixed(percent, 0) + " %" : QString::fromUtf8("—"),
               MetricsPanel::tr(effort.meaning) +
                   MetricsPanel::tr("\n\nPeak |current| %1 A of the drive's %2 A limit.")
                       .arg(fixed(m.peak_current_A, 2), fixed(i_max_A, 1)),
               percent, true, MetricsPanel::tr(effort.name), MetricsPanel::tr(effort.meaning)});
  rows << take("saturation_time") << take("chattering") << take("stop_time");
  return rows;
}

int MetricsPanel::valueWidth_px(const QFontMetrics& fm) {
  // The widest number a day-long run prints. "not reached" is narrower in English and German
  // (a monospace font); measuring the translation made the pseudo locale's column, and with it
  // the window, too wide at 1024 px.
  int w = 0;
  for (const char* widest : {"0000000.00 A²·s", "not reached", "00000.000 s", "000.000 °"})
    w = std::max(w, fm.horizontalAdvance(QString::fromUtf8(widest)));
  return w + 8;
}

int MetricsPanel::clinicalValueWidth_px(const QFontMetrics& fm) {
  // The clinical rows' widest values (no ∫ i² dt, no "not reached"): a column three digits
  // narrower than the engineering one leaves the plain words room; German's longest word
  // ("Motorauslastung,") was wider than the name column at 1024 px and scrolled the panel.
  int w = 0;
  for (const char* widest : {"00000.00 A/s", "00000.000 s", "000.000 °"})
    w = std::max(w, fm.horizontalAdvance(QString::fromUtf8(widest)));
  return w + 8;
}

MetricsPanel::MetricsPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("metricsPanel");
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(10, 4, 10, 4);
  outer->setSpacing(2);
  status_ = new QLabel(this);
  status_->setObjectName("runStatus");
  status_->setWordWrap(true);
  outer->addWidget(status_);
  auto* grid = new QGridLayout();
  grid->setHorizontalSpacing(12);
  grid->setVerticalSpacing(0);
  int r = 0;
  auto* time_label = new QLabel(tr("Simulated time"), this);
  time_label->setWordWrap(true);  // a longer language wraps its words, never widens the panel
  grid->addWidget(time_label, r, 0);
  time_ = new QLabel(this);
  time_->setObjectName("metricValue");
  time_->ensurePolished();
  // Fixed size: metrics change five times a second; a fixed label never re-lays out the window.
  // Wide enough for the widest value a day-long run can print (not more: at 1024 px the panel
  // is ~270 px wide, and a wider value column cut the values, issue 8 item 2).
  const int value_width_px = valueWidth_px(time_->fontMetrics());
  time_->setFixedSize(value_width_px, time_->fontMetrics().height() + 2);
  grid->addWidget(time_, r++, 1);
  // What the verdict leaves out: the device's approach, or the profile's start-up time.
  judged_label_ = new QLabel(tr("Judged from"), this);
  judged_label_->setWordWrap(true);
  judged_ = new QLabel(this);
  judged_->setObjectName("metricValue");
  judged_->ensurePolished();
  judged_->setFixedSize(value_width_px, judged_->fontMetrics().height() + 2);
  const QString judged_help =
      tr("The verdict judges the run from this time on. With Start = approach the start-up is\n"
         "the device's approach from the rest angle (the whole approach is left out); with\n"
         "Start = paper it is the profile's start-up time (limits.startup_s).");
  judged_label_->setToolTip(judged_help);
  judged_->setToolTip(judged_help);
  grid->addWidget(judged_label_, r, 0);
  grid->addWidget(judged_, r++, 1);
  // What is judged first (issue 23 item 12): the values the verdict uses, after the start-up,
  // with their limits, in the verdict's own words; the whole run's metrics below, not judged.
  auto* judged_head = new QLabel(tr("<b>What the verdict judges</b>"), this);
  judged_head->setObjectName("judgedHeading");
  judged_head->setWordWrap(true);
  grid->addWidget(judged_head, r++, 0, 1, 2);
  judged_values_ = new QLabel(this);
  judged_values_->setObjectName("judgedValues");
  judged_values_->setWordWrap(true);
  judged_values_->setTextFormat(Qt::PlainText);
  judged_values_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  judged_values_->setToolTip(
      tr("The values the verdict compares with the patient's clinical limits: from the end of\n"
         "the start-up on (time at a mechanical stop: over the whole run)"));
  grid->addWidget(judged_values_, r++, 0, 1, 2);
  auto* whole_head = new QLabel(tr("<b>Whole run</b> (start-up included; not judged)"), this);
  whole_head->setObjectName("unjudgedHeading");
  whole_head->setWordWrap(true);
  grid->addWidget(whole_head, r++, 0, 1, 2);
  engineering_widgets_ = {judged_head, judged_values_, whole_head};
  // One label and value per row; `into` gets the value labels by key, `widgets` both.
  auto addRow = [&](const MetricRow& row, QHash<QString, QLabel*>& into,
                    std::vector<QWidget*>& widgets, int width_px) {
    auto* label = new QLabel(row.label, this);
    label->setWordWrap(true);  // a narrow panel wraps the name, never cuts the value
    auto* value = new QLabel(this);
    value->setObjectName("metricValue");
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    value->ensurePolished();
    value->setFixedSize(width_px, value->fontMetrics().height() + 2);
    value->setAccessibleName(row.plain.isEmpty() ? row.label : row.plain);
    grid->addWidget(label, r, 0);
    grid->addWidget(value, r++, 1);
    into.insert(row.key, value);
    tips_.insert(value, label);
    widgets.push_back(label);
    widgets.push_back(value);
  };
  for (const MetricRow& row : metricRows(RunMetrics{}))
    addRow(row, values_, engineering_widgets_, value_width_px);
  // The clinical view's rows: the same values in the therapist's words (clinicalMetricRows).
  auto* clinical_head = new QLabel(tr("<b>This run</b> (start-up included)"), this);
  clinical_head->setObjectName("clinicalHeading");
  clinical_head->setWordWrap(true);
  grid->addWidget(clinical_head, r++, 0, 1, 2);
  clinical_widgets_ = {clinical_head};
  for (const MetricRow& row : clinicalMetricRows(RunMetrics{}, 0.0))
    addRow(row, clinical_values_, clinical_widgets_, clinicalValueWidth_px(time_->fontMetrics()));
  setTips(metricRows(RunMetrics{}), values_);
  setTips(clinicalMetricRows(RunMetrics{}, 0.0), clinical_values_);
  grid->setColumnStretch(0, 1);
  outer->addLayout(grid);
  outer->addStretch(1);
  setChartView(ChartView::Engineering);
  clear(tr("Ready"));
}

void MetricsPanel::setTips(const QList<MetricRow>& rows, const QHash<QString, QLabel*>& values) {
  for (const MetricRow& row : rows) {
    QLabel* value = values.value(row.key);
    if (!value) continue;
    // The engineering rows say what they measure, then what it means for the patient; the
    // clinical rows (clinicalMetricRows) carry the meaning first already.
    const QString tip = row.help.startsWith(row.meaning) || row.meaning.isEmpty()
                            ? row.help
                            : row.help + tr("\n\nFor the patient: %1").arg(row.meaning);
    if (value->toolTip() == tip) continue;  // the Ts bound's reason changes; the rest do not
    value->setToolTip(tip);
    tips_.value(value)->setToolTip(tip);
    value->setAccessibleDescription(tip);
  }
}

void MetricsPanel::setChartView(ChartView view) {
  view_ = view;
  const bool clinical = view == ChartView::Clinical;
  for (QWidget* w : engineering_widgets_) w->setVisible(!clinical);
  for (QWidget* w : clinical_widgets_) w->setVisible(clinical);
  judged_label_->setVisible(!clinical);
  judged_->setVisible(!clinical);
  // The time shares the value column: as wide as the view's values, so the column is no wider.
  time_->setFixedWidth(clinical ? clinicalValueWidth_px(time_->fontMetrics())
                                : valueWidth_px(time_->fontMetrics()));
}

QString MetricsPanel::clinicalValue(const QString& key) const {
  const QLabel* l = clinical_values_.value(key);
  return l ? l->text() : QString();
}

MetricRow judgedFromRow(const Verdict& verdict) {
  MetricRow row;
  row.key = "judged_from";
  row.label = verdict.startup_is_approach ? MetricsPanel::tr("Judged from (end of the approach)")
                                          : MetricsPanel::tr("Judged from (after start-up)");
  row.value = fixed(verdict.startup_end_s, 3) + " s";
  row.help =
      verdict.startup_is_approach
          ? MetricsPanel::tr("The verdict leaves out the device's approach from the rest angle")
          : MetricsPanel::tr(
                "The verdict leaves out the profile's start-up time (Start-up (not judged))");
  row.number = verdict.startup_end_s;
  return row;
}

void MetricsPanel::showStatus() {
  QString html = tr("<b>Live metrics</b> · %1").arg(status_words_.toHtmlEscaped());
  if (!stale_note_.isEmpty())
    html += " <span style=\"color:#8a6d00\">(" + stale_note_.toHtmlEscaped() + ")</span>";
  status_->setText(html);
}

void MetricsPanel::setStaleNote(const QString& note) {
  if (note == stale_note_) return;
  stale_note_ = note;
  showStatus();
}

QString MetricsPanel::statusText() const {
  QString text = tr("Live metrics · %1").arg(status_words_);
  if (!stale_note_.isEmpty()) text += " (" + stale_note_ + ")";
  return text;
}

void MetricsPanel::showMetrics(const RunMetrics& metrics, double sim_time_s,
                               const QString& status) {
  status_words_ = status;
  showStatus();
  time_->setText(fixed(sim_time_s, 3) + " s");
  const MetricRow judged = judgedFromRow(metrics.verdict);
  judged_label_->setText(judged.label);
  judged_->setText(judged.value);
  judged_values_->setText(localText(metrics.verdict.summary_phrase, metrics.verdict.summary));
  const QList<MetricRow> rows = metricRows(metrics);
  for (const MetricRow& row : rows) {
    if (QLabel* l = values_.value(row.key)) l->setText(row.value);
  }
  setTips(rows, values_);
  const QList<MetricRow> clinical = clinicalMetricRows(metrics, i_max_A_);
  for (const MetricRow& row : clinical) {
    if (QLabel* l = clinical_values_.value(row.key)) l->setText(row.value);
  }
  setTips(clinical, clinical_values_);
}

void MetricsPanel::clear(const QString& status) {
  status_words_ = status;
  showStatus();
  time_->setText(QString::fromUtf8("—"));
  judged_label_->setText(tr("Judged from"));
  judged_->setText(QString::fromUtf8("—"));
  judged_values_->setText(QString::fromUtf8("—"));
  for (QLabel* l : values_) l->setText(QString::fromUtf8("—"));
  for (QLabel* l : clinical_values_) l->setText(QString::fromUtf8("—"));
}

QString MetricsPanel::value(const QString& key) const {
  const QLabel* l = values_.value(key);
  return l ? l->text() : QString();
}

void MetricsPanel::showTime(double sim_time_s) {
  time_->setText(fixed(sim_time_s, 3) + " s");
}

QString MetricsPanel::timeText() const {
  return time_->text();
}

QString MetricsPanel::judgedFromLabel() const {
  return judged_label_->text();
}

QString MetricsPanel::judgedValuesText() const {
  return judged_values_->text();
}

QString MetricsPanel::judgedFromText() const {
  return judged_->text();
}

}  // namespace kjosim::ui
