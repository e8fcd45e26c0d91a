// Therapy protocols (docs/protocols.md): the expansion (durations, counts, progression, C2 at
// every junction), the per-block and per-set metrics and verdicts against independent
// computations, the controller's state carried over, skips, places in words, the checks.
#include "engine/model/protocol.h"

#include <cmath>

#include "engine/model/protocol_reference.h"
#include "engine/run/simulator.h"
#include "test_support.h"

using namespace kjosim;
using Catch::Matchers::Contains;

namespace {
constexpr double kDeg = M_PI / 180.0;

TrajectorySpec cpm() {  // 0-60 deg, 10 s a cycle, starting at rest at 0 deg... almost: a > 0
  TrajectorySpec s;
  s.name = "CPM";
  s.type = TrajectoryType::Sinusoid;
  s.offset_deg = 30.0;
  s.amplitude_deg = 30.0;
  s.frequency_Hz = 0.1;
  s.phase_deg = -90.0;
  return s;
}

TrajectorySpec extension() {  // 90 -> 20 -> 90 deg in 8 s, repeating
  TrajectorySpec s;
  s.name = "Seated extension";
  s.type = TrajectoryType::Waypoints;
  s.waypoints = {{0.0, 90.0}, {2.5, 20.0}, {3.5, 20.0}, {6.0, 90.0}, {8.0, 90.0}};
  s.repeat = true;
  return s;
}

TrajectorySpec stretch() {  // ramp and hold, one cycle: finite, ends as it starts
  TrajectorySpec s;
  s.name = "Stretch";
  s.type = TrajectoryType::RampHold;
  s.start_deg = 60.0;
  s.target_deg = 100.0;
  s.ramp_s = 3.0;
  s.hold_s = 2.0;
  s.rest_s = 1.0;
  s.repetitions = 1;
  return s;
}

TrajectorySpec lift() {  // finite and open: 30 -> 60 deg, a move between two reps
  TrajectorySpec s;
  s.name = "Lift";
  s.type = TrajectoryType::Waypoints;
  s.waypoints = {{0.0, 30.0}, {2.0, 60.0}};
  return s;
}

ProtocolBlock block(TrajectorySpec ex, long long sets, long long reps, double rest_s,
                    RestMode mode = RestMode::Hold) {
  ProtocolBlock b;
  b.exercise = std::move(ex);
  b.sets = sets;
  b.reps = reps;
  b.rest_s = rest_s;
  b.rest = mode;
  return b;
}

ProtocolSpec threeBlocks() {
  ProtocolSpec p;
  p.name = "Test session";
  ProtocolBlock a = block(cpm(), 3, 2, 5.0, RestMode::ReturnToRest);
  a.range_step_deg = 5.0;
  a.range_max_deg = 68.0;
  a.speed_first_percent = 100.0;
  a.speed_last_percent = 120.0;
  ProtocolBlock b = block(extension(), 2, 2, 4.0);
  b.speed_first_percent = 80.0;
  b.speed_last_percent = 110.0;
  p.blocks = {a, b, block(stretch(), 1, 2, 0.0), block(lift(), 2, 2, 3.0)};
  return p;
}

Scenario protocolScenario(const ProtocolSpec& spec) {
  Scenario sc = test::defaultScenario();
  sc.run.start = StartMode::Approach;
  sc.protocol = spec;
  fitRunToProtocol(sc);
  return sc;
}

double exerciseLength(const ProtocolPlan& plan, int block, int set) {
  double sum = 0.0;
  for (const auto& s : plan.segments()) {
    if (s.block == block && s.set == set && s.phase == ProtocolPhase::Exercise)
      sum += s.t_end_s - s.t_begin_s;
  }
  return sum;
}
}  // namespace

