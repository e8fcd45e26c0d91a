#include "engine/model/protocol.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "engine/model/approach.h"
#include "engine/model/protocol_reference.h"
#include "engine/schema/units.h"

namespace kjosim {

namespace {
constexpr double kMaxAngle_deg = 120.0;
/// Moves are gentle, as a device's transitions are: peaks of at most 30 deg/s and 60 deg/s^2
/// (a 60 deg move then takes 3.75 s), and within half the profile's limits when those are lower.
constexpr double kMovePeakVelocity_deg_s = 30.0;
constexpr double kMovePeakAcceleration_deg_s2 = 60.0;
constexpr double kMoveShareOfLimits = 0.5;
/// Two ends closer than this (rad, rad/s, rad/s^2) need no move between them.
constexpr double kSameState = 1e-12;

std::string blockPath(std::size_t b, std::string_view key) {
  return "blocks[" + std::to_string(b) + "]" + (key.empty() ? "" : "." + std::string(key));
}

bool sameState(const Reference& a, const Reference& b) {
  return std::fabs(a.angle_rad - b.angle_rad) <= kSameState &&
         std::fabs(a.velocity_rad_s - b.velocity_rad_s) <= kSameState &&
         std::fabs(a.acceleration_rad_s2 - b.acceleration_rad_s2) <= kSameState;
}

/// The lowest and highest angle of one cycle of an exercise, rad (its critical times and a grid
/// of 4096 points: exact for the analytic types, within the grid's step for a spline).
std::pair<double, double> cycleRange(const Trajectory& ex) {
  std::vector<double> times;
  const double span = ex.span_s();
  ex.criticalTimes(span, times);
  constexpr int kGrid = 4096;
  for (int i = 0; i <= kGrid; ++i) times.push_back(span * i / kGrid);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double t : times) {
    const double a = ex.sample(t).angle_rad;
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  return {lo, hi};
}

/// A move from one state to another that stays inside 0-120 deg and within the move peaks: the
/// rest-to-rest estimate first, lengthened by a quarter until it fits (at most 40
/// times, ~7500x). Throws when none fits.
MinimumJerkApproach fittingMove(const Reference& from, const Reference& to,
                                const MotionLimits& limits) {
  // A move that starts or ends faster than the peaks (an exercise ending in full swing) may
  // reach a quarter more than that speed or acceleration, no more (its quintic overshoots its
  // ends a little); the whole plan is checked against the profile's limits afterwards.
  const double v_max =
      std::max({std::min(kMovePeakVelocity_deg_s, kMoveShareOfLimits * limits.max_velocity_deg_s) *
                    kRadPerDeg,
                1.25 * std::fabs(from.velocity_rad_s), 1.25 * std::fabs(to.velocity_rad_s)});
  const double a_max = std::max(
      {std::min(kMovePeakAcceleration_deg_s2, kMoveShareOfLimits * limits.max_acceleration_deg_s2) *
           kRadPerDeg,
       std::fabs(from.acceleration_rad_s2), std::fabs(to.acceleration_rad_s2)});
  const double d = std::fabs(to.angle_rad - from.angle_rad);
  // Rest to rest over d: peak velocity 1.875 d / T, peak acceleration 5.7735 d / T^2.
  double T = std::max({kMinMove_s, 1.875 * d / v_max, std::sqrt(5.7735 * d / a_max)});
  std::vector<double> times;
  for (int attempt = 0; attempt < 40; ++attempt, T *= 1.25) {
    const MinimumJerkApproach move(from, to, T);
    times.clear();
    move.criticalTimes(times);
    bool fits = true;
    for (double t : times) {
      const Reference r = move.sample(t);
      fits = fits && r.angle_rad >= -1e-12 && r.angle_rad <= kMaxAngle_deg * kRadPerDeg + 1e-12 &&
             std::fabs(r.velocity_rad_s) <= v_max && std::fabs(r.acceleration_rad_s2) <= a_max;
    }
    if (fits) return move;
  }
  throw std::invalid_argument("no move from " + formatNumber(from.angle_rad / kRadPerDeg) +
                              " deg to " + formatNumber(to.angle_rad / kRadPerDeg) +
                              " deg stays inside 0-120 deg, " +
                              formatNumber(std::round(v_max / kRadPerDeg)) + " deg/s and " +
                              formatNumber(std::round(a_max / kRadPerDeg)) + " deg/s^2");
}

/// What a block's set k does to its exercise.
struct SetShape {
  double speed;  // time scale, 1 = as designed
  double low_rad, scale;
};

SetShape setShape(const ProtocolBlock& b, long long k, double low_rad, double high_rad) {
  const double f = b.sets > 1 ? static_cast<double>(k) / static_cast<double>(b.sets - 1) : 0.0;
  const double speed_percent =
      b.speed_first_percent + (b.speed_last_percent - b.speed_first_percent) * f;
  const double high_deg =
      std::min(high_rad / kRadPerDeg + static_cast<double>(k) * b.range_step_deg, b.range_max_deg);
  const double scale =
      high_rad > low_rad ? (high_deg * kRadPerDeg - low_rad) / (high_rad - low_rad) : 1.0;
  return {speed_percent / 100.0, low_rad, scale};
}

using Piece = ProtocolReference::Piece;

/// What an expansion or a skip produces: the pieces and their segments, one for one.
struct Expanded {
  std::vector<Piece> pieces;
  std::vector<ProtocolSegment> segments;
};

/// Builds the pieces of one protocol, block by block.
class Expander {
 public:
  explicit Expander(const Profile& profile) : profile_(profile) {}

