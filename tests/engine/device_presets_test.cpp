// Device presets (engine/run/device_presets.h, docs/device.md): "typical" applies exactly the
// values docs/device.md documents, "ideal" is the paper's loop bit for bit, and the default
// scenario and every bundled exercise run with the typical device.
#include "engine/run/device_presets.h"

#include <filesystem>

#include "../support/test_paths.h"
#include "engine/io/io.h"
#include "test_support.h"

using namespace kjosim;

namespace {
/// The table of docs/device.md "The typical device", written out again: the expectation.
struct Documented {
  std::string part, path, value;
};
const std::vector<Documented> kDocumentedTypical = {
    {"encoder", "profile.sensing.encoder_counts_per_rev", "4096"},
    {"noise", "profile.sensing.angle_noise_deg", "0.02"},
    {"velocity_filter", "profile.sensing.velocity_filter_Hz", "50"},
    {"delay", "profile.sensing.delay_periods", "1"},
    {"current_lag", "profile.drive.current_bandwidth_Hz", "500"},
    {"approach", "run.start", "approach"},
    {"chi_floor", "controller.chi_min", "0.01"},
    {"freeze", "controller.adaptation_when_saturated", "freeze"},
};

std::string sessionText(const Scenario& sc) {
  return sessionToJson(sc);
}
}  // namespace

TEST_CASE("the presets: ideal then typical, over the same fields", "[device_presets]") {
  REQUIRE(devicePresets().size() == 2);
  CHECK(devicePresets()[0].token == "ideal");
  CHECK(devicePresets()[1].token == "typical");
  CHECK(devicePresetTokens("|") == "ideal|typical");
  CHECK(findDevicePreset("typical") == &devicePresets()[1]);
  CHECK(findDevicePreset("bogus") == nullptr);
  const auto& ideal = devicePresets()[0].settings;
  const auto& typical = devicePresets()[1].settings;
  REQUIRE(ideal.size() == typical.size());
  for (std::size_t i = 0; i < ideal.size(); ++i) CHECK(ideal[i].path == typical[i].path);
}

TEST_CASE("typical applies exactly the documented values, and nothing else", "[device_presets]") {
  const DevicePreset& typical = *findDevicePreset("typical");
  REQUIRE(typical.settings.size() == kDocumentedTypical.size());
  for (std::size_t i = 0; i < kDocumentedTypical.size(); ++i) {
    CHECK(typical.settings[i].part == kDocumentedTypical[i].part);
    CHECK(typical.settings[i].path == kDocumentedTypical[i].path);
    CHECK(typical.settings[i].value == kDocumentedTypical[i].value);
  }
  const Scenario base = test::defaultScenario();
  Scenario sc = base;
  REQUIRE(applyDevicePreset(typical, sc).empty());
  for (const Documented& d : kDocumentedTypical) {
    CAPTURE(d.path);
    CHECK(scenarioFieldText(sc, d.path) == d.value);
    CHECK(scenarioFieldText(base, d.path) != d.value);  // each setting changes something
  }
  CHECK(sc.profile.sensing.encoder_counts_per_rev == 4096.0);
  CHECK(sc.profile.sensing.angle_noise_deg == 0.02);
  CHECK(sc.profile.sensing.velocity_filter_Hz == 50.0);
  CHECK(sc.profile.sensing.delay_periods == 1);
  CHECK(sc.profile.drive.current_bandwidth_Hz == 500.0);
  CHECK(sc.run.start == StartMode::Approach);
  CHECK(sc.controller.chi_min == 0.01);
  CHECK(sc.controller.adaptation_when_saturated == SaturatedAdaptation::Freeze);
  CHECK(matchingDevicePreset(sc) == &typical);
  // Back to ideal: the scenario file is the one we started from, byte for byte.
  REQUIRE(applyDevicePreset(*findDevicePreset("ideal"), sc).empty());
  CHECK(sessionText(sc) == sessionText(base));
  CHECK(matchingDevicePreset(sc) == findDevicePreset("ideal"));
}

TEST_CASE("ideal on the default scenario is the paper's run, bit for bit", "[device_presets]") {
  const Scenario base = test::defaultScenario();
  Scenario ideal = base;
  REQUIRE(applyDevicePreset(*findDevicePreset("ideal"), ideal).empty());
  std::vector<double> a, b;
  test::runWith(base, [&](const Sample& r) { a.push_back(r.current_A); });
  test::runWith(ideal, [&](const Sample& r) { b.push_back(r.current_A); });
  CHECK(a == b);
}

