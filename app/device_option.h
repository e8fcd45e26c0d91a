// The `--device PRESET [--device-parts PART,...]` options of `kjosim-cli run` and `tune`
// (docs/device.md): one registration and one application, so both commands read the same
// presets the same way. Called on main()'s one thread.
#pragma once

#include <optional>
#include <string>

#include "engine/run/simulator.h"
#include "engine/schema/problem.h"

namespace CLI {
class App;
}

namespace kjosim::cli {

/// The scenario `run` and `tune` start from: --session FILE, else the reference adult with the
/// paper's exercise; then --profile and --trajectory replace their parts ("" = not given).
std::optional<Scenario> baseScenario(const std::string& session, const std::string& profile,
                                     const std::string& trajectory, Problems& problems);

/// Where a command's scenario comes from: the options above, or --protocol FILE (a therapy
/// protocol, engine/io/protocol_io.h: it gives the profile, the exercises and the run's length,
/// so --session, --profile and --trajectory are refused beside it). A --trajectory FILE.mot or
/// .sto is imported with --column (default knee_angle_r) and --clip; what the import did is
/// printed on stderr.
struct ScenarioSource {
  std::string session, profile, trajectory, protocol;
  std::string column;  // --column: the motion file's knee column ("" = knee_angle_r)
  bool clip = false;   // --clip: samples outside 0-120 deg clipped instead of refused
};
std::optional<Scenario> baseScenario(const ScenarioSource& source, Problems& problems);
/// Registers --protocol on `command` (run, tune), filling source.protocol.
void addProtocolOption(CLI::App& command, ScenarioSource& source);

struct DeviceCliOptions {
  std::string device;  // "" (the scenario as given), "ideal", "typical"
  std::string parts;   // "sensing,drive": only these parts of the preset ("" = every part)
};

/// Registers --device and --device-parts on `command`, filling `options`.
void addDeviceOptions(CLI::App& command, DeviceCliOptions& options);

/// Writes the preset (its named parts only, when given) into `scenario`; one problem per unknown
/// preset, unknown part, or --device-parts without --device. Apply it before the other flags so
/// that --controller, --set ... refine the preset.
void applyDeviceOptions(const DeviceCliOptions& options, Scenario& scenario, Problems& problems);

}  // namespace kjosim::cli
