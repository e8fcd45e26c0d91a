// What to do next about a verdict reason: suggestions computed from the reason and the setup
// (docs/gui.md "Suggestions" has the table of which reason gives which, and why). A suggestion is
// plain words, a short why, and what it does: edits of the scenario by dotted path from its root
// (the names `kjosim-cli run --set` takes) and/or an action that is not a field edit (tuning).
//
// Rules that keep a suggestion honest: it is only offered when it changes the setup (no χ floor
// that is already set, no tanh when the switching is tanh, no range that is already inside), when
// the law reads the field it edits (the law table), and when the scenario it makes still passes
// checkScenario (no slowing below what the fields' ranges and the motion limits allow). For a
// protocol run the edits are of the block the reason happened in.
//
// Pure functions; any thread.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/model/verdict.h"
#include "engine/run/metrics.h"
#include "engine/run/simulator.h"

namespace kjosim {

/// One edit: the field at `path` (from the scenario's root: "controller.chi_min",
/// "trajectory.frequency_Hz", "protocol.blocks[1].speed_first_percent", "run.duration_s") gets
/// `value` as text: a number (formatNumber), a choice's token ("tanh"), true/false, or a table's
/// rows in JSON ("[[0,90],[3.125,20]]").
struct ScenarioEdit {
  std::string path;
  std::string value;
  /// "path=value": what `kjosim-cli run --set` takes.
  std::string str() const { return path + "=" + value; }
};

/// The action of a suggestion that is not a field edit: tuning the gains (the GUI opens the Tune
/// page; the CLI's words name `kjosim-cli tune`).
inline constexpr std::string_view kTuneAction = "tune";

struct Suggestion {
  std::string id;     // stable: "slow_down", "reduce_range", "chi_floor", "smoother_switching",
                      // "tune_gains", "run_longer"
  std::string words;  // "Slow the exercise to 80 %"
  std::string why;    // one sentence
  std::vector<ScenarioEdit> edits;  // in the order they are applied; empty for an action only
  std::string action;               // "" or kTuneAction
  Phrase words_phrase = {};         // `words` with its values apart (words == its english())
  Phrase why_phrase = {};           // `why` so
};

/// The exercise's speed a "slow_down" asks for, % of its speed now.
inline constexpr double kSlowDownPercent = 80.0;
/// The χ floor a "chi_floor" sets, rad/s.
inline constexpr double kChiFloor_rad_s = 0.01;
/// "reduce_range" keeps the reference inside [kRangeFloor_deg, kRangeCeiling_deg]: 20° below the
/// 120° flexion stop and 10° above the 0° extension stop (overshoot within the error limit).
inline constexpr double kRangeFloor_deg = 10.0;
inline constexpr double kRangeCeiling_deg = 100.0;
/// "run_longer": the run judged for at least this long after its start-up, s.
inline constexpr double kJudgedAtLeast_s = 10.0;

/// The suggestions for one reason of a run of `scenario` (the setup as it is now), best first.
/// Every reason kind the judge gives (verdict.h, withEmergencyStop) has at least one for the
/// bundled setups; a kind this code does not know gets none.
std::vector<Suggestion> suggestionsFor(const VerdictReason& reason, const Scenario& scenario);
/// Every template (Phrase id) the suggestions' words and whys are made of, once each.
const std::vector<std::string_view>& suggestionTemplates();

/// Applies the suggestion's edits to `scenario` (its action is the caller's). Returns "" or the
/// problem ("controller.chi_min: must be >= 0 ..."); on a problem, or when the scenario would not
/// pass checkScenario, `scenario` is unchanged. A protocol run's length is not refitted here
/// (fitRunToProtocol, as the CLI and the GUI's model do after any edit).
std::string applySuggestion(Scenario& scenario, const Suggestion& suggestion);

/// The metrics JSON of a run of `scenario` (metricsToJson) with `verdict_suggestions` appended:
/// one object a verdict reason, {what, t_s, where (a protocol run), suggestions: [{id, words, why,
/// edits: ["path=value", ...], action (or null)}]}; a protocol run's blocks get their own after
/// their keys. The keys before it keep their order and text.
std::string metricsToJsonWithSuggestions(const RunMetrics& metrics, const Scenario& scenario,
                                         double wall_time_s);

/// Sets the field at a scenario-root path from text (ScenarioEdit); "" or the problem. The
/// objects: profile., trajectory., controller., run., protocol.blocks[i]. and
/// protocol.blocks[i].exercise. (the field index of each).
std::string setScenarioField(Scenario& scenario, const std::string& path, const std::string& value);
/// The field's value as ScenarioEdit text, or "" for an unknown path.
std::string scenarioFieldText(const Scenario& scenario, const std::string& path);

}  // namespace kjosim
