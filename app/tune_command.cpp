#include "tune_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli_common.h"
#include "engine/control/control_law.h"
#include "engine/io/io.h"
#include "engine/io/protocol_io.h"
#include "engine/tune/tune.h"
#include "engine/tune/tune_io.h"

namespace kjosim::cli {
namespace {

namespace fs = std::filesystem;

int report(const std::vector<std::string>& problems) {
  for (const auto& p : problems) std::cerr << "kjosim-cli tune: " << printableText(p) << "\n";
  return kExitInvalid;
}

/// The box: the law's default, less --fix keys, with --param KEY=LOW:HIGH[:log|:lin] replacing
/// (or adding) a key's bounds.
std::vector<TuneParameter> boxOf(const TuneCliOptions& o, ControllerType type,
                                 std::vector<std::string>& problems) {
  std::vector<TuneParameter> box = defaultTuneBox(type);
  for (const std::string& key : o.fixed) {
    const auto it =
        std::find_if(box.begin(), box.end(), [&](const TuneParameter& p) { return p.key == key; });
    if (it == box.end()) {
      std::string keys;
      for (const auto& p : box) keys += (keys.empty() ? "" : " ") + p.key;
      problems.push_back("--fix " + key + ": not in the box (its keys: " + keys + ")");
      continue;
    }
    box.erase(it);
  }
  for (const std::string& text : o.params) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
      problems.push_back("--param " + text + ": must be KEY=LOW:HIGH (e.g. rho=1:100)");
      continue;
    }
    TuneParameter p;
    p.key = text.substr(0, eq);
    std::string rest = text.substr(eq + 1);
    std::optional<bool> scale;
    for (const char* suffix : {":log", ":lin"}) {
      const std::string s = suffix;
      if (rest.size() > s.size() && rest.compare(rest.size() - s.size(), s.size(), s) == 0) {
        scale = s == ":log";
        rest.resize(rest.size() - s.size());
      }
    }
    const auto colon = rest.find(':');
    const auto low = parseWholeNumber(rest.substr(0, colon));
    const auto high =
        colon == std::string::npos ? std::nullopt : parseWholeNumber(rest.substr(colon + 1));
    if (!low || !high) {
      problems.push_back("--param " + text + ": must be KEY=LOW:HIGH with two numbers");
      continue;
    }
    p.low = *low;
    p.high = *high;
    const auto it = std::find_if(box.begin(), box.end(),
                                 [&](const TuneParameter& b) { return b.key == p.key; });
    p.log_scale = scale ? *scale : (it != box.end() ? it->log_scale : p.low > 0.0);
    if (it != box.end()) {
      *it = p;
    } else {
      box.push_back(p);
    }
  }
  return box;
}

std::optional<Scenario> scenarioOf(const TuneCliOptions& o, Problems& problems) {
  ScenarioSource source;
  source.session = o.session, source.profile = o.profile, source.trajectory = o.trajectory;
  source.protocol = o.protocol;
  auto base = baseScenario(source, problems);
  if (!base) return std::nullopt;
  Scenario sc = std::move(*base);
  // The device first, as `run` does: the tuner then judges every candidate on the device's loop,
  // and the tuned session carries the device settings (it is the base with new gains).
  applyDeviceOptions(o.device, sc, problems);
  if (!problems.empty()) return std::nullopt;
  if (!applyControllerOption(o.controller, sc, problems)) return std::nullopt;
  return sc;
}

std::string formatFigures(const TuneRunFigures& f) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "RMS error %.4g deg, max error %.4g deg, peak current %.4g A, chattering %.4g A/s, "
                "verdict %s",
                f.rms_error_deg, f.max_error_deg, f.peak_current_A, f.chattering_A_per_s,
                std::string(verdictWords(f.verdict)).c_str());
  return buf;
}

}  // namespace

CLI::App* addTuneCommand(CLI::App& app, TuneCliOptions& o) {
  CLI::App* c = app.add_subcommand(
      "tune",
      "Tune the controller's gains for this patient (NLopt, robust checks); writes the tuned "
      "session and FILE.report.json. Exit 0 tuned; 4 target or a check missed (best set written); "
      "2 bad input; 130 cancelled (nothing written)");
  c->add_option("--session", o.session, "Session JSON to tune (default: the reference adult)");
  c->add_option("--profile", o.profile, "Profile NAME (bundled or user) or FILE.json");
  c->add_option("--trajectory", o.trajectory, "Trajectory FILE.json or FILE.csv");
  c->add_option("--protocol", o.protocol,
                "Therapy protocol FILE.json: tune for the whole session, judged by its worst "
                "block (writes the tuned protocol)");
  c->add_option("--controller", o.controller, controlLawTokens(" | "));
  addDeviceOptions(*c, o.device);
  c->add_option("--budget", o.budget, "Candidates at most (default 600)");
  c->add_option("--jobs", o.jobs, "Worker threads (default: every core)");
  c->add_option("--target-deg", o.target_deg,
                "Stop once the RMS error after start-up is at or below this, deg (default 0.25)");
  c->add_option("--seed", o.seed, "Seed of the search and the variations (default 1)");
  c->add_option("--param", o.params,
                "KEY=LOW:HIGH[:log|:lin] bounds of a tuned gain (replaces its default; repeat)")
      ->take_all();
  c->add_option("--fix", o.fixed, "KEY left at the session's value (not tuned; repeat)")
      ->take_all();
  c->add_option("--variations", o.variations,
                "Study preset each candidate is also checked on: table-uncertainty | day-to-day | "
                "identified-uncertainty (an identified profile's intervals) | none (default "
                "table-uncertainty)");
  c->add_option("--long-session", o.long_session_s,
                "Length of the tuned set's long check, s (default 300; 0: none)");
  c->add_option("--out", o.out, "The tuned session FILE.json (report: FILE.report.json)")
      ->required();
  return c;
}