  ProtocolBlockPlan block(const ProtocolBlock& b, int index) {
    auto ex = std::shared_ptr<const Trajectory>(makeTrajectory(b.exercise));
    const auto [low, high] = cycleRange(*ex);
    const double cycle_s = ex->span_s();
    // A finite exercise that does not end as it starts needs a move between two reps.
    const bool closes = ex->periodic() || sameState(ex->sample(0.0), ex->sample(cycle_s));
    ProtocolBlockPlan plan;
    plan.name = b.name.empty() ? b.exercise.name : b.name;
    for (long long k = 0; k < b.sets; ++k) {
      const int set = static_cast<int>(k);
      if (k > 0) rest(b, index, set - 1);
      const SetShape shape = setShape(b, k, low, high);
      ProtocolSetPlan sp;
      sp.speed_percent = shape.speed * 100.0;
      sp.low_deg = low / kRadPerDeg;
      sp.high_deg = (low + (high - low) * shape.scale) / kRadPerDeg;
      sp.reps = b.reps;
      sp.rep_s = cycle_s / shape.speed;
      const Piece cycle = ProtocolReference::exercisePiece(
          ex, shape.speed, shape.low_rad, shape.scale, cycle_s, closes && !ex->periodic());
      if (closes) {
        exercise(cycle, index, set, b.reps, sp.rep_s, 0);
      } else {
        for (long long r = 0; r < b.reps; ++r) exercise(cycle, index, set, 1, sp.rep_s, r);
      }
      plan.sets.push_back(sp);
    }
    return plan;
  }

  /// The end: at rest at the last angle.
  Expanded finish() && {
    if (!out_.segments.empty()) {
      const ProtocolSegment& last = out_.segments.back();
      moveTo({last_.angle_rad, 0.0, 0.0}, last.block, last.set);
    }
    return std::move(out_);
  }

