#include "ui/report/report_study.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "engine/study/study_io.h"
#include "ui/rehearse/rehearse_fields.h"
#include "ui/rehearse/study_fan_chart.h"
#include "ui/rehearse/study_nominal.h"
#include "ui/rehearse/study_percentile_table.h"
#include "ui/rehearse/study_runner.h"
#include "ui/report/report_painter.h"
#include "ui/report/report_sections.h"
#include "ui/run/verdict_banner.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/live_chart.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace fs = std::filesystem;

namespace {

QString number(double v) {
  return reportNumber(v, 4);
}

constexpr double kFanChartHeight_mm = 64.0;  // as the run's charts (report_sections.cpp): legible

/// "Body mass ±15 % (uniform)", "Drive current limit 6 to 8 A (normal, ±2σ)".
QString variationText(const Study& study, const StudyVariation& v) {
  QString text = fieldLabel(qs(v.field));
  if (v.relative) {
    text += QString::fromUtf8(" ±%1 %").arg(number(v.percent));
  } else {
    const FieldRef ref = findProfileField(study.base.profile, v.field);
    const QString unit = prettyUnit(ref.spec.unit);
    text += QCoreApplication::translate("StudySectionPainter", " %1 to %2%3")
                .arg(number(v.low), number(v.high), unit.isEmpty() ? QString() : " " + unit);
  }
  text += v.distribution == StudyDistribution::Uniform
              ? QCoreApplication::translate("StudySectionPainter", " (uniform)")
              : QCoreApplication::translate("StudySectionPainter", " (normal, range = ±%1σ)")
                    .arg(number(v.sigmas));
  return text;
}

/// Draws one study: the widgets (fan charts, percentile table) and the nominal run are made once,
/// so the report's two passes draw the same thing and the run is simulated once.
class StudySectionPainter {
  Q_DECLARE_TR_FUNCTIONS(StudySectionPainter)

 public:
  StudySectionPainter(std::shared_ptr<const ReportStudy> study, std::optional<Scenario> against)
      : s_(std::move(study)), against_(std::move(against)) {}
  void draw(ReportPainter& page);

