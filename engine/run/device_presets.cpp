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

/// Walks a scenario's fields with their dotted paths ("profile.drive.i_max_A"), and reads or
/// writes the one at `path`.
class PathField final : public FieldVisitor {
 public:
  PathField(std::string_view path, const std::string* write) : path_(path), write_(write) {}
  bool found = false;
  std::string value_text;  // the value read (before a write)
  std::string error;       // the rule a write broke

  void setPrefix(std::string_view root) { stack_ = {std::string(root)}; }
  void number(const NumberSpec& s, double& v) override {
    if (!at(s.key)) return;
    value_text = formatNumber(v);
    if (!write_) return;
    const auto parsed = parse(*write_);
    if (!parsed) {
      error = "must be a number (got \"" + *write_ + "\")";
    } else if (const std::string rule = checkNumber(s, *parsed); !rule.empty()) {
      error = rule + " (got " + *write_ + ")";
    } else {
      v = *parsed;
    }
  }
  void optionalNumber(const NumberSpec& s, std::optional<double>& v) override {
    if (!at(s.key)) return;
    value_text = v ? formatNumber(*v) : "";
    if (!write_) return;
    if (write_->empty()) {
      v.reset();
      return;
    }
    double value = v.value_or(0.0);
    number(s, value);
    if (error.empty()) v = value;
  }
  void integer(const IntegerSpec& s, long long& v) override {
    if (!at(s.key)) return;
    value_text = std::to_string(v);
    if (!write_) return;
    const auto parsed = parse(*write_);
    if (!parsed || *parsed != std::floor(*parsed) || *parsed < static_cast<double>(s.min) ||
        *parsed > static_cast<double>(s.max)) {
      error = "must be a whole number from " + std::to_string(s.min) + " to " +
              std::to_string(s.max) + " (got \"" + *write_ + "\")";
    } else {
      v = static_cast<long long>(*parsed);
    }
  }
  void flag(const FlagSpec& s, bool& v) override {
    if (!at(s.key)) return;
    value_text = v ? "true" : "false";
    if (!write_) return;
    if (*write_ == "true" || *write_ == "false") {
      v = *write_ == "true";
    } else {
      error = "must be true or false (got \"" + *write_ + "\")";
    }
  }
  void text(const TextSpec& s, std::string& v) override {
    if (!at(s.key)) return;
    value_text = v;
    if (write_) v = *write_;
  }
  void choice(const ChoiceSpec& s, std::string& token) override {
    if (!at(s.key)) return;
    value_text = token;
    if (!write_) return;
    for (std::string_view o : s.options) {
      if (o == *write_) {
        token = *write_;
        return;
      }
    }
    std::string list;
    for (std::string_view o : s.options) list += (list.empty() ? "" : "|") + std::string(o);
    error = "must be " + list + " (got \"" + *write_ + "\")";
  }
  void table(const TableSpec& s, std::vector<std::vector<double>>&) override { at(s.key); }
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view key, std::string_view) override {
    stack_.emplace_back(key);
    return true;
  }
  void endObject() override { stack_.pop_back(); }

 private:
  static std::optional<double> parse(const std::string& s) {
    if (s.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  }
  bool at(std::string_view key) {
    if (found) return false;
    std::string p;
    for (const std::string& part : stack_) p += part + ".";
    p += key;
    found = p == path_;
    return found;
  }
  std::string path_;
  const std::string* write_;
  std::vector<std::string> stack_;
};

/// Reads (write == nullptr) or writes one field of the scenario; found false for an unknown path.
PathField visitPath(Scenario& sc, std::string_view path, const std::string* write) {
  PathField f(path, write);
  f.setPrefix("profile");
  visitFields(f, sc.profile);
  if (!f.found) {
    f.setPrefix("controller");
    visitFields(f, sc.controller);
  }
  if (!f.found) {
    f.setPrefix("run");
    visitFields(f, sc.run);
  }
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

const DevicePreset* matchingDevicePreset(const Scenario& scenario) {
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

}  // namespace kjosim
