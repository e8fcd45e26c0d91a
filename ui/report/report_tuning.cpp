#include "ui/report/report_tuning.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "engine/control/control_law.h"
#include "engine/io/io.h"
#include "ui/tune/tune_box_editor.h"
#include "ui/tune/tune_tables.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace fs = std::filesystem;

namespace {

QString number(double v) {
  if (!std::isfinite(v)) return QString::fromUtf8("—");
  return QString::number(v, 'g', 4);
}
/// A gain as the tuned session holds it, to 6 significant digits (enough to retype it).
QString gainNumber(double v) {
  if (!std::isfinite(v)) return QString::fromUtf8("—");
  return QString::number(v, 'g', 6);
}
/// The tuner's words (engine/tune/tune.h: ASCII, for the CLI too) as the rest of the report writes
/// them: "2.38 deg -> 0.145 deg" reads "2.38° → 0.145°".
QString printed(std::string_view words) {
  return prettyMessage(qs(words));
}
/// What the kept set is called: "tuned" only when it passes every check.
QString keptSetName(const TuneResult& r) {
  if (r.cancelled) return "the best set so far (the tuning was cancelled)";
  return r.passes ? QString("the tuned set") : QString("the best set found (the tuning failed)");
}
QString minus(QString text) {
  if (text.startsWith('-')) text.replace(0, 1, QString::fromUtf8("\u2212"));
  return text;
}

/// TuneResult::stopped_because in words.
QString stoppedWords(const std::string& why) {
  if (why == "target")
    return "at the target: a set met it in the short checks (the long session is checked after "
           "them)";
  if (why == "budget") return "the budget of candidates was used up";
  if (why == "converged") return "the search converged (no better set nearby)";
  if (why == "cancelled") return "cancelled by the user (the best set so far)";
  return qs(why);
}

QString figuresVerdict(const TuneRunFigures& f) {
  if (!f.ran) return "not run";
  return qs(verdictWords(f.verdict)) + (f.aborted ? QString(" (aborted)") : QString());
}

class TuningSectionPainter {
 public:
  TuningSectionPainter(std::shared_ptr<const ReportTuning> tuning, std::optional<Scenario> against)
      : t_(std::move(tuning)), against_(std::move(against)) {}
  void draw(ReportPainter& page) const;

