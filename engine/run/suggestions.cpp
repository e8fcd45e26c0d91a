#include "engine/run/suggestions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "engine/control/control_law.h"
#include "engine/run/simulator_internal.h"

namespace kjosim {

namespace {

using Rows = std::vector<std::vector<double>>;

/// Six significant digits: an edit's text reads as a person would write it ("0.128", not
/// "0.12800000000000003"), and the value applied is the text's.
double tidy(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return std::strtod(buf, nullptr);
}

std::string number(double v) {
  return formatNumber(tidy(v));
}

/// "80", "62.5": up to one decimal.
PhraseArg brief(double v, std::string unit = {}) {
  return numberArg(v, NumberStyle::Brief, 1, std::move(unit));
}

// The templates of the suggestions' words and whys (Phrase ids); suggestionTemplates() lists
// them.
constexpr const char* kBlockNamed = "block %1 (%2)";
constexpr const char* kBlock = "block %1";
constexpr const char* kSlowBlock = "Slow %1 to %2 of its speed";
constexpr const char* kSlowExercise = "Slow the exercise to %1";
constexpr const char* kWhySlow =
    "A slower movement needs less torque to accelerate the leg, so the motor works further "
    "from its limit and the knee follows the reference more closely.";
constexpr const char* kKeepBlockBelow = "Keep %1 below %2";
constexpr const char* kReduceRange = "Reduce the range to %1\xE2\x80\x93%2";
constexpr const char* kWhyRange =
    "The knee reached a mechanical stop: a range that ends well inside the stops (0\xC2\xB0 "
    "and 120\xC2\xB0) leaves room for the overshoot of a fast reversal.";
constexpr const char* kChiFloorWords = "Keep a minimum boundary layer: \xCF\x87 floor %1";
constexpr const char* kWhyChiFloor =
    "The pseudo-sign's boundary layer \xCF\x87(t) shrinks as the run goes on until the current "
    "switches like a sign: a floor keeps it smooth in long sessions (the patient feels the "
    "switching as a buzz).";
constexpr const char* kTanhWords = "Use a smoother switching function (tanh)";
constexpr const char* kWhyTanh =
    "tanh(s/\xCF\x86) changes the current gradually near the sliding surface instead of "
    "flipping it, which removes most of the chattering at a small cost in accuracy.";
constexpr const char* kTuneWords = "Tune the gains for this patient";
constexpr const char* kWhyTune =
    "The gains were not chosen for this patient's leg: the tuner searches gains "
    "that pass the verdict (the Tune page, or kjosim-cli tune).";
constexpr const char* kRunLongerWords = "Run for %1, past the %2 start-up";
constexpr const char* kWhyRunLonger =
    "The verdict judges the tracking only after the start-up: a run that ends inside it "
    "says nothing about the exercise.";

/// A suggestion with its words and why (the English texts from the phrases).
Suggestion suggestion(std::string id, Phrase words, Phrase why,
                      std::vector<ScenarioEdit> edits = {}, std::string action = {}) {
  Suggestion s;
  s.id = std::move(id);
  s.words = words.english();
  s.why = why.english();
  s.words_phrase = std::move(words);
  s.why_phrase = std::move(why);
  s.edits = std::move(edits);
  s.action = std::move(action);
  return s;
}

std::string rowsText(const Rows& rows) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json row = nlohmann::json::array();
    for (double v : r) row.push_back(tidy(v));
    j.push_back(std::move(row));
  }
  return j.dump();
}

