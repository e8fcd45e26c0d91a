// kjosim's options and kjosim(1) from them.
#include "gui_options.h"

#include <string_view>

#include "man_page.h"

namespace kjosim::app {

namespace {

man::Option toMan(const QCommandLineOption& o) {
  man::Option m;
  for (const QString& n : o.names())
    m.names.push_back((n.size() == 1 ? "-" : "--") + n.toStdString());
  m.value = o.valueName().toStdString();
  m.help = o.description().toStdString();
  return m;
}

}  // namespace

std::vector<QCommandLineOption> GuiOptions::all() const {
  return {profile,  trajectory, session, autostart, quit_after, quit_at_end, speed,    continuous,
          duration, tab,        compare, report,    study,      tune_report, language, help_man};
}

void GuiOptions::addTo(QCommandLineParser& parser) {
  parser.setApplicationDescription(
      "KJO Sim: a powered knee-joint orthosis and its FFOASMC controller.");
  builtin_ = {parser.addHelpOption(), parser.addVersionOption()};
  for (const QCommandLineOption& o : all()) parser.addOption(o);
}

std::string GuiOptions::manPage(const std::string& version) const {
  man::Page page;
  page.name = "kjosim";
  page.summary = "the KJO Sim knee-orthosis simulator (desktop app)";
  page.version = version;
  page.synopsis = {"kjosim [OPTIONS]"};
  man::Section description{"Description", {}, {}, {}};
  description.paragraphs = {
      "KJO Sim simulates a powered knee-joint orthosis under the fast finite-time "
      "fractional-order adaptive sliding-mode controller (FFOASMC) and its baselines. The window "
      "opens on the default scenario (reference-adult, the paper's sinusoid, FFOASMC) unless "
      "the options choose another; the same engine runs headless as kjosim-cli(1).",
      "With --quit-after the app prints one JSON line on stdout before quitting (simulated "
      "time, redraw rate and the run's metrics), so scripts can drive the real application.",
      "With --report the app writes the clinic report of the --session run as a PDF (header, "
      "verdict, patient, exercise, controller, charts, metrics, comparisons, the session file "
      "as an appendix) and exits without showing a window; the PDF appears whole or not at all.",
      "Exit status: 0 ok; 2 bad arguments or an input that cannot be loaded (reason on stderr; "
      "with --report nothing is written); 1 the report could not be written.",
      "Qt's own options (-platform, -display, -style, ...) are accepted too; --help-all lists "
      "them."};
  page.sections.push_back(description);
  man::Section options{"Options", {}, {}, {}};
  for (const QCommandLineOption& o : builtin_) options.options.push_back(toMan(o));
  // Qt adds --help-all together with --help (addHelpOption() returns only the latter).
  options.options.push_back({{"--help-all"}, "", "Displays help, including generic Qt options."});
  for (const QCommandLineOption& o : all()) {
    if (!(o.flags() & QCommandLineOption::HiddenFromHelp)) options.options.push_back(toMan(o));
  }
  page.sections.push_back(options);
  for (man::Section& s : man::commonSections("kjosim-cli")) page.sections.push_back(std::move(s));
  return man::render(page);
}

bool wantsTextOnly(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a(argv[i]);
    if (a == "--") return false;  // what follows is positional
    if (a == "-h" || a == "-?" || a == "--help" || a == "--help-all" || a == "-v" ||
        a == "--version" || a == "--help-man")
      return true;
  }
  return false;
}

}  // namespace kjosim::app
