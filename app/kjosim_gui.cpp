// kjosim: the desktop GUI. Opens on the default scenario (reference-adult, paper sinusoid,
// FFOASMC) unless told otherwise:
//
//   kjosim [--profile P] [--trajectory T] [--session S] [--autostart] [--quit-after SECONDS]
//          [--quit-at-end]
//          [--speed 0.1|0.5|1|2|10|max] [--continuous] [--duration SECONDS]
//          [--tab patient|exercise|controller|compare|rehearse]
//          [--compare CONTROLLER[:SWITCHING],...]
//   kjosim --session S --report OUT.pdf [--compare ...] [--study DIR] [--tune-report FILE]
//          (headless: app/report_command.h)
//   both with [--language en|de|pseudo]: over the View > Language setting and the system locale
//          (ui/widgets/language.h)
//
// --quit-after prints one JSON line on stdout before quitting (simulated time, redraw rate and
// the run's metrics) so demos and scripted checks can drive the real application; with
// --quit-at-end it does so as soon as the run (and its --compare runs) ended.
// Options are for this run: --speed and --tab are not kept as the next start's speed and tab, and a
// run that quits by itself (--quit-after, --quit-at-end, --report) writes no settings at all.
// Exit codes: 0 ok; 2 bad arguments or an input that cannot be loaded (reason on stderr);
// 1 the --report PDF could not be written.
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string_view>
#include <vector>

#include "cli_common.h"
#include "engine/control/control_law.h"
#include "engine/run/metrics.h"
#include "engine/run/suggestions.h"
#include "gui_options.h"
#include "report_command.h"
#include "ui/run/compare.h"
#include "ui/setup/profile_store.h"
#include "ui/widgets/language.h"
#include "ui/window/main_window.h"
#include "ui/window/window_chrome.h"

namespace {

using namespace kjosim;

using cli::kExitInvalid;

template <std::size_t N>
int indexOf(const std::array<std::string_view, N>& names, const QString& token) {
  for (std::size_t i = 0; i < N; ++i) {
    if (token.toStdString() == names[i]) return static_cast<int>(i);
  }
  return -1;
}

int fail(const QString& message) {
  std::cerr << "kjosim: " << kjosim::printableText(message.toStdString()) << "\n";
  return kExitInvalid;
}

/// QGuiApplication's constructor takes "-session ID" / "--session ID" out of argv for X11
/// session management (restoring a desktop session), so our --session never reached the
/// parser and the default scenario ran. Our session argument is therefore taken out of argv
/// before the QApplication exists; it returns the file ("" if none), `present` tells whether
/// the option was given at all (an empty value is then an error).
QString takeSessionArgument(int& argc, char** argv, bool* present) {
  QString file;
  *present = false;
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (arg == "--") {  // everything after it is positional: kept as is
      while (i < argc) argv[out++] = argv[i++];
      break;
    }
    if (arg == "--session" || arg == "-session" || arg == "-s") {
      *present = true;
      if (i + 1 < argc) file = QString::fromLocal8Bit(argv[++i]);
      continue;
    }
    bool taken = false;
    for (const std::string_view prefix : {"--session=", "-session=", "-s="}) {
      if (arg.substr(0, prefix.size()) == prefix) {
        *present = true;
        file = QString::fromLocal8Bit(argv[i] + prefix.size());
        taken = true;
        break;
      }
    }
    if (!taken) argv[out++] = argv[i];
  }
  argc = out;
  argv[argc] = nullptr;  // argv[argc] is NULL by the C standard; keep it so
  return file;
}

void setApplicationNames() {
  // These names make QStandardPaths::AppDataLocation = ~/.local/share/KJOSim/kjosim, the folder
  // above the user profiles that the engine's defaultProfileDirs() computes for GUI and CLI.
  QCoreApplication::setOrganizationName(kjosim::kOrganisationName);
  QCoreApplication::setApplicationName(kjosim::kApplicationName);
  QCoreApplication::setApplicationVersion(KJOSIM_VERSION);
}

}  // namespace