std::optional<Rows> parseRows(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_array()) return std::nullopt;
  Rows rows;
  for (const auto& r : j) {
    if (!r.is_array()) return std::nullopt;
    std::vector<double> row;
    for (const auto& v : r) {
      if (!v.is_number()) return std::nullopt;
      row.push_back(v.get<double>());
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

template <class T>
std::string setIn(T& object, const std::string& path, const std::string& value) {
  const FieldIndex<T>& index = FieldIndex<T>::get();
  const FieldEntry* e = index.find(path);
  if (!e) return "unknown field";
  if (e->kind != FieldKind::Table) return index.setText(object, *e, value);
  const auto rows = parseRows(value);
  if (!rows) return "must be rows of numbers in JSON, [[t, angle], ...] (got \"" + value + "\")";
  return index.setTableRows(object, *e, *rows);
}

template <class T>
std::string textIn(const T& object, const std::string& path) {
  const FieldIndex<T>& index = FieldIndex<T>::get();
  const FieldEntry* e = index.find(path);
  if (!e) return "";
  if (e->kind != FieldKind::Table) return index.text(object, *e);
  return rowsText(index.tableRows(object, *e).value_or(Rows{}));
}

bool startsWith(const std::string& s, std::string_view prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

/// Calls f(object, path below it) for the object a scenario-root path names; "" and no call
/// when it names none (`problem` then says why).
template <class S, class F>
void resolve(S& sc, const std::string& path, std::string& problem, F&& f) {
  static constexpr std::string_view kBlocks = "protocol.blocks[";
  if (startsWith(path, "profile.")) return f(sc.profile, path.substr(8));
  if (startsWith(path, "trajectory.")) return f(sc.trajectory, path.substr(11));
  if (startsWith(path, "controller.")) return f(sc.controller, path.substr(11));
  if (startsWith(path, "run.")) return f(sc.run, path.substr(4));
  if (startsWith(path, kBlocks)) {
    const std::size_t close = path.find("].", kBlocks.size());
    if (close == std::string::npos) {
      problem = "unknown field";
      return;
    }
    const std::string digits = path.substr(kBlocks.size(), close - kBlocks.size());
    const bool whole =
        !digits.empty() && digits.size() < 4 &&
        std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
    const std::size_t b = whole ? std::stoul(digits) : 0;
    if (!sc.protocol || !whole || b >= sc.protocol->blocks.size()) {
      problem = "no such protocol block";
      return;
    }
    auto& block = sc.protocol->blocks[b];
    const std::string rest = path.substr(close + 2);
    if (startsWith(rest, "exercise.")) return f(block.exercise, rest.substr(9));
    return f(block, rest);
  }
  problem = "unknown field";
}

// --- the exercise: its range and its speed ---------------------------------------------------

struct Range {
  double lo_deg, hi_deg;
};

/// The angles an exercise spans, from its spec; none for a recording (csv, motion) without
/// samples.
std::optional<Range> rangeOf(const TrajectorySpec& t) {
  switch (t.type) {
    case TrajectoryType::Sinusoid: {
      const double a = std::fabs(t.amplitude_deg);
      return Range{t.offset_deg - a, t.offset_deg + a};
    }
    case TrajectoryType::RampHold:
      return Range{std::min(t.start_deg, t.target_deg), std::max(t.start_deg, t.target_deg)};
    case TrajectoryType::Waypoints: {
      if (t.waypoints.empty()) return std::nullopt;
      Range r{1e9, -1e9};
      for (const auto& w : t.waypoints) {
        if (w.size() < 2) return std::nullopt;
        r = {std::min(r.lo_deg, w[1]), std::max(r.hi_deg, w[1])};
      }
      return r;
    }
    case TrajectoryType::Csv:
    case TrajectoryType::Motion:
      return std::nullopt;  // a recording's angles are the patient's: not reshaped here
  }
  return std::nullopt;
}

/// The edits that slow an exercise spec to `percent` of its speed (prefix: where it sits), or
/// none for a recording (its timing is the recorded one).
std::vector<ScenarioEdit> slowEdits(const TrajectorySpec& t, const std::string& prefix,
                                    double percent) {
  const double f = percent / 100.0;
  switch (t.type) {
    case TrajectoryType::Sinusoid:
      return {{prefix + "frequency_Hz", number(t.frequency_Hz * f)}};
    case TrajectoryType::RampHold:
      return {{prefix + "ramp_s", number(t.ramp_s / f)}};
    case TrajectoryType::Waypoints: {
      Rows rows = t.waypoints;
      for (auto& r : rows) {
        if (!r.empty()) r[0] = tidy(r[0] / f);
      }
      return {{prefix + "waypoints", rowsText(rows)}};
    }
    case TrajectoryType::Csv:
    case TrajectoryType::Motion:
      return {};
  }
  return {};
}

/// The edits that keep an exercise spec inside [floor, ceiling]; none when it is inside already.
std::vector<ScenarioEdit> rangeEdits(const TrajectorySpec& t, const std::string& prefix,
                                     Range& to) {
  const auto r = rangeOf(t);
  if (!r || (r->lo_deg >= kRangeFloor_deg && r->hi_deg <= kRangeCeiling_deg)) return {};
  to = {std::max(r->lo_deg, kRangeFloor_deg), std::min(r->hi_deg, kRangeCeiling_deg)};
  if (!(to.hi_deg > to.lo_deg)) return {};
  auto clamp = [](double a) { return std::clamp(a, kRangeFloor_deg, kRangeCeiling_deg); };
  std::vector<ScenarioEdit> out;
  switch (t.type) {
    case TrajectoryType::Sinusoid:
      out.push_back({prefix + "offset_deg", number(0.5 * (to.lo_deg + to.hi_deg))});
      out.push_back({prefix + "amplitude_deg", number(0.5 * (to.hi_deg - to.lo_deg))});
      break;
    case TrajectoryType::RampHold:
      if (clamp(t.start_deg) != t.start_deg)
        out.push_back({prefix + "start_deg", number(clamp(t.start_deg))});
      if (clamp(t.target_deg) != t.target_deg)
        out.push_back({prefix + "target_deg", number(clamp(t.target_deg))});
      break;
    case TrajectoryType::Waypoints: {
      Rows rows = t.waypoints;
      for (auto& w : rows) w[1] = clamp(w[1]);
      out.push_back({prefix + "waypoints", rowsText(rows)});
      break;
    }
    case TrajectoryType::Csv:
    case TrajectoryType::Motion:
      break;
  }
  return out;
}

// --- the suggestions ---------------------------------------------------------------------------

/// The block a protocol run's reason happened in (the approach counts as the first block, the
/// time after the end as the last), or -1 without a protocol.
int blockOf(const VerdictReason& reason, const Scenario& sc) {
  if (!sc.protocol || sc.protocol->blocks.empty()) return -1;
  const auto plan = protocolPlanOf(sc);
  if (!plan) return 0;
  const double t = reason.t_s - exerciseStart_s(sc.run);
  if (t <= 0.0) return 0;
  const ProtocolPlace place = plan->locate(t);
  if (place.block >= 0) return place.block;
  return static_cast<int>(sc.protocol->blocks.size()) - 1;
}

PhraseArg blockName(const Scenario& sc, int b) {
  const ProtocolBlock& block = sc.protocol->blocks[static_cast<std::size_t>(b)];
  const std::string name = block.name.empty() ? block.exercise.name : block.name;
  const PhraseArg number = numberArg(b + 1.0, NumberStyle::Fixed, 0);
  if (name.empty()) return phraseArg({kBlock, {number}});
  return phraseArg({kBlockNamed, {number, textArg(name)}});
}

std::string blockPrefix(int b) {
  return "protocol.blocks[" + std::to_string(b) + "].";
}

std::optional<Suggestion> slowDown(const Scenario& sc, int block) {
  std::vector<ScenarioEdit> edits;
  Phrase words;
  if (block >= 0) {
    const ProtocolBlock& b = sc.protocol->blocks[static_cast<std::size_t>(block)];
    const double f = kSlowDownPercent / 100.0;
    edits = {{blockPrefix(block) + "speed_first_percent", number(b.speed_first_percent * f)},
             {blockPrefix(block) + "speed_last_percent", number(b.speed_last_percent * f)}};
    words = {kSlowBlock, {blockName(sc, block), brief(kSlowDownPercent, "%")}};
  } else {
    edits = slowEdits(sc.trajectory, "trajectory.", kSlowDownPercent);
    if (edits.empty()) return std::nullopt;
    words = {kSlowExercise, {brief(kSlowDownPercent, "%")}};
  }
  return suggestion("slow_down", std::move(words), {kWhySlow, {}}, std::move(edits));
}

std::optional<Suggestion> reduceRange(const Scenario& sc, int block) {
  std::vector<ScenarioEdit> edits;
  Phrase words;
  Range to{};
  if (block >= 0) {
    const ProtocolBlock& b = sc.protocol->blocks[static_cast<std::size_t>(block)];
    const auto r = rangeOf(b.exercise);
    if (!r) return std::nullopt;
    const double top_deg =
        std::min(r->hi_deg + static_cast<double>(b.sets - 1) * b.range_step_deg, b.range_max_deg);
    if (top_deg <= kRangeCeiling_deg) return std::nullopt;
    edits = {{blockPrefix(block) + "range_max_deg", number(kRangeCeiling_deg)}};
    words = {kKeepBlockBelow, {blockName(sc, block), brief(kRangeCeiling_deg, "\xC2\xB0")}};
  } else {
    edits = rangeEdits(sc.trajectory, "trajectory.", to);
    if (edits.empty()) return std::nullopt;
    words = {kReduceRange, {brief(to.lo_deg), brief(to.hi_deg, "\xC2\xB0")}};
  }
  return suggestion("reduce_range", std::move(words), {kWhyRange, {}}, std::move(edits));
}

std::optional<Suggestion> chiFloor(const Scenario& sc) {
  const ControllerParams& c = sc.controller;
  if (!controlLaw(c.type).uses("chi_min") || c.switching != SwitchingFunction::PseudoSign ||
      c.chi_min > 0.0)
    return std::nullopt;
  return suggestion(
      "chi_floor",
      {kChiFloorWords, {numberArg(kChiFloor_rad_s, NumberStyle::Shortest, 0, "rad/s")}},
      {kWhyChiFloor, {}}, {{"controller.chi_min", number(kChiFloor_rad_s)}});
}

std::optional<Suggestion> smootherSwitching(const Scenario& sc) {
  const ControllerParams& c = sc.controller;
  if (!controlLaw(c.type).uses("switching") || c.switching == SwitchingFunction::Tanh)
    return std::nullopt;
  return suggestion("smoother_switching", {kTanhWords, {}}, {kWhyTanh, {}},
                    {{"controller.switching", "tanh"}});
}

Suggestion tuneGains() {
  return suggestion("tune_gains", {kTuneWords, {}}, {kWhyTune, {}}, {}, std::string(kTuneAction));
}

std::optional<Suggestion> runLonger(const Scenario& sc) {
  if (sc.protocol) return std::nullopt;  // a protocol run lasts its plan
  const double judged_from_s = startupLimits(sc).startup_s;
  const double length_s = std::ceil(judged_from_s + kJudgedAtLeast_s);
  std::vector<ScenarioEdit> edits;
  if (sc.run.continuous) edits.push_back({"run.continuous", "false"});
  if (sc.run.continuous || sc.run.duration_s < length_s)
    edits.push_back({"run.duration_s", number(length_s)});
  if (edits.empty()) return std::nullopt;
  return suggestion("run_longer",
                    {kRunLongerWords, {brief(length_s, "s"), brief(judged_from_s, "s")}},
                    {kWhyRunLonger, {}}, std::move(edits));
}

/// Whether the suggestion changes the scenario and leaves it valid.
bool applies(const Scenario& sc, const Suggestion& s) {
  if (s.edits.empty()) return !s.action.empty();
  Scenario copy = sc;
  if (!applySuggestion(copy, s).empty()) return false;
  for (const ScenarioEdit& e : s.edits) {
    if (scenarioFieldText(copy, e.path) != scenarioFieldText(sc, e.path)) return true;
  }
  return false;
}

}  // namespace

const std::vector<std::string_view>& suggestionTemplates() {
  static const std::vector<std::string_view> all = {
      kBlockNamed,  kBlock,    kSlowBlock,      kSlowExercise, kWhySlow,   kKeepBlockBelow,
      kReduceRange, kWhyRange, kChiFloorWords,  kWhyChiFloor,  kTanhWords, kWhyTanh,
      kTuneWords,   kWhyTune,  kRunLongerWords, kWhyRunLonger};
  return all;
}

namespace {
nlohmann::ordered_json suggestionsJson(const Verdict& verdict, const Scenario& sc) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const VerdictReason& r : verdict.reasons) {
    nlohmann::ordered_json reason;
    reason["what"] = r.what;
    reason["t_s"] = r.t_s;
    if (!r.where.empty()) reason["where"] = r.where;
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const Suggestion& s : suggestionsFor(r, sc)) {
      nlohmann::ordered_json j;
      j["id"] = s.id;
      j["words"] = s.words;
      j["why"] = s.why;
      nlohmann::ordered_json edits = nlohmann::ordered_json::array();
      for (const ScenarioEdit& e : s.edits) edits.push_back(e.str());
      j["edits"] = std::move(edits);
      j["action"] =
          s.action.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s.action);
      list.push_back(std::move(j));
    }
    reason["suggestions"] = std::move(list);
    out.push_back(std::move(reason));
  }
  return out;
}
}  // namespace