 private:
  void prepare();
  void verdict(ReportPainter& page) const;
  void setup(ReportPainter& page) const;
  void worst(ReportPainter& page) const;
  void fanCharts(ReportPainter& page) const;
  void percentiles(ReportPainter& page) const;
  void grid(ReportPainter& page) const;
  std::shared_ptr<const ReportStudy> s_;
  std::optional<Scenario> against_;
  bool prepared_ = false;
  long long grid_point_ = 0;
  std::unique_ptr<StudyFanChart> error_chart_, current_chart_;
  std::unique_ptr<StudyPercentileTable> table_;
};

void StudySectionPainter::prepare() {
  if (prepared_) return;
  prepared_ = true;
  const Study& st = s_->study;
  const long long w = worstRun(s_->result.results);
  grid_point_ = w >= 0 ? w / st.members : 0;  // the grid point the Rehearse tab shows first
  const double i_max_A = st.base.profile.drive.i_max_A;
  const double startup_s = st.base.profile.clinical.startup_s;
  // Member 0 at the grid point, as the Rehearse tab draws it (study_nominal.h).
  const NominalLines nominal =
      simulateNominal(memberScenario(st, s_->samples, grid_point_ * st.members));
  error_chart_ = std::make_unique<StudyFanChart>(StudyFanChart::Signal::Error);
  current_chart_ = std::make_unique<StudyFanChart>(StudyFanChart::Signal::Current);
  for (StudyFanChart* c : {error_chart_.get(), current_chart_.get()}) {
    // Laid out and "visible" without a window on screen, so render() paints it as shown.
    c->setAttribute(Qt::WA_DontShowOnScreen);
    // Room above the plot for the top tick label (LiveChart's 2 px would cut it in half).
    c->chart()->chart()->setMargins(QMargins(4, 8, 6, 2));
    c->showEnvelope(st, s_->result.envelope, grid_point_, i_max_A, startup_s);
    c->resize(800, 300);
    c->show();
  }
  error_chart_->showNominal(chartPoints(nominal.error_deg));
  current_chart_->showNominal(chartPoints(nominal.current_A));
  table_ = std::make_unique<StudyPercentileTable>();
  table_->showResults(st, s_->result.results);
}

void StudySectionPainter::draw(ReportPainter& page) {
  prepare();
  if (against_) {
    const QStringList differ = scenarioDifferences(s_->study.base, *against_);
    if (!differ.isEmpty()) {
      page.paragraph(tr("Note: this rehearsal was made on another setup than the run of this "
                        "report (it differs in: %1). Its figures are of the study's own setup.")
                         .arg(differ.join(", ")),
                     0.0, true, QColor(170, 60, 0));
    }
  }
  verdict(page);
  setup(page);
  worst(page);
  fanCharts(page);
  percentiles(page);
  grid(page);
}

void StudySectionPainter::verdict(ReportPainter& page) const {
  const StudyPassCount c = studyPassCount(*s_);
  const VerdictColours look = verdictColours(c.level);
  const QStringList lines = qs(s_->words).split('\n', Qt::SkipEmptyParts);
  page.banner(verdictChipText(c.level), look.chip_bg, look.chip_fg, look.band_bg,
              tr("Pass rate %1").arg(passRateText(c)), lines);
}

void StudySectionPainter::setup(ReportPainter& page) const {
  const Study& st = s_->study;
  std::vector<std::pair<QString, QString>> rows;
  rows.emplace_back(tr("Study"), qs(st.name));
  rows.emplace_back(tr("From"), s_->source);
  const QString sampling = st.sampling == StudySampling::LatinHypercube
                               ? tr("Latin hypercube sampling")
                               : tr("random sampling");
  rows.emplace_back(tr("Variations of the patient"),
                    tr("%1 (member 0 is the patient as set up; %2, seed %3)")
                        .arg(st.members)
                        .arg(sampling)
                        .arg(st.seed));
  QStringList varied;
  for (const StudyVariation& v : st.variations) varied << variationText(st, v);
  if (st.spasm_seeds) varied << tr("the spasm onsets (random onsets per variation)");
  rows.emplace_back(tr("Varied"), varied.isEmpty() ? tr("nothing") : varied.join("\n"));
  if (!st.grid.empty()) {
    QStringList axes;
    for (const StudyGridAxis& a : st.grid) {
      QStringList values;
      for (std::size_t i = 0; i < a.size(); ++i)
        values << (a.choice ? qs(a.tokens[i]) : number(a.values[i]));
      axes << fieldLabel(qs(a.name), "controller.") + ": " + values.join(", ");
    }
    rows.emplace_back(
        tr("Controller grid"),
        tr("%n point(s): %1", nullptr, static_cast<int>(st.gridPoints())).arg(axes.join("; ")));
  }
  rows.emplace_back(tr("Runs"), tr("%1, each %2 s at a control period of %3 ms")
                                    .arg(st.runs())
                                    .arg(number(st.base.run.duration_s))
                                    .arg(number(st.base.run.dt_s * 1000.0)));
  rows.emplace_back(tr("Judged"), tr("by each run's verdict against the patient's limits, "
                                     "after the first %1 s (start-up)")
                                      .arg(number(st.base.profile.clinical.startup_s)));
  page.keyValueTable(rows);
}

void StudySectionPainter::worst(ReportPainter& page) const {
  const Study& st = s_->study;
  const long long w = worstRun(s_->result.results);
  if (w < 0) return;
  const MemberResult& r = s_->result.results[static_cast<std::size_t>(w)];
  const long long member = w % st.members;
  page.subheading(tr("Worst member and why"), 30.0);
  std::vector<std::pair<QString, QString>> rows;
  QString which = tr("member %1 (run %2)").arg(member).arg(w);
  const std::vector<std::string> settings = gridSettings(st, w / st.members);
  if (!settings.empty()) {
    QStringList parts;
    for (const std::string& t : settings) parts << qs(t);
    which += tr(", controller %1").arg(parts.join(", "));
  }
  rows.emplace_back(tr("Worst run"), which);
  if (!st.variations.empty())
    rows.emplace_back(tr("Its variation"), memberValuesText(st, s_->samples, member));
  rows.emplace_back(tr("Verdict"), localVerdictWords(r.level));
  QStringList why;
  for (const QString& reason : qs(r.reasons).split(" | ", Qt::SkipEmptyParts)) why << reason;
  rows.emplace_back(tr("Why"),
                    why.isEmpty() ? tr("every limit held (all runs are OK)") : why.join("\n"));
  if (r.level != VerdictLevel::Ok)
    rows.emplace_back(tr("First at"), QString("t = %1 s").arg(number(r.first_t_s)));
  rows.emplace_back(tr("To rerun it"),
                    s_->from_folder
                        ? tr("kjosim-cli run --session worst-session.json (in the folder)")
                        : tr("Open worst case in the Rehearse tab"));
  page.keyValueTable(rows);
}

void StudySectionPainter::fanCharts(ReportPainter& page) const {
  const Study& st = s_->study;
  const StudyPassCount c = studyPassCount(*s_, grid_point_);
  const double bin_s = static_cast<double>(st.stepsPerBin()) * st.base.run.dt_s;
  page.subheading(tr("Fan charts"), 2 * kFanChartHeight_mm);
  QString where;
  if (!st.grid.empty()) {
    QStringList parts;
    for (const std::string& t : gridSettings(st, grid_point_)) parts << qs(t);
    where = tr(" at the worst run's grid point (%1)").arg(parts.join(", "));
  }
  page.paragraph(tr("Band: the middle 90 % (5–95 %) of the %1 runs%2, line: their median; "
                    "dashed: the nominal run (member 0). Per %3 s bin each run contributes its "
                    "peak in the bin, so a short spike is not averaged away. The error scale is "
                    "fitted from %4 s on (the start-up, clipped).")
                     .arg(c.runs)
                     .arg(where)
                     .arg(number(bin_s))
                     .arg(number(st.base.profile.clinical.startup_s)),
                 8.5);
  page.drawWidget(error_chart_.get(), kFanChartHeight_mm);
  page.drawWidget(current_chart_.get(), kFanChartHeight_mm);
}

void StudySectionPainter::percentiles(ReportPainter& page) const {
  page.subheading(tr("Metrics over the runs"), 40.0);
  page.paragraph(tr("Percentiles over every run (nearest rank), each printed as the metrics "
                    "table prints a single run's value."),
                 8.5);
  std::vector<QStringList> rows;
  for (int r = 0; r < table_->rowCount(); ++r) {
    QStringList row;
    for (int c = 0; c < table_->columnCount(); ++c) {
      const QTableWidgetItem* item = table_->item(r, c);
      row << (item ? item->text() : QString());
    }
    rows.push_back(row);
  }
  page.table({tr("Metric"), "p5", tr("median"), "p95", tr("max")}, rows,
             {0.4, 0.15, 0.15, 0.15, 0.15});
}

void StudySectionPainter::grid(ReportPainter& page) const {
  const Study& st = s_->study;
  if (st.grid.empty()) return;
  page.subheading(tr("Pass rate per controller setting"), 30.0);
  std::vector<QStringList> rows;
  for (long long g = 0; g < st.gridPoints(); ++g) {
    QStringList parts;
    for (const std::string& t : gridSettings(st, g)) parts << qs(t);
    const StudyPassCount c = studyPassCount(*s_, g);
    rows.push_back({parts.join(", "), QString::number(c.runs), QString::number(c.ok),
                    QString::number(c.caution), QString::number(c.not_ok),
                    reportFixed(100.0 * c.passRate(), 1) + " %"});
  }
  page.table({tr("Settings"), tr("Runs"), localVerdictWords(VerdictLevel::Ok),
              localVerdictWords(VerdictLevel::Caution), localVerdictWords(VerdictLevel::NotOk),
              tr("Pass rate")},
             rows, {0.4, 0.12, 0.12, 0.12, 0.12, 0.12});
}

}  // namespace

