// The one lookup of a scenario's field by the name a user writes: `kjosim-cli run --set` and
// scheduled controller changes (controller_changes.h) both resolve names here, so both take the
// same names and say the same of an ambiguous one. Pure functions on the field index; any thread.
#pragma once

#include <string>
#include <vector>

#include "engine/control/controller.h"
#include "engine/model/profile.h"
#include "engine/schema/schema.h"

namespace kjosim {

/// A field of the controller (ControllerParams) or of the profile.
struct ScenarioField {
  bool controller = false;  // in ControllerParams, else in Profile
  const FieldEntry* entry = nullptr;
  std::string name;  // as a message names it: "controller.k", "orthosis.coulomb_Nm"
};

/// Which fields of each object a name may reach (null: none of that object).
struct ScenarioFieldFilter {
  bool (*controller)(const FieldEntry&) = nullptr;
  bool (*profile)(const FieldEntry&) = nullptr;
};

/// The drive's current limit's short name ("i_max" for drive.i_max_A), which scheduled changes
/// have always used and --set keeps.
inline constexpr std::string_view kCurrentLimitName = "i_max";
inline constexpr std::string_view kCurrentLimitPath = "drive.i_max_A";

/// The fields `name` names among those `filter` lets through: "controller.k" (the controller's
/// path after "controller."), a profile path ("orthosis.coulomb_Nm"), "i_max", or a key alone
/// ("k", "body_mass_kg"), which names every field of either object with that key. One entry:
/// found; none: unknown; several: ambiguous (ambiguousFieldMessage).
std::vector<ScenarioField> resolveScenarioField(const std::string& name,
                                                const ScenarioFieldFilter& filter);

/// "is ambiguous: name orthosis.coulomb_Nm or overrides.coulomb_Nm".
std::string ambiguousFieldMessage(const std::vector<ScenarioField>& candidates);

}  // namespace kjosim