TEST_CASE("Expansion: sets, reps, rests, progression and durations", "[protocol]") {
  const Profile profile = test::referenceAdult();
  const ProtocolSpec spec = threeBlocks();
  REQUIRE(checkProtocol(spec, profile).empty());
  const ProtocolPlan plan = expandProtocol(spec, profile);
  REQUIRE(plan.blocks().size() == 4);

  // Block 1: three sets of two 10 s cycles at 100, 110, 120 % speed; range 0-60, 65, 68 (capped).
  const auto& cpm_sets = plan.blocks()[0].sets;
  REQUIRE(cpm_sets.size() == 3);
  const double speeds[] = {100.0, 110.0, 120.0}, highs[] = {60.0, 65.0, 68.0};
  for (int k = 0; k < 3; ++k) {
    CHECK(cpm_sets[k].speed_percent == Approx(speeds[k]));
    CHECK(cpm_sets[k].low_deg == Approx(0.0).margin(1e-9));
    CHECK(cpm_sets[k].high_deg == Approx(highs[k]));
    CHECK(cpm_sets[k].reps == 2);
    CHECK(cpm_sets[k].rep_s == Approx(10.0 / (speeds[k] / 100.0)));
    CHECK(exerciseLength(plan, 0, k) == Approx(2.0 * 10.0 / (speeds[k] / 100.0)));
  }
  // The peak of set 2 is 65 deg: the range is mapped, not clipped.
  const auto& segs = plan.segments();
  double peak = 0.0;
  for (const auto& s : segs) {
    if (s.block != 0 || s.set != 1 || s.phase != ProtocolPhase::Exercise) continue;
    for (double t = s.t_begin_s; t <= s.t_end_s; t += 1e-3)
      peak = std::max(peak, plan.reference().sample(t).angle_rad / kDeg);
  }
  CHECK(peak == Approx(65.0).epsilon(1e-6));

  // Rests: 5 s at the 90 deg rest angle (return_to_rest) after sets 1 and 2 of block 1, 4 s held
  // at the last angle in block 2; none after a block's last set, none with rest_s = 0.
  int rests = 0;
  for (const auto& s : segs) {
    if (s.phase != ProtocolPhase::Rest) continue;
    ++rests;
    const double length = s.t_end_s - s.t_begin_s;
    const double angle = plan.reference().sample(0.5 * (s.t_begin_s + s.t_end_s)).angle_rad / kDeg;
    if (s.block == 0) {
      CHECK(length == Approx(5.0));
      CHECK(angle == Approx(profile.patient.rest_angle_deg));
    } else {
      CHECK(s.block != 2);
      CHECK(length == Approx(s.block == 1 ? 4.0 : 3.0));
    }
  }
  CHECK(rests == 2 + 1 + 1);
  // Block 2's speed: 80 % then 110 % of an 8 s cycle.
  CHECK(exerciseLength(plan, 1, 0) == Approx(2.0 * 8.0 / 0.8));
  CHECK(exerciseLength(plan, 1, 1) == Approx(2.0 * 8.0 / 1.1));
  // The open exercise: two one-rep segments per set with a move between them.
  int lift_exercises = 0, lift_moves = 0;
  for (const auto& s : segs) {
    if (s.block != 3 || s.set != 0) continue;
    lift_exercises += s.phase == ProtocolPhase::Exercise;
    lift_moves += s.phase == ProtocolPhase::Move;
  }
  CHECK(lift_exercises == 2);
  CHECK(lift_moves >= 1);
  // The closed finite exercise: one segment of two cycles, no move between them.
  for (const auto& s : segs) {
    if (s.block == 2 && s.phase == ProtocolPhase::Exercise) CHECK(s.reps == 2);
  }

  // Segments tile [0, duration]; blocks tile it too, each set inside its block.
  CHECK(segs.front().t_begin_s == 0.0);
  for (std::size_t i = 1; i < segs.size(); ++i) CHECK(segs[i].t_begin_s == segs[i - 1].t_end_s);
  CHECK(segs.back().t_end_s == plan.duration_s());
  CHECK(plan.blocks().front().t_begin_s == 0.0);
  for (std::size_t b = 1; b < plan.blocks().size(); ++b)
    CHECK(plan.blocks()[b].t_begin_s == plan.blocks()[b - 1].t_end_s);
  CHECK(plan.blocks().back().t_end_s == plan.duration_s());
  for (const auto& b : plan.blocks()) {
    for (const auto& s : b.sets) {
      CHECK(s.t_begin_s >= b.t_begin_s);
      CHECK(s.t_end_s <= b.t_end_s);
      CHECK(s.t_end_s > s.t_begin_s);
    }
  }
  // The session ends at rest.
  const Reference end = plan.reference().sample(plan.duration_s());
  CHECK(end.velocity_rad_s == 0.0);
  CHECK(end.acceleration_rad_s2 == 0.0);
  // Same protocol, same plan, bit for bit.
  const ProtocolPlan again = expandProtocol(spec, profile);
  CHECK(again.duration_s() == plan.duration_s());
  for (double t = 0.0; t < plan.duration_s(); t += 0.7)
    CHECK(again.reference().sample(t).angle_rad == plan.reference().sample(t).angle_rad);
}

