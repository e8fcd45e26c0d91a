// Robust gain tuning (docs/tuning.md): the chosen controller's parameters (Mbar
// included) searched by NLopt's derivative-free optimisers, a global stage (CRS2 with local
// mutation) and then a local one (BOBYQA) from its best point, both in the unit cube of the
// (log-)scaled box. Not a hand-written optimiser.
//
// The cost of a candidate is the RMS tracking error of the nominal scenario after start-up (deg,
// from TuneOptions::rms_after_s). Every candidate is checked in stages, stopping at the first
// stage that fails (fail fast), each stage a small batch of runs on `jobs` threads:
//   1. "nominal": the scenario as given;
//   2. "robust": twice the control period, moving mass (J and tau_g) -/+20 %, friction (B and
//      A) -/+20 % (TuneOptions::mass_percent, friction_percent, dt_factor);
//   3. "variations": `variation_members` members of the study preset `variations`
//      (engine/study/study_presets.h, default "table-uncertainty"), sampled as a study would.
// In every run: no abort; max |error| after start-up <= the profile's limit; peak |current|
// after current_after_s <= the profile's max_current_percent of i_max; chattering (total
// variation of the current per second after start-up) <= the profile's limit; and the run's
// verdict OK. A candidate that fails costs a penalty above every passing one (the later the
// failing stage, the lower). The search stops early once a candidate passes every stage with
// `margin` headroom on each limit, its RMS error is at or below target_rms_deg in every run of
// the stages (the nominal and each checked plant), and it holds over the long session (below):
// accuracy below that is more than the device can use (docs/tuning.md).
//
// Long session: a set that would stop the search is first run over long_session_s (default
// 300 s). If it fails there with a decaying switching function (the paper's pseudo-sign tends
// to sign as chi(t) -> 0, and chatters), sat and then tanh with phi = 0.05 and 0.2 rad/s are
// tried (at most 12 tries per search); the first that holds there and passes every short stage
// (and the target) replaces it, and TuneResult::switching_note says so. A set that still fails
// costs a penalty and the search goes on. When the search ends without such a set, up to 5 of
// the best passing sets are tried the same way and the first that holds is kept (else the best
// one, marked as failing the long session).
//
// Determinism: the same base scenario, options and seed give the same result, bit for bit,
// whatever `jobs` is (a batch's results are kept by run index, never by which worker finished
// first; NLopt's random numbers are seeded with `seed` on the calling thread).
//
// Thread: tuneController() blocks the calling thread, which runs NLopt and calls `progress`
// (never from a worker); the runs of a batch are on worker threads the call starts and joins.
// `cancel` may be set from any thread (or a signal handler): every run checks it every
// kCancelCheckSteps control steps (about a millisecond of computing), and the call returns the
// best set so far with cancelled = true (no further checks). Any number of tunings may run at
// once on different threads.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/run/simulator.h"

namespace kjosim {

/// One tuned parameter: a ControllerParams key ("Mbar", "rho", "k", "gamma", "eta", "mu",
/// "lambda", "beta", ...) and its box. log_scale: searched in log(value) (both bounds > 0).
struct TuneParameter {
  std::string key;
  double low = 0.0, high = 0.0;
  bool log_scale = true;
};

/// The default box of a law: its gains, log-scaled over about three decades around the paper's
/// values (powers and the fractional order linearly in their stable ranges). The PD law tunes
/// Kp and Kd. Never empty.
std::vector<TuneParameter> defaultTuneBox(ControllerType type);

/// What the tuner reports while it searches.
struct TuneProgress {
  long long candidates = 0;  // evaluated so far (of budget)
  long long budget = 0;
  long long runs = 0;         // simulation runs so far
  double best_cost = 0.0;     // the optimiser's best cost (RMS deg for a passing set)
  double best_rms_deg = 0.0;  // nominal RMS error after start-up of the best set
  bool best_passes = false;   // the best set passes every stage
  double elapsed_s = 0.0;     // wall time
  std::string stage;          // "before", "global", "local", "long session", "switching", "done"
};

struct TuneOptions {
  std::vector<TuneParameter> box;  // what is tuned; empty: refused (use defaultTuneBox())
  long long budget = 600;          // candidates (parameter sets), >= 1
  double target_rms_deg = 0.25;    // stop once a passing set is at or below this
  double margin = 0.10;  // headroom on every limit for the early stop (fraction of the limit)
  std::string variations = "table-uncertainty";  // study preset token, or "none"
  long long variation_members = 4;               // members of the preset checked per candidate
  double mass_percent = 20.0;                    // robust stage: moving mass -/+ this
  double friction_percent = 20.0;                // and friction -/+ this
  double dt_factor = 2.0;                        // and the control period times this
  double rms_after_s = -1.0;      // cost from this time on; < 0: the end of start-up (below)
  double current_after_s = 0.5;   // peak current judged from this time on
  double long_session_s = 300.0;  // the kept set's long check; 0: none
  unsigned jobs = 0;              // worker threads; 0 = std::thread::hardware_concurrency()
  std::uint64_t seed = 1;         // NLopt's random numbers and the variation members
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const TuneProgress&)> progress;  // on the calling thread, per candidate
};

