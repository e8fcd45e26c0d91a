// The identification of engine/identify/identify.h (docs/identification.md): the bundled
// identification session recorded for every bundled profile with the typical device recovers
// derivePlant()'s J, B, A and tau_g; the intervals cover the truth over seeded noise draws; a
// recording made without our simulator is recovered too; a recording that lacks motion is refused
// with what it lacks.
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <random>

#include "engine/identify/identify.h"
#include "engine/identify/zero_phase.h"
#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/device_presets.h"
#include "engine/run/simulator.h"
#include "test_support.h"

namespace kjosim {
namespace {

Scenario identificationSession() {
  Problems problems;
  auto sc = loadSession(test::bundledProfilesDir() + "/sessions/identification-typical.json",
                        defaultProfileDirs(), problems);
  for (const Problem& p : problems) FAIL_CHECK(p.str());
  REQUIRE(sc);
  return *sc;
}

// The session's exercise and device on `profile`, relaxed (the recording's rule), noise `seed`.
Scenario sessionFor(const Profile& profile, long long seed) {
  Scenario sc = identificationSession();
  const SensingData sensing = sc.profile.sensing;
  const double bandwidth_Hz = sc.profile.drive.current_bandwidth_Hz;
  sc.profile = profile;
  sc.profile.sensing = sensing;
  sc.profile.sensing.noise_seed = seed;
  sc.profile.drive.current_bandwidth_Hz = bandwidth_Hz;
  sc.profile.human_torque = HumanTorqueData{};
  return sc;
}

std::string csvOf(const Scenario& sc) {
  Simulation sim(sc);
  return test::csvOfRun(sim);
}

Recording recordingOf(const Scenario& sc) {
  Problems problems;
  auto rec = parseRecordingCsv(csvOf(sc), "rec.csv", {}, problems);
  for (const Problem& p : problems) FAIL_CHECK(p.str());
  REQUIRE(rec);
  return *rec;
}

// The recording straight from the samples (no CSV text): what the coverage test draws 50 of.
Recording recordingInMemory(const Scenario& sc) {
  Recording rec;
  rec.file = "memory";
  test::runWith(sc, [&](const Sample& r) {
    rec.t_s.push_back(r.t_s);
    rec.theta_rad.push_back(r.theta_meas_rad);
    rec.current_A.push_back(r.current_A);
    rec.saturated.push_back(r.saturated ? 1 : 0);
    rec.stop_contact.push_back(r.stop_contact ? 1 : 0);
  });
  return rec;
}

double relativeError(double estimate, double truth) {
  return std::abs(estimate - truth) / std::abs(truth);
}

std::array<double, 4> truthOf(const Profile& p) {
  const PlantParameters d = derivePlant(p);
  return {d.inertia_kgm2, d.viscous_Nms_per_rad, d.coulomb_Nm, d.gravity_Nm};
}

}  // namespace

TEST_CASE("every bundled profile's plant is recovered from the identification session",
          "[identify]") {
  const char* names[] = {"reference-adult", "large-adult",   "paediatric",
                         "small-elderly",   "spastic-adult", "spasm-episodes"};
  for (const char* name : names) {
    Problems problems;
    auto profile = loadProfile(test::bundledProfilesDir() + "/" + name + ".json", problems);
    REQUIRE(profile);
    const Scenario sc = sessionFor(*profile, 1);
    const Recording rec = recordingOf(sc);
    const IdentifyOutcome out = identifyPlant(rec, identifyOptionsFor(sc.profile));
    INFO(name << ": " << out.refusal);
    REQUIRE(out.fit);
    const std::array<double, 4> truth = truthOf(sc.profile);
    const double tolerance[4] = {0.03, 0.15, 0.20, 0.03};
    for (int j = 0; j < 4; ++j) {
      const ParameterFit& p = out.fit->parameters[static_cast<std::size_t>(j)];
      const double truth_j = truth[static_cast<std::size_t>(j)];
      INFO(p.symbol << " = " << p.value << " in [" << p.low << ", " << p.high << "], truth "
                    << truth_j);
      CHECK(relativeError(p.value, truth_j) < tolerance[j]);
      CHECK(p.low <= truth_j);
      CHECK(truth_j <= p.high);
    }
    CHECK(out.fit->r_squared > 0.999);
    CHECK(out.fit->condition_number < 10.0);
    CHECK(out.fit->samples_used > out.fit->samples_total / 2);
    CHECK(out.fit->warnings.empty());
  }
}

TEST_CASE("a stretch reflex during the recording is named, with its size", "[identify]") {
  Problems problems;
  auto profile = loadProfile(test::bundledProfilesDir() + "/spastic-adult.json", problems);
  REQUIRE(profile);
  Scenario sc = sessionFor(*profile, 1);
  sc.profile.human_torque = profile->human_torque;  // its reflex on: 1.5 N m s/rad above 25 deg/s
  const IdentifyOutcome out = identifyPlant(recordingInMemory(sc), identifyOptionsFor(sc.profile));
  REQUIRE(out.fit);
  CHECK(out.fit->r_squared > 0.999);                // the fit alone looks fine
  CHECK(out.fit->parameters[1].value > 1.5 * 1.4);  // and B holds the reflex
  REQUIRE(out.fit->warnings.size() == 1);
  const std::string& w = out.fit->warnings[0];
  CHECK_THAT(w, Catch::Contains("the damping grows with speed") &&
                    Catch::Contains("stretch reflex (spasticity)"));
  // "... the knee resists X N m s/rad more ...": X within 20 % of the reflex's 1.5.
  const std::size_t at = w.find("resists ");
  REQUIRE(at != std::string::npos);
  CHECK(std::stod(w.substr(at + 8)) == Approx(1.5).epsilon(0.2));
}

TEST_CASE("spasms during the recording are pointed at, not fitted silently", "[identify]") {
  Problems problems;
  auto profile = loadProfile(test::bundledProfilesDir() + "/spasm-episodes.json", problems);
  REQUIRE(profile);
  Scenario sc = sessionFor(*profile, 1);
  sc.profile.human_torque = profile->human_torque;  // its spasms on: not relaxed
  const IdentifyOutcome out = identifyPlant(recordingInMemory(sc), identifyOptionsFor(sc.profile));
  REQUIRE(out.fit);
  REQUIRE(out.fit->warnings.size() == 1);
  CHECK_THAT(out.fit->warnings[0], Catch::Contains("departs from the model") &&
                                       Catch::Contains("a spasm") && Catch::Contains("--from"));
}

TEST_CASE("the 95 % intervals contain the true values in at least 90 % of 50 noise draws",
          "[identify]") {
  const Profile profile = test::referenceAdult();
  const std::array<double, 4> truth = truthOf(profile);
  std::array<int, 4> covered{};
  const int draws = 50;
  for (int seed = 1; seed <= draws; ++seed) {
    const Scenario sc = sessionFor(profile, seed);
    const IdentifyOutcome out =
        identifyPlant(recordingInMemory(sc), identifyOptionsFor(sc.profile));
    INFO("seed " << seed << ": " << out.refusal);
    REQUIRE(out.fit);
    for (std::size_t j = 0; j < 4; ++j) {
      const ParameterFit& p = out.fit->parameters[j];
      if (p.low <= truth[j] && truth[j] <= p.high) ++covered[j];
    }
  }
  for (std::size_t j = 0; j < 4; ++j) {
    INFO("parameter " << j << ": " << covered[j] << " of " << draws);
    CHECK(covered[j] >= 45);
  }
}

namespace {

// The plant of docs/model.md §1 written out here, with its own RK4, its own PD loop on its own
// multisine and its own noise: nothing of Simulation, Plant or Device.
struct OwnKnee {
  double J = 0.42, B = 0.9, A = 0.45, tau_g = 9.5, km = 6.0;
  double accel(double theta, double omega, double i) const {
    const double friction = A * std::tanh(omega / 1e-3);
    return (km * i - B * omega - friction + tau_g * std::cos(theta)) / J;
  }
};

Recording ownRecording(const OwnKnee& knee, unsigned seed) {
  const double h = 1e-3, pi = 3.14159265358979323846, deg = pi / 180.0;
  const auto reference = [&](double t) {  // 60 deg + three tones, and its velocity
    const double f[3] = {0.1, 0.45, 1.2}, a[3] = {25.0, 8.0, 4.0};
    double q = 60.0 * deg, v = 0.0;
    for (int k = 0; k < 3; ++k) {
      q += a[k] * deg * std::sin(2 * pi * f[k] * t + k);
      v += a[k] * deg * 2 * pi * f[k] * std::cos(2 * pi * f[k] * t + k);
    }
    return std::pair<double, double>{q, v};
  };
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.03 * deg);
  Recording rec;
  rec.file = "own.csv";
  double theta = reference(0.0).first, omega = reference(0.0).second;
  for (int n = 0; n <= 30000; ++n) {
    const double t = n * h;
    const double measured = theta + noise(rng);
    const auto [q, v] = reference(t);
    const double i = std::clamp(20.0 * (q - measured) + 1.5 * (v - omega) + knee.B * v / knee.km -
                                    knee.tau_g * std::cos(q) / knee.km,
                                -10.0, 10.0);
    rec.t_s.push_back(t);
    rec.theta_rad.push_back(measured);
    rec.current_A.push_back(i);
    // Classical RK4 over the period, the current held.
    const double sub = h / 10.0;
    for (int k = 0; k < 10; ++k) {
      const double k1t = omega, k1w = knee.accel(theta, omega, i);
      const double k2t = omega + 0.5 * sub * k1w,
                   k2w = knee.accel(theta + 0.5 * sub * k1t, omega + 0.5 * sub * k1w, i);
      const double k3t = omega + 0.5 * sub * k2w,
                   k3w = knee.accel(theta + 0.5 * sub * k2t, omega + 0.5 * sub * k2w, i);
      const double k4t = omega + sub * k3w,
                   k4w = knee.accel(theta + sub * k3t, omega + sub * k3w, i);
      theta += sub / 6.0 * (k1t + 2 * k2t + 2 * k3t + k4t);
      omega += sub / 6.0 * (k1w + 2 * k2w + 2 * k3w + k4w);
    }
  }
  return rec;
}

}  // namespace