 private:
  /// The rest after set `set` of block `index`: to rest and hold, unless there is no hold.
  void rest(const ProtocolBlock& b, int index, int set) {
    const double hold_rad =
        b.rest == RestMode::Hold ? last_.angle_rad : profile_.patient.rest_angle_deg * kRadPerDeg;
    if (b.rest == RestMode::ReturnToRest || b.rest_s > 0.0)
      moveTo({hold_rad, 0.0, 0.0}, index, set);
    if (b.rest_s > 0.0) {
      out_.pieces.push_back(ProtocolReference::holdPiece(t_, t_ + b.rest_s, hold_rad));
      out_.segments.push_back({ProtocolPhase::Rest, index, set, t_, t_ + b.rest_s, 0, 0.0});
      t_ += b.rest_s;
    }
  }

  void exercise(Piece piece, int index, int set, long long reps, double rep_s,
                long long first_rep) {
    moveTo(ProtocolReference::sampleAt(piece, 0.0), index, set);
    const double length = static_cast<double>(reps) * rep_s;
    piece.t_begin_s = t_;
    piece.t_end_s = t_ + length;
    piece.tau_end = static_cast<double>(reps) * piece.cycle_s;
    last_ = ProtocolReference::sampleAt(piece, length);
    out_.pieces.push_back(piece);
    out_.segments.push_back(
        {ProtocolPhase::Exercise, index, set, t_, t_ + length, reps, rep_s, first_rep});
    t_ += length;
  }

  void moveTo(const Reference& to, int index, int set) {
    // The first exercise starts the protocol (the run's approach leads into it).
    if (out_.pieces.empty() || sameState(last_, to)) return;
    const MinimumJerkApproach move = fittingMove(last_, to, profile_.limits);
    out_.pieces.push_back(ProtocolReference::movePiece(t_, move));
    out_.segments.push_back({ProtocolPhase::Move, index, set, t_, t_ + move.duration_s(), 0, 0.0});
    t_ += move.duration_s();
    last_ = to;
  }

  const Profile& profile_;
  double t_ = 0.0;
  Reference last_{};
  Expanded out_;
};

/// The blocks' and sets' windows from the segments: a block from its first segment to its last
/// (they tile the session), a set over its segments that are not a rest; a part left without
/// segments (skipped) gets an empty window where it would have begun.
void fillWindows(const std::vector<ProtocolSegment>& segments,
                 std::vector<ProtocolBlockPlan>& blocks, double end_s) {
  double t = 0.0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    ProtocolBlockPlan& bp = blocks[b];
    bp.t_begin_s = bp.t_end_s = t;
    bool any = false;
    for (auto& sp : bp.sets) sp.t_begin_s = sp.t_end_s = -1.0;
    for (const ProtocolSegment& s : segments) {
      if (s.block != static_cast<int>(b)) continue;
      if (!any) bp.t_begin_s = s.t_begin_s;
      any = true;
      bp.t_end_s = s.t_end_s;
      if (s.phase == ProtocolPhase::Rest) continue;
      ProtocolSetPlan& sp = bp.sets[static_cast<std::size_t>(s.set)];
      if (sp.t_begin_s < 0.0) sp.t_begin_s = s.t_begin_s;
      sp.t_end_s = s.t_end_s;
    }
    if (!any) bp.t_begin_s = bp.t_end_s = std::min(t, end_s);
    double set_t = bp.t_begin_s;
    for (auto& sp : bp.sets) {
      if (sp.t_begin_s < 0.0) sp.t_begin_s = sp.t_end_s = set_t;
      set_t = sp.t_end_s;
    }
    t = bp.t_end_s;
  }
}

/// The segment that holds protocol time t (the last one beginning at or before it).
std::size_t segmentAt(const std::vector<ProtocolSegment>& segments, double t_s) {
  auto it = std::upper_bound(segments.begin(), segments.end(), t_s,
                             [](double t, const ProtocolSegment& s) { return t < s.t_begin_s; });
  return it == segments.begin() ? 0 : static_cast<std::size_t>(it - segments.begin()) - 1;
}

/// The segment a skip at segment i goes on to (segments.size(): the end), or why none.
std::optional<std::size_t> skipTarget(const std::vector<ProtocolSegment>& segs, std::size_t i,
                                      ProtocolSkip what, std::string* why) {
  const ProtocolSegment& s = segs[i];
  const std::size_t n = segs.size();
  auto restNear = [&] {
    if (s.phase == ProtocolPhase::Rest) return true;
    if (s.phase != ProtocolPhase::Move) return false;
    // The move into a rest (not the one out of it: that one is on its way to the next set).
    return i + 1 < n && segs[i + 1].phase == ProtocolPhase::Rest;
  };
  switch (what) {
    case ProtocolSkip::Rest:
      if (!restNear()) {
        if (why) *why = "no rest to skip here (the session is not in a rest)";
        return std::nullopt;
      }
      for (std::size_t j = i + 1; j < n; ++j) {
        if (segs[j].phase == ProtocolPhase::Exercise) return j;
      }
      return n;
    case ProtocolSkip::Set:
      if (s.phase == ProtocolPhase::Rest) {
        if (why) *why = "in a rest: Skip rest goes on to the next set";
        return std::nullopt;
      }
      for (std::size_t j = i + 1; j < n; ++j) {
        if (segs[j].block == s.block && segs[j].phase == ProtocolPhase::Rest) return j;
        if (segs[j].block != s.block && segs[j].phase == ProtocolPhase::Exercise) return j;
      }
      return n;
    case ProtocolSkip::Session:
      return n;
  }
  return std::nullopt;
}

}  // namespace

