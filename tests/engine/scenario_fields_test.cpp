// The one lookup of a scenario field by the name a user writes (scenario_fields.h), shared by
// `kjosim-cli run --set` and scheduled controller changes.
#include <catch2/catch.hpp>

#include "engine/control/scenario_fields.h"

using namespace kjosim;

namespace {
bool settable(const FieldEntry& e) {
  return e.settable();
}
const ScenarioFieldFilter kSettable{settable, settable};

std::vector<std::string> namesOf(const std::string& name,
                                 const ScenarioFieldFilter& filter = kSettable) {
  std::vector<std::string> out;
  for (const ScenarioField& f : resolveScenarioField(name, filter)) out.push_back(f.name);
  return out;
}
}  // namespace

TEST_CASE("a dotted path names its field in the controller or the profile", "[scenario_fields]") {
  const auto k = resolveScenarioField("controller.k", kSettable);
  REQUIRE(k.size() == 1);
  CHECK(k.front().controller);
  CHECK(k.front().entry->path == "k");
  const auto c = resolveScenarioField("orthosis.coulomb_Nm", kSettable);
  REQUIRE(c.size() == 1);
  CHECK_FALSE(c.front().controller);
  CHECK(c.front().name == "orthosis.coulomb_Nm");
  CHECK(namesOf("i_max") == std::vector<std::string>{"drive.i_max_A"});
}

TEST_CASE("a bare key names the one field that has it", "[scenario_fields]") {
  CHECK(namesOf("rho") == std::vector<std::string>{"controller.rho"});
  CHECK(namesOf("body_mass_kg") == std::vector<std::string>{"patient.body_mass_kg"});
}

TEST_CASE("a key several fields have is ambiguous; a name no field has is unknown",
          "[scenario_fields]") {
  const auto both = resolveScenarioField("coulomb_Nm", kSettable);
  CHECK(both.size() == 2);
  CHECK(ambiguousFieldMessage(both) ==
        "is ambiguous: name orthosis.coulomb_Nm or overrides.coulomb_Nm");
  CHECK(namesOf("nonsense").empty());
  CHECK(namesOf("controller.nonsense").empty());
  CHECK(namesOf("controller.coulomb_Nm").empty());  // a profile key under the controller
  // The filter decides what a name may reach: the profile's fields are out of reach here.
  CHECK(namesOf("coulomb_Nm", {settable, nullptr}).empty());
  CHECK(namesOf("i_max", {settable, nullptr}).empty());
}