TEST_CASE("a recording made without our simulator is recovered", "[identify]") {
  const OwnKnee knee;
  IdentifyOptions options;
  options.km_Nm_per_A = knee.km;
  options.i_max_A = 10.0;
  options.startup_s = 1.0;
  const IdentifyOutcome out = identifyPlant(ownRecording(knee, 7), options);
  INFO(out.refusal);
  REQUIRE(out.fit);
  const double truth[4] = {knee.J, knee.B, knee.A, knee.tau_g};
  const double tolerance[4] = {0.03, 0.15, 0.20, 0.03};
  for (std::size_t j = 0; j < 4; ++j) {
    const ParameterFit& p = out.fit->parameters[j];
    INFO(p.symbol << " = " << p.value << " in [" << p.low << ", " << p.high << "], truth "
                  << truth[j]);
    CHECK(relativeError(p.value, truth[j]) < tolerance[j]);
    CHECK(p.low <= truth[j]);
    CHECK(truth[j] <= p.high);
  }
}

namespace {

// A recording of a given angle curve with the current the model asks for (no noise).
Recording modelRecording(const std::function<double(double)>& theta_of, double seconds) {
  const OwnKnee knee;
  Recording rec;
  rec.file = "made.csv";
  const double h = 1e-3;
  for (int n = 0; n * h <= seconds; ++n) {
    const double t = n * h;
    const double q = theta_of(t);
    const double v = (theta_of(t + 1e-5) - theta_of(t - 1e-5)) / 2e-5;
    const double a = (theta_of(t + 1e-4) - 2 * q + theta_of(t - 1e-4)) / 1e-8;
    rec.t_s.push_back(t);
    rec.theta_rad.push_back(q);
    rec.current_A.push_back(
        (knee.J * a + knee.B * v + knee.A * (v > 0 ? 1 : -1) - knee.tau_g * std::cos(q)) / knee.km);
  }
  return rec;
}

IdentifyOptions ownOptions() {
  IdentifyOptions o;
  o.km_Nm_per_A = OwnKnee{}.km;
  o.i_max_A = 100.0;
  return o;
}

}  // namespace