 private:
  void summary(ReportPainter& page) const;
  void gains(ReportPainter& page) const;
  void figures(ReportPainter& page) const;
  void constraints(ReportPainter& page) const;
  void search(ReportPainter& page) const;
  std::shared_ptr<const ReportTuning> t_;
  std::optional<Scenario> against_;
};

void TuningSectionPainter::draw(ReportPainter& page) const {
  if (against_) {
    Scenario tuned = *against_;
    tuned.controller = t_->report.result.after;
    if (sessionToJson(tuned) != sessionToJson(*against_)) {
      const TuneResult& r = t_->report.result;
      const QString column = r.passes && !r.cancelled ? "After" : "Best set found";
      page.paragraph("Note: the run of this report does not use " + keptSetName(r) +
                         " below (its controller differs from the \u201C" + column +
                         "\u201D column); the figures are the tuner's own.",
                     0.0, true, QColor(170, 60, 0));
    }
  }
  summary(page);
  gains(page);
  figures(page);
  constraints(page);
  search(page);
}

void TuningSectionPainter::summary(ReportPainter& page) const {
  const TuneResult& r = t_->report.result;
  // A failed tuning says so first, in plain words: its best set is not a tuned set.
  const QString failed = r.passes || r.cancelled
                             ? QString()
                             : QString("The tuning failed: no set passes every check. ");
  page.paragraph(failed + printed(r.message), 11.0, true,
                 r.passes ? QColor(0, 110, 80) : QColor(170, 60, 0));
  std::vector<std::pair<QString, QString>> rows;
  rows.emplace_back("From", t_->source);
  const ControlLawInfo* law = findControlLaw(t_->report.controller);
  rows.emplace_back("Controller", law ? qs(law->label) : qs(t_->report.controller));
  if (!t_->report.profile_name.empty()) rows.emplace_back("Profile", qs(t_->report.profile_name));
  if (!t_->report.trajectory_name.empty())
    rows.emplace_back("Exercise", qs(t_->report.trajectory_name));
  if (!t_->report.session_file.empty())
    rows.emplace_back("Tuned session", qs(t_->report.session_file));
  rows.emplace_back("Every constraint holds",
                    r.passes ? QString("yes") : QString("no: see the constraints below"));
  if (!r.switching_note.empty()) rows.emplace_back("Long session", printed(r.switching_note));
  page.keyValueTable(rows);
}

void TuningSectionPainter::gains(ReportPainter& page) const {
  const TuneResult& r = t_->report.result;
  // The law's gains, then whatever else the box tuned (Mbar, ...), each once.
  std::vector<std::string> keys;
  auto add = [&keys](std::string key) {
    for (const std::string& k : keys) {
      if (k == key) return;
    }
    keys.push_back(std::move(key));
  };
  for (std::string_view g : controlLaw(r.after.type).gains) add(std::string(g));
  for (const TuneParameter& p : r.box) add(p.key);
  std::vector<QStringList> rows;
  for (const std::string& k : keys) {
    double b = 0.0, a = 0.0;
    std::string unit_text;
    if (!controllerNumber(r.before, k, &b, &unit_text) || !controllerNumber(r.after, k, &a))
      continue;
    bool tuned = false;
    for (const TuneParameter& p : r.box) tuned = tuned || p.key == k;
    const QString unit = prettyUnit(unit_text);
    rows.push_back({fieldLabel(qs(k), "controller.") + (tuned ? QString() : QString(" (kept)")),
                    minus(gainNumber(b)), minus(gainNumber(a)),
                    unit.isEmpty() ? QString::fromUtf8("—") : unit});
  }
  if (r.before.switching != r.after.switching) {
    rows.push_back({"Switching function", qs(kSwitchingNames[static_cast<int>(r.before.switching)]),
                    qs(kSwitchingNames[static_cast<int>(r.after.switching)]), QString()});
  }
  page.subheading("Gains before and after", 30.0);
  const QString kept = r.passes && !r.cancelled ? "After" : "Best set found";
  page.table({"Gain", "Before", kept, "Unit"}, rows, {0.46, 0.2, 0.2, 0.14});
}

void TuningSectionPainter::figures(ReportPainter& page) const {
  const TuneResult& r = t_->report.result;
  const TuneRunFigures &b = r.before_figures, &a = r.after_figures;
  std::vector<QStringList> rows = {
      {"RMS error after start-up", number(b.rms_error_deg) + QString::fromUtf8(" °"),
       number(a.rms_error_deg) + QString::fromUtf8(" °")},
      {"Max error after start-up", number(b.max_error_deg) + QString::fromUtf8(" °"),
       number(a.max_error_deg) + QString::fromUtf8(" °")},
      {"Peak current", number(b.peak_current_A) + " A", number(a.peak_current_A) + " A"},
      {"Chattering", number(b.chattering_A_per_s) + " A/s", number(a.chattering_A_per_s) + " A/s"},
      {"Verdict", figuresVerdict(b), figuresVerdict(a)},
  };
  page.subheading("The nominal run before and after", 30.0);
  page.table({"Figure", "Before", "After"}, rows, {0.5, 0.25, 0.25});
  if (!a.verdict_summary.empty())
    page.paragraph("Verdict of " + keptSetName(r) + ": " + printed(a.verdict_summary), 8.5);
}

void TuningSectionPainter::constraints(ReportPainter& page) const {
  const TuneResult& r = t_->report.result;
  std::vector<QStringList> rows;
  for (const TuneConstraint& c : r.constraints) {
    rows.push_back({qs(c.name), constraintValueText(c.value, c.unit),
                    constraintValueText(c.limit, c.unit),
                    c.limit != 0.0 ? marginText(c.margin) : QString::fromUtf8("—"),
                    c.ok ? QString::fromUtf8("\u2714 holds") : QString::fromUtf8("\u2716 broken")});
  }
  page.subheading("Constraints of " + keptSetName(r), 30.0);
  page.paragraph(
      "Each limit checked on " + keptSetName(r) +
          ", stage by stage (nominal; robust: twice the control period, moving mass and "
          "friction changed; the variation set; the long session). Margin: the headroom as a "
          "share of the limit.",
      8.5);
  page.table({"Constraint", "Value", "Limit", "Margin", ""}, rows, {0.48, 0.13, 0.13, 0.11, 0.15});
}

void TuningSectionPainter::search(ReportPainter& page) const {
  const TuneResult& r = t_->report.result;
  std::vector<std::pair<QString, QString>> rows;
  QStringList box;
  for (const TuneParameter& p : r.box) {
    box << QString("%1 %2 to %3%4")
               .arg(fieldLabel(qs(p.key), "controller."), minus(number(p.low)),
                    minus(number(p.high)), p.log_scale ? QString(" (log)") : QString());
  }
  rows.emplace_back("Searched", box.join("\n"));
  QStringList fields;
  for (const std::string& f : r.variation_fields) fields << fieldLabel(qs(f));
  rows.emplace_back(
      "Variation set",
      r.variations == "none"
          ? QString("none")
          : qs(r.variations) + (fields.isEmpty() ? QString() : ": " + fields.join(", ")));
  rows.emplace_back("Runs used", QString("%1 simulation runs for %2 candidate gain sets (budget "
                                         "%3)")
                                     .arg(r.runs)
                                     .arg(r.candidates)
                                     .arg(r.budget));
  rows.emplace_back("Target", QString::fromUtf8("RMS error %1 °").arg(number(r.target_rms_deg)) +
                                  (r.target_met ? QString(" (met)") : QString(" (not met)")));
  rows.emplace_back("Stopped", stoppedWords(r.stopped_because));
  rows.emplace_back("Seed", QString::number(r.seed));
  rows.emplace_back("Wall time", QString::number(r.wall_s, 'f', 1) + " s");
  page.subheading("What the search used", 30.0);
  page.keyValueTable(rows);
}

}  // namespace

