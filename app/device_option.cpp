#include "device_option.h"

#include <CLI/CLI.hpp>
#include <algorithm>

#include "engine/io/data_location.h"
#include "engine/io/io.h"
#include "engine/run/device_presets.h"

namespace kjosim::cli {

void addDeviceOptions(CLI::App& command, DeviceCliOptions& o) {
  command.add_option("--device", o.device,
                     devicePresetTokens(" | ") +
                         ": realism preset applied before the other flags (docs/device.md)");
  command.add_option("--device-parts", o.parts,
                     "PART,PART...: only these parts of the --device preset (e.g. sensing,drive)");
}

void applyDeviceOptions(const DeviceCliOptions& o, Scenario& sc, Problems& problems) {
  if (o.device.empty() && !o.parts.empty())
    problems.push_back({"", "--device-parts", "needs --device (the preset the parts are of)"});
  if (o.device.empty()) return;
  const DevicePreset* preset = findDevicePreset(o.device);
  if (!preset) {
    problems.push_back(
        {"", "--device", "must be " + devicePresetTokens("|") + " (got \"" + o.device + "\")"});
    return;
  }
  std::vector<std::string> parts;
  for (std::size_t at = 0; !o.parts.empty() && at <= o.parts.size();) {
    const std::size_t comma = std::min(o.parts.find(',', at), o.parts.size());
    parts.push_back(o.parts.substr(at, comma - at));
    at = comma + 1;
  }
  for (const FieldProblem& p : applyDevicePreset(*preset, sc, parts))
    problems.push_back({"", "--device " + o.device, p.str()});
}

std::optional<Scenario> baseScenario(const std::string& session, const std::string& profile,
                                     const std::string& trajectory, Problems& problems) {
  const ProfileDirs dirs = defaultProfileDirs();
  Scenario sc;
  if (!session.empty()) {
    auto loaded = loadSession(session, dirs, problems);
    if (!loaded) return std::nullopt;
    sc = *loaded;
  } else {
    auto p = resolveProfile("reference-adult", dirs, problems);
    if (!p) return std::nullopt;
    sc.profile = *p;
  }
  if (!profile.empty()) {
    auto p = resolveProfile(profile, dirs, problems);
    if (!p) return std::nullopt;
    sc.profile = *p;
  }
  if (!trajectory.empty()) {
    auto tr = loadTrajectory(trajectory, problems);
    if (!tr) return std::nullopt;
    sc.trajectory = *tr;
  }
  return sc;
}

}  // namespace kjosim::cli
