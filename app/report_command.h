// kjosim --session S.json --report OUT.pdf: the clinic report of a session, headless (no window;
// main() selects the offscreen platform before the QApplication exists). The session is run to
// its end (ui/report/report.h: deterministic, so the report matches any other run of it), with
// the --compare runs if given, and the PDF is written atomically.
//
// Main thread, with a QApplication (offscreen).
#pragma once

#include <QString>
#include <QStringList>

namespace kjosim::app {

struct ReportCommand {
  QString session_file;  // required
  QString output_pdf;    // required
  QString compare;       // "itsmc,ffoasmc:sign" or ""
  QString study_dir;     // --study: a kjosim-cli study folder (the rehearsal section), or ""
  QString tune_report;   // --tune-report: a tuned.report.json (the tuning section), or ""
};

/// Exit status of the command: 0 written; 2 the session (or an argument) is invalid, nothing
/// written; 1 the PDF could not be written (the reason on stderr; no partial file is left).
int runReportCommand(const ReportCommand& command);

/// Whether argv asks for a report (--report given), and whether the user chose a Qt platform
/// (-platform / --platform): main() uses both before any QApplication exists.
bool wantsReport(int argc, char** argv);
bool choosesPlatform(int argc, char** argv);

}  // namespace kjosim::app