std::optional<ReportTuning> loadReportTuning(const std::string& path, Problems& problems) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    problems.push_back({path, "", "is not a file (give the tuned.report.json of kjosim-cli tune)"});
    return std::nullopt;
  }
  auto report = readTuneReport(path, problems);
  if (!report) return std::nullopt;
  if (report->result.invalid) {
    problems.push_back({path, "invalid",
                        "is true: the tuning could not run, there is no before/after (" +
                            report->result.message + ")"});
    return std::nullopt;
  }
  ReportTuning out;
  out.report = std::move(*report);
  out.source = "tuning report " + qs(fs::absolute(path, ec).lexically_normal().string());
  return out;
}

QString marginText(double margin) {
  const double pct = 100.0 * margin;
  const QString size = QString::number(std::fabs(pct), 'f', std::fabs(pct) < 10.0 ? 1 : 0);
  return (pct < 0 ? QString::fromUtf8("\u2212") : QString("+")) + size + " %";
}

ReportSection tuningReportSection(std::shared_ptr<const ReportTuning> tuning,
                                  std::optional<Scenario> report_scenario) {
  auto painter =
      std::make_shared<TuningSectionPainter>(std::move(tuning), std::move(report_scenario));
  return {"Tuning of the controller: before and after",
          [painter](ReportPainter& page) { painter->draw(page); }};
}

}  // namespace kjosim::ui
