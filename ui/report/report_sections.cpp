// What each section of the clinic report shows, from the same code as the window: the verdict
// banner's words, the labels of the forms, the law table, the chart table through ChartsPanel,
// the trajectory preview, the leg view's painter (the pose strip) and metricRows().
#include "ui/report/report_sections.h"

#include <QAbstractAxis>
#include <QChart>
#include <QChartView>
#include <QFileInfo>
#include <QLabel>
#include <QLegend>
#include <QLocale>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/control/control_law.h"
#include "engine/io/io.h"
#include "engine/model/trajectory.h"
#include "engine/schema/schema.h"
#include "ui/report/report_identification.h"
#include "ui/report/report_poses.h"
#include "ui/run/charts_panel.h"
#include "ui/run/compare.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/overlay_look.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/run_reference.h"
#include "ui/setup/trajectory_preview.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

constexpr double kRadToDeg = 57.295779513082320876798;
constexpr double kChartHeight_mm = 66.0;  // three charts and their legends on a page
constexpr double kPreviewHeight_mm = 62.0;
constexpr std::size_t kReportChangeRows = 50;  // rows of the changes table; the rest counted

QString number(double v) {
  return reportNumber(v);
}

QString withUnit(const QString& value, std::string_view unit) {
  const QString u = prettyUnit(unit);
  if (u.isEmpty()) return value;
  return u == QString::fromUtf8("°") ? value + u : value + " " + u;
}

/// Every field of a configuration object as {label, "value unit"} rows, in visitFields() order,
/// with the forms' labels; a field of another variant than the object's chosen one is left out
/// (only_for), as the forms hide it. Nested objects get their group title as a prefix.
class FieldRows final : public FieldVisitor {
 public:
  FieldRows(QString prefix, QString context) : context_(std::move(context)) {
    path_.push_back(std::move(prefix));
    chosen_.emplace_back();
  }
  std::vector<std::pair<QString, QString>> rows;
  /// The object each row belongs to (its first path component, "" at the top).
  std::vector<QString> groups;
  /// Each row's key path ("limits.startup_s").
  std::vector<QString> paths;
  /// Only these keys (empty: all).
  std::vector<std::string> only;

  void number(const NumberSpec& s, double& v) override {
    add(s.key, s.only_for, withUnit(kjosim::ui::number(v), s.unit));
  }
  void optionalNumber(const NumberSpec& s, std::optional<double>& v) override {
    if (v) add(s.key, s.only_for, withUnit(kjosim::ui::number(*v), s.unit));
  }
  void integer(const IntegerSpec& s, long long& v) override {
    add(s.key, s.only_for, QString::number(v));
  }
  void flag(const FlagSpec& s, bool& v) override {
    add(s.key, s.only_for,
        v ? QCoreApplication::translate("ReportContent", "yes")
          : QCoreApplication::translate("ReportContent", "no"));
  }
  void text(const TextSpec& s, std::string& v) override {
    // Degrees as everywhere else in the report ("90 deg" -> "90°"); the appendix keeps the file.
    if (!v.empty()) add(s.key, s.only_for, prettyMessage(QString::fromStdString(v)));
  }
  void choice(const ChoiceSpec& s, std::string& token) override {
    chosen_.back().push_back(token);
    add(s.key, s.only_for, choiceLabel(qs(s.key), QString::fromStdString(token)));
  }
  void table(const TableSpec& s, std::vector<std::vector<double>>& table_rows) override {
    const auto cell = [](const std::vector<double>& r) {
      QStringList values;
      for (double x : r) values << kjosim::ui::number(x);
      return "(" + values.join(", ") + ")";
    };
    // A recorded exercise holds thousands of samples: its first and last rows and their count,
    // not pages of numbers (the appendix names the file; the preview draws them all).
    constexpr std::size_t kWholeUpTo = 12, kHead = 3, kTail = 2;
    QStringList cells;
    if (table_rows.size() <= kWholeUpTo) {
      for (const auto& r : table_rows) cells << cell(r);
    } else {
      QStringList head, tail;
      for (std::size_t k = 0; k < kHead; ++k) head << cell(table_rows[k]);
      for (std::size_t k = table_rows.size() - kTail; k < table_rows.size(); ++k)
        tail << cell(table_rows[k]);
      const int count = static_cast<int>(table_rows.size());
      const QString summary =
          QCoreApplication::translate("ReportContent", "%1 … %2 (%n rows)", nullptr, count);
      cells << summary.arg(head.join(" "), tail.join(" "));
    }
    QStringList units;
    for (const NumberSpec& c : s.columns) units << prettyUnit(c.unit);
    add(s.key, s.only_for,
        cells.isEmpty() ? QCoreApplication::translate("ReportContent", "none")
                        : cells.join(" ") + "  [" + units.join(", ") + "]");
  }
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view key, std::string_view) override {
    path_.push_back(path_.back().isEmpty() ? qs(key) : path_.back() + "." + qs(key));
    chosen_.emplace_back();
    return true;
  }
  void endObject() override {
    path_.pop_back();
    chosen_.pop_back();
  }

 private:
  void add(std::string_view key, std::string_view only_for, const QString& value) {
    if (!only.empty() && std::find(only.begin(), only.end(), std::string(key)) == only.end())
      return;
    if (!only_for.empty()) {
      const auto& c = chosen_.back();
      if (std::find(c.begin(), c.end(), std::string(only_for)) == c.end()) return;
    }
    const QString path = path_.back().isEmpty() ? qs(key) : path_.back() + "." + qs(key);
    rows.emplace_back(fieldLabel(path, context_), value);
    paths.push_back(path);
    groups.push_back(path_.size() > 1 ? path_[1].section('.', 0, 0) : QString());
  }
  std::vector<QString> path_;
  std::vector<std::vector<std::string>> chosen_;
  QString context_;
};

