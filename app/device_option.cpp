#include "device_option.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "engine/io/data_location.h"
#include "engine/io/io.h"
#include "engine/io/motion_io.h"
#include "engine/io/protocol_io.h"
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

void addProtocolOption(CLI::App& command, ScenarioSource& source) {
  command.add_option("--protocol", source.protocol,
                     "Therapy protocol FILE.json: the whole session of blocks, sets and rests "
                     "(docs/protocols.md); instead of --session/--profile/--trajectory");
}

std::optional<Scenario> baseScenario(const ScenarioSource& source, Problems& problems) {
  const std::string ext = std::filesystem::path(source.trajectory).extension().string();
  const bool motion = ext == ".mot" || ext == ".sto";
  if ((!source.column.empty() || source.clip) && !motion) {
    problems.push_back({"", source.clip ? "--clip" : "--column",
                        "applies to an OpenSim motion file: --trajectory FILE.mot or FILE.sto"});
    return std::nullopt;
  }
  if (!source.protocol.empty()) {
    for (const auto& [flag, value] :
         {std::pair<const char*, const std::string&>{"--session", source.session},
          {"--profile", source.profile},
          {"--trajectory", source.trajectory}}) {
      if (!value.empty()) {
        problems.push_back({"", flag,
                            "cannot be combined with --protocol (the protocol names its base "
                            "and its exercises)"});
      }
    }
    if (!problems.empty()) return std::nullopt;
    return loadProtocol(source.protocol, defaultProfileDirs(), problems);
  }
  auto sc = baseScenario(source.session, source.profile, motion ? "" : source.trajectory, problems);
  if (!sc || !motion) return sc;
  MotionImportOptions options;
  if (!source.column.empty()) options.column = source.column;
  options.clip = source.clip;
  auto imported = loadMotionFile(source.trajectory, options, problems);
  if (!imported) return std::nullopt;
  for (const std::string& note : imported->notes)
    std::cerr << "kjosim-cli: " << printableText(source.trajectory + ": " + note) << "\n";
  sc->trajectory = std::move(imported->spec);
  return sc;
}

}  // namespace kjosim::cli
