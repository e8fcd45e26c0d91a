// Device presets (issue 14): what a real orthosis adds to the paper's ideal loop, as one named
// list of settings. "ideal" is the paper (every realism part off: exact sensing, an instant drive,
// the paper's start, the decaying pseudo-sign, adaptation on every period); "typical" is a typical
// powered knee orthosis, every part on with values from orthosis and drive data sheets
// (docs/device.md says where each number comes from). The one list: `kjosim-cli run --device`,
// `study`/`tune` and the GUI's Device choice (Patient tab) all read it.
//
// A preset is data: {dotted scenario path, value as text} pairs over the fields of the scenario
// files (visitFields: profile.*, controller.*, run.*), so applying one goes through each field's
// own rule and a preset can be written into a session file like any edit. "ideal" holds no
// values of its own: its settings are the defaults (Scenario{}) of every path that "typical"
// sets, so the two presets always cover the same fields.
//
// Pure functions and constant data; any thread.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/run/simulator.h"
#include "engine/schema/problem.h"

namespace kjosim {

struct DeviceSetting {
  std::string part;   // the realism part it belongs to: "sensing", "chi_floor", ...
  std::string path;   // "profile.sensing.encoder_counts_per_rev", "controller.chi_min", ...
  std::string value;  // the field's value as a file writes it: "4096", "0.01", "freeze"
};

struct DevicePreset {
  std::string_view token;        // "ideal", "typical"
  std::string_view label;        // what the GUI's choice shows
  std::string_view description;  // one sentence: what it stands for
  std::vector<DeviceSetting> settings;
};

/// The presets: "ideal" first (the paper), then "typical".
const std::vector<DevicePreset>& devicePresets();
/// nullptr if no preset has that token.
const DevicePreset* findDevicePreset(std::string_view token);
/// "ideal|typical".
std::string devicePresetTokens(std::string_view separator);

/// The parts of a preset, each once, in the order of its settings.
std::vector<std::string> devicePresetParts(const DevicePreset& preset);

/// Writes every setting of `preset` (only those of `parts`, when not empty) into `scenario`
/// through the field's rule. Returns one FieldProblem per setting that could not be applied
/// (unknown path, broken rule) and per unknown part; the others are applied.
FieldProblems applyDevicePreset(const DevicePreset& preset, Scenario& scenario,
                                const std::vector<std::string>& parts = {});
/// The value of a scenario field as text ("4096", "freeze", "true"), or nullopt for an unknown
/// path. Numbers in their shortest round-trip form (formatNumber).
std::optional<std::string> scenarioFieldText(const Scenario& scenario, std::string_view path);
/// The start an exercise brings with it (the GUI sets it when an exercise is picked): `paper` for
/// the paper's sinusoid, so the default scenario stays the paper's, else `approach`.
StartMode exerciseDefaultStart(const TrajectorySpec& spec);
/// The preset whose every setting the scenario holds, or nullptr (a custom device). A start that
/// is the exercise's own default (exerciseDefaultStart) matches either preset: picking an
/// exercise is not a choice of device. The GUI's Device choice, its stale-tuning notice and the
/// tuner's report all name the device by this rule.
const DevicePreset* matchingDevicePreset(const Scenario& scenario);

}  // namespace kjosim
