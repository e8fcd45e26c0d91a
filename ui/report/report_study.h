// The rehearsal section of the clinic report (issue 15): what a population study said about this
// patient -- the pass rate, the verdict in the engine's plain words (studyVerdictWords), what was
// varied, the worst member and why, the fan charts of the angle error and the motor current (the
// Rehearse tab's StudyFanChart, painted as vectors), and the metric percentiles (the tab's
// StudyPercentileTable cells).
//
// Two sources give the same ReportStudy:
//  - a study folder as `kjosim-cli study` / `study-merge` write it (loadReportStudy): study.json
//    (the study, its base session inline), members.csv (every run's metrics and verdict),
//    envelope-state.csv (the envelope's exact cells: the fan chart is drawn from them, the same
//    bits the GUI had when it ran the study) and summary.json (written last, so a folder with it
//    is whole; its "summary" is the verdict text printed). envelope.csv holds the same
//    percentiles rounded to text and is not needed.
//  - the GUI's current rehearsal (reportStudyOf a FinishedStudy).
//
// Loading: any thread (no Qt widgets). Painting: UI thread (it builds the chart widgets).
#pragma once

#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <string>

#include "engine/io/io.h"
#include "engine/study/study.h"
#include "ui/report/report_painter.h"

namespace kjosim::ui {

struct FinishedStudy;

struct ReportStudy {
  Study study;
  StudySamples samples;
  StudyRunResult result;  // one MemberResult per run (all ran) and the merged envelope
  std::string words;      // the verdict in plain words (summary.json "summary")
  QString source;         // where it came from, for the report ("study folder …", "Rehearse tab")
  bool from_folder = false;  // read from a study folder (its worst run has a session file there)
};

/// Reads a finished study folder. Refused (nullopt, the reason in `problems`): a missing folder
/// or file, a file the readers refuse, a shard of a study that was not merged (summary.json
/// "complete": false), runs missing from members.csv.
std::optional<ReportStudy> loadReportStudy(const std::string& dir, Problems& problems);
/// The GUI's finished (not cancelled) rehearsal.
ReportStudy reportStudyOf(const FinishedStudy& finished);

/// Pass counts over every run (or the runs of one grid point, grid_point >= 0).
struct StudyPassCount {
  long long runs = 0, ok = 0, caution = 0, not_ok = 0;
  VerdictLevel level = VerdictLevel::Ok;  // the worst level of a run
  double passRate() const { return runs ? static_cast<double>(ok) / static_cast<double>(runs) : 0; }
};
StudyPassCount studyPassCount(const ReportStudy& study, long long grid_point = -1);

/// "96 % (192 of 200 runs OK, 8 caution, 0 not OK)": the pass rate as the report prints it.
QString passRateText(const StudyPassCount& count);

/// The rehearsal section of the report (ReportInputs::extra_sections): under its heading the
/// pass rate and the verdict words in the verdict's colours, what was varied, the worst member
/// and why, the two fan charts (at the worst run's grid point, over the nominal run, simulated
/// once when first drawn), the metric percentiles, and with a grid the pass rate per point.
/// report_scenario (given for a study folder): the report's own scenario; where the study's base
/// differs from it (another patient, exercise, controller or run), the section says so first.
ReportSection studyReportSection(std::shared_ptr<const ReportStudy> study,
                                 std::optional<Scenario> report_scenario = std::nullopt);
/// The parts ("patient", "exercise", "controller", "run settings") in which `a` and `b` differ.
QStringList scenarioDifferences(const Scenario& a, const Scenario& b);

}  // namespace kjosim::ui