QFont unshaped(QFont f) {
  f.setStyleStrategy(QFont::PreferNoShaping);  // see ReportPainter::font(): Qt 6.4's PDF marks
  return f;
}

QString seconds(double t_s) {
  return reportNumber(t_s) + " s";
}

/// The chart table in one column: each chart full width on the page (the window's grid has two).
std::vector<ChartSpec> oneColumn() {
  std::vector<ChartSpec> charts = defaultCharts();
  for (std::size_t i = 0; i < charts.size(); ++i) charts[i].at(static_cast<int>(i), 0);
  return charts;
}

}  // namespace

QString reportNumber(double v, int significant) {
  QLocale locale;
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  return locale.toString(v, 'g', significant);
}

QString reportFixed(double v, int decimals) {
  QLocale locale;
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  return locale.toString(v, 'f', decimals);
}

void prepareForPaper(QChartView* view) {
  QChart* c = view->chart();
  c->setMargins(QMargins(4, 8, 8, 2));
  c->setTitleFont(unshaped(c->titleFont()));
  c->legend()->setFont(unshaped(c->legend()->font()));
  for (QAbstractAxis* a : c->axes()) {
    a->setTitleFont(unshaped(a->titleFont()));
    a->setLabelsFont(unshaped(a->labelsFont()));
  }
  if (QWidget* frame = view->parentWidget()) {
    for (QLabel* l : frame->findChildren<QLabel*>()) l->setFont(unshaped(l->font()));
  }
}

ReportContent::ReportContent(const ReportInputs& inputs) : in_(inputs) {
  const ReportRun& run = *in_.run;
  main_label_ = controllerLabel(in_.scenario.controller);
  charts_ = std::make_unique<ChartsPanel>(oneColumn());
  // Laid out and "visible" without a window on screen, so render() paints it as shown.
  charts_->setAttribute(Qt::WA_DontShowOnScreen);
  charts_->setMainHistory(run.history.get(), main_label_);
  QList<Overlay> overlays;
  for (const ComparisonInput& c : in_.comparisons) {
    if (overlays.size() < ChartsPanel::kMaxOverlays) overlays.append({c.run->history, c.label});
  }
  charts_->setOverlays(overlays);
  charts_->setRegressorSize(run.regressor_size);
  charts_->setCurrentLimit_A(in_.scenario.profile.drive.i_max_A);
  charts_->setSurfaceMarkers(run.metrics.ts_bound_s, run.metrics.reaching_time_s);
  charts_->setRunEvents(run.applied_changes, run.stop_s, run.pushes);
  charts_->setApproach(approachEnd_s(in_.scenario.run));  // shaded as in the window
  for (int i = 0; i < charts_->chartCount(); ++i) prepareForPaper(charts_->chartAt(i));
  charts_->resize(800, 2400);
  charts_->show();
  charts_->setView(ChartsPanel::View::Whole);

  preview_ = std::make_unique<TrajectoryPreview>();
  preview_->setAttribute(Qt::WA_DontShowOnScreen);
  prepareForPaper(preview_.get());
  preview_->setBackgroundBrush(Qt::white);  // the view's grey window colour around the chart
  // The reference the run follows, on the run's time axis (the window's preview, run_reference.h):
  // the approach from the rest angle (shaded, as on the charts), then the exercise.
  const std::unique_ptr<Trajectory> tr = runReference(in_.scenario);
  const double window_s = in_.scenario.run.duration_s;
  const double shift_s = approachEnd_s(in_.scenario.run).value_or(0.0);
  QList<QPointF> marks;  // in exercise time, as the preview takes them
  if (tr) {
    for (const LimitViolation& v :
         findViolations(*tr, in_.scenario.profile.limits, window_s, 1e-3, 400)) {
      marks.append(QPointF(v.t_s - shift_s, tr->sample(v.t_s).angle_rad * kRadToDeg));
    }
  }
  preview_->setApproach(approachEnd_s(in_.scenario.run));
  preview_->showTrajectory(tr.get(), window_s, marks);
  preview_->resize(700, 240);
  preview_->show();
  identification_ = identificationReportSection(in_.scenario.profile);
}

