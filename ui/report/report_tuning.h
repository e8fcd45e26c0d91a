// The tuning section of the clinic report (issue 15): a robust gain tuning (engine/tune/tune.h) as
// before / after -- what the tuner said in plain words, the controller's gains before and after,
// the nominal run's figures before and after, every constraint of the kept set with its value,
// limit and margin (stage by stage, as tuned.report.json holds them), and what the search used:
// the box, the variation set, the candidates and runs, the seed, the target, the wall time.
//
// Two sources give the same ReportTuning: a tuned.report.json (`kjosim-cli tune` writes it
// beside the tuned session; loadReportTuning reads it with the engine's readTuneReport) and, in
// the GUI, the tuning applied in this session. The section draws the file's numbers as they
// are: it runs nothing.
//
// Loading: any thread. Painting: UI thread.
#pragma once

#include <QString>
#include <memory>
#include <optional>
#include <string>

#include "engine/schema/problem.h"
#include "engine/tune/tune_io.h"
#include "ui/report/report_painter.h"

namespace kjosim::ui {

struct ReportTuning {
  TuneReport report;
  QString source;  // "tuning report FILE", "the tuning applied in this session"
};

/// Reads a tuning report file. Refused (nullopt, the reason in `problems`): a missing or
/// unreadable file, a file readTuneReport() refuses (not a "tune_report", a bad field), or the
/// report of a tuning that could not run (invalid: there is no before/after to show).
std::optional<ReportTuning> loadReportTuning(const std::string& path, Problems& problems);

/// "+34 %", "−12 %": a constraint's margin (a fraction of its limit) as the report prints it.
QString marginText(double margin);
// A constraint's value and limit are printed by constraintValueText() (tune_tables.h), the
// Tune page's own formatter, so a row reads in the report as in the window.

/// The tuning section (ReportInputs::extra_sections). report_scenario (given for a file): the
/// report's own scenario; when its controller is not the tuned set, the section says so first.
ReportSection tuningReportSection(std::shared_ptr<const ReportTuning> tuning,
                                  std::optional<Scenario> report_scenario = std::nullopt);

}  // namespace kjosim::ui