/// Problems with the options for this scenario (empty box, budget < 1, low >= high, an unknown
/// key with a did-you-mean, a key the law does not read, bounds outside the field's range, a
/// log-scaled bound <= 0, an unknown preset, a target <= 0). Empty: tuneController() may run.
std::vector<std::string> checkTuneOptions(const Scenario& base, const TuneOptions& options);

/// One checked limit of the kept set. margin = (limit - value) / limit (the headroom, a fraction
/// of the limit; negative when broken).
struct TuneConstraint {
  std::string name;   // "robust: peak current after 0.5 s"
  std::string stage;  // "nominal", "robust", "variations", "long session"
  double value = 0.0, limit = 0.0, margin = 0.0;
  bool ok = false;
  std::string unit;  // "deg", "A", "A/s", "level" (verdict 0 OK, 1 caution, 2 not OK), "runs"
};

/// The figures of one scenario run (the nominal before/after, and every check).
struct TuneRunFigures {
  bool ran = false;
  bool aborted = false;
  double rms_error_deg = 0.0;       // after rms_after_s
  double max_error_deg = 0.0;       // after start-up: the profile's startup_s, or with start =
                                    // approach the end of the approach (as the verdict)
  double peak_current_A = 0.0;      // after current_after_s
  double chattering_A_per_s = 0.0;  // total variation of the current per s after startup_s
  VerdictLevel verdict = VerdictLevel::Ok;
  std::string verdict_summary;
};

/// Which check the candidates failed on, for the words after a search that found no set: each
/// candidate evaluated (a distinct parameter set) counts once for every check that broke in
/// the stage where it failed (a limit broken by one of that stage's runs, or the long session).
struct TuneFailureCount {
  std::string check;  // "aborted runs", "max error after start-up", "peak current",
                      // "chattering after start-up", "verdict" (not OK with every limit
                      // held), "long session"
  std::string stage;  // "nominal", "robust", "variations", "long session"
  long long candidates = 0;
};

struct TuneResult {
  ControllerParams before, after;
  RunMetrics before_metrics, after_metrics;  // the nominal run's full metrics (after_metrics
                                             // is empty, steps = 0, when cancelled)
  TuneRunFigures before_figures, after_figures;
  std::vector<TuneConstraint> constraints;  // of `after`, every stage (no fail fast)
  bool passes = false;                      // every constraint ok
  long long candidates = 0, runs = 0;
  double wall_s = 0.0;
  bool target_met = false;  // passes and RMS <= target
  bool cancelled = false;
  bool invalid = false;        // checkTuneOptions() refused; `message` lists why
  std::string message;         // plain words: what was found, or why it could not be
  std::string switching_note;  // the long-session choice, "" when no long check was made
  std::vector<TuneFailureCount> failures;  // most candidates first (ties: by check, stage name)
  long long evaluated = 0;                 // distinct candidates run (the cache answers repeats)
  // What was asked (for the report).
  std::vector<TuneParameter> box;
  std::string variations;
  std::vector<std::string> variation_fields;  // the preset's fields used for this profile
  std::uint64_t seed = 1;
  double target_rms_deg = 0.25;
  long long budget = 0;
  std::string stopped_because;  // "target", "budget", "cancelled", "converged", "invalid"
};

/// Every template the tuner fills its words from (engine/tune/tune_words.h): the message, the
/// switching note, the constraint names and the words they nest.
const std::vector<std::string_view>& tuneTemplates();

/// Tunes the controller of `base` (its type; the other ControllerParams fields kept). Blocks.
/// Never throws for bad options: returns invalid = true with the problems in `message`.
TuneResult tuneController(const Scenario& base, const TuneOptions& options);

/// The figures of one run of `scenario` as the tuner judges it (cancel checked every 2048
/// steps; a cancelled run has ran = false).
TuneRunFigures tuneRunFigures(const Scenario& scenario, const TuneOptions& options,
                              const std::atomic<bool>* cancel = nullptr);

/// The scenario with the moving mass (J, tau_g) and friction (B, A) scaled by the factors,
/// through the profile's overrides (docs/tuning.md "Plants").
Scenario scaledPlantScenario(const Scenario& base, double mass_factor, double friction_factor);

}  // namespace kjosim