ReportContent::~ReportContent() = default;

void ReportContent::draw(ReportPainter& page) {
  header(page);
  verdict(page);
  patient(page);
  exercise(page);
  controller(page);
  charts(page);
  poses(page);
  metrics(page);
  protocol(page);
  comparisons(page);
  if (identification_) {  // the profile's plant came from a recording
    page.heading(identification_->title);
    identification_->draw(page);
  }
  for (const ReportSection& s : in_.extra_sections) {
    page.heading(s.title);
    if (s.draw) s.draw(page);
  }
  appendix(page);
}

void ReportContent::header(ReportPainter& page) {
  page.paragraph(tr("KJO Sim \u2014 report of a simulated run"), 18.0, true);
  const Profile& p = in_.scenario.profile;
  const QString file = in_.session_file_name.isEmpty() ? tr("(not saved)") : in_.session_file_name;
  page.keyValueTable({
      {tr("Product"), "KJO Sim " + reportVersionText()},
      {tr("Report created"), in_.created.toString("yyyy-MM-dd HH:mm:ss t")},
      {tr("Patient id (pseudonymous)"), QString::fromStdString(p.patient.id)},
      {tr("Profile"), QString::fromStdString(p.name)},
      {tr("Session file"), file},
  });
  // Whole, on one line (a wrapped hash cannot be searched for or compared at a glance).
  page.monospace(tr("Session fingerprint (SHA-256): %1").arg(sessionFingerprint(in_.session_json)),
                 7.5);
}

void ReportContent::verdict(ReportPainter& page) {
  const ReportRun& run = *in_.run;
  const Verdict& v = run.metrics.verdict;
  page.heading(tr("Verdict"), 35.0);
  // The banner's own words: headline, one line per reason with its time, the summary.
  QStringList lines = verdictPlainText(v).split('\n');
  const QString headline = lines.takeFirst() + "  \u00B7  " + main_label_;
  if (run.fault) lines << QString::fromStdString(run.fault->message());
  const VerdictColours c = verdictColours(v.level);
  page.banner(verdictChipText(v.level), c.chip_bg, c.chip_fg, c.band_bg, headline, lines);
  const MetricRow judged = judgedFromRow(v);
  const QString before = v.startup_is_approach ? tr("the device's approach before it is not judged")
                                               : tr("the start-up before it is not judged");
  page.paragraph(tr("Judged against the limits of the profile \u201C%1\u201D over %2 s of "
                    "simulated time. %3 %4: %5.")
                     .arg(QString::fromStdString(in_.scenario.profile.name),
                          reportFixed(run.history->endTime_s(), 3), judged.label, judged.value,
                          before));
  suggestions(page);
}