TEST_CASE("a recording that lacks motion is refused with what it lacks", "[identify]") {
  const double deg = 3.14159265358979323846 / 180.0;
  SECTION("slowly one way: only flexion") {
    const IdentifyOutcome out = identifyPlant(
        modelRecording([&](double t) { return (30.0 + 8.0 * t) * deg; }, 8.0), ownOptions());
    CHECK_FALSE(out.fit);
    CHECK_THAT(out.refusal, Catch::Contains("moves only in flexion") &&
                                Catch::Contains("record both directions"));
  }
  SECTION("both ways but slowly") {
    const IdentifyOutcome out = identifyPlant(
        modelRecording([&](double t) { return (60.0 + 30.0 * std::sin(0.3 * t)) * deg; }, 40.0),
        ownOptions());
    CHECK_FALSE(out.fit);
    CHECK_THAT(out.refusal, Catch::Contains("never moves fast"));
  }
  SECTION("fast, but over a small range") {
    const IdentifyOutcome out = identifyPlant(
        modelRecording([&](double t) { return (60.0 + 5.0 * std::sin(12.0 * t)) * deg; }, 20.0),
        ownOptions());
    CHECK_FALSE(out.fit);
    CHECK_THAT(out.refusal, Catch::Contains("covers only"));
  }
  SECTION("a current of the wrong sign is no knee") {
    Recording rec = modelRecording(
        [&](double t) {
          return (60.0 + 30.0 * std::sin(1.3 * t) + 10.0 * std::sin(5.1 * t)) * deg;
        },
        30.0);
    const IdentifyOutcome good = identifyPlant(rec, ownOptions());
    REQUIRE(good.fit);
    for (double& i : rec.current_A) i = -i;
    const IdentifyOutcome out = identifyPlant(rec, ownOptions());
    CHECK_FALSE(out.fit);
    CHECK_THAT(out.refusal, Catch::Contains("not physically possible"));
  }
  SECTION("a gap in the sampling") {
    Recording rec =
        modelRecording([&](double t) { return (60.0 + 30.0 * std::sin(2.0 * t)) * deg; }, 10.0);
    for (std::size_t k = 5000; k < rec.t_s.size(); ++k) rec.t_s[k] += 0.25;
    const IdentifyOutcome out = identifyPlant(rec, ownOptions());
    CHECK_FALSE(out.fit);
    CHECK_THAT(out.refusal,
               Catch::Contains("not sampled uniformly") && Catch::Contains("t = 4.999 s"));
  }
}

