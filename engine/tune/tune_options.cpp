// The tuner's options (tune.h): the default box of a law and the checks of the options
// and the box before a search starts.
#include <algorithm>
#include <cmath>

#include "engine/control/control_law.h"
#include "engine/io/io_internal.h"
#include "engine/study/study.h"
#include "engine/study/study_presets.h"
#include "engine/tune/tune.h"

namespace kjosim {

namespace {

std::string keyList(const std::vector<std::string_view>& keys) {
  std::string s;
  for (auto k : keys) s += (s.empty() ? "" : " ") + std::string(k);
  return s;
}

}  // namespace

std::vector<TuneParameter> defaultTuneBox(ControllerType type) {
  // The law's row holds its box (engine/control/control_laws.cpp).
  std::vector<TuneParameter> box;
  for (const GainBounds& b : controlLaw(type).tune_box)
    box.push_back({std::string(b.key), b.low, b.high, b.log_scale});
  return box;
}

std::vector<std::string> checkTuneOptions(const Scenario& base, const TuneOptions& o) {
  std::vector<std::string> out;
  const ControlLawInfo& law = controlLaw(base.controller.type);
  if (o.box.empty()) out.push_back("nothing to tune: the box of parameters is empty");
  if (o.budget < 1)
    out.push_back("the budget must be at least 1 candidate (got " + std::to_string(o.budget) + ")");
  if (o.budget > 1000000)
    out.push_back("the budget must be at most 1000000 candidates (got " + std::to_string(o.budget) +
                  ")");
  if (!(o.target_rms_deg > 0.0) || !std::isfinite(o.target_rms_deg))
    out.push_back("the target RMS error must be > 0 deg (got " + formatNumber(o.target_rms_deg) +
                  ")");
  if (!(o.margin >= 0.0 && o.margin < 1.0))
    out.push_back("the margin must be >= 0 and < 1 (got " + formatNumber(o.margin) + ")");
  if (o.variations != "none" && o.variations != "custom" && !findStudyPreset(o.variations)) {
    std::string tokens;
    for (const auto& p : studyPresets())
      if (p.token != "custom")
        tokens += std::string(tokens.empty() ? "" : ", ") + std::string(p.token);
    out.push_back("unknown variation set \"" + o.variations + "\" (known: " + tokens + ", none)");
  }
  if (const StudyPreset* preset = findStudyPreset(o.variations);
      preset && !presetApplies(*preset, base.profile))
    out.push_back(presetRefusal(*preset, base.profile));
  if (o.variations == "custom")
    out.push_back("the variation set \"custom\" has no fields of its own: name a preset or none");
  if (o.variation_members < 0 || o.variation_members > 100)
    out.push_back("variation members must be 0 to 100 (got " + std::to_string(o.variation_members) +
                  ")");
  if (!(o.mass_percent >= 0 && o.mass_percent < 100) ||
      !(o.friction_percent >= 0 && o.friction_percent < 100))
    out.push_back("the mass and friction percentages must be >= 0 and < 100");
  if (!(o.dt_factor >= 1.0 && o.dt_factor <= 10.0))
    out.push_back("the control-period factor must be >= 1 and <= 10 (got " +
                  formatNumber(o.dt_factor) + ")");
  if (!(o.long_session_s >= 0.0 && o.long_session_s <= 3600.0))
    out.push_back("the long session must be 0 to 3600 s (got " + formatNumber(o.long_session_s) +
                  ")");
  std::vector<std::string> keys_seen;
  for (const TuneParameter& p : o.box) {
    const std::string where = "parameter \"" + p.key + "\": ";
    const ControllerFieldRef ref = findControllerField(p.key);
    if (!ref.found || ref.choice) {
      std::string near;
      std::size_t best = 3;
      for (const std::string& g : controllerGainNames()) {
        const std::size_t d = io_detail::editDistance(g, p.key);
        if (d < best) {
          best = d;
          near = g;
        }
      }
      out.push_back(where + "unknown" + (near.empty() ? "" : " (did you mean \"" + near + "\"?)") +
                    "; the " + std::string(law.label) + " gains are: " + keyList(law.gains));
      continue;
    }
    if (std::find(law.gains.begin(), law.gains.end(), p.key) == law.gains.end()) {
      out.push_back(where + "not a gain of " + std::string(law.label) +
                    " (its gains: " + keyList(law.gains) + ")");
      continue;
    }
    if (std::find(keys_seen.begin(), keys_seen.end(), p.key) != keys_seen.end())
      out.push_back(where + "given twice");
    keys_seen.push_back(p.key);
    if (!std::isfinite(p.low) || !std::isfinite(p.high) || !(p.low < p.high)) {
      out.push_back(where + "the low bound must be below the high bound (got " +
                    formatNumber(p.low) + ":" + formatNumber(p.high) + ")");
      continue;
    }
    if (p.log_scale && !(p.low > 0.0))
      out.push_back(where + "a log-scaled bound must be > 0 (got " + formatNumber(p.low) + ")");
    for (double v : {p.low, p.high}) {
      const std::string rule = checkNumber(ref.spec, v);
      if (!rule.empty()) {
        out.push_back(where + "bound " + formatNumber(v) + " " + rule);
        break;
      }
    }
  }
  if (out.empty()) {
    for (const FieldProblem& p : checkScenario(base)) out.push_back("scenario: " + p.str());
  }
  return out;
}

}  // namespace kjosim