void ReportContent::patient(ReportPainter& page) {
  Profile p = in_.scenario.profile;
  page.heading(tr("Patient and orthosis"), 40.0);
  if (!p.description.empty()) page.paragraph(prettyMessage(QString::fromStdString(p.description)));
  FieldRows fields("", "profile.");
  visitFields(fields, p);
  // With the approach the verdict's start-up is the approach, not this field: print the time
  // the verdict used (one source: the verdict's own startup_end_s).
  const Verdict& v = in_.run->metrics.verdict;
  for (std::size_t i = 0; i < fields.rows.size(); ++i) {
    if (fields.paths[i] == "limits.startup_s" && v.startup_is_approach) {
      fields.rows[i].second = tr("%1 (the approach; %2 with a paper start)")
                                  .arg(seconds(v.startup_end_s), seconds(p.clinical.startup_s));
    }
  }
  // One table per object of the profile (patient, orthosis, drive, ...), as the Patient tab
  // groups them; the name and description are above already.
  for (std::size_t i = 0; i < fields.rows.size();) {
    const QString group = fields.groups[i];
    std::vector<std::pair<QString, QString>> rows;
    for (; i < fields.rows.size() && fields.groups[i] == group; ++i) rows.push_back(fields.rows[i]);
    if (group.isEmpty()) continue;
    page.subheading(groupTitle(group), 12.0);
    page.keyValueTable(rows);
  }
  const PlantParameters d = derivePlant(p);
  page.subheading(tr("Derived plant (docs/model.md §1)"), 40.0);
  page.table(
      {tr("Quantity"), tr("Symbol"), tr("Value")},
      {
          {tr("Total inertia about the knee"), "J", withUnit(number(d.inertia_kgm2), "kg m^2")},
          {tr("Viscous friction"), "B", withUnit(number(d.viscous_Nms_per_rad), "N m s/rad")},
          {tr("Coulomb friction"), "A", withUnit(number(d.coulomb_Nm), "N m")},
          {tr("Gravity torque amplitude"), QString::fromUtf8("τg"),
           withUnit(number(d.gravity_Nm), "N m")},
          {tr("Motor torque constant (at the knee)"), "km",
           withUnit(number(d.km_Nm_per_A), "N m/A")},
          {tr("Normalised inertia"), "M = J / km",
           withUnit(number(d.normalised_inertia), "A s^2/rad")},
          {tr("Shank and foot mass"), "m1", withUnit(number(d.shank_mass_kg), "kg")},
          {tr("Shank length"), "l1", withUnit(number(d.shank_length_m), "m")},
      },
      {0.5, 0.2, 0.3});
}

void ReportContent::exercise(ReportPainter& page) {
  TrajectorySpec t = in_.scenario.trajectory;
  page.heading(tr("Exercise"), kPreviewHeight_mm + 10.0);
  const std::optional<double> approach_s = approachEnd_s(in_.scenario.run);
  const QString clock = approach_s
                            ? tr(" on the run's time axis: the device's approach from the rest "
                                 "angle (shaded, 0–%1, not judged), then the exercise")
                                  .arg(seconds(*approach_s))
                            : QString();
  const int marks_shown = preview_->markCount();
  const QString marks_text =
      marks_shown == 0 ? tr("none does") : tr("%n mark(s)", nullptr, marks_shown);
  page.paragraph(tr("Desired knee angle θd over the run%1, inside the allowed 0–120° band; "
                    "a mark would show where it breaks the patient's speed or acceleration "
                    "limit (%2).")
                     .arg(clock, marks_text),
                 8.5);
  page.drawWidget(preview_.get(), kPreviewHeight_mm);
  FieldRows fields("", "trajectory.");
  visitFields(fields, t);
  for (std::size_t i = 0; i < fields.rows.size(); ++i) {
    if (fields.paths[i] == "name" && t.name == kUnnamedTrajectory)
      fields.rows[i].second = tr("unnamed exercise");
  }
  RunSettings run = in_.scenario.run;
  FieldRows run_fields("run", "run.");
  visitFields(run_fields, run);
  for (auto& r : run_fields.rows) fields.rows.push_back(r);
  page.keyValueTable(fields.rows);
}

