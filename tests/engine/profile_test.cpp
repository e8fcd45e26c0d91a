// Profile derivation (SPEC §1.1, Winter's table) and overrides.
#include "kjosim/profile.h"

#include "test_support.h"

using namespace kjosim;

TEST_CASE("reference-adult derives the SPEC's plant values", "[profile]") {
  const DerivedPlant d = derivePlant(test::referenceAdult());
  // SPEC §1.1 prints these rounded to three digits.
  CHECK(d.shank_mass_kg == Approx(4.27).margin(0.005));
  CHECK(d.shank_length_m == Approx(0.418).margin(0.0005));
  CHECK(d.shank_inertia_kgm2 == Approx(0.403).margin(0.0005));
  CHECK(d.shank_mass_kg * d.shank_com_ratio * d.shank_length_m * kGravity_m_s2 ==
        Approx(10.6).margin(0.05));
  CHECK(d.inertia_kgm2 == Approx(0.403 + 0.05).margin(0.001));
  CHECK(d.viscous_Nms_per_rad == Approx(0.8));
  CHECK(d.coulomb_Nm == Approx(0.5));
  CHECK(d.gravity_Nm == Approx(10.616 + 0.8 * 0.5 * 0.35 * 9.81).margin(0.01));
  CHECK(d.normalised_inertia == Approx(d.inertia_kgm2 / 8.0));
}

TEST_CASE("Measured values and derived overrides replace the estimates", "[profile]") {
  Profile p = test::referenceAdult();
  p.patient.shank_mass_kg = 5.0;
  p.patient.shank_length_m = 0.45;
  DerivedPlant d = derivePlant(p);
  CHECK(d.shank_mass_kg == 5.0);
  CHECK(d.shank_inertia_kgm2 == Approx(5.0 * std::pow(0.735 * 0.45, 2)));
  p.patient.shank_inertia_kgm2 = 0.5;
  p.overrides.gravity_Nm = 12.0;
  p.overrides.coulomb_Nm = 0.0;
  d = derivePlant(p);
  CHECK(d.inertia_kgm2 == Approx(0.55));
  CHECK(d.gravity_Nm == 12.0);
  CHECK(d.coulomb_Nm == 0.0);
}

TEST_CASE("Cross-field consistency rules", "[profile]") {
  Profile p = test::referenceAdult();
  CHECK(checkConsistency(p).empty());
  p.patient.shank_mass_kg = 20.0;  // 29 % of 70 kg
  auto issues = checkConsistency(p);
  REQUIRE(issues.size() == 1);
  CHECK_THAT(issues[0],
             Catch::StartsWith("patient.shank_mass_kg: must be at most 15 % of the body mass"));
  p = test::referenceAdult();
  p.patient.shank_length_m = 0.7;
  issues = checkConsistency(p);
  REQUIRE(issues.size() == 1);
  CHECK_THAT(issues[0],
             Catch::StartsWith("patient.shank_length_m: must be at most 35 % of the height"));
}
