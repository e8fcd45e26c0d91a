// Protocol files (`"kind": "protocol"`, docs/protocols.md): a name, a base (a session file, or a
// profile with controller and run settings) and the blocks, each naming its exercise (a bundled
// trajectory by name, a trajectory, CSV or motion file relative to the protocol, or inline).
// Validated like every other file: every problem names the file, the field path
// ("blocks[2].reps"), the rule and the value. Reentrant; any thread.
#pragma once

#include <optional>
#include <string>

#include "engine/io/io.h"
#include "engine/run/simulator.h"

namespace kjosim {

/// The scenario a protocol file describes: its base's profile, controller and run settings,
/// `protocol` set and the run fitted to it (fitRunToProtocol). Problems (the file's and the
/// checkScenario ones of the expanded protocol) are added; nullopt when there are any.
std::optional<Scenario> parseProtocol(const std::string& text, const std::string& file,
                                      const ProfileDirs& dirs, Problems& problems);
std::optional<Scenario> loadProtocol(const std::string& path, const ProfileDirs& dirs,
                                     Problems& problems);

/// The protocol file of a scenario with a protocol: profile, controller and run inline, each
/// block's exercise by its exercise_ref when it has one, else inline. parseProtocol of the text
/// (beside the same files) gives the scenario back.
std::string protocolToJson(const Scenario& scenario);
/// protocolToJson() with every exercise written inline: a protocol that reads back from any
/// folder and without the bundled data (a study's base, the tuner's output).
std::string selfContainedProtocolJson(const Scenario& scenario);

}  // namespace kjosim