void ReportContent::controller(ReportPainter& page) {
  ControllerParams params = in_.scenario.controller;
  const ControlLawInfo& law = controlLaw(params.type);
  page.heading(tr("Controller"), 40.0);
  page.paragraph(fieldText(law.label) + QString::fromUtf8(" — ") + fieldText(law.description) +
                 ". " + main_label_ + ".");
  FieldRows gains("", "controller.");
  for (std::string_view g : law.gains) gains.only.emplace_back(g);
  visitFields(gains, params);
  page.subheading(tr("Gains"), 20.0);
  page.keyValueTable(gains.rows);
  FieldRows settings("", "controller.");
  for (std::string_view s : law.settings) settings.only.emplace_back(s);
  visitFields(settings, params);
  if (!settings.rows.empty()) {
    page.subheading(tr("Settings"), 20.0);
    page.keyValueTable(settings.rows);
  }
  const std::vector<ControllerChange>& changes = in_.run->applied_changes;
  if (!changes.empty()) {
    page.subheading(tr("Changes during the run"), 20.0);
    std::vector<QStringList> rows;
    // The first ones only: the table stays a page or so however long the list (the session
    // in the appendix holds them all).
    const std::size_t shown = std::min(changes.size(), kReportChangeRows);
    for (std::size_t i = 0; i < shown; ++i) {
      const ControllerChange& c = changes[i];
      rows.push_back({reportFixed(c.t_s, 3) + " s",
                      fieldLabel(QString::fromStdString(c.name), "controller."),
                      QString::fromStdString(c.valueText())});
    }
    page.table({tr("From"), tr("Gain"), tr("New value")}, rows, {0.25, 0.45, 0.3});
    if (shown < changes.size()) {
      page.paragraph(
          tr("… and %n more change(s), from t = %1 s to %2 s (all in the session "
             "file, in the appendix). On the charts they are marked in at most %3 "
             "groups.",
             nullptr, static_cast<int>(changes.size() - shown))
              .arg(reportFixed(changes[shown].t_s, 3), reportFixed(changes.back().t_s, 3))
              .arg(ChartsPanel::kMaxChangeMarks),
          8.5);
    }
  }
}

void ReportContent::charts(ReportPainter& page) {
  const RunHistory& h = *in_.run->history;
  // No forced page break: the heading keeps with the first chart, and each chart starts a page
  // only when it does not fit (a break before them left a page half empty).
  page.heading(tr("Charts over the whole run"), kChartHeight_mm + 10.0);
  QString intro = tr("0 to %1 s, the main run (%2) in solid lines")
                      .arg(reportFixed(h.endTime_s(), 1), main_label_);
  if (!in_.comparisons.empty())
    intro +=
        tr("; each comparison in its own line, named under the first chart and under "
           "Comparisons");
  if (const std::optional<double> a = approachEnd_s(in_.scenario.run))
    intro += tr("; the device's approach (0–%1) shaded: not judged").arg(seconds(*a));
  page.paragraph(intro + ".", 8.5);
  for (int i = 0; i < charts_->chartCount(); ++i) {
    page.ensureSpace(kChartHeight_mm);
    QWidget* frame = charts_->chartAt(i)->parentWidget();
    const QSize size(static_cast<int>(std::lround(page.contentWidth())),
                     static_cast<int>(std::lround(page.mm(kChartHeight_mm))));
    frame->resize(size);
    charts_->markDirty();
    charts_->redraw(false);  // decimated to this plot width
    page.drawWidget(frame, kChartHeight_mm);
  }
}

void ReportContent::poses(ReportPainter& page) {
  page.heading(tr("Poses at the moments that matter"), 70.0);
  drawPoseStrip(page, in_.scenario, *in_.run);
}

void ReportContent::metrics(ReportPainter& page) {
  const RunMetrics& m = in_.run->metrics;
  page.heading(tr("Metrics"), 60.0);
  std::vector<QStringList> rows;
  rows.push_back({tr("Simulated time"), reportFixed(in_.run->history->endTime_s(), 3) + " s",
                  tr("Length of the run")});
  const MetricRow judged = judgedFromRow(m.verdict);
  rows.push_back({judged.label, judged.value, judged.help});
  for (const MetricRow& r : metricRows(m)) {
    QString help = r.help;
    help.replace('\n', ' ');
    rows.push_back({r.label, r.value, help});
  }
  page.table({tr("Metric"), tr("Value"), tr("What it measures")}, rows, {0.28, 0.17, 0.55}, false);
}