std::string metricsToJsonWithSuggestions(const RunMetrics& m, const Scenario& sc,
                                         double wall_time_s) {
  // The metrics' own text read back: nlohmann writes every number so that it reads back to the
  // same double, so the keys before the new ones keep their bytes.
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(metricsToJson(m, wall_time_s));
  j["verdict_suggestions"] = suggestionsJson(m.verdict, sc);
  if (j.contains("blocks")) {
    for (std::size_t b = 0; b < m.blocks.size() && b < j["blocks"].size(); ++b)
      j["blocks"][b]["verdict_suggestions"] =
          suggestionsJson(m.blocks[b].whole.metrics.verdict, sc);
  }
  return j.dump();
}

std::string setScenarioField(Scenario& sc, const std::string& path, const std::string& value) {
  std::string problem;
  resolve(sc, path, problem,
          [&](auto& object, const std::string& rest) { problem = setIn(object, rest, value); });
  return problem;
}

std::string scenarioFieldText(const Scenario& sc, const std::string& path) {
  std::string text, problem;
  resolve(sc, path, problem,
          [&](const auto& object, const std::string& rest) { text = textIn(object, rest); });
  return text;
}

std::string applySuggestion(Scenario& sc, const Suggestion& s) {
  Scenario next = sc;
  for (const ScenarioEdit& e : s.edits) {
    if (std::string why = setScenarioField(next, e.path, e.value); !why.empty())
      return e.path + ": " + why;
  }
  Scenario fitted = next;
  fitRunToProtocol(fitted);  // what a run of it runs (a protocol's length follows its speed)
  if (const FieldProblems problems = checkScenario(fitted); !problems.empty())
    return problems.front().str();
  sc = std::move(next);
  return "";
}

std::vector<Suggestion> suggestionsFor(const VerdictReason& reason, const Scenario& sc) {
  const int block = blockOf(reason, sc);
  std::vector<std::optional<Suggestion>> candidates;
  const std::string& w = reason.what;
  if (w == "chattering" || w == "chattering_burst") {
    candidates = {chiFloor(sc), smootherSwitching(sc), tuneGains()};
  } else if (w == "stop_contact") {
    candidates = {reduceRange(sc, block), slowDown(sc, block), tuneGains()};
  } else if (w == "error" || w == "current" || w == "current_limit" || w == "abort" ||
             w == "emergency_stop") {
    candidates = {slowDown(sc, block), tuneGains()};
  } else if (w == "short_run") {
    candidates = {runLonger(sc)};
  }
  std::vector<Suggestion> out;
  for (auto& c : candidates) {
    if (c && applies(sc, *c)) out.push_back(std::move(*c));
  }
  return out;
}

}  // namespace kjosim
