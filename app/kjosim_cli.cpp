// kjosim-cli: the headless runner over kjosim_engine.
//
//   kjosim-cli run [options]        simulate, metrics JSON on stdout, optional CSV
//   kjosim-cli validate FILE...     check profiles, trajectories, sessions, protocols, studies, CSV
//   kjosim-cli profiles             list bundled and user profiles
//   kjosim-cli schema               every file field with unit and rule (Markdown)
//   kjosim-cli paper --out DIR      the paper's claims checked, data + figures of Figs. 3-9
//   kjosim-cli study FILE --out DIR a population study (docs/studies.md); study-merge DIR...
//   kjosim-cli tune --out FILE      tune the gains for this patient (docs/tuning.md)
//   kjosim-cli identify REC.csv --profile BASE --out FILE   the plant from a device recording
//
// Exit codes: 0 success; 2 bad usage or invalid input (one line per problem on stderr);
// 3 run aborted (NaN or divergence), with the time and the signal that failed; tune: 4 the best
// set found misses the target or a check (written), 130 cancelled (also study and identify).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.h"
#include "cli_man_page.h"
#include "device_option.h"
#include "engine/control/control_law.h"
#include "engine/io/data_location.h"
#include "engine/io/io.h"
#include "engine/io/protocol_io.h"
#include "engine/io/recorder.h"
#include "engine/io/sto_recorder.h"
#include "engine/run/simulator.h"
#include "engine/run/suggestions.h"
#include "engine/study/study_io.h"
#include "identify_command.h"
#include "paper_figures.h"
#include "protocol_table.h"
#include "set_option.h"
#include "study_command.h"
#include "tune_command.h"

namespace {

using namespace kjosim;
namespace fs = std::filesystem;

using cli::kExitAborted;
using cli::kExitInvalid;
using cli::kExitOk;
using cli::reportProblems;

int usageError(const std::string& message) {
  std::cerr << "kjosim-cli: " << printableText(message) << "\nRun 'kjosim-cli --help' for usage.\n";
  return kExitInvalid;
}

template <std::size_t N>
std::optional<std::size_t> indexOf(const std::array<std::string_view, N>& names,
                                   const std::string& token) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == token) return i;
  }
  return std::nullopt;
}

struct RunOptions {
  cli::ScenarioSource source;  // --session, --profile, --trajectory (--column, --clip), --protocol
  std::string controller, switching, regressor, psi0, fractional;
  std::string saturated_adaptation;
  cli::DeviceCliOptions device;  // --device, --device-parts
  std::string start;             // paper | approach (run.start)
  std::optional<double> duration_s, dt_s, approach_s;
  std::optional<long long> substeps;
  std::vector<std::string> sets;
  std::string out_csv, metrics_json;
};

std::optional<Scenario> buildScenario(const RunOptions& o, Problems& problems) {
  if (!o.source.protocol.empty() && o.duration_s) {
    problems.push_back({"", "--duration",
                        "cannot be combined with --protocol (the run lasts the "
                        "protocol's plan)"});
    return std::nullopt;
  }
  auto base = cli::baseScenario(o.source, problems);
  if (!base) return std::nullopt;
  Scenario sc = std::move(*base);
  // The device preset before the other flags: --controller, --switching, --set ... refine it.
  cli::applyDeviceOptions(o.device, sc, problems);
  auto pick = [&](const auto& names, const std::string& token, const char* flag, auto& target) {
    if (token.empty()) return;
    if (auto i = indexOf(names, token)) {
      target = static_cast<std::decay_t<decltype(target)>>(*i);
    } else {
      std::string list;
      for (auto n : names) list += (list.empty() ? "" : "|") + std::string(n);
      problems.push_back(
          {"", std::string("--") + flag, "must be " + list + " (got \"" + token + "\")"});
    }
  };
  cli::applyControllerOption(o.controller, sc, problems);  // a problem, then the other flags
  pick(kSwitchingNames, o.switching, "switching", sc.controller.switching);
  pick(kRegressorNames, o.regressor, "regressor", sc.controller.regressor);
  pick(kInitialEstimateNames, o.psi0, "psi0", sc.controller.psi0);
  pick(kFractionalMethodNames, o.fractional, "fractional", sc.run.fractional);
  pick(kSaturatedAdaptationNames, o.saturated_adaptation, "adaptation-when-saturated",
       sc.controller.adaptation_when_saturated);
  pick(kStartModeNames, o.start, "start", sc.run.start);
  auto setRun = [&](const char* key, const char* flag, double value) {
    const std::string err = setNumberField(sc.run, key, value);
    if (!err.empty()) problems.push_back({"", flag, err});
  };
  if (o.duration_s) setRun("duration_s", "--duration", *o.duration_s);
  if (o.dt_s) setRun("dt_s", "--dt", *o.dt_s);
  if (o.substeps) setRun("substeps", "--substeps", static_cast<double>(*o.substeps));
  if (o.approach_s) setRun("approach_s", "--approach", *o.approach_s);
  for (const std::string& s : o.sets) cli::applySetOption(s, sc, problems);
  if (!problems.empty()) return std::nullopt;
  fitRunToProtocol(sc);  // a protocol: --start and --approach change the run's length
  for (const FieldProblem& p : checkScenario(sc)) problems.push_back({"", "scenario", p.str()});
  if (!problems.empty()) return std::nullopt;
  return sc;
}

