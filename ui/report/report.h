// The clinic report of a run (issue 15): one multi-page A4 PDF made with QPdfWriter. In order:
// a header (product, version and git revision, date and time, the pseudonymous patient id, the
// profile, the session file), the verdict in large plain words with its reasons (the verdict
// banner's words, verdict_banner.h), the patient and the derived plant (derivePlant) with units,
// the exercise (the trajectory preview over 0-120 deg with the limits), the controller and every
// gain (the law table), the charts over the whole run (the window's chart table and ChartsPanel,
// rendered as vectors), the poses at the moments that matter (the leg view's painter,
// report_poses.h), the metrics table (metricRows(), the GUI's own formatting), the
// comparisons if any (overlaid on the charts and side by side), the identification the profile's
// plant came from if it carries one (report_identification.h), for a protocol run the session
// (its timeline, the verdict table per block and each block's charts: report_protocol.cpp), the
// extra sections (rehearsal, tuning), and the session file itself as an appendix in small type.
// Every page has a footer: "page n of m", "Simulation - not a clinical guarantee" and the
// fingerprint (SHA-256 of the session file's bytes, abbreviated). See docs/report.md.
//
// UI thread only (it builds and renders widgets); needs a QApplication (offscreen is fine).
#pragma once

#include <QByteArray>
#include <QDateTime>
#include <QString>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "engine/control/controller_changes.h"
#include "engine/run/simulator.h"
#include "ui/report/report_painter.h"
#include "ui/run/change_marks.h"
#include "ui/run/run_history.h"

namespace kjosim::ui {

/// A finished run as the report shows it: its chart history, its final metrics and verdict.
struct ReportRun {
  std::shared_ptr<const RunHistory> history;
  RunMetrics metrics;  // final; an emergency stop already in the verdict (judgedMetrics())
  std::vector<ControllerChange> applied_changes;  // marked on the charts
  std::vector<PushSpan> pushes;                   // the pushes on the knee, marked too
  std::optional<double> stop_s;                   // emergency stop time, if any
  std::optional<Fault> fault;                     // the run diverged, if it did
  std::size_t regressor_size = 4;                 // psi columns (the estimates chart)
  /// A protocol run: the plan in force at its end (skips applied), else null.
  std::shared_ptr<const ProtocolPlan> protocol_plan = {};
};

/// Runs `scenario` to its end, headless and deterministic (the same bits every time: a 20 s run
/// takes ~10 ms), as the report's run. Throws std::invalid_argument for an invalid scenario
/// (checkScenario()); a continuous run is run for its duration_s.
ReportRun rerunForReport(const Scenario& scenario);

/// One comparison: the same patient and exercise with another controller. `run` absent: the
/// report runs `scenario` itself (rerunForReport).
struct ComparisonInput {
  QString label;  // controllerLabel(scenario.controller) when empty
  Scenario scenario;
  std::optional<ReportRun> run;
};

struct ReportInputs {
  /// The session file's bytes (sessionToJson() for a run the GUI has not saved): the
  /// fingerprint is their SHA-256, and they are printed in the appendix.
  QByteArray session_json;
  QString session_file_name;  // as shown in the header (no folder); "" : "(not saved)"
  Scenario scenario;          // what session_json describes
  /// The run shown; absent: rerun from `scenario` (rerunForReport). The GUI passes its own run
  /// when it differs from a rerun (an emergency stop, live gain changes not yet in a session).
  std::optional<ReportRun> run;
  std::vector<ComparisonInput> comparisons;  // at most ChartsPanel::kMaxOverlays are overlaid
  /// Drawn in order after the comparisons, before the appendix, each under its title.
  std::vector<ReportSection> extra_sections;
  QDateTime created = QDateTime::currentDateTime();
};

/// The build's version and git revision, "0.1.0 (git 1a2b3c4)" ("unknown" without git).
QString reportVersionText();
/// Lowercase hex SHA-256 of the session bytes, and its abbreviation "1a2b3c4d…9f8e7d6c".
QString sessionFingerprint(const QByteArray& session_json);
QString shortFingerprint(const QString& full_hex);

/// Writes the report to `pdf_path` atomically: the PDF is made in memory, then written through
/// a temporary file in the same folder and renamed (writeFileAtomically), so a failure at any
/// point leaves no partial file and an existing report untouched. Runs the scenario (and the
/// comparisons) first when no run is given. Returns false with the reason in *error (an invalid
/// scenario, a failed run, an unwritable folder).
bool writeReport(const ReportInputs& inputs, const QString& pdf_path, QString* error);

/// The report as PDF bytes (what writeReport() writes). Returns an empty array and the reason
/// in *error on failure. pages (optional): the page count.
QByteArray renderReport(const ReportInputs& inputs, QString* error, int* pages = nullptr);

/// Tests only: called with the PDF bytes just before they are written; returning false makes
/// writeReport() fail as if the disk were full after `*fail_after_bytes` bytes (set it; -1 means
/// fail before any byte). Pass {} to remove it.
void setReportWriteHookForTests(std::function<bool(long long* fail_after_bytes)> hook);

}  // namespace kjosim::ui