TEST_CASE("Expansion: angle, velocity and acceleration continuous at every junction",
          "[protocol]") {
  const Profile profile = test::referenceAdult();
  const ProtocolPlan plan = expandProtocol(threeBlocks(), profile);
  const auto& pieces = static_cast<const ProtocolReference&>(plan.reference()).pieces();
  REQUIRE(pieces.size() == plan.segments().size());
  REQUIRE(pieces.size() > 20);
  for (std::size_t i = 1; i < pieces.size(); ++i) {
    const auto& a = pieces[i - 1];
    INFO("junction " << i << " at t = " << pieces[i].t_begin_s << " s");
    const Reference left = ProtocolReference::sampleAt(a, a.t_end_s - a.t_begin_s);
    const Reference right = ProtocolReference::sampleAt(pieces[i], 0.0);
    CHECK(std::fabs(left.angle_rad - right.angle_rad) < 1e-9);
    CHECK(std::fabs(left.velocity_rad_s - right.velocity_rad_s) < 1e-9);
    CHECK(std::fabs(left.acceleration_rad_s2 - right.acceleration_rad_s2) < 1e-9);
  }
  // And within the motion limits and 0-120 deg over the whole session.
  CHECK(checkLimits(plan.reference(), profile.limits, plan.duration_s(), 1e-3).empty());
}

