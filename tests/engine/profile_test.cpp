// Profile derivation (docs/model.md §1.1, Winter's table) and overrides.
#include "engine/model/profile.h"

#include <filesystem>
#include <set>

#include "../support/test_paths.h"
#include "test_support.h"

using namespace kjosim;

TEST_CASE("reference-adult derives the plant values of docs/model.md §1.1", "[profile]") {
  const PlantParameters d = derivePlant(test::referenceAdult());
  // docs/model.md §1.1 prints these rounded to three digits.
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
  PlantParameters d = derivePlant(p);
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
  CHECK_THAT(issues[0].str(),
             Catch::StartsWith("patient.shank_mass_kg: must be at most 15 % of the body mass"));
  p = test::referenceAdult();
  p.patient.shank_length_m = 0.7;
  issues = checkConsistency(p);
  REQUIRE(issues.size() == 1);
  CHECK_THAT(issues[0].str(),
             Catch::StartsWith("patient.shank_length_m: must be at most 35 % of the height"));
}

TEST_CASE("Winter's derivation for every bundled profile, against the table", "[profile]") {
  // Winter, Table 4.1 (docs/model.md §1.1): shank+foot mass 0.061 x body mass, length 0.246 x
  // height, centre of mass 0.606 x length from the knee, radius of gyration 0.735 x length; then
  //   Jk = m1 (0.735 l1)^2, J = Jk + Jeq_ex, B = fvk + fvex, A = fsk + fsex,
  //   tau_g = (m1 0.606 l1 + m3 k2 l3) 9.81, M = J / km.
  // The inputs are the bundled files' numbers; the derived columns were computed by hand
  // (a calculator, 9 digits) from them, not by the program.
  struct Row {
    const char* name;
    double body_kg, height_m, m3_kg, l3_m, k2, jeq_kgm2, fvk, fvex, fsk, fsex, km;
    double m1_kg, l1_m, jk_kgm2, tau_g_Nm, M_As2_per_rad;
  };
  const Row table[] = {
      {"large-adult", 110, 1.9, 1, 0.4, 0.5, 0.06, 0.6, 0.3, 0.35, 0.25, 10, /* -> */ 6.71, 0.4674,
       0.791907789, 20.606591, 0.0851907789},
      {"paediatric", 26, 1.28, 0.4, 0.25, 0.5, 0.02, 0.2, 0.15, 0.1, 0.1, 4, /* -> */ 1.586,
       0.31488, 0.0849509059, 3.45936118, 0.0262377265},
      {"reference-adult", 70, 1.7, 0.8, 0.35, 0.5, 0.05, 0.5, 0.3, 0.3, 0.2, 8, /* -> */ 4.27,
       0.4182, 0.403432248, 11.9892197, 0.056679031},
      {"small-elderly", 52, 1.55, 0.7, 0.32, 0.5, 0.045, 0.7, 0.3, 0.4, 0.2, 8, /* -> */ 3.172,
       0.3813, 0.249138857, 8.28893067, 0.0367673571},
      {"spasm-episodes", 64, 1.68, 0.8, 0.35, 0.5, 0.05, 0.5, 0.3, 0.3, 0.2, 8, /* -> */ 3.904,
       0.41328, 0.360224515, 10.9651054, 0.0512780643},
      {"spastic-adult", 78, 1.76, 0.8, 0.35, 0.5, 0.05, 1.2, 0.3, 0.4, 0.2, 8, /* -> */ 4.758,
       0.43296, 0.48183092, 13.6199524, 0.066478865},
  };
  std::set<std::string> bundled;
  for (const auto& f : std::filesystem::directory_iterator(kjosim::test::bundledProfilesDir())) {
    if (f.path().extension() == ".json") bundled.insert(f.path().stem().string());
  }
  CHECK(bundled.size() == std::size(table));  // a new bundled profile needs its row here
  for (const Row& r : table) {
    CAPTURE(r.name);
    REQUIRE(bundled.count(r.name) == 1);
    Problems problems;
    const auto p =
        loadProfile(kjosim::test::bundledProfilesDir() + "/" + r.name + ".json", problems);
    REQUIRE(p);
    // The file still holds the table's inputs and no measured overrides.
    CHECK(p->patient.body_mass_kg == r.body_kg);
    CHECK(p->patient.height_m == r.height_m);
    CHECK_FALSE(p->patient.shank_mass_kg);
    CHECK_FALSE(p->patient.shank_length_m);
    CHECK_FALSE(p->patient.shank_inertia_kgm2);
    CHECK_FALSE(p->overrides.inertia_kgm2);
    CHECK_FALSE(p->overrides.gravity_Nm);
    CHECK(p->orthosis.mass_kg == r.m3_kg);
    CHECK(p->orthosis.length_m == r.l3_m);
    CHECK(p->orthosis.com_ratio == r.k2);
    CHECK(p->orthosis.inertia_kgm2 == r.jeq_kgm2);
    CHECK(p->drive.km_Nm_per_A == r.km);
    const PlantParameters d = derivePlant(*p);
    CHECK(d.shank_mass_kg == Approx(r.m1_kg).epsilon(1e-8));
    CHECK(d.shank_length_m == Approx(r.l1_m).epsilon(1e-8));
    CHECK(d.shank_com_ratio == Approx(0.606).epsilon(1e-12));
    CHECK(d.shank_inertia_kgm2 == Approx(r.jk_kgm2).epsilon(1e-8));
    CHECK(d.inertia_kgm2 == Approx(r.jk_kgm2 + r.jeq_kgm2).epsilon(1e-8));
    CHECK(d.viscous_Nms_per_rad == Approx(r.fvk + r.fvex).epsilon(1e-12));
    CHECK(d.coulomb_Nm == Approx(r.fsk + r.fsex).epsilon(1e-12));
    CHECK(d.gravity_Nm == Approx(r.tau_g_Nm).epsilon(1e-8));
    CHECK(d.km_Nm_per_A == r.km);
    CHECK(d.normalised_inertia == Approx(r.M_As2_per_rad).epsilon(1e-8));
  }
}
