// File > Export report… and the button beside the run verdict (issue 15): the clinic report
// (report.h) of what the window shows, as a PDF the user names in a file dialog (default
// "<patient-id>-<yyyy-mm-dd>.pdf"); an error is shown in a message box and no file is left.
//
// What the window's report holds (docs/report.md "From the window"):
//  - the run: the window's last run when it has ended (finished, stopped, or faulted) and the
//    setup has not been edited since; its session is the run as a session (its start plus every
//    live change, File > Save run as session), so the embedded file reruns it. Otherwise the
//    report reruns the setup shown now (as the headless report does). While a run goes on or is
//    paused the report is refused ("the report shows a whole run").
//  - the comparisons shown over that run (not when the report reruns an edited setup: they
//    were run against the old one);
//  - the Rehearse tab's study when one has finished and is not stale (made from this setup);
//  - the tuning: the report file `kjosim-cli tune` writes beside a tuned session
//    (tuneReportPathFor(): "t.json" -> "t.report.json"), when the session shown was opened from
//    such a file and its controller is still the tuned one.
//
// UI thread only.
#pragma once

#include <QDate>
#include <QString>
#include <optional>

#include "engine/run/simulator.h"
#include "ui/report/report.h"

class QAction;

namespace kjosim::ui {

class MainWindow;

/// "<patient-id>-<yyyy-mm-dd>.pdf" (characters a file name cannot hold become '-').
QString defaultReportFileName(const Scenario& scenario, const QDate& date);

/// The window's report inputs as described above; nullopt with the reason when refused.
std::optional<ReportInputs> windowReportInputs(MainWindow& window, QString* error);
/// Writes the window's report to `path` (atomically, report.h). False with the reason.
bool exportWindowReport(MainWindow& window, const QString& path, QString* error);

/// The headless report's --study DIR and --tune-report FILE (either may be empty): their
/// sections appended to in.extra_sections (rehearsal first). False, nothing appended and the
/// reasons (one per line, "file: where: what") in *error when a folder or file is refused.
bool addReportSectionsFromFiles(ReportInputs& in, const QString& study_dir,
                                const QString& tune_report, QString* error);

/// "Export report…" (Ctrl+Shift+E): the file dialog, the report, a message box on failure.
/// Owned by `window`; the File menu and the verdict banner's button show it.
QAction* makeExportReportAction(MainWindow* window);

}  // namespace kjosim::ui