TEST_CASE("A block's metrics and verdict match an independent computation", "[protocol]") {
  const Scenario sc = protocolScenario(threeBlocks());
  REQUIRE(checkScenario(sc).empty());
  std::vector<Sample> rows;
  Simulation sim(sc);
  while (sim.advance()) rows.push_back(sim.sample());
  REQUIRE_FALSE(sim.fault());
  const RunMetrics m = sim.metrics();
  REQUIRE(m.blocks.size() == 4);
  const double startup_end = sc.run.approach_s;
  auto recompute = [&](const PartMetrics& part, bool last) {
    ClinicalLimits limits = sc.profile.clinical;
    limits.startup_s = std::max(startup_end, part.t_begin_s);
    MetricsAccumulator acc(sc.run.dt_s, sc.run.reach_tolerance, sc.run.reach_hold_s);
    VerdictJudge judge(limits, sc.profile.drive.i_max_A, sc.run.dt_s, part.t_begin_s == 0.0);
    for (const Sample& r : rows) {
      if (r.t_s < part.t_begin_s || (!last && r.t_s >= part.t_end_s)) continue;
      acc.add(r.t_s, r.error_rad, r.surface_rad_s, r.current_A, r.saturated, r.stop_contact);
      judge.add(r.t_s, r.theta_rad, r.error_rad, r.current_A, r.saturated, r.stop_contact);
    }
    RunMetrics out = acc.snapshot(Eigen::VectorXd::Zero(1), std::nullopt);
    out.verdict = judge.verdict(true);
    return out;
  };
  for (std::size_t b = 0; b < m.blocks.size(); ++b) {
    const BlockMetrics& bm = m.blocks[b];
    INFO("block " << b);
    REQUIRE(bm.whole.ran);
    const RunMetrics want = recompute(bm.whole, b + 1 == m.blocks.size());
    CHECK(bm.whole.metrics.steps == want.steps);
    CHECK(bm.whole.metrics.rms_error_rad == want.rms_error_rad);
    CHECK(bm.whole.metrics.max_error_rad == want.max_error_rad);
    CHECK(bm.whole.metrics.peak_current_A == want.peak_current_A);
    CHECK(bm.whole.metrics.chattering_index_A_per_s == want.chattering_index_A_per_s);
    CHECK(bm.whole.metrics.verdict.level == want.verdict.level);
    CHECK(bm.whole.metrics.verdict.reasons.size() == want.verdict.reasons.size());
    for (std::size_t k = 0; k < bm.sets.size(); ++k) {
      INFO("set " << k);
      REQUIRE(bm.sets[k].ran);
      const bool last = b + 1 == m.blocks.size() && k + 1 == bm.sets.size();
      const RunMetrics ws = recompute(bm.sets[k], last);
      CHECK(bm.sets[k].metrics.steps == ws.steps);
      CHECK(bm.sets[k].metrics.rms_error_rad == ws.rms_error_rad);
      CHECK(bm.sets[k].metrics.verdict.level == ws.verdict.level);
    }
  }
  // Every row is in exactly one block.
  long long steps = 0;
  for (const auto& bm : m.blocks) steps += bm.whole.metrics.steps;
  CHECK(steps == m.steps);
  // The session's verdict is no better than its worst block's.
  VerdictLevel worst = VerdictLevel::Ok;
  for (const auto& bm : m.blocks) worst = std::max(worst, bm.whole.metrics.verdict.level);
  CHECK(m.verdict.level >= worst);
  // Reasons say where they happened.
  for (const auto& r : m.verdict.reasons) CHECK_THAT(r.where, Contains("t = "));
}

TEST_CASE("The first block as designed runs as the exercise alone, bit for bit", "[protocol]") {
  ProtocolSpec spec;
  spec.blocks = {block(extension(), 1, 3, 0.0), block(cpm(), 1, 1, 0.0)};
  Scenario sc = protocolScenario(spec);
  const RunMetrics m = runToEnd(sc);
  const PartMetrics& first = m.blocks.front().whole;
  // The exercise alone, in a run of its own as long as the session (the fractional memory's
  // kernel is fitted to the run's length: same length, same bits), over the block's rows.
  Scenario alone = test::defaultScenario();
  alone.run.start = StartMode::Approach;
  alone.trajectory = extension();
  alone.run.duration_s = sc.run.duration_s;
  Simulation sim(alone);
  long long rows = 0;
  while (sim.advance()) {
    if (sim.sample().t_s >= first.t_end_s) break;  // the block's window is half-open
    ++rows;
  }
  // Rebuild the alone run's metrics over the same rows (the run itself has one more row).
  Simulation again(alone);
  MetricsAccumulator acc(alone.run.dt_s, alone.run.reach_tolerance, alone.run.reach_hold_s);
  for (long long n = 0; n < rows && again.advance(); ++n) {
    const Sample& r = again.sample();
    acc.add(r.t_s, r.error_rad, r.surface_rad_s, r.current_A, r.saturated, r.stop_contact);
  }
  const RunMetrics want = acc.snapshot(Eigen::VectorXd::Zero(1), std::nullopt);
  CHECK(first.metrics.steps == want.steps);
  CHECK(first.metrics.rms_error_rad == want.rms_error_rad);
  CHECK(first.metrics.max_error_rad == want.max_error_rad);
  CHECK(first.metrics.peak_current_A == want.peak_current_A);
}