TEST_CASE("what is left out is counted by its reason, and the window is honoured", "[identify]") {
  const Scenario sc = sessionFor(test::referenceAdult(), 3);
  const Recording rec = recordingInMemory(sc);
  IdentifyOptions options = identifyOptionsFor(sc.profile);
  const IdentifyOutcome whole = identifyPlant(rec, options);
  REQUIRE(whole.fit);
  const auto& left = whole.fit->left_out;
  CHECK(left[static_cast<std::size_t>(LeftOut::Startup)] == 3000);  // 3 s at 1 kHz
  CHECK(left[static_cast<std::size_t>(LeftOut::Slow)] > 0);
  CHECK(left[static_cast<std::size_t>(LeftOut::Window)] == 0);
  long long sum = whole.fit->samples_used;
  for (long long c : left) sum += c;
  CHECK(sum == whole.fit->samples_total);
  options.from_s = 10.0;
  options.to_s = 30.0;
  const IdentifyOutcome part = identifyPlant(rec, options);
  REQUIRE(part.fit);
  CHECK(part.fit->left_out[static_cast<std::size_t>(LeftOut::Startup)] == 0);
  CHECK(part.fit->left_out[static_cast<std::size_t>(LeftOut::Window)] ==
        whole.fit->samples_total - 20001);
  for (std::size_t k = 0; k < rec.t_s.size(); ++k) {
    if (part.fit->used[k]) REQUIRE((rec.t_s[k] >= 10.0 && rec.t_s[k] <= 30.0));
  }
  std::atomic<bool> cancel{true};
  CHECK(identifyPlant(rec, options, &cancel).refusal == "cancelled");
}