void visitFields(FieldVisitor& v, ProtocolBlock& b) {
  v.text({"name", 200, "Shown in the timeline and the results; empty: the exercise's name"},
         b.name);
  v.integer({"sets", 1, kMaxProtocolSets, "Sets of the exercise in this block"}, b.sets);
  v.integer({"reps", 1, kMaxProtocolReps, "Cycles of the exercise per set"}, b.reps);
  v.number({"rest_s", "s", 0.0, 3600.0, false, false,
            "Rest between two sets (the moves to and from it come on top)"},
           b.rest_s);
  visitChoice(v, "rest", kRestModeNames, b.rest,
              "hold (the last angle) | return_to_rest (move to the profile's rest angle and hold)");
  v.number({"speed_first_percent", "%", 10.0, 300.0, false, false,
            "Speed of the first set, % of the exercise as designed"},
           b.speed_first_percent);
  v.number({"speed_last_percent", "%", 10.0, 300.0, false, false,
            "Speed of the last set (linear in between)"},
           b.speed_last_percent);
  v.number({"range_step_deg", "deg", 0.0, 60.0, false, false,
            "Flexion end raised by this per set (the lowest angle kept)"},
           b.range_step_deg);
  v.number({"range_max_deg", "deg", 0.0, 120.0, false, false,
            "The flexion end is never raised above this"},
           b.range_max_deg);
}

void visitFields(FieldVisitor& v, ProtocolSpec& s) {
  v.text({"name", 200, "Shown in the timeline, the results and the report"}, s.name);
  v.text({"description", 4000, "Where the protocol's numbers come from"}, s.description);
}

namespace {
// The rules of checkProtocol() as templates (FieldProblem::rule is one filled in);
// protocolProblemTemplates() lists them, so the GUI can write them in its language.
constexpr const char* kNeedsBlock = "a protocol needs at least one block";
constexpr const char* kAtMostBlocks = "at most %1 blocks";
constexpr const char* kRangeNeedsMove =
    "a range progression needs an exercise that moves (this one stays at %1 deg)";
constexpr const char* kAboveLowest = "must be above the exercise's lowest angle (%1 deg)";
constexpr const char* kNoLength = "has no length (a cycle of 0 s)";
constexpr const char* kWouldLast = "the session would last more than %1 h (without its moves)";
constexpr const char* kLasts = "the session lasts more than %1 h";
}  // namespace