TEST_CASE("The controller's state carries over from block to block", "[protocol]") {
  const Scenario sc = protocolScenario(threeBlocks());
  Simulation sim(sc);
  const auto plan = sim.protocolPlan();
  REQUIRE(plan);
  std::vector<std::array<double, 5>> first_psi(plan->blocks().size());
  std::vector<bool> seen(plan->blocks().size(), false);
  std::array<double, 5> psi0{};
  bool have0 = false;
  while (sim.advance()) {
    const Sample& r = sim.sample();
    if (!have0) psi0 = r.psi, have0 = true;
    for (std::size_t b = 1; b < plan->blocks().size(); ++b) {
      const double t_begin = sc.run.approach_s + plan->blocks()[b].t_begin_s;
      if (!seen[b] && r.t_s >= t_begin) {
        first_psi[b] = r.psi;
        seen[b] = true;
      }
    }
  }
  const RunMetrics m = sim.metrics();
  const std::size_t n = static_cast<std::size_t>(sim.regressorSize());
  for (std::size_t b = 1; b < m.blocks.size(); ++b) {
    INFO("block " << b + 1);
    REQUIRE(seen[b]);
    const Eigen::VectorXd& end_before = m.blocks[b - 1].whole.metrics.final_psi;
    REQUIRE(static_cast<std::size_t>(end_before.size()) == n);
    bool moved = false;
    for (std::size_t j = 0; j < n; ++j) {
      // The estimate a block starts with is the one the block before ended with: no reset.
      CHECK(first_psi[b][j] == end_before(static_cast<Eigen::Index>(j)));
      moved = moved || first_psi[b][j] != psi0[j];
    }
    CHECK(moved);
  }
}

TEST_CASE("Skips: a rest, a set, the session; the reference stays C2 through them", "[protocol]") {
  const Profile profile = test::referenceAdult();
  const ProtocolPlan plan = expandProtocol(threeBlocks(), profile);
  const auto& segs = plan.segments();
  auto first = [&](ProtocolPhase phase, int block) {
    for (const auto& s : segs) {
      if (s.phase == phase && s.block == block) return s;
    }
    FAIL("no such segment");
    return segs.front();
  };
  auto continuous = [&](const ProtocolPlan& a, const ProtocolPlan& b, double t) {
    const Reference x = a.reference().sample(t), y = b.reference().sample(t);
    CHECK(std::fabs(x.angle_rad - y.angle_rad) < 1e-9);
    CHECK(std::fabs(x.velocity_rad_s - y.velocity_rad_s) < 1e-9);
    CHECK(std::fabs(x.acceleration_rad_s2 - y.acceleration_rad_s2) < 1e-9);
    for (double before = t - 2.0; before < t; before += 0.25) {
      CHECK(a.reference().sample(before).angle_rad == b.reference().sample(before).angle_rad);
    }
  };

  SECTION("Skip rest, 1 s into block 1's first 5 s rest: the next set starts about 4 s sooner") {
    const ProtocolSegment rest = first(ProtocolPhase::Rest, 0);
    const double t = rest.t_begin_s + 1.0;
    CHECK(skipRefusal(plan, t, ProtocolSkip::Rest).empty());
    const ProtocolPlan next = skipAhead(plan, t, ProtocolSkip::Rest, profile.limits);
    continuous(plan, next, t);
    CHECK(next.duration_s() < plan.duration_s() - 3.0);
    CHECK(next.locate(t + 0.01).phase == ProtocolPhase::Move);
    CHECK(next.blocks()[0].sets[1].reps == 2);
    CHECK(checkLimits(next.reference(), profile.limits, next.duration_s(), 1e-3).empty());
    // The later sets and blocks are untouched, only sooner.
    const double shift = plan.duration_s() - next.duration_s();
    CHECK(next.blocks()[2].t_begin_s == Approx(plan.blocks()[2].t_begin_s - shift));
  }
  SECTION("Skip rest outside a rest is refused with its reason; the plan is unchanged") {
    const ProtocolSegment ex = first(ProtocolPhase::Exercise, 1);
    const double t = ex.t_begin_s + 0.5;
    CHECK_THAT(skipRefusal(plan, t, ProtocolSkip::Rest), Contains("no rest"));
    CHECK(skipAhead(plan, t, ProtocolSkip::Rest, profile.limits).duration_s() == plan.duration_s());
    CHECK_THAT(skipRefusal(plan, first(ProtocolPhase::Rest, 1).t_begin_s + 0.1, ProtocolSkip::Set),
               Contains("Skip rest"));
    CHECK_THAT(skipRefusal(plan, plan.duration_s() + 1.0, ProtocolSkip::Session),
               Contains("ended"));
  }
  SECTION("Skip set, in the middle of a set: on to the rest after it, the set cut short") {
    const ProtocolSegment ex = first(ProtocolPhase::Exercise, 1);
    const double t = ex.t_begin_s + 3.3;  // moving: the move starts from a moving reference
    const ProtocolPlan next = skipAhead(plan, t, ProtocolSkip::Set, profile.limits);
    continuous(plan, next, t);
    const ProtocolPlace p = next.locate(next.blocks()[1].sets[0].t_end_s + 0.01);
    CHECK(p.phase == ProtocolPhase::Rest);
    CHECK(p.block == 1);
    CHECK(next.blocks()[1].sets[0].t_end_s < plan.blocks()[1].sets[0].t_end_s);
    CHECK(checkLimits(next.reference(), profile.limits, next.duration_s(), 1e-3).empty());
  }
  SECTION("Stop session: to rest where the knee is, and the end") {
    const double t = first(ProtocolPhase::Exercise, 0).t_begin_s + 2.0;
    const ProtocolPlan next = skipAhead(plan, t, ProtocolSkip::Session, profile.limits);
    continuous(plan, next, t);
    CHECK(next.duration_s() < t + 30.0);
    const Reference end = next.reference().sample(next.duration_s());
    CHECK(end.velocity_rad_s == 0.0);
    CHECK(end.angle_rad == Approx(plan.reference().sample(t).angle_rad));
    // The blocks never reached have empty windows at the end.
    CHECK(next.blocks()[3].t_begin_s == next.blocks()[3].t_end_s);
  }
}

