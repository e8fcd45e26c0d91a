#include "engine/run/device_presets.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace kjosim {

namespace {
// The typical device (docs/device.md "The typical device": the data-sheet reasoning for each).
std::vector<DeviceSetting> typicalSettings() {
  return {
      {"encoder", "profile.sensing.encoder_counts_per_rev", "4096"},
      {"noise", "profile.sensing.angle_noise_deg", "0.02"},
      {"velocity_filter", "profile.sensing.velocity_filter_Hz", "50"},
      {"delay", "profile.sensing.delay_periods", "1"},
      {"current_lag", "profile.drive.current_bandwidth_Hz", "500"},
      {"approach", "run.start", "approach"},
      {"chi_floor", "controller.chi_min", "0.01"},
      {"freeze", "controller.adaptation_when_saturated", "freeze"},
  };
}

/// One field of a scenario by its dotted path ("profile.drive.i_max_A"): found, its value as
/// text (before a write), the rule a write broke.
struct PathField {
  bool found = false;
  std::string value_text;
  std::string error;
};

/// Reads (write == nullptr) or writes the field of `object` at `path` if the path is in `root`.
template <class T>
bool visitPathIn(T& object, std::string_view root, std::string_view path, const std::string* write,
                 PathField& f) {
  if (path.size() <= root.size() || path.compare(0, root.size(), root) != 0 ||
      path[root.size()] != '.')
    return false;
  const FieldIndex<T>& index = FieldIndex<T>::get();
  const FieldEntry* e = index.find(path.substr(root.size() + 1));
  if (!e) return false;
  f.found = true;
  f.value_text = index.text(object, *e);
  if (write) f.error = index.setText(object, *e, *write);
  return true;
}

/// Reads (write == nullptr) or writes one field of the scenario; found false for an unknown path.
PathField visitPath(Scenario& sc, std::string_view path, const std::string* write) {
  PathField f;
  visitPathIn(sc.profile, "profile", path, write, f) ||
      visitPathIn(sc.controller, "controller", path, write, f) ||
      visitPathIn(sc.run, "run", path, write, f);
  return f;
}

std::vector<DevicePreset> makePresets() {
  std::vector<DevicePreset> presets;
  // "ideal": the defaults of every path "typical" sets.
  const Scenario defaults;
  std::vector<DeviceSetting> ideal;
  for (const DeviceSetting& s : typicalSettings()) {
    const auto text = scenarioFieldText(defaults, s.path);
    ideal.push_back({s.part, s.path, text.value_or("")});
  }
  presets.push_back({"ideal", "Ideal (the paper)",
                     "exact sensing, an instant drive, the paper's start and pseudo-sign: the "
                     "loop of the paper's simulations",
                     std::move(ideal)});
  presets.push_back({"typical", "Typical device",
                     "a typical powered knee orthosis: joint encoder, measurement noise, "
                     "filtered velocity, one period of computation delay, the current loop's lag, "
                     "a start-up approach, a floor on chi(t) and no adaptation while the drive "
                     "clips",
                     typicalSettings()});
  return presets;
}
}  // namespace

const std::vector<DevicePreset>& devicePresets() {
  static const std::vector<DevicePreset> presets = makePresets();
  return presets;
}

const DevicePreset* findDevicePreset(std::string_view token) {
  for (const DevicePreset& p : devicePresets()) {
    if (p.token == token) return &p;
  }
  return nullptr;
}

std::string devicePresetTokens(std::string_view separator) {
  std::string out;
  for (const DevicePreset& p : devicePresets()) {
    if (!out.empty()) out += separator;
    out += p.token;
  }
  return out;
}

std::vector<std::string> devicePresetParts(const DevicePreset& preset) {
  std::vector<std::string> parts;
  for (const DeviceSetting& s : preset.settings) {
    if (std::find(parts.begin(), parts.end(), s.part) == parts.end()) parts.push_back(s.part);
  }
  return parts;
}

FieldProblems applyDevicePreset(const DevicePreset& preset, Scenario& scenario,
                                const std::vector<std::string>& parts) {
  FieldProblems problems;
  const std::vector<std::string> known = devicePresetParts(preset);
  for (const std::string& part : parts) {
    if (std::find(known.begin(), known.end(), part) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      problems.push_back(
          {"",
           "is not a part of the " + std::string(preset.token) + " device (parts: " + list + ")",
           part});
    }
  }
  for (const DeviceSetting& s : preset.settings) {
    if (!parts.empty() && std::find(parts.begin(), parts.end(), s.part) == parts.end()) continue;
    const PathField f = visitPath(scenario, s.path, &s.value);
    if (!f.found) {
      problems.push_back({s.path, "is not a field of a scenario", s.value});
    } else if (!f.error.empty()) {
      problems.push_back({s.path, f.error, s.value});
    }
  }
  return problems;
}

std::optional<std::string> scenarioFieldText(const Scenario& scenario, std::string_view path) {
  Scenario copy = scenario;
  const PathField f = visitPath(copy, path, nullptr);
  if (!f.found) return std::nullopt;
  return f.value_text;
}

namespace {
/// The preset whose every setting `scenario` holds, start included.
const DevicePreset* exactDevicePreset(const Scenario& scenario) {
  for (const DevicePreset& p : devicePresets()) {
    bool all = true;
    for (const DeviceSetting& s : p.settings) {
      const auto now = scenarioFieldText(scenario, s.path);
      if (!now || *now != s.value) all = false;
    }
    if (all) return &p;
  }
  return nullptr;
}
}  // namespace

StartMode exerciseDefaultStart(const TrajectorySpec& spec) {
  const TrajectorySpec paper;
  const bool paper_sinusoid =
      spec.type == TrajectoryType::Sinusoid && spec.offset_deg == paper.offset_deg &&
      spec.amplitude_deg == paper.amplitude_deg && spec.frequency_Hz == paper.frequency_Hz &&
      spec.phase_deg == paper.phase_deg;
  return paper_sinusoid ? StartMode::Paper : StartMode::Approach;
}

const DevicePreset* matchingDevicePreset(const Scenario& scenario) {
  if (const DevicePreset* p = exactDevicePreset(scenario)) return p;
  if (scenario.run.start != exerciseDefaultStart(scenario.trajectory)) return nullptr;
  for (const DevicePreset& preset : devicePresets()) {
    Scenario with_its_start = scenario;
    applyDevicePreset(preset, with_its_start, {"approach"});
    if (exactDevicePreset(with_its_start) == &preset) return &preset;
  }
  return nullptr;
}

}  // namespace kjosim