int main(int argc, char** argv) {
  bool session_given = false;
  const QString session_file = takeSessionArgument(argc, argv, &session_given);
  kjosim::app::GuiOptions opts;  // the one definition of the options: --help and kjosim(1)
  QCommandLineParser parser;
  opts.addTo(parser);
  if (kjosim::app::wantsTextOnly(argc, argv)) {
    // --help, --version and --help-man must work on a machine without a display (a package
    // build, an ssh session): QApplication would abort there for want of a platform plugin, so
    // these are parsed with a QCoreApplication, which needs none.
    QCoreApplication core(argc, argv);
    setApplicationNames();
    parser.process(core);  // prints --help / --version and exits (or an error, exit 1)
    if (parser.isSet(opts.help_man)) {
      std::cout << opts.manPage(KJOSIM_VERSION);
      return 0;
    }
  }  // a "-v" that was an option's value: on to the window
  // A report shows no window: no display needed (batch use), unless -platform says otherwise.
  if (kjosim::app::wantsReport(argc, argv) && !kjosim::app::choosesPlatform(argc, argv)) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication app(argc, argv);
  setApplicationNames();
  QApplication::setApplicationDisplayName("KJO Sim");
  parser.process(app);
  const QCommandLineOption &profile = opts.profile, &trajectory = opts.trajectory,
                           &autostart = opts.autostart, &quit_after = opts.quit_after,
                           &quit_at_end = opts.quit_at_end, &speed = opts.speed,
                           &continuous = opts.continuous, &duration = opts.duration,
                           &tab = opts.tab, &compare = opts.compare;
  // The language first: the report and every widget take their words when they are made.
  const QString language = kjosim::ui::chooseLanguage(
      parser.value(opts.language),
      kjosim::ui::openSettings()->value(kjosim::ui::kLanguageSettingKey).toString());
  if (!kjosim::ui::installLanguage(language)) {
    return fail("--language must be one of " + kjosim::ui::languageCodes() + " (got \"" + language +
                "\")");
  }

  if (parser.isSet(opts.report)) {
    // The report describes the session file as it is (its fingerprint is of its bytes): options
    // that would change the scenario are refused rather than silently left out of the record.
    for (const QCommandLineOption* o : {&profile, &trajectory, &duration, &continuous}) {
      if (parser.isSet(*o)) {
        return fail("--report reports the session file as it is: --" + o->names().front() +
                    " cannot be combined with it (edit the session instead)");
      }
    }
    if (!session_given || session_file.isEmpty()) return fail("--report needs --session FILE.json");
    for (const QCommandLineOption* o : {&opts.study, &opts.tune_report}) {
      if (parser.isSet(*o) && parser.value(*o).isEmpty())
        return fail("--" + o->names().front() + " needs a " + o->valueName());
    }
    return kjosim::app::runReportCommand({session_file, parser.value(opts.report),
                                          parser.value(compare), parser.value(opts.study),
                                          parser.value(opts.tune_report)});
  }
  for (const QCommandLineOption* o : {&opts.study, &opts.tune_report}) {
    if (parser.isSet(*o))
      return fail("--" + o->names().front() + " adds a section to a report: give --report OUT.pdf");
  }

  kjosim::ui::installStyle();
  kjosim::ui::MainWindow::Options options;
  // A run that quits by itself is a script's: it leaves the settings as it found them (the
  // window state, the recent files), so a demo or a test does not change the user's next start.
  options.save_settings = !parser.isSet(quit_at_end) && !parser.isSet(quit_after);
  options.dirs = kjosim::ui::profileDirs();
  options.recordings_dir =
      QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + "/recordings";
  kjosim::ui::MainWindow window(options);

  QString error;
  if (session_given) {
    if (session_file.isEmpty()) return fail("--session needs a FILE.json");
    if (!window.loadSessionFile(session_file, &error)) return fail(error);
  }
  if (parser.isSet(profile) && !window.selectProfile(parser.value(profile), &error))
    return fail(error);
  if (parser.isSet(trajectory) && !window.loadTrajectoryFile(parser.value(trajectory), &error))
    return fail(error);
  if (parser.isSet(continuous)) window.setContinuous(true);
  if (parser.isSet(duration)) {
    bool ok = false;
    const double d = parser.value(duration).toDouble(&ok);
    if (!ok || !(d > 0.0)) return fail("--duration must be a positive number of seconds");
    window.setDuration_s(d);
  }
  if (parser.isSet(speed)) {
    const QString v = parser.value(speed);
    bool ok = false;
    const double factor = v == "max" ? 0.0 : v.chopped(v.endsWith('x') ? 1 : 0).toDouble(&ok);
    if (v != "max" && (!ok || !(factor == 0.1 || factor == 0.5 || factor == 1.0 || factor == 2.0 ||
                                factor == 10.0))) {
      return fail("--speed must be 0.1, 0.5, 1, 2, 10 or max");
    }
    window.setSpeedFactor(factor);
  }
  if (parser.isSet(tab) && !window.showTab(parser.value(tab))) {
    return fail("--tab must be patient, exercise, controller, compare or rehearse");
  }
  int comparisons_wanted = 0;
  if (parser.isSet(compare)) {
    // A comma-separated list, run one after the other once the main run has ended.
    auto queue = std::make_shared<std::vector<std::pair<ControllerType, SwitchingFunction>>>();
    for (const QString& item : parser.value(compare).split(',', Qt::SkipEmptyParts)) {
      const QStringList parts = item.split(':');
      const ControlLawInfo* law = findControlLaw(parts.value(0).toStdString());
      const int sw = parts.size() > 1 ? indexOf(kSwitchingNames, parts.value(1)) : 0;
      if (!law || sw < 0 || parts.size() > 2) {
        return fail(QString::fromStdString("--compare must be a list of " + controlLawTokens("|") +
                                           "[:pseudo|sign|sat|tanh]"));
      }
      queue->emplace_back(law->type, static_cast<SwitchingFunction>(sw));
    }
    comparisons_wanted = static_cast<int>(queue->size());
    auto next = [&window, queue] {
      if (queue->empty()) return;
      const auto [type, sw] = queue->front();
      queue->erase(queue->begin());
      window.requestComparison(type, sw);
    };
    QObject::connect(&window, &kjosim::ui::MainWindow::runEnded, &window, next);
    QObject::connect(&window, &kjosim::ui::MainWindow::comparisonFinished, &window, next);
  }
  double quit_s = 0.0;
  if (parser.isSet(quit_after)) {
    bool ok = false;
    quit_s = parser.value(quit_after).toDouble(&ok);
    if (!ok || !(quit_s > 0.0)) return fail("--quit-after must be a positive number of seconds");
  }

  window.markSetupUnmodified();  // what the command line set up is the starting point
  if (window.firstStart()) {
    window.showMaximized();  // a window manager maximises; without one the geometry already fits
  } else {
    window.show();
  }
  if (parser.isSet(autostart)) {
    QTimer::singleShot(0, &window, [&window] {
      window.startRun();
      if (!window.scenarioProblems().isEmpty()) {
        std::cerr << "kjosim: cannot start: "
                  << kjosim::printableText(window.scenarioProblems().front().toStdString()) << "\n";
      }
    });
  }
  // The summary is printed once, by whichever comes first: the deadline or the end.
  auto quit_now = [&window, done = std::make_shared<bool>(false)] {
    if (*done) return;
    *done = true;
    window.processFrame();
    const double frames_s = window.framesElapsed_s();
    std::printf(
        "{\"t_s\":%.6f,\"state\":\"%s\",\"frames\":%lld,\"redraw_Hz\":%.2f,\"redraw_last5s_Hz\":%"
        ".2f,"
        "\"comparisons\":%d,\"metrics\":%s}\n",
        window.bridge().simTime_s(),
        QVariant::fromValue(window.bridge().state()).toString().toUtf8().constData(),
        window.framesDrawn(), frames_s > 0 ? window.framesDrawn() / frames_s : 0.0,
        window.recentRedrawRate_Hz(), window.overlayCount(),
        // The CLI's metrics JSON, verdict_suggestions included (for the setup shown).
        metricsToJsonWithSuggestions(window.bridge().metrics(), window.scenario(), 0.0).c_str());
    std::fflush(stdout);
    window.setConfirmClose(false);  // a scripted quit: nobody to answer
    window.close();
  };
  if (quit_s > 0.0) {
    QTimer::singleShot(static_cast<int>(quit_s * 1000.0), &window, quit_now);
  }
  if (parser.isSet(quit_at_end)) {
    auto finished = std::make_shared<int>(0);
    QObject::connect(&window, &kjosim::ui::MainWindow::runEnded, &window,
                     [quit_now, comparisons_wanted] {
                       if (comparisons_wanted == 0) QTimer::singleShot(0, quit_now);
                     });
    QObject::connect(&window, &kjosim::ui::MainWindow::comparisonFinished, &window,
                     [quit_now, comparisons_wanted, finished] {
                       if (++*finished >= comparisons_wanted) QTimer::singleShot(0, quit_now);
                     });
  }
  return app.exec();
}
