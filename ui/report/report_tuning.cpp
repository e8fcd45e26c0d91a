#include "ui/report/report_tuning.h"

#include <QLocale>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>

#include "engine/control/control_law.h"
#include "engine/io/io.h"
#include "engine/study/study_presets.h"
#include "ui/report/report_sections.h"
#include "ui/tune/tune_box_editor.h"
#include "ui/tune/tune_tables.h"
#include "ui/tune/tune_text.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace fs = std::filesystem;

namespace {

QString number(double v) {
  if (!std::isfinite(v)) return QString::fromUtf8("—");
  return reportNumber(v, 4);
}
/// A gain as the tuned session holds it, to 6 significant digits (enough to retype it).
QString gainNumber(double v) {
  if (!std::isfinite(v)) return QString::fromUtf8("—");
  return reportNumber(v, 6);
}
/// The tuner's words (engine/tune/tune.h: ASCII, for the CLI too, read back from the report file)
/// in the report's language and as the rest of the report writes them: "2.38 deg -> 0.145 deg"
/// reads "2.38° → 0.145°".
QString printed(const std::string& words) {
  return prettyMessage(tuneText(words));
}
/// What the kept set is called: "tuned" only when it passes every check. Every sentence that
/// names it has it as an object (German: accusative, "den abgestimmten Satz").
QString keptSetName(const TuneResult& r) {
  if (r.cancelled)
    return QCoreApplication::translate("TuningSectionPainter",
                                       "the best set so far (the tuning was cancelled)");
  return r.passes ? QCoreApplication::translate("TuningSectionPainter", "the tuned set")
                  : QCoreApplication::translate("TuningSectionPainter",
                                                "the best set found (the tuning failed)");
}
/// A whole number (the seed: retyped into --seed) in the language's digits, no group separators.
QString reportInteger(std::uint64_t n) {
  QLocale locale;
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  return locale.toString(static_cast<qulonglong>(n));
}
/// A study preset by its name in the language installed and its token (what --variations
/// takes to repeat the tuning); an unknown token as it is.
QString presetName(const std::string& token) {
  const StudyPreset* p = findStudyPreset(token);
  return p ? fieldText(p->label) + " (" + qs(token) + ")" : qs(token);
}
QString minus(QString text) {
  if (text.startsWith('-')) text.replace(0, 1, QString::fromUtf8("\u2212"));
  return text;
}

/// TuneResult::stopped_because in words.
QString stoppedWords(const std::string& why) {
  if (why == "target")
    return QCoreApplication::translate("TuningSectionPainter",
                                       "at the target: a set met it in the short checks (the long "
                                       "session is checked after them)");
  if (why == "budget")
    return QCoreApplication::translate("TuningSectionPainter",
                                       "the budget of candidates was used up");
  if (why == "converged")
    return QCoreApplication::translate("TuningSectionPainter",
                                       "the search converged (no better set nearby)");
  if (why == "cancelled")
    return QCoreApplication::translate("TuningSectionPainter",
                                       "cancelled by the user (the best set so far)");
  return qs(why);
}

QString figuresVerdict(const TuneRunFigures& f) {
  if (!f.ran) return QCoreApplication::translate("TuningSectionPainter", "not run");
  return f.aborted ? QCoreApplication::translate("TuningSectionPainter", "%1 (aborted)")
                         .arg(localVerdictWords(f.verdict))
                   : localVerdictWords(f.verdict);
}

class TuningSectionPainter {
  Q_DECLARE_TR_FUNCTIONS(TuningSectionPainter)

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
      const QString column = r.passes && !r.cancelled ? tr("After") : tr("Best set found");
      page.paragraph(tr("Note: the run of this report does not use %1 below (its controller "
                        "differs from the \u201C%2\u201D column); the figures are the tuner's own.")
                         .arg(keptSetName(r), column),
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
  const QString failed =
      r.passes || r.cancelled ? QString() : tr("The tuning failed: no set passes every check. ");
  page.paragraph(failed + printed(r.message), 11.0, true,
                 r.passes ? QColor(0, 110, 80) : QColor(170, 60, 0));
  std::vector<std::pair<QString, QString>> rows;
  rows.emplace_back(tr("From"), t_->source);
  const ControlLawInfo* law = findControlLaw(t_->report.controller);
  rows.emplace_back(tr("Controller"), law ? qs(law->label) : qs(t_->report.controller));
  if (!t_->report.profile_name.empty())
    rows.emplace_back(tr("Profile"), qs(t_->report.profile_name));
  if (!t_->report.trajectory_name.empty())
    rows.emplace_back(tr("Exercise"), qs(t_->report.trajectory_name));
  if (!t_->report.session_file.empty())
    rows.emplace_back(tr("Tuned session"), qs(t_->report.session_file));
  rows.emplace_back(tr("Every constraint holds"),
                    r.passes ? tr("yes") : tr("no: see the constraints below"));
  if (!r.switching_note.empty()) rows.emplace_back(tr("Long session"), printed(r.switching_note));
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
    rows.push_back({tuned ? fieldLabel(qs(k), "controller.")
                          : tr("%1 (kept)").arg(fieldLabel(qs(k), "controller.")),
                    minus(gainNumber(b)), minus(gainNumber(a)),
                    unit.isEmpty() ? QString::fromUtf8("—") : unit});
  }
  if (r.before.switching != r.after.switching) {
    rows.push_back({tr("Switching function"),
                    qs(kSwitchingNames[static_cast<int>(r.before.switching)]),
                    qs(kSwitchingNames[static_cast<int>(r.after.switching)]), QString()});
  }
  page.subheading(tr("Gains before and after"), 30.0);
  const QString kept = r.passes && !r.cancelled ? tr("After") : tr("Best set found");
  page.table({tr("Gain"), tr("Before"), kept, tr("Unit")}, rows, {0.46, 0.2, 0.2, 0.14});
}

void TuningSectionPainter::figures(ReportPainter& page) const {
  const TuneResult& r = t_->report.result;
  const TuneRunFigures &b = r.before_figures, &a = r.after_figures;
  std::vector<QStringList> rows = {
      {tr("RMS error after start-up"), number(b.rms_error_deg) + QString::fromUtf8(" °"),
       number(a.rms_error_deg) + QString::fromUtf8(" °")},
      {tr("Max error after start-up"), number(b.max_error_deg) + QString::fromUtf8(" °"),
       number(a.max_error_deg) + QString::fromUtf8(" °")},
      {tr("Peak current"), number(b.peak_current_A) + " A", number(a.peak_current_A) + " A"},
      {tr("Chattering"), number(b.chattering_A_per_s) + " A/s",
       number(a.chattering_A_per_s) + " A/s"},
      {tr("Verdict"), figuresVerdict(b), figuresVerdict(a)},
  };
  page.subheading(tr("The nominal run before and after"), 30.0);
  page.table({tr("Figure"), tr("Before"), tr("After")}, rows, {0.5, 0.25, 0.25});
  if (!a.verdict_summary.empty())
    page.paragraph(tr("Verdict of %1: %2").arg(keptSetName(r), printed(a.verdict_summary)), 8.5);
}

void TuningSectionPainter::constraints(ReportPainter& page) const {
  const TuneResult& r = t_->report.result;
  std::vector<QStringList> rows;
  for (const TuneConstraint& c : r.constraints) {
    rows.push_back({printed(c.name), constraintValueText(c.value, c.unit),
                    constraintValueText(c.limit, c.unit),
                    c.limit != 0.0 ? marginText(c.margin) : QString::fromUtf8("—"),
                    c.ok ? tr("\u2714 holds") : tr("\u2716 broken")});
  }
  page.subheading(tr("Constraints of %1").arg(keptSetName(r)), 30.0);
  page.paragraph(tr("Each limit checked on %1, stage by stage (nominal; robust: twice the control "
                    "period, moving mass and friction changed; the variation set; the long "
                    "session). Margin: the headroom as a share of the limit.")
                     .arg(keptSetName(r)),
                 8.5);
  page.table({tr("Constraint"), tr("Value"), tr("Limit"), tr("Margin"), ""}, rows,
             {0.46, 0.13, 0.13, 0.13, 0.15});
}

void TuningSectionPainter::search(ReportPainter& page) const {
  const TuneResult& r = t_->report.result;
  std::vector<std::pair<QString, QString>> rows;
  QStringList box;
  for (const TuneParameter& p : r.box) {
    box << tr("%1 %2 to %3%4")
               .arg(fieldLabel(qs(p.key), "controller."), minus(number(p.low)),
                    minus(number(p.high)), p.log_scale ? tr(" (log)") : QString());
  }
  rows.emplace_back(tr("Searched"), box.join("\n"));
  QStringList fields;
  for (const std::string& f : r.variation_fields) fields << fieldLabel(qs(f));
  rows.emplace_back(
      tr("Variation set"),
      r.variations == "none"
          ? tr("none")
          : presetName(r.variations) + (fields.isEmpty() ? QString() : ": " + fields.join(", ")));
  rows.emplace_back(tr("Runs used"), tr("%1 simulation runs for %2 candidate gain sets (budget %3)")
                                         .arg(r.runs)
                                         .arg(r.candidates)
                                         .arg(r.budget));
  rows.emplace_back(tr("Target"),
                    r.target_met ? tr("RMS error %1 ° (met)").arg(number(r.target_rms_deg))
                                 : tr("RMS error %1 ° (not met)").arg(number(r.target_rms_deg)));
  rows.emplace_back(tr("Stopped"), stoppedWords(r.stopped_because));
  rows.emplace_back(tr("Seed"), reportInteger(r.seed));
  rows.emplace_back(tr("Wall time"), reportFixed(r.wall_s, 1) + " s");
  page.subheading(tr("What the search used"), 30.0);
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
  out.source = QCoreApplication::translate("TuningSectionPainter", "tuning report %1")
                   .arg(qs(fs::absolute(path, ec).lexically_normal().string()));
  return out;
}

QString marginText(double margin) {
  const double pct = 100.0 * margin;
  const QString size = reportFixed(std::fabs(pct), std::fabs(pct) < 10.0 ? 1 : 0);
  return (pct < 0 ? QString::fromUtf8("\u2212") : QString("+")) + size + " %";
}

ReportSection tuningReportSection(std::shared_ptr<const ReportTuning> tuning,
                                  std::optional<Scenario> report_scenario) {
  auto painter =
      std::make_shared<TuningSectionPainter>(std::move(tuning), std::move(report_scenario));
  return {QCoreApplication::translate("TuningSectionPainter",
                                      "Tuning of the controller: before and after"),
          [painter](ReportPainter& page) { painter->draw(page); }};
}

}  // namespace kjosim::ui
