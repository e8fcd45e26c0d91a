// `kjosim-cli run --set NAME=VALUE`: a number of the scenario's controller or profile, named by
// its dotted path in the field index (schema.h) or by its key where no other settable field has
// that key. Main thread.
#pragma once

#include <string>
#include <vector>

#include "engine/io/io.h"
#include "engine/run/simulator.h"

namespace kjosim::cli {

/// Sets the field `NAME=VALUE` names: "controller.k" or "k", "orthosis.coulomb_Nm",
/// "patient.body_mass_kg" or "body_mass_kg", and "i_max" for drive.i_max_A (the name the
/// scheduled controller changes use); else any field by its path from the scenario's root
/// (setScenarioField: "trajectory.frequency_Hz", "controller.switching=tanh",
/// "protocol.blocks[1].speed_first_percent", a table as JSON rows), as verdict_suggestions write. A malformed argument, an unknown or ambiguous name, a value
/// that is not a number or breaks the field's rule is one problem {"", "--set NAME", what} (an
/// unknown name: then one more a line of settableNameLines()).
void applySetOption(const std::string& argument, Scenario& scenario, Problems& problems);

/// The --help line of --set.
std::string setOptionHelp();

/// Every settable name, grouped by object, in lines of at most 100 characters indented by two
/// spaces ("  controller.   rho k alpha ..."), the last "  and i_max for drive.i_max_A": what
/// an unknown name is told, one problem a line after its own.
std::vector<std::string> settableNameLines();

}  // namespace kjosim::cli