const std::vector<std::string_view>& protocolProblemTemplates() {
  static const std::vector<std::string_view> all = {kNeedsBlock,
                                                    kAtMostBlocks,
                                                    kRangeNeedsMove,
                                                    kAboveLowest,
                                                    kNoLength,
                                                    kWouldLast,
                                                    kLasts,
                                                    protocol_words::kProtocolLength,
                                                    protocol_words::kApproachPlusProtocol};
  return all;
}

FieldProblems checkProtocol(const ProtocolSpec& spec, const Profile& profile,
                            ProtocolPlan* plan_out) {
  FieldProblems out;
  for (auto& p : checkFields(spec)) out.push_back(p);
  if (spec.blocks.empty()) out.push_back({"blocks", kNeedsBlock, "0"});
  if (static_cast<long long>(spec.blocks.size()) > kMaxProtocolBlocks) {
    out.push_back({"blocks", fillTemplate(kAtMostBlocks, {std::to_string(kMaxProtocolBlocks)}),
                   std::to_string(spec.blocks.size())});
  }
  if (!out.empty()) return out;
  double total_s = 0.0;
  for (std::size_t i = 0; i < spec.blocks.size(); ++i) {
    const ProtocolBlock& b = spec.blocks[i];
    for (auto p : checkFields(b)) {
      p.path = blockPath(i, p.path);
      out.push_back(p);
    }
    std::unique_ptr<Trajectory> ex;
    try {
      ex = makeTrajectory(b.exercise);
    } catch (const std::invalid_argument& e) {
      out.push_back({blockPath(i, "exercise"), e.what(), ""});
      continue;
    }
    const auto [low, high] = cycleRange(*ex);
    if (b.range_step_deg > 0.0 && !(high > low + 1e-9)) {
      out.push_back({blockPath(i, "range_step_deg"),
                     fillTemplate(kRangeNeedsMove, {formatNumber(low / kRadPerDeg)}),
                     formatNumber(b.range_step_deg)});
    }
    if (high > low + 1e-9 && !(b.range_max_deg * kRadPerDeg > low + 1e-9)) {
      out.push_back({blockPath(i, "range_max_deg"),
                     fillTemplate(kAboveLowest, {formatNumber(low / kRadPerDeg)}),
                     formatNumber(b.range_max_deg)});
    }
    if (!(ex->span_s() > 0.0)) {
      out.push_back({blockPath(i, "exercise"), kNoLength, ""});
      continue;
    }
    const double slowest = std::min(b.speed_first_percent, b.speed_last_percent) / 100.0;
    if (slowest > 0.0) {
      total_s +=
          static_cast<double>(b.sets) * (static_cast<double>(b.reps) * ex->span_s() / slowest) +
          static_cast<double>(b.sets - 1) * b.rest_s;
    }
  }
  if (out.empty() && total_s > kMaxProtocolDuration_s) {
    out.push_back({"blocks",
                   fillTemplate(kWouldLast, {formatNumber(kMaxProtocolDuration_s / 3600.0)}),
                   clockText(total_s)});
  }
  if (!out.empty()) return out;
  try {
    ProtocolPlan plan = expandProtocol(spec, profile);
    if (plan.duration_s() > kMaxProtocolDuration_s) {
      out.push_back({"blocks",
                     fillTemplate(kLasts, {formatNumber(kMaxProtocolDuration_s / 3600.0)}),
                     clockText(plan.duration_s())});
    } else if (plan_out) {
      *plan_out = std::move(plan);
    }
  } catch (const std::invalid_argument& e) {
    out.push_back({"blocks", e.what(), ""});
  }
  return out;
}