void ReportContent::comparisons(ReportPainter& page) {
  if (in_.comparisons.empty()) return;
  page.heading(tr("Comparisons"), 40.0);
  page.paragraph(
      tr("The same patient, exercise and run with another controller (or gain set); each is "
         "drawn over the charts above in the line named here. Metrics side by side (the same "
         "formatting as the window):"),
      8.5);
  // Short column titles, the runs named once above the table (a controller label wrapped in a
  // narrow column reads badly and cannot be searched for).
  QStringList header{tr("Metric"), tr("Main run")};
  std::vector<std::pair<QString, QString>> names{
      {tr("Main run"), tr("%1 — solid lines").arg(main_label_)}};
  std::vector<QList<MetricRow>> columns{metricRows(in_.run->metrics)};
  std::vector<const Verdict*> verdicts{&in_.run->metrics.verdict};
  for (std::size_t i = 0; i < in_.comparisons.size(); ++i) {
    const ComparisonInput& c = in_.comparisons[i];
    const QString title = tr("Comparison %1").arg(i + 1);
    header << title;
    names.emplace_back(
        title, tr("%1 — %2 line").arg(overlayDisplayName(c.label), overlayLineWords(c.label)));
    columns.push_back(metricRows(c.run->metrics));
    verdicts.push_back(&c.run->metrics.verdict);
  }
  page.keyValueTable(names);
  std::vector<QStringList> rows;
  QStringList verdict_row{tr("Verdict")};
  for (const Verdict* v : verdicts) verdict_row << localVerdictWords(v->level);
  rows.push_back(verdict_row);
  for (int r = 0; r < columns[0].size(); ++r) {
    QStringList row{columns[0][r].label};
    for (const auto& col : columns) row << col[r].value;
    rows.push_back(row);
  }
  const double first = 0.3, rest = (1.0 - first) / static_cast<double>(columns.size());
  std::vector<double> widths{first};
  for (std::size_t i = 0; i < columns.size(); ++i) widths.push_back(rest);
  page.table(header, rows, widths, true);
}

// A recorded exercise's thousand samples then take a few pages, not fifty. Only arrays the
// writer spread over lines are joined: a string cannot hold a line break, so no match is inside
// one.
QString packedNumberArrays(const QString& json, int width) {
  static const QRegularExpression array(QStringLiteral(
      R"(\[\s*(-?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?(?:\s*,\s*-?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?)*)\s*\])"));
  static const QRegularExpression gap(QStringLiteral(R"(\s*,\s*)"));
  QString compact;
  qsizetype from = 0;
  for (auto it = array.globalMatch(json); it.hasNext();) {
    const QRegularExpressionMatch m = it.next();
    if (!m.captured(0).contains('\n')) continue;
    compact += json.mid(from, m.capturedStart() - from);
    compact += "[" + m.captured(1).replace(gap, ", ") + "]";
    from = m.capturedEnd();
  }
  compact += json.mid(from);
  static const QRegularExpression alone(QStringLiteral(R"(^(\s*)(\[[^\[\]"]*\],?)$)"));
  QStringList out;
  QString packing_indent;  // the indent of the last line when it packs arrays, else null
  for (const QString& line : compact.split('\n')) {
    const QRegularExpressionMatch m = alone.match(line);
    if (m.hasMatch() && !packing_indent.isNull() && m.captured(1) == packing_indent &&
        out.back().endsWith(',') && out.back().size() + 1 + m.captured(2).size() <= width) {
      out.back() += " " + m.captured(2);
      continue;
    }
    out << line;
    packing_indent = m.hasMatch() ? m.captured(1) : QString();
  }
  return out.join('\n');
}

void ReportContent::appendix(ReportPainter& page) {
  const bool protocol = in_.scenario.protocol.has_value();
  page.heading(protocol ? tr("Appendix: the protocol file") : tr("Appendix: the session file"),
               40.0);
  const QString fp = sessionFingerprint(in_.session_json);
  const QString how = protocol ? tr("File > Open protocol in kjosim, or kjosim-cli run --protocol "
                                    "FILE.json. Its SHA-256:")
                               : tr("kjosim --session FILE.json, or kjosim-cli run --session "
                                    "FILE.json. The original file's SHA-256:");
  const QString what = protocol ? tr("protocol", "the file in the appendix")
                                : tr("session", "the file in the appendix");
  page.paragraph(tr("To rerun: copy the %1 below into a file FILE.json (pdftotext -layout gives "
                    "it back; leave out the page footers; a line broken to fit the page goes on "
                    "after ↪ on the next line: join them, e.g. sed -z 's/\\n↪//g'), then run %2")
                     .arg(what, how),
                 8.0);
  page.monospace(fp, 7.5);
  page.monospace(QString::fromUtf8(in_.session_json));
  // A session that names a bundled or user profile or a trajectory file depends on files
  // outside the report: the resolved, self-contained session follows, so the report alone is
  // enough to rerun.
  if (protocol) return;  // already written out, every exercise inline
  const QByteArray self_contained = QByteArray::fromStdString(sessionToJson(in_.scenario));
  if (self_contained != in_.session_json) {
    page.subheading(tr("The same session, self-contained (every file it names written out)"), 10.0);
    page.monospace(packedNumberArrays(QString::fromUtf8(self_contained)));
  }
}

}  // namespace kjosim::ui
