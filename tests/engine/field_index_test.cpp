// The field index (schema.h): paths, lookups by path or key, typed access, and the traits
// declared with the specs (live, tuning bounds, settable).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/control/controller.h"
#include "engine/model/profile.h"
#include "engine/schema/schema.h"
#include "engine/tune/tune.h"

using namespace kjosim;

namespace {

std::vector<std::string> pathsOf(const std::vector<const FieldEntry*>& entries) {
  std::vector<std::string> out;
  for (const FieldEntry* e : entries) out.push_back(e->path);
  return out;
}

/// A value inside the field's rule and different from `now`.
double otherValidValue(const FieldEntry& e, double now) {
  if (e.kind == FieldKind::Integer) {
    return static_cast<double>(now == static_cast<double>(e.integer.min) ? e.integer.max
                                                                         : e.integer.min);
  }
  const double lo = std::isfinite(e.number.min) ? e.number.min : -1e3;
  const double hi = std::isfinite(e.number.max) ? e.number.max : 1e3;
  const double candidates[] = {lo + 0.25 * (hi - lo), lo + 0.75 * (hi - lo)};
  return candidates[0] != now ? candidates[0] : candidates[1];
}

/// Sets every numeric field of a default T in turn and checks that it is the one field that
/// changed and that it reads back: the path, the ordinal and the access agree.
template <class T>
void checkEveryNumberSetsItsOwnField() {
  const FieldIndex<T>& index = FieldIndex<T>::get();
  for (const FieldEntry& e : index.entries()) {
    if (!e.numeric()) continue;
    CAPTURE(e.path);
    T object{};
    const double value = otherValidValue(e, index.number(object, e).value_or(NAN));
    REQUIRE(index.setNumber(object, e, value).empty());
    CHECK(index.number(object, e) == value);
    CHECK(pathsOf(differingFields(T{}, object)) == std::vector<std::string>{e.path});
  }
}

}  // namespace

TEST_CASE("the index has every field once, with its dotted path, in walk order", "[field_index]") {
  const auto& entries = FieldIndex<Profile>::get().entries();
  for (std::size_t i = 0; i < entries.size(); ++i) CHECK(entries[i].ordinal == i);
  const FieldEntry* mass = FieldIndex<Profile>::get().find("patient.body_mass_kg");
  REQUIRE(mass);
  CHECK(mass->key == "body_mass_kg");
  CHECK(mass->kind == FieldKind::Number);
  CHECK(mass->number.unit == "kg");
  CHECK(FieldIndex<Profile>::get().find("body_mass_kg") == nullptr);  // find takes paths only
  const FieldEntry* type = FieldIndex<ControllerParams>::get().find("type");
  REQUIRE(type);
  CHECK(type->kind == FieldKind::Choice);
  CHECK(std::find(type->options.begin(), type->options.end(), "pd") != type->options.end());
}

TEST_CASE("a name is a dotted path or a key that one field alone has", "[field_index]") {
  const FieldIndex<Profile>& index = FieldIndex<Profile>::get();
  const FieldMatch unique = index.match("knee_coulomb_Nm");
  REQUIRE(unique.entry);
  CHECK(unique.entry->path == "patient.knee_coulomb_Nm");
  const FieldMatch path = index.match("orthosis.coulomb_Nm");
  REQUIRE(path.entry);
  CHECK(path.entry->path == "orthosis.coulomb_Nm");
  const FieldMatch twice = index.match("coulomb_Nm");
  CHECK(twice.entry == nullptr);
  CHECK(pathsOf(twice.candidates) ==
        std::vector<std::string>{"orthosis.coulomb_Nm", "overrides.coulomb_Nm"});
  CHECK(joinedPaths(twice.candidates, " or ") == "orthosis.coulomb_Nm or overrides.coulomb_Nm");
  CHECK(index.match("zeta").candidates.empty());
  CHECK(index.match("zeta").entry == nullptr);
  // A filter narrows what a bare key may mean: among the texts, "name" is unique.
  const FieldMatch text = index.match("id", [](const FieldEntry& e) { return !e.numeric(); });
  REQUIRE(text.entry);
  CHECK(text.entry->path == "patient.id");
}

TEST_CASE("setNumberField takes a path or a unique key and refuses an ambiguous one",
          "[field_index]") {
  Profile p;
  CHECK(setNumberField(p, "orthosis.coulomb_Nm", 1.5).empty());
  CHECK(p.orthosis.coulomb_Nm == 1.5);
  CHECK(setNumberField(p, "coulomb_Nm", 2.0) ==
        "ambiguous: orthosis.coulomb_Nm or overrides.coulomb_Nm");
  CHECK(p.orthosis.coulomb_Nm == 1.5);
  CHECK(setNumberField(p, "i_max_A", 0.0) == "must be > 0 and <= 100 A (got 0)");
  CHECK(setNumberField(p, "nonsense", 1.0) == "unknown field");
  CHECK(setNumberField(p, "delay_periods", 0.5) == "must be a whole number from 0 to 1 (got 0.5)");
  CHECK(setNumberField(p, "overrides.coulomb_Nm", 3.0).empty());
  CHECK(p.overrides.coulomb_Nm == 3.0);
}