ProtocolPlan expandProtocol(const ProtocolSpec& spec, const Profile& profile) {
  if (spec.blocks.empty()) throw std::invalid_argument(kNeedsBlock);
  Expander e(profile);
  ProtocolPlan plan;
  for (std::size_t i = 0; i < spec.blocks.size(); ++i) {
    const ProtocolBlock& b = spec.blocks[i];
    if (b.sets < 1 || b.reps < 1 || !(b.speed_first_percent > 0.0) || !(b.speed_last_percent > 0.0))
      throw std::invalid_argument(blockPath(i, "") + ": sets, reps and speeds must be > 0");
    plan.blocks_.push_back(e.block(b, static_cast<int>(i)));
  }
  Expanded out = std::move(e).finish();
  plan.duration_s_ = out.segments.back().t_end_s;
  plan.segments_ = std::move(out.segments);
  fillWindows(plan.segments_, plan.blocks_, plan.duration_s_);
  plan.reference_ = std::make_shared<ProtocolReference>(std::move(out.pieces));
  return plan;
}

std::string skipRefusal(const ProtocolPlan& plan, double t_s, ProtocolSkip what) {
  if (plan.segments().empty() || !(t_s < plan.duration_s())) return "the session has ended";
  if (t_s < 0.0) return "the session has not started (the approach)";
  std::string why;
  const auto j = skipTarget(plan.segments(), segmentAt(plan.segments(), t_s), what, &why);
  return j ? "" : why;
}

ProtocolPlan skipAhead(const ProtocolPlan& plan, double t_s, ProtocolSkip what,
                       const MotionLimits& limits) {
  if (!skipRefusal(plan, t_s, what).empty()) return plan;
  const auto& segs = plan.segments();
  const auto& pieces = static_cast<const ProtocolReference&>(plan.reference()).pieces();
  const std::size_t i = segmentAt(segs, t_s);
  const std::size_t j = *skipTarget(segs, i, what, nullptr);
  Expanded out;
  for (std::size_t k = 0; k <= i; ++k) {
    if (k == i && !(t_s > segs[k].t_begin_s + 1e-12)) break;  // nothing of it ran
    out.segments.push_back(segs[k]);
    out.pieces.push_back(pieces[k]);
  }
  if (!out.segments.empty()) {
    Piece& cut = out.pieces.back();
    cut.tau_end = cut.speed * (t_s - cut.t_begin_s);  // where the cut piece stops
    out.segments.back().t_end_s = cut.t_end_s = t_s;
  }
  const Reference from = plan.reference().sample(t_s);
  const Reference to = j < segs.size() ? ProtocolReference::sampleAt(pieces[j], 0.0)
                                       : Reference{from.angle_rad, 0.0, 0.0};
  double t = t_s;
  if (!sameState(from, to)) {
    const MinimumJerkApproach move = fittingMove(from, to, limits);
    const ProtocolSegment& tag = j < segs.size() ? segs[j] : segs[i];
    out.pieces.push_back(ProtocolReference::movePiece(t, move));
    out.segments.push_back(
        {ProtocolPhase::Move, tag.block, tag.set, t, t + move.duration_s(), 0, 0.0});
    t += move.duration_s();
  }
  const double shift = j < segs.size() ? t - segs[j].t_begin_s : 0.0;
  for (std::size_t k = j; k < segs.size(); ++k) {
    ProtocolSegment seg = segs[k];
    Piece piece = pieces[k];
    seg.t_begin_s += shift;
    seg.t_end_s += shift;
    piece.t_begin_s = seg.t_begin_s;
    piece.t_end_s = seg.t_end_s;
    out.segments.push_back(seg);
    out.pieces.push_back(std::move(piece));
  }
  ProtocolPlan next;
  next.blocks_ = plan.blocks();
  next.duration_s_ = out.segments.back().t_end_s;
  next.segments_ = std::move(out.segments);
  fillWindows(next.segments_, next.blocks_, next.duration_s_);
  next.reference_ = std::make_shared<ProtocolReference>(std::move(out.pieces));
  return next;
}