std::optional<ReportStudy> loadReportStudy(const std::string& dir, Problems& problems) {
  const fs::path d(dir);
  std::error_code ec;
  if (!fs::is_directory(d, ec)) {
    problems.push_back({dir, "", "is not a folder (give the --out folder of kjosim-cli study)"});
    return std::nullopt;
  }
  // summary.json is written last: without it the folder is not a finished study.
  const std::string summary_path = (d / "summary.json").string();
  if (!fs::exists(d / "summary.json", ec)) {
    problems.push_back({summary_path, "",
                        "is missing: not the folder of a finished study (kjosim-cli study "
                        "writes it last)"});
    return std::nullopt;
  }
  const auto summary_text = readTextFile(summary_path, problems);
  if (!summary_text) return std::nullopt;
  QJsonParseError json_error{};
  const QJsonDocument summary_doc =
      QJsonDocument::fromJson(QByteArray::fromStdString(*summary_text), &json_error);
  const QJsonObject summary = summary_doc.object();
  if (json_error.error != QJsonParseError::NoError || !summary_doc.isObject() ||
      summary.value("kind").toString() != "study-summary") {
    problems.push_back({summary_path, "", "is not a study summary (\"kind\": \"study-summary\")"});
    return std::nullopt;
  }
  if (!summary.value("complete").toBool()) {
    const QString shard = summary.value("shard").toString();
    problems.push_back({summary_path, "complete",
                        shard.isEmpty()
                            ? std::string("is false: the study did not run to its end")
                            : "is false: this folder is shard " + shard.toStdString() +
                                  " of a study; merge the shards with kjosim-cli study-merge"});
    return std::nullopt;
  }
  const std::string study_path = (d / "study.json").string();
  const auto study_text = readTextFile(study_path, problems);
  if (!study_text) return std::nullopt;
  auto study = parseStudy(*study_text, study_path, defaultProfileDirs(), problems);
  if (!study) return std::nullopt;

  ReportStudy out;
  out.study = std::move(*study);
  out.samples = sampleStudy(out.study);
  const std::string members_path = (d / "members.csv").string();
  const std::string state_path = (d / "envelope-state.csv").string();
  const auto members = readTextFile(members_path, problems);
  const auto state = readTextFile(state_path, problems);
  if (!members || !state) return std::nullopt;
  out.result.results.resize(static_cast<std::size_t>(out.study.runs()));
  out.result.envelope = StudyEnvelope(out.study.gridPoints(), out.study.envelopeBins());
  if (!parseMembersCsv(*members, members_path, out.study, out.result.results, problems) ||
      !parseEnvelopeState(*state, state_path, out.result.envelope, problems))
    return std::nullopt;
  for (const MemberResult& r : out.result.results) {
    if (r.ran()) ++out.result.runs_done;
  }
  if (out.result.runs_done != out.study.runs()) {
    problems.push_back({members_path, "",
                        "holds " + std::to_string(out.result.runs_done) + " of the study's " +
                            std::to_string(out.study.runs()) + " runs"});
    return std::nullopt;
  }
  out.words = summary.value("summary").toString().toStdString();
  if (out.words.empty()) out.words = studyVerdictWords(out.study, out.samples, out.result.results);
  out.source = QCoreApplication::translate("StudySectionPainter", "study folder %1")
                   .arg(qs(fs::absolute(d, ec).lexically_normal().string()));
  out.from_folder = true;
  return out;
}