TEST_CASE("Skips in a run: the run ends sooner, the parts follow the new plan", "[protocol]") {
  Scenario sc = protocolScenario(threeBlocks());
  Simulation sim(sc);
  const long long planned = sim.plannedSteps();
  CHECK_THAT(sim.skipProtocol(ProtocolSkip::Rest), Contains("approach"));
  const auto plan = sim.protocolPlan();
  const double rest_begin = [&] {
    for (const auto& s : plan->segments()) {
      if (s.phase == ProtocolPhase::Rest) return s.t_begin_s;
    }
    return 0.0;
  }();
  while (sim.time_s() < sc.run.approach_s + rest_begin + 1.0 && sim.advance()) {
  }
  CHECK(sim.skipProtocol(ProtocolSkip::Rest).empty());
  REQUIRE(sim.appliedSkips().size() == 1);
  CHECK(sim.appliedSkips()[0].what == ProtocolSkip::Rest);
  CHECK(sim.plannedSteps() < planned - 3000);
  CHECK(sim.protocolPlan() != plan);
  CHECK_THAT(sim.skipProtocol(ProtocolSkip::Rest), Contains("no rest"));
  while (sim.advance()) {
  }
  REQUIRE_FALSE(sim.fault());
  CHECK(sim.stepsDone() == sim.plannedSteps());
  const RunMetrics m = sim.metrics();
  long long steps = 0;
  for (const auto& b : m.blocks) {
    CHECK(b.whole.ran);
    steps += b.whole.metrics.steps;
  }
  CHECK(steps == m.steps);
  CHECK(sim.skipProtocol(ProtocolSkip::Session) == "the session has ended");
  Simulation plain(test::shortDefaultScenario(0.1));
  CHECK(plain.skipProtocol(ProtocolSkip::Set) == "not a protocol run");
}