TEST_CASE("typed access reads and writes numbers, optional numbers, texts and choices",
          "[field_index]") {
  const FieldIndex<Profile>& index = FieldIndex<Profile>::get();
  Profile p;
  const FieldEntry& shank = *index.find("patient.shank_mass_kg");
  CHECK(shank.kind == FieldKind::OptionalNumber);
  CHECK_FALSE(index.number(p, shank).has_value());
  CHECK(index.text(p, shank).empty());
  CHECK(index.setText(p, shank, "4.5").empty());
  CHECK(p.patient.shank_mass_kg == 4.5);
  CHECK(index.text(p, shank) == "4.5");
  CHECK(index.setText(p, shank, "").empty());
  CHECK_FALSE(p.patient.shank_mass_kg.has_value());
  CHECK(index.setText(p, shank, "heavy") == "must be a number (got \"heavy\")");
  CHECK(index.setText(p, shank, "30") == "must be > 0 and <= 25 kg (got 30)");
  CHECK_FALSE(p.patient.shank_mass_kg.has_value());

  const FieldEntry& delay = *index.find("sensing.delay_periods");
  CHECK(index.setText(p, delay, "2") == "must be a whole number from 0 to 1 (got \"2\")");
  CHECK(index.setText(p, delay, "1").empty());
  CHECK(p.sensing.delay_periods == 1);

  const FieldIndex<ControllerParams>& ci = FieldIndex<ControllerParams>::get();
  ControllerParams c;
  const FieldEntry& switching = *ci.find("switching");
  CHECK(ci.text(c, switching) == "pseudo");
  CHECK(ci.setText(c, switching, "tanh").empty());
  CHECK(c.switching == SwitchingFunction::Tanh);
  CHECK(ci.setText(c, switching, "smooth") == "must be pseudo|sign|sat|tanh (got \"smooth\")");
  CHECK(c.switching == SwitchingFunction::Tanh);
}

TEST_CASE("every numeric field is reached by its own entry", "[field_index]") {
  checkEveryNumberSetsItsOwnField<Profile>();
  checkEveryNumberSetsItsOwnField<ControllerParams>();
}

TEST_CASE("the controller's fields that wait for the next run, and why", "[field_index]") {
  std::vector<std::string> fixed;
  for (const FieldEntry& e : FieldIndex<ControllerParams>::get().entries()) {
    if (!e.traits.live) fixed.push_back(e.path);
  }
  CHECK(fixed ==
        std::vector<std::string>{"type", "beta", "regressor", "psi0", "adaptation_when_saturated"});
  ControllerParams now, next;
  next.beta = 0.8;
  next.rho = 4.0;
  next.adaptation_when_saturated = SaturatedAdaptation::Freeze;
  CHECK(betweenRunsReasons(now, next) ==
        std::vector<std::string>{
            "beta can only change between runs (the fractional memory depends on it)",
            "the adaptation while saturated can only change between runs"});
  next = now;
  next.rho = 4.0;
  next.switching = SwitchingFunction::Sat;
  CHECK(betweenRunsReasons(now, next).empty());
}

TEST_CASE("a law's default tuning box is its gains that carry tuning bounds", "[field_index]") {
  // The bounds of the paper's law, in the order the search takes its dimensions.
  const std::vector<TuneParameter> expected = {
      {"Mbar", 0.005, 5.0, true},   {"rho", 0.3, 300.0, true},  {"k", 0.3, 100.0, true},
      {"gamma", 0.01, 30.0, true},  {"eta", 0.001, 1.0, true},  {"mu", 0.01, 30.0, true},
      {"lambda", 0.5, 0.99, false}, {"beta", 0.5, 0.99, false},
  };
  const std::vector<TuneParameter> box = defaultTuneBox(ControllerType::Ffoasmc);
  REQUIRE(box.size() == expected.size());
  for (std::size_t i = 0; i < box.size(); ++i) {
    CAPTURE(i);
    CHECK(box[i].key == expected[i].key);
    CHECK(box[i].low == expected[i].low);
    CHECK(box[i].high == expected[i].high);
    CHECK(box[i].log_scale == expected[i].log_scale);
  }
  const std::vector<TuneParameter> pd = defaultTuneBox(ControllerType::Pd);
  REQUIRE(pd.size() == 2);
  CHECK(pd[0].key == "Kp");
  CHECK(pd[1].key == "Kd");
  CHECK(pd[1].low == 0.5);
  CHECK(pd[1].high == 50.0);
  // ITSMC reads no beta: its box leaves it out.
  for (const TuneParameter& p : defaultTuneBox(ControllerType::Itsmc)) CHECK(p.key != "beta");
}