int runCommand(const RunOptions& o) {
  Problems problems;
  auto sc = buildScenario(o, problems);
  if (!sc) return reportProblems(problems);
  for (const std::string& path : {o.out_csv, o.metrics_json}) {
    if (path.empty()) continue;
    const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : ".";
    std::error_code ec;
    std::string why;  // refused before the run, not after it (engine/io/io.h: WriteTarget)
    if (!fs::is_directory(dir, ec)) {
      problems.push_back(
          {path, "", "cannot be written: folder " + dir.string() + " does not exist"});
    } else if (inspectWriteTarget(path, &why) == WriteTarget::Refused) {
      problems.push_back({path, "", "cannot be written: " + why});
    }
  }
  if (!problems.empty()) return reportProblems(problems);

  const auto start = std::chrono::steady_clock::now();
  Simulation sim(*sc);
  // --out FILE.sto: OpenSim storage; anything else the CSV recording. Both stream.
  const bool sto = fs::path(o.out_csv).extension() == ".sto";
  std::optional<CsvRecorder> recorder;
  std::optional<StoRecorder> sto_recorder;
  if (!o.out_csv.empty() && sto) {
    sto_recorder.emplace(o.out_csv, sim.plannedSteps(), "kjosim-cli run");
    if (!sto_recorder->ok()) return reportProblems({{"", "", sto_recorder->error()}});
  } else if (!o.out_csv.empty()) {
    recorder.emplace(o.out_csv, sim.regressorSize());
    if (!recorder->ok()) return reportProblems({{"", "", recorder->error()}});
  }
  while (sim.advance()) {
    if (recorder) recorder->write(sim.sample());
    if (sto_recorder) sto_recorder->write(sim.sample());
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (sim.fault()) {
    std::cerr << "kjosim-cli: " << sim.fault()->message() << "\n";
    if (recorder) {
      const std::string kept = recorder->keepAs(".aborted");
      std::cerr << "kjosim-cli: the " << sim.stepsDone() << " rows recorded up to then are in "
                << kept << " (not " << o.out_csv << ")\n";
    }
    if (sto_recorder) std::cerr << "kjosim-cli: nothing written to " << o.out_csv << "\n";
    return kExitAborted;
  }
  if (recorder && !recorder->commit()) return reportProblems({{"", "", recorder->error()}});
  if (sto_recorder && !sto_recorder->commit())
    return reportProblems({{"", "", sto_recorder->error()}});
  const RunMetrics metrics = sim.metrics();
  const std::string json = metricsToJsonWithSuggestions(metrics, *sc, wall_s);
  if (!o.metrics_json.empty()) {
    std::string err;
    if (!writeFileAtomically(o.metrics_json, json + "\n", &err))
      return reportProblems({{"", "", err}});
  }
  for (const std::string& row : cli::blockTable(metrics)) std::cerr << printableText(row) << "\n";
  std::cout << json << "\n";
  return kExitOk;
}

int validateCommand(const std::vector<std::string>& files) {
  const ProfileDirs dirs = defaultProfileDirs();
  bool all_ok = true;
  for (const std::string& file : files) {
    Problems problems;
    std::string summary;
    const std::string ext = fs::path(file).extension().string();
    if (ext == ".csv" || ext == ".CSV") {
      if (auto tr = loadTrajectory(file, problems)) {
        summary = "trajectory CSV, " + std::to_string(tr->samples.size()) + " samples";
        for (const auto& v : checkLimits(*makeTrajectory(*tr), MotionLimits{}, 1e9, 1e-3)) {
          problems.push_back({file, "", v.message + " (default limits)"});
        }
      }
    } else if (ext == ".mot" || ext == ".sto") {
      if (auto tr = loadTrajectory(file, problems)) {
        summary = "OpenSim motion file, " + std::to_string(tr->samples.size()) +
                  " samples of knee_angle_r";
      }
    } else if (auto text = readTextFile(file, problems)) {
      const std::string kind = detectKind(*text);
      if (kind == "profile") {
        if (auto p = parseProfile(*text, file, problems)) summary = "profile \"" + p->name + "\"";
      } else if (kind == "trajectory") {
        if (auto tr = loadTrajectory(file, problems)) {
          summary = "trajectory \"" + tr->name + "\"";
          for (const auto& v : checkLimits(*makeTrajectory(*tr), MotionLimits{}, 1e9, 1e-3)) {
            problems.push_back({file, "", v.message + " (default limits 180 deg/s, 1000 deg/s^2)"});
          }
        }
      } else if (kind == "session") {
        if (auto sc = parseSession(*text, file, dirs, problems)) {
          summary = "session: profile \"" + sc->profile.name + "\", trajectory \"" +
                    sc->trajectory.name + "\"";
        }
      } else if (kind == "protocol") {
        if (auto sc = parseProtocol(*text, file, dirs, problems)) {
          summary = "protocol \"" + sc->protocol->name + "\", " +
                    std::to_string(sc->protocol->blocks.size()) + " blocks, " +
                    clockText(sc->run.duration_s) + " with the approach";
        }
      } else if (kind == "study") {
        if (auto st = parseStudy(*text, file, dirs, problems))
          summary = "study \"" + st->name + "\", " + std::to_string(st->runs()) + " runs";
      } else {
        // Invalid JSON explains itself; otherwise the kind is missing or unknown.
        Problems parse;
        parseProfile(*text, file, parse);
        const std::string kinds =
            "\"profile\", \"trajectory\", \"session\", \"protocol\" or \"study\"";
        if (!parse.empty() && parse.front().where != "kind") {
          problems.push_back(parse.front());
        } else if (kind.empty()) {
          problems.push_back({file, "kind", "is missing (required): must be " + kinds});
        } else {
          problems.push_back({file, "kind", "must be " + kinds + " (got \"" + kind + "\")"});
        }
      }
    }
    if (problems.empty()) {
      std::cout << printableText(file + ": ok (" + summary + ")") << "\n";
    } else {
      all_ok = false;
      reportProblems(problems);
    }
  }
  return all_ok ? kExitOk : kExitInvalid;
}

int profilesCommand() {
  const ProfileDirs dirs = defaultProfileDirs();
  std::printf("%-22s %-8s %7s %6s %8s %6s  %s\n", "NAME", "WHERE", "MASS_kg", "H_m", "km_Nm/A",
              "imax_A", "DESCRIPTION");
  for (const auto& e : listProfiles(dirs)) {
    if (!e.profile) {
      std::printf("%-22s %-8s invalid: %s\n", e.name.c_str(), e.bundled ? "bundled" : "user",
                  e.problem.c_str());
      continue;
    }
    const Profile& p = *e.profile;
    std::printf("%-22s %-8s %7.1f %6.2f %8.2f %6.1f  %s\n", e.name.c_str(),
                e.bundled ? "bundled" : "user", p.patient.body_mass_kg, p.patient.height_m,
                p.drive.km_Nm_per_A, p.drive.i_max_A, p.name.c_str());
  }
  // Where each WHERE came from: the folder and the rule of engine/io/data_location.h that found it.
  const DataLocation data = locateData();
  std::printf("\nbundled: %s (%s)\nuser:    %s (%s)\n",
              dirs.bundled.empty() ? "(none)" : dirs.bundled.c_str(), data.describe().c_str(),
              dirs.user.c_str(),
              std::getenv("KJOSIM_USER_DIR") && *std::getenv("KJOSIM_USER_DIR")
                  ? "from $KJOSIM_USER_DIR"
                  : "your profiles; set $KJOSIM_USER_DIR to use another folder");
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"KJO Sim headless runner: the knee-orthosis FFOASMC simulator without the GUI.",
               "kjosim-cli"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "kjosim-cli " KJOSIM_VERSION);

  RunOptions ro;
  CLI::App* run = app.add_subcommand("run", "Simulate a scenario; metrics JSON on stdout");
  run->add_option("--session", ro.source.session, "Session JSON (profile + trajectory + settings)");
  run->add_option("--profile", ro.source.profile, "Profile NAME (bundled or user) or FILE.json");
  run->add_option("--trajectory", ro.source.trajectory,
                  "Trajectory FILE.json, FILE.csv or OpenSim motion FILE.mot / FILE.sto");
  run->add_option("--column", ro.source.column,
                  "The knee column of a --trajectory FILE.mot/.sto (default knee_angle_r)");
  run->add_flag("--clip", ro.source.clip,
                "Clip a motion file's samples outside 0-120 deg instead of refusing them");
  cli::addProtocolOption(*run, ro.source);
  run->add_option("--controller", ro.controller, controlLawTokens(" | "));
  run->add_option("--duration", ro.duration_s, "Simulated time, s (default 20)");
  run->add_option("--dt", ro.dt_s, "Control period, s (default 0.001)");
  run->add_option("--substeps", ro.substeps, "RK4 substeps per period (default 10)");
  run->add_option("--switching", ro.switching, "pseudo | sign | sat | tanh");
  run->add_option("--regressor", ro.regressor, "paper | extended");
  run->add_option("--psi0", ro.psi0, "zero | nominal");
  run->add_option("--fractional", ro.fractional, "fast | reference");
  run->add_option("--adaptation-when-saturated", ro.saturated_adaptation,
                  "continue (the paper) | freeze (no adaptation on a clipped command)");
  cli::addDeviceOptions(*run, ro.device);
  run->add_option("--start", ro.start,
                  "paper (theta0, the exercise from t = 0; default) | approach (from the "
                  "profile's rest angle, a minimum-jerk approach first)");
  run->add_option("--approach", ro.approach_s,
                  "Approach duration with --start approach, s (default 3; part of --duration)");
  run->add_option("--set", ro.sets, cli::setOptionHelp())->take_all();
  run->add_option("--out", ro.out_csv,
                  "Write every control step to FILE.csv (FILE.sto: OpenSim storage of the knee "
                  "angle, the desired angle and the current)");
  run->add_option("--metrics", ro.metrics_json, "Also write the metrics JSON to FILE.json");

  std::vector<std::string> files;
  CLI::App* validate = app.add_subcommand(
      "validate", "Check profile, trajectory, session, protocol and study files");
  validate->add_option("FILE", files, "Files to check")->required();
  CLI::App* profiles = app.add_subcommand("profiles", "List bundled and user profiles");
  CLI::App* schema = app.add_subcommand("schema", "Print every file field with unit and rule");
  kjosim::cli::PaperOptions paper_options;
  CLI::App* paper = kjosim::cli::addPaperCommand(app, paper_options);
  kjosim::cli::StudyOptions study_options;
  const auto study = kjosim::cli::addStudyCommands(app, study_options);
  kjosim::cli::TuneCliOptions tune_options;
  CLI::App* tune = kjosim::cli::addTuneCommand(app, tune_options);
  kjosim::cli::IdentifyCliOptions identify_options;
  CLI::App* identify = kjosim::cli::addIdentifyCommand(app, identify_options);

  // The manual page, from these very definitions (the build writes kjosim-cli.1 with it).
  if (argc == 2 && std::string(argv[1]) == "--help-man") {
    std::cout << kjosim::cli::manPage(app, KJOSIM_VERSION);
    return kExitOk;
  }
  if (argc > 1 && argv[1][0] != '-') {
    const std::string command = argv[1];
    if (command != "run" && command != "validate" && command != "profiles" && command != "schema" &&
        command != "paper" && command != "study" && command != "study-merge" && command != "tune" &&
        command != "identify") {
      return usageError("unknown command '" + command +
                        "' (commands: run, validate, profiles, schema, paper, study, study-merge, "
                        "tune, identify)");
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::CallForVersion&) {
    std::cout << "kjosim-cli " KJOSIM_VERSION "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      app.exit(e);
      return kExitOk;
    }
    return usageError(e.what());
  }
  try {
    if (*run) return runCommand(ro);
    if (*validate) return validateCommand(files);
    if (*profiles) return profilesCommand();
    if (*paper) return kjosim::cli::paperCommand(paper_options);
    if (*study.study) return kjosim::cli::studyCommand(study_options);
    if (*study.merge) return kjosim::cli::studyMergeCommand(study_options);
    if (*tune) return kjosim::cli::tuneCommand(tune_options);
    if (*identify) return kjosim::cli::identifyCommand(identify_options);
    if (*schema) {
      std::cout << schemaMarkdown();
      return kExitOk;
    }
  } catch (const std::exception& e) {
    std::cerr << "kjosim-cli: " << e.what() << "\n";
    return kExitInvalid;
  }
  return usageError("no command given");
}
