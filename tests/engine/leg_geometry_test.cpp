#include "engine/model/leg_geometry.h"

#include <catch2/catch.hpp>
#include <cmath>

using kjosim::angleOfPoint;
using kjosim::anklePoint;
using kjosim::legGeometry;
using kjosim::Profile;
using kjosim::toePoint;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("the leg's proportions come from the profile, the shank from the plant",
          "[leg_geometry]") {
  Profile p;
  p.patient.height_m = 1.80;
  auto leg = legGeometry(p);
  CHECK(leg.thigh_m == Approx(0.245 * 1.80));
  CHECK(leg.shank_m == Approx(0.246 * 1.80));
  CHECK(leg.foot_m == Approx(0.152 * 1.80));
  p.patient.shank_length_m = 0.5;
  CHECK(legGeometry(p).shank_m == 0.5);
  CHECK(legGeometry(p).orthosis_m == p.orthosis.length_m);
}

TEST_CASE("theta 0 points forward, 90 deg down, 120 deg back under the seat", "[leg_geometry]") {
  Profile p;
  const auto leg = legGeometry(p);
  CHECK(anklePoint(leg, 0.0).x_m == Approx(leg.shank_m));
  CHECK(anklePoint(leg, 0.0).y_m == Approx(0.0).margin(1e-12));
  CHECK(anklePoint(leg, kPi / 2).x_m == Approx(0.0).margin(1e-12));
  CHECK(anklePoint(leg, kPi / 2).y_m == Approx(-leg.shank_m));
  CHECK(anklePoint(leg, 2 * kPi / 3).x_m < 0.0);
  // Hanging, the toe is ahead of the ankle and below it.
  CHECK(toePoint(leg, kPi / 2).x_m > 0.0);
  CHECK(toePoint(leg, kPi / 2).y_m < anklePoint(leg, kPi / 2).y_m);
  for (double deg : {0.0, 30.0, 90.0, 119.0})
    CHECK(angleOfPoint(anklePoint(leg, deg * kPi / 180)) == Approx(deg * kPi / 180));
}
