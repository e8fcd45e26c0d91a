// Human torque modes (docs/model.md §1.2): values, signs, seeded reproducibility.
#include "engine/model/human_torque.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace kjosim;

TEST_CASE("Each human torque mode", "[human_torque]") {
  HumanTorqueData d;
  CHECK(HumanTorque(d, 10).torque(1.0, 0.5, 2.0) == 0.0);
  d.mode = HumanTorqueMode::Constant;
  d.constant_Nm = -2.0;
  CHECK(HumanTorque(d, 10).torque(3.0, 0.5, 2.0) == -2.0);
  CHECK(HumanTorque(d, 10).constantPart() == -2.0);
  d.mode = HumanTorqueMode::Sinusoid;
  d.amplitude_Nm = 1.5;
  d.frequency_Hz = 5.0;
  d.phase_deg = 90.0;
  CHECK(HumanTorque(d, 10).torque(0.0, 0, 0) == Approx(1.5));
  CHECK(HumanTorque(d, 10).torque(0.1, 0, 0) == Approx(-1.5));  // half a period at 5 Hz
  CHECK(HumanTorque(d, 10).constantPart() == 0.0);
}

TEST_CASE("Spasticity resists speed above the threshold, symmetrically", "[human_torque]") {
  HumanTorqueData d;
  d.mode = HumanTorqueMode::Spasticity;
  d.spastic_gain_Nms_per_rad = 2.0;
  d.spastic_threshold_deg_s = 30.0;
  const HumanTorque h(d, 10);
  const double th = 30.0 * M_PI / 180.0;
  CHECK(h.torque(0, 0, 0.9 * th) == 0.0);
  CHECK(h.torque(0, 0, th + 1.0) == Approx(-2.0));
  CHECK(h.torque(0, 0, -th - 1.0) == Approx(2.0));
}

TEST_CASE("Spasm pulses: listed onsets, smooth shape, seeded random onsets", "[human_torque]") {
  HumanTorqueData d;
  d.mode = HumanTorqueMode::Spasm;
  d.spasm_amplitude_Nm = 4.0;
  d.spasm_duration_s = 0.5;
  d.spasm_onsets_s = {{1.0}, {3.0}};
  const HumanTorque h(d, 10);
  CHECK(h.torque(0.99, 0, 0) == 0.0);
  CHECK(h.torque(1.25, 0, 0) == Approx(4.0));  // peak at mid-pulse
  CHECK(h.torque(1.0 + 1e-6, 0, 0) < 1e-9);    // starts smoothly (sin^2)
  CHECK(h.torque(1.6, 0, 0) == 0.0);
  CHECK(h.torque(3.1, 0, 0) > 0.0);
  d.spasm_onsets_s.clear();
  d.spasm_rate_per_min = 6.0;
  d.seed = 42;
  const HumanTorque a(d, 600), b(d, 600);
  d.seed = 43;
  const HumanTorque c(d, 600);
  CHECK(a.spasmOnsets() == b.spasmOnsets());
  CHECK(a.spasmOnsets() != c.spasmOnsets());
  // 6 per minute over 10 minutes: 60 expected; Poisson spread sqrt(60) ~ 8.
  CHECK(a.spasmOnsets().size() > 30);
  CHECK(a.spasmOnsets().size() < 90);
}