ProtocolPlace ProtocolPlan::locate(double t_s) const {
  ProtocolPlace p;
  p.session_left_s = std::max(duration_s_ - t_s, 0.0);
  if (segments_.empty() || t_s < 0.0 || !(t_s < duration_s_)) return p;
  const std::size_t i = segmentAt(segments_, t_s);
  const ProtocolSegment& s = segments_[i];
  p.block = s.block;
  p.set = s.set;
  p.phase = s.phase;
  if (s.phase == ProtocolPhase::Exercise && s.rep_s > 0.0) {
    p.rep = s.first_rep +
            std::min(static_cast<long long>(std::floor((t_s - s.t_begin_s) / s.rep_s)), s.reps - 1);
  }
  if (s.phase == ProtocolPhase::Move && i + 1 < segments_.size()) {
    const ProtocolSegment& next = segments_[i + 1];
    p.into_set =
        next.phase == ProtocolPhase::Exercise && next.block == s.block && next.set == s.set;
  }
  p.block_left_s = std::max(blocks_[static_cast<std::size_t>(s.block)].t_end_s - t_s, 0.0);
  return p;
}

namespace {
// The templates of a place (Phrase ids); placeTemplates() lists them.
constexpr const char* kPlaceApproach = "approach, t = %1";
constexpr const char* kPlaceAfterEnd = "after the end, t = %1";
constexpr const char* kPlaceRep = "block %1 (%2), set %3, rep %4, t = %5";
constexpr const char* kPlaceRest = "block %1 (%2), rest after set %3, t = %4";
constexpr const char* kPlaceMoveInto = "block %1 (%2), move into set %3, t = %4";
constexpr const char* kPlaceEndOfSet = "block %1 (%2), end of set %3, t = %4";

/// A block, set or rep number as people count (from 1).
PhraseArg ordinal(long long index) {
  return numberArg(static_cast<double>(index + 1), NumberStyle::Fixed, 0);
}
}  // namespace

const std::vector<std::string_view>& placeTemplates() {
  static const std::vector<std::string_view> all = {kPlaceApproach, kPlaceAfterEnd, kPlaceRep,
                                                    kPlaceRest,     kPlaceMoveInto, kPlaceEndOfSet};
  return all;
}

Phrase placePhrase(const ProtocolPlan& plan, double t_run_s, double start_s) {
  const PhraseArg at = textArg(clockText(t_run_s));
  const double t = t_run_s - start_s;
  if (t < 0.0) return {kPlaceApproach, {at}};
  const ProtocolPlace p = plan.locate(t);
  if (p.block < 0) return {kPlaceAfterEnd, {at}};
  const auto& block = plan.blocks()[static_cast<std::size_t>(p.block)];
  std::vector<PhraseArg> args = {ordinal(p.block), textArg(block.name), ordinal(p.set)};
  const char* id = kPlaceRep;
  switch (p.phase) {
    case ProtocolPhase::Exercise:
      args.push_back(ordinal(p.rep));
      break;
    case ProtocolPhase::Rest:
      id = kPlaceRest;
      break;
    case ProtocolPhase::Move:
      id = p.into_set ? kPlaceMoveInto : kPlaceEndOfSet;
      break;
  }
  args.push_back(at);
  return {id, std::move(args)};
}

std::string describePlace(const ProtocolPlan& plan, double t_run_s, double start_s) {
  return placePhrase(plan, t_run_s, start_s).english();
}

std::string clockText(double t_s) {
  if (!std::isfinite(t_s) || t_s < 0.0) t_s = 0.0;
  const long long s = static_cast<long long>(std::floor(t_s + 1e-9));
  const long long h = s / 3600, m = (s / 60) % 60, sec = s % 60;
  auto two = [](long long v) { return (v < 10 ? "0" : "") + std::to_string(v); };
  return h > 0 ? std::to_string(h) + ":" + two(m) + ":" + two(sec)
               : std::to_string(s / 60) + ":" + two(sec);
}

}  // namespace kjosim