ReportStudy reportStudyOf(const FinishedStudy& finished) {
  ReportStudy out;
  out.study = finished.study;
  out.samples = finished.samples;
  out.result = finished.result;
  out.words = studyVerdictWords(out.study, out.samples, out.result.results);
  out.source =
      QCoreApplication::translate("StudySectionPainter", "the Rehearse tab of this session");
  return out;
}

StudyPassCount studyPassCount(const ReportStudy& s, long long grid_point) {
  StudyPassCount c;
  for (const MemberResult& r : s.result.results) {
    if (!r.ran() || (grid_point >= 0 && r.run / s.study.members != grid_point)) continue;
    ++c.runs;
    if (r.level == VerdictLevel::Ok) ++c.ok;
    if (r.level == VerdictLevel::Caution) ++c.caution;
    if (r.level == VerdictLevel::NotOk) ++c.not_ok;
    c.level = std::max(c.level, r.level);
  }
  return c;
}

QString passRateText(const StudyPassCount& c) {
  return QCoreApplication::translate("StudySectionPainter",
                                     "%1 % (%2 of %3 runs OK, %4 caution, %5 not OK)")
      .arg(reportFixed(100.0 * c.passRate(), c.ok == c.runs || c.ok == 0 ? 0 : 1))
      .arg(c.ok)
      .arg(c.runs)
      .arg(c.caution)
      .arg(c.not_ok);
}

QStringList scenarioDifferences(const Scenario& a, const Scenario& b) {
  const std::string b_json = sessionToJson(b);
  QStringList out;
  auto differs = [&](auto take) {
    Scenario mixed = b;  // b with one part of a: equal to b exactly when that part is the same
    take(mixed);
    return sessionToJson(mixed) != b_json;
  };
  if (differs([&](Scenario& m) { m.profile = a.profile; }))
    out << QCoreApplication::translate("StudySectionPainter", "patient", "a part of the setup");
  if (differs([&](Scenario& m) { m.trajectory = a.trajectory; }))
    out << QCoreApplication::translate("StudySectionPainter", "exercise", "a part of the setup");
  if (differs([&](Scenario& m) {
        m.controller = a.controller;
        m.controller_changes = a.controller_changes;
      }))
    out << QCoreApplication::translate("StudySectionPainter", "controller", "a part of the setup");
  if (differs([&](Scenario& m) { m.run = a.run; }))
    out << QCoreApplication::translate("StudySectionPainter", "run settings",
                                       "a part of the setup");
  return out;
}

ReportSection studyReportSection(std::shared_ptr<const ReportStudy> study,
                                 std::optional<Scenario> report_scenario) {
  auto painter =
      std::make_shared<StudySectionPainter>(std::move(study), std::move(report_scenario));
  return {QCoreApplication::translate("StudySectionPainter",
                                      "Rehearsal over likely variations of the patient"),
          [painter](ReportPainter& page) { painter->draw(page); }};
}

}  // namespace kjosim::ui