TEST_CASE("Places in words, clock text", "[protocol]") {
  CHECK(clockText(0.0) == "0:00");
  CHECK(clockText(872.9) == "14:32");
  CHECK(clockText(3725.0) == "1:02:05");
  const Profile profile = test::referenceAdult();
  const ProtocolPlan plan = expandProtocol(threeBlocks(), profile);
  CHECK(describePlace(plan, 1.0, 3.0) == "approach, t = 0:01");
  CHECK(describePlace(plan, 3.0 + 12.0, 3.0) == "block 1 (CPM), set 1, rep 2, t = 0:15");
  const auto& rest = plan.segments()[2];
  REQUIRE(rest.phase == ProtocolPhase::Rest);
  CHECK_THAT(describePlace(plan, 3.0 + rest.t_begin_s + 0.5, 3.0),
             Contains("block 1 (CPM), rest after set 1"));
  CHECK_THAT(describePlace(plan, 3.0 + plan.duration_s() + 1.0, 3.0), Contains("after the end"));
  // The open exercise (block 4) has a segment a rep: the second one is rep 2, in either set.
  int lift_segments = 0;
  for (const auto& s : plan.segments()) {
    if (s.block != 3 || s.phase != ProtocolPhase::Exercise) continue;
    CHECK(plan.locate(0.5 * (s.t_begin_s + s.t_end_s)).rep == lift_segments % 2);
    ++lift_segments;
  }
  CHECK(lift_segments == 4);
  // A move into a set, and the move out of one (into the rest after it) are told apart.
  const auto& segs = plan.segments();
  for (std::size_t i = 1; i + 1 < segs.size(); ++i) {
    if (segs[i].phase != ProtocolPhase::Move) continue;
    const ProtocolPlace m = plan.locate(0.5 * (segs[i].t_begin_s + segs[i].t_end_s));
    CHECK(m.into_set == (segs[i + 1].phase == ProtocolPhase::Exercise));
    if (segs[i + 1].phase == ProtocolPhase::Rest) {
      CHECK_THAT(describePlace(plan, 3.0 + segs[i].t_begin_s + 0.01, 3.0), Contains("end of set"));
    }
  }
  const ProtocolPlace p = plan.locate(plan.blocks()[1].sets[1].t_end_s - 0.5);
  CHECK(p.block == 1);
  CHECK(p.block_left_s ==
        Approx(plan.blocks()[1].t_end_s - plan.blocks()[1].sets[1].t_end_s + 0.5));
  CHECK(p.session_left_s == Approx(plan.duration_s() - plan.blocks()[1].sets[1].t_end_s + 0.5));
}

TEST_CASE("The checks: what cannot expand says why, with its path", "[protocol]") {
  const Profile profile = test::referenceAdult();
  auto problemsOf = [&](const ProtocolSpec& spec) {
    std::string text;
    for (const auto& p : checkProtocol(spec, profile)) text += p.str() + "\n";
    return text;
  };
  ProtocolSpec none;
  CHECK_THAT(problemsOf(none), Contains("blocks") && Contains("at least one block"));
  ProtocolSpec many;
  many.blocks.assign(kMaxProtocolBlocks + 1, block(cpm(), 1, 1, 0.0));
  CHECK_THAT(problemsOf(many), Contains("at most 50 blocks"));
  ProtocolSpec bad = threeBlocks();
  bad.blocks[1].sets = 0;
  bad.blocks[2].reps = kMaxProtocolReps + 1;
  CHECK_THAT(problemsOf(bad), Contains("blocks[1].sets") && Contains("blocks[2].reps"));
  TrajectorySpec still = cpm();
  still.amplitude_deg = 0.0;
  ProtocolSpec flat;
  flat.blocks = {block(still, 2, 1, 0.0)};
  flat.blocks[0].range_step_deg = 5.0;
  CHECK_THAT(problemsOf(flat), Contains("blocks[0].range_step_deg") && Contains("moves"));
  ProtocolSpec low = threeBlocks();
  low.blocks[1].range_max_deg = 10.0;  // below the extension's lowest angle, 20 deg
  CHECK_THAT(problemsOf(low), Contains("blocks[1].range_max_deg"));
  ProtocolSpec broken = threeBlocks();
  broken.blocks[0].exercise.frequency_Hz = 0.0;
  CHECK_THAT(problemsOf(broken), Contains("blocks[0].exercise"));
  ProtocolSpec endless;
  endless.blocks = {block(cpm(), 100, 1000, 0.0)};  // 100 x 1000 x 10 s = 278 h
  CHECK_THAT(problemsOf(endless), Contains("more than 8 h"));
  // A scenario with a protocol: its length must be the plan's.
  Scenario sc = protocolScenario(threeBlocks());
  CHECK(checkScenario(sc).empty());
  sc.run.duration_s += 5.0;
  bool length = false;
  for (const auto& p : checkScenario(sc)) length = length || p.path == "run.duration_s";
  CHECK(length);
}