TEST_CASE("a setting that breaks its field's rule is reported, the others applied",
          "[device_presets]") {
  DevicePreset bad{"bad",
                   "bad",
                   "",
                   {{"a", "controller.chi_min", "5"},
                    {"a", "controller.nope", "1"},
                    {"b", "controller.adaptation_when_saturated", "sometimes"},
                    {"b", "controller.rho", "4"}}};
  Scenario sc = test::defaultScenario();
  const FieldProblems problems = applyDevicePreset(bad, sc);
  REQUIRE(problems.size() == 3);
  CHECK(problems[0].path == "controller.chi_min");
  CHECK(problems[1].path == "controller.nope");
  CHECK(problems[2].rule.find("continue|freeze") != std::string::npos);
  CHECK(sc.controller.rho == 4.0);
  CHECK(sc.controller.chi_min == 0.0);
  CHECK(matchingDevicePreset(sc) == findDevicePreset("ideal"));
}

TEST_CASE("one part of a preset alone", "[device_presets]") {
  const DevicePreset& typical = *findDevicePreset("typical");
  const auto parts = devicePresetParts(typical);
  REQUIRE(parts.size() >= 2);
  for (const std::string& part : parts) {
    CAPTURE(part);
    Scenario sc = test::defaultScenario();
    REQUIRE(applyDevicePreset(typical, sc, {part}).empty());
    for (const Documented& d : kDocumentedTypical) {
      CAPTURE(d.path);
      if (d.part == part) {
        CHECK(scenarioFieldText(sc, d.path) == d.value);
      } else {
        CHECK(scenarioFieldText(sc, d.path) == scenarioFieldText(test::defaultScenario(), d.path));
      }
    }
  }
  Scenario sc = test::defaultScenario();
  const FieldProblems p = applyDevicePreset(typical, sc, {"warp_drive"});
  REQUIRE(p.size() == 1);
  CHECK(p[0].rule.find("is not a part of the typical device") == 0);
}

TEST_CASE("the default scenario and every bundled exercise run with the typical device",
          "[device_presets]") {
  namespace fs = std::filesystem;
  std::vector<std::string> exercises = {""};  // "": the default scenario
  for (const auto& e : fs::directory_iterator(kjosim::test::bundledProfilesDir() + "/trajectories"))
    exercises.push_back(e.path().string());
  std::sort(exercises.begin(), exercises.end());
  REQUIRE(exercises.size() >= 6);
  for (const std::string& path : exercises) {
    CAPTURE(path);
    Scenario sc = test::defaultScenario();
    if (!path.empty()) {
      Problems problems;
      const auto tr = loadTrajectory(path, problems);
      REQUIRE(tr);
      sc.trajectory = *tr;
    }
    REQUIRE(applyDevicePreset(*findDevicePreset("typical"), sc).empty());
    std::optional<Fault> fault;
    const RunMetrics m = runToEnd(sc, &fault);
    CHECK_FALSE(fault);
    CHECK(m.steps == 20001);
    INFO(verdictToken(m.verdict.level));
    CHECK(std::isfinite(m.rms_error_rad));
  }
}

TEST_CASE("an exercise's own start names no device; another start does", "[device_presets]") {
  Scenario sc = test::defaultScenario();
  CHECK(exerciseDefaultStart(sc.trajectory) == StartMode::Paper);
  sc.trajectory.type = TrajectoryType::RampHold;  // any exercise but the paper's sinusoid
  REQUIRE(exerciseDefaultStart(sc.trajectory) == StartMode::Approach);
  // The ideal loop on it, with the approach the exercise brings: still the ideal device (the
  // tuner's report and the GUI's stale-tuning notice said "custom").
  sc.run.start = StartMode::Approach;
  CHECK(matchingDevicePreset(sc) == findDevicePreset("ideal"));
  // The typical device with the exercise's start is typical, as before.
  REQUIRE(applyDevicePreset(*findDevicePreset("typical"), sc).empty());
  CHECK(matchingDevicePreset(sc) == findDevicePreset("typical"));
  // On the paper's sinusoid the approach is not its own start: ideal values with it are custom.
  Scenario paper = test::defaultScenario();
  paper.run.start = StartMode::Approach;
  CHECK(matchingDevicePreset(paper) == nullptr);
}