TEST_CASE("the identified profile carries the estimates, the record and where they came from",
          "[identify]") {
  const Scenario sc = sessionFor(test::referenceAdult(), 1);
  Recording rec = recordingInMemory(sc);
  rec.file = "/some/folder/knee-2026-12-24.csv";
  rec.sha256 = std::string(64, 'a');
  const IdentifyOutcome out = identifyPlant(rec, identifyOptionsFor(sc.profile));
  REQUIRE(out.fit);
  const IdentificationRecord r = identificationRecord(*out.fit, rec, 8.0, "2026-12-24");
  CHECK(r.recording == "knee-2026-12-24.csv");
  CHECK(r.inertia_kgm2.value == out.fit->parameters[0].value);
  CHECK(r.gravity_Nm.high == out.fit->parameters[3].high);
  CHECK(r.samples_used + r.samples_left_out == out.fit->samples_total);
  CHECK(r.fit_trace.size() <= kMaxFitTraceRows);
  CHECK(r.fit_trace.size() > 300);
  for (const auto& row : r.fit_trace) REQUIRE(std::isfinite(row[2]));
  CHECK(checkFields(r).empty());
  const Profile p = identifiedProfile(sc.profile, r);
  const PlantParameters d = derivePlant(p);
  CHECK(d.inertia_kgm2 == r.inertia_kgm2.value);
  CHECK(d.viscous_Nms_per_rad == r.viscous_Nms_per_rad.value);
  CHECK(d.coulomb_Nm == r.coulomb_Nm.value);
  CHECK(d.gravity_Nm == r.gravity_Nm.value);
  REQUIRE(p.identification);
  CHECK(p.identification->recording_sha256 == rec.sha256);
  CHECK_THAT(p.description, Catch::Contains("knee-2026-12-24.csv") &&
                                Catch::Contains("2026-12-24") && Catch::Contains("aaaaaaaa"));
  CHECK(checkFields(p).empty());
  // A long name of non-ASCII letters is cut between characters, within the name's 80.
  Profile umlauts = sc.profile;
  umlauts.name = "";
  for (int k = 0; k < 70; ++k) umlauts.name += "\xC3\xBC";  // 70 u-umlauts, 140 bytes
  const Profile cut = identifiedProfile(umlauts, r);
  CHECK(checkFields(cut).empty());
  CHECK(cut.name.size() == 2 * 67 + std::string(" (identified)").size());
}

TEST_CASE("the zero-phase low-pass keeps a slow tone's phase and a straight line", "[identify]") {
  const double h = 1e-3, pi = 3.14159265358979323846;
  std::vector<double> line(2000), tone(4000);
  for (std::size_t k = 0; k < line.size(); ++k) line[k] = 0.3 + 0.002 * static_cast<double>(k);
  const std::vector<double> line_f = zeroPhaseLowPass(line, h, 5.0);
  for (std::size_t k = 0; k < line.size(); ++k) REQUIRE(line_f[k] == Approx(line[k]).margin(1e-5));
  for (std::size_t k = 0; k < tone.size(); ++k) tone[k] = std::sin(2 * pi * 1.0 * k * h);
  const std::vector<double> tone_f = zeroPhaseLowPass(tone, h, 10.0);
  // |H|^2 of a second-order Butterworth at f / fc = 0.1: 1 / (1 + 0.1^4); no phase.
  for (std::size_t k = 1000; k < 3000; ++k)
    REQUIRE(tone_f[k] == Approx(tone[k] / (1.0 + 1e-4)).margin(2e-4));
  // The bandwidth is a scale for the cutoff: a 4 s tone's leakage puts 99 % a little above it.
  CHECK(motionBandwidth_Hz(tone, h, 0.99) == Approx(1.0).epsilon(0.25));
}

}  // namespace kjosim