TEST_CASE("An open CSV exercise repeats through moves at any speed", "[protocol]") {
  // Half a 1.6 s swing, 50 -> 10 deg: a spline that starts and ends accelerating hard inside its
  // data (over 200 deg/s^2, beyond the 60 deg/s^2 of a gentle move), at rest outside it. Played
  // at 80-110 % its end time rounds; the move between two reps starts from the end exactly.
  TrajectorySpec swing;
  swing.name = "Swing";
  swing.type = TrajectoryType::Csv;
  for (int i = 0; i <= 16; ++i) {
    const double t = 0.05 * i;
    swing.samples.push_back({t, (30.0 + 20.0 * std::cos(2.0 * M_PI * t / 1.6)) * kDeg});
  }
  REQUIRE(std::fabs(makeTrajectory(swing)->sample(1e-6).acceleration_rad_s2) / kDeg > 200.0);
  const Profile profile = test::referenceAdult();
  ProtocolSpec spec;
  ProtocolBlock b = block(swing, 4, 3, 2.0);
  b.speed_first_percent = 80.0;
  b.speed_last_percent = 110.0;
  spec.blocks = {b};
  REQUIRE(checkProtocol(spec, profile).empty());
  const ProtocolPlan plan = expandProtocol(spec, profile);
  CHECK(checkLimits(plan.reference(), profile.limits, plan.duration_s(), 1e-3).empty());
  int moves = 0;
  for (const auto& s : plan.segments()) moves += s.phase == ProtocolPhase::Move;
  // Two between the three reps of each set, one out of each of the 3 rests (into a rest and at
  // the end none: the exercise ends at rest where the hold is).
  CHECK(moves == 4 * 2 + 3);
  // Every exercise segment ends at the exercise's end (10 deg, at rest), whatever its speed.
  const auto& pieces = static_cast<const ProtocolReference&>(plan.reference()).pieces();
  for (const auto& p : pieces) {
    if (p.kind != ProtocolReference::Piece::Kind::Exercise) continue;
    const Reference end = ProtocolReference::sampleAt(p, p.t_end_s - p.t_begin_s);
    CHECK(end.angle_rad == Approx(10.0 * kDeg));
    CHECK(end.acceleration_rad_s2 == 0.0);
  }
}

TEST_CASE("Stop session in a run: the blocks never reached did not run", "[protocol]") {
  Simulation sim(protocolScenario(threeBlocks()));
  while (sim.time_s() < sim.scenario().run.approach_s + 12.0 && sim.advance()) {
  }
  REQUIRE(sim.skipProtocol(ProtocolSkip::Session).empty());
  while (sim.advance()) {
  }
  REQUIRE_FALSE(sim.fault());
  const RunMetrics m = sim.metrics();
  REQUIRE(m.blocks.size() == 4);
  CHECK(m.blocks[0].whole.ran);
  long long steps = 0;
  for (std::size_t b = 0; b < m.blocks.size(); ++b) {
    INFO("block " << b + 1);
    if (b > 0) CHECK_FALSE(m.blocks[b].whole.ran);
    steps += m.blocks[b].whole.metrics.steps;
  }
  CHECK(steps == m.steps);  // the stop's move and the last row are block 1's
  CHECK(m.blocks[0].sets[0].ran);
  CHECK_FALSE(m.blocks[0].sets[1].ran);
}