int tuneCommand(const TuneCliOptions& o) {
  Problems problems;
  auto base = scenarioOf(o, problems);
  if (!base) return reportProblems(problems);
  std::vector<std::string> issues;
  TuneOptions options;
  options.box = boxOf(o, base->controller.type, issues);
  if (o.budget) options.budget = *o.budget;
  if (o.target_deg) options.target_rms_deg = *o.target_deg;
  if (o.seed) {
    if (*o.seed < 0) issues.push_back("--seed must be >= 0");
    options.seed = static_cast<std::uint64_t>(*o.seed);
  }
  options.jobs = o.jobs;
  options.variations = o.variations;
  if (o.long_session_s) options.long_session_s = *o.long_session_s;
  const fs::path out(o.out);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  std::error_code ec;
  // Both files are checked before tuning: exit 2 writes neither (the report was once found a
  // folder only after the session had been written).
  const std::string report_path = tuneReportPathFor(o.out);
  if (!fs::is_directory(dir, ec))
    issues.push_back("--out " + o.out + ": folder " + dir.string() + " does not exist");
  else if (std::string why; inspectWriteTarget(o.out, &why) == WriteTarget::Refused)
    issues.push_back("--out " + o.out + ": " + why);  // before the tuning, not after it
  // A device or FIFO (/dev/null) takes the session, but the report is not put beside it: that
  // would create "/dev/null.report.json", a file the user did not name.
  const bool out_is_stream = inspectWriteTarget(o.out) == WriteTarget::Stream;
  if (!out_is_stream && fs::is_directory(report_path, ec))
    issues.push_back("--out " + o.out + ": its report " + report_path +
                     " would go where a folder is (rename the folder or choose another --out)");
  for (const std::string& p : checkTuneOptions(*base, options)) issues.push_back(p);
  if (!issues.empty()) return report(issues);

  ProgressLine line(::isatty(STDERR_FILENO) == 1);
  // "tune: 12/600 candidates, 40 runs, best 0.31 deg (passes), 1.2 s [global]"
  options.progress = [&line](const TuneProgress& p) {
    line.show(false, "tune: %lld/%lld candidates, %lld runs, best %.3g deg (%s), %.1f s [%s]",
              p.candidates, p.budget, p.runs, p.best_rms_deg,
              p.best_passes ? "passes" : "fails a check", p.elapsed_s, p.stage.c_str());
  };
  const TuneResult result = [&] {
    const CancelOnInterrupt interrupt;  // Ctrl-C cancels the tuning only, not what follows
    options.cancel = interrupt.flag();
    return tuneController(*base, options);
  }();
  line.end();
  if (result.invalid) return report(std::vector<std::string>{result.message});
  if (result.cancelled) {
    std::cerr << "kjosim-cli: tuning cancelled after " << result.candidates << " candidates and "
              << result.runs << " runs; nothing written to " << o.out << "\n";
    return kExitCancelled;
  }
  Scenario tuned = *base;
  tuned.controller = result.after;
  std::string err;
  const std::string tuned_json =
      tuned.protocol ? selfContainedProtocolJson(tuned) : sessionToJson(tuned);
  if (!writeFileAtomically(o.out, tuned_json, &err) ||
      (!out_is_stream &&
       !writeFileAtomically(report_path, tuneReportJson(result, *base, out.filename().string()),
                            &err)))
    return report(std::vector<std::string>{err});
  std::cout << result.message << "\n";
  std::cout << "before: " << formatFigures(result.before_figures) << "\n";
  std::cout << "after:  " << formatFigures(result.after_figures) << "\n";
  if (!result.switching_note.empty()) std::cout << result.switching_note << "\n";
  if (out_is_stream)
    std::cout << "wrote " << o.out << "; no report: --out is a device or FIFO, not a file\n";
  else
    std::cout << "wrote " << o.out << " and " << report_path << "\n";
  return result.target_met ? kExitOk : kExitTargetMissed;
}

}  // namespace kjosim::cli
