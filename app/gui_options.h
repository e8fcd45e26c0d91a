// The desktop app's command-line options, defined once: main() adds them to its
// QCommandLineParser (which prints --help), and manPage() renders kjosim(1) from the same
// objects, so the two cannot drift. Needs a QCoreApplication only for parsing, never a display.
// Main thread.
#pragma once

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <string>
#include <vector>

namespace kjosim::app {

struct GuiOptions {
  QCommandLineOption profile{{"profile", "p"}, "Profile NAME (bundled or user) or FILE.json.", "P"};
  QCommandLineOption trajectory{{"trajectory", "t"}, "Trajectory FILE.json or FILE.csv.", "T"};
  QCommandLineOption session{
      {"session", "s"}, "Session FILE.json (profile + trajectory + controller + run).", "S"};
  QCommandLineOption autostart{"autostart", "Start the run as soon as the window is shown."};
  QCommandLineOption quit_after{
      "quit-after", "Quit after SECONDS of wall time, printing a JSON summary.", "SECONDS"};
  QCommandLineOption quit_at_end{
      "quit-at-end",
      "Quit as soon as the run and its --compare runs have ended, printing the JSON summary "
      "(--quit-after is then a deadline)."};
  QCommandLineOption speed{"speed", "Run speed: 0.1, 0.5, 1, 2, 10 or max.", "X"};
  QCommandLineOption continuous{"continuous", "Run until stopped instead of a fixed duration."};
  QCommandLineOption duration{"duration", "Simulated time of a fixed run, s.", "SECONDS"};
  QCommandLineOption tab{
      "tab", "Setup tab to show: patient, exercise, controller, compare or rehearse.", "NAME"};
  QCommandLineOption compare{
      "compare", "When the run ends, add comparison runs, e.g. itsmc or itsmc,ffoasmc:sign.",
      "CONTROLLER[:SWITCHING],..."};
  QCommandLineOption report{
      "report",
      "Write the clinic report (PDF) of the --session run to OUT.pdf and exit, without a "
      "window (offscreen; with the --compare runs if given).",
      "OUT.pdf"};
  QCommandLineOption study{
      "study",
      "With --report: add the rehearsal of the study folder DIR (what kjosim-cli study --out "
      "wrote): pass rate, verdict, worst member, fan charts.",
      "DIR"};
  QCommandLineOption tune_report{
      "tune-report",
      "With --report: add the tuning before/after of FILE (the tuned.report.json of kjosim-cli "
      "tune): gains, figures, every constraint.",
      "FILE"};
  QCommandLineOption language{
      "language",
      "Language of the window and the report: en, de (or pseudo, the development locale); "
      "overrides View > Language and the system locale.",
      "CODE"};
  /// Prints kjosim(1) in roff and exits; hidden from --help (the build uses it).
  QCommandLineOption help_man = [] {
    QCommandLineOption o("help-man", "Print the manual page (roff) and exit.");
    o.setFlags(QCommandLineOption::HiddenFromHelp);
    return o;
  }();

  /// The program's own options, in --help order.
  std::vector<QCommandLineOption> all() const;
  /// Sets the description and adds --help, --help-all, --version and all().
  void addTo(QCommandLineParser& parser);
  /// kjosim(1) for the options of the last addTo() (the help and version options included).
  std::string manPage(const std::string& version) const;

 private:
  std::vector<QCommandLineOption> builtin_;  // what addHelpOption/addVersionOption returned
};

/// Whether argv asks only for text (--help, --help-all, -h, -?, --version, -v, --help-man) that
/// needs no display: main() then parses with a QCoreApplication, before any QApplication.
bool wantsTextOnly(int argc, char** argv);

}  // namespace kjosim::app
