// Therapy protocols (docs/protocols.md): a session as a therapist plans it, a list of blocks, each
// an exercise done in sets of repetitions with rests between them and a progression of speed and
// range from set to set. expandProtocol() turns one into a single reference over time (a pure
// function: the same protocol and profile give the same plan, bit for bit) that a Simulation
// follows without restarting, so the controller's state carries over from block to block.
//
// The expansion, in protocol time (t = 0 where the first block starts; with start = approach the
// run's approach comes before it):
//  - set k of a block (k = 0 .. sets - 1) is its exercise `reps` cycles long (a cycle: the
//    period of a periodic exercise, the whole of a finite one), at speed s_k (time scaled: the
//    cycle lasts span / s_k) and with its flexion end raised by k * range_step_deg, capped at
//    range_max_deg (the angle mapped linearly, the exercise's lowest angle kept);
//  - between two sets the device comes to rest (a move), holds rest_s (at the last angle, or at
//    the profile's rest angle after a move there), and moves to the next set's first point;
//  - every move is a minimum-jerk quintic (the start-up approach's, approach.h) from the
//    position, velocity and acceleration where it starts to those where it ends, so the
//    reference is C2 at every junction; a move lasts long enough that it stays within 30 deg/s and
//    60 deg/s^2 (half the profile's limits when lower; at least kMinMove_s), and none is inserted
//    where the two ends already agree;
//  - the session ends with a move to rest at the last angle.
//
// Plain data and immutable plans; any thread may use them.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/profile.h"
#include "engine/model/trajectory.h"
#include "engine/schema/phrase.h"
#include "engine/schema/schema.h"

namespace kjosim {

/// What the device does during a block's rests.
enum class RestMode { Hold, ReturnToRest };
inline constexpr std::array<std::string_view, 2> kRestModeNames = {"hold", "return_to_rest"};

struct ProtocolBlock {
  std::string name;  // shown in the timeline and the results; "" = the exercise's name
  /// The exercise, resolved (a CSV's or motion file's samples loaded).
  TrajectorySpec exercise;
  /// Where the exercise came from, as the file wrote it (a bundled name or a path relative to the
  /// protocol file); "" = inline. The writer names it again instead of inlining.
  std::string exercise_ref;
  long long sets = 1;
  long long reps = 1;   // cycles of the exercise per set
  double rest_s = 0.0;  // hold between two sets (the moves to and from it come on top)
  RestMode rest = RestMode::Hold;
  double speed_first_percent = 100.0;  // speed of set 1; linear to speed_last_percent at the last
  double speed_last_percent = 100.0;
  double range_step_deg = 0.0;   // flexion end raised by this per set
  double range_max_deg = 120.0;  // ... never above this
};

/// The block's own fields (not its exercise, which a file gives as a trajectory).
void visitFields(FieldVisitor& v, ProtocolBlock& block);

struct ProtocolSpec {
  std::string name = "Protocol";
  std::string description;
  std::vector<ProtocolBlock> blocks;
};

/// Name and description.
void visitFields(FieldVisitor& v, ProtocolSpec& spec);

/// At most this many blocks, sets per block and reps per set (a file cannot ask for years).
inline constexpr long long kMaxProtocolBlocks = 50;
inline constexpr long long kMaxProtocolSets = 100;
inline constexpr long long kMaxProtocolReps = 1000;
/// At most this long in all (the moves included), s: 8 h.
inline constexpr double kMaxProtocolDuration_s = 8.0 * 3600.0;
/// The shortest move between two parts, s.
inline constexpr double kMinMove_s = 1.0;

enum class ProtocolPhase { Move, Exercise, Rest };
inline constexpr std::array<std::string_view, 3> kProtocolPhaseNames = {"move", "exercise", "rest"};

/// One piece of the expanded reference, in protocol time.
struct ProtocolSegment {
  ProtocolPhase phase = ProtocolPhase::Move;
  int block = 0;  // 0-based
  int set = 0;    // 0-based: the set it leads into or belongs to; a rest: the set before it
  double t_begin_s = 0.0, t_end_s = 0.0;
  // Exercise: the cycles in it and one cycle's length at this set's speed, and the set's cycles
  // before it (an exercise that does not end as it starts has a segment a cycle).
  long long reps = 0;
  double rep_s = 0.0;
  long long first_rep = 0;
};

/// One set as expanded.
struct ProtocolSetPlan {
  double t_begin_s = 0.0, t_end_s = 0.0;  // the move into it and its exercise (not the rest after)
  double speed_percent = 100.0;
  double low_deg = 0.0, high_deg = 0.0;  // the set's range
  long long reps = 0;
  double rep_s = 0.0;
};

struct ProtocolBlockPlan {
  std::string name;                       // the block's name, or its exercise's
  double t_begin_s = 0.0, t_end_s = 0.0;  // lead-in move, sets and rests between them
  std::vector<ProtocolSetPlan> sets;
};

/// Where in a session a time falls.
struct ProtocolPlace {
  int block = -1;      // 0-based; -1 before the first block (the approach) and after the end
  int set = -1;        // 0-based
  long long rep = -1;  // 0-based, in an exercise; -1 in a move or rest
  ProtocolPhase phase = ProtocolPhase::Move;
  bool into_set = false;      // a move: it leads into its set (else it ends it: to a rest, the end)
  double block_left_s = 0.0;  // until the block's end
  double session_left_s = 0.0;  // until the session's end
};

/// What a therapist can skip during a run.
enum class ProtocolSkip { Rest, Set, Session };
inline constexpr std::array<std::string_view, 3> kProtocolSkipNames = {"rest", "set", "session"};

class ProtocolPlan {
 public:
  /// The reference in protocol time (held at its end value after duration_s()).
  const Trajectory& reference() const { return *reference_; }
  std::shared_ptr<const Trajectory> sharedReference() const { return reference_; }
  const std::vector<ProtocolSegment>& segments() const { return segments_; }
  const std::vector<ProtocolBlockPlan>& blocks() const { return blocks_; }
  double duration_s() const { return duration_s_; }
  /// Where protocol time t_s falls (binary search).
  ProtocolPlace locate(double t_s) const;

 private:
  friend ProtocolPlan expandProtocol(const ProtocolSpec&, const Profile&);
  friend ProtocolPlan skipAhead(const ProtocolPlan&, double, ProtocolSkip, const MotionLimits&);
  std::shared_ptr<const Trajectory> reference_;
  std::vector<ProtocolSegment> segments_;
  std::vector<ProtocolBlockPlan> blocks_;
  double duration_s_ = 0.0;
};

/// The problems of a protocol for this profile, each with its path ("blocks[1].sets",
/// "blocks[0].exercise", "blocks[2].range_max_deg", "blocks" ...): field ranges, empty or too
/// many blocks, an exercise that cannot be built, a range progression over an exercise that does
/// not move, a session over kMaxProtocolDuration_s. The motion limits of the expanded reference
/// are checked with the scenario (checkScenario). Empty: expandProtocol() will succeed, and the
/// plan it built to check the length is in *plan when one is given (no second expansion).
FieldProblems checkProtocol(const ProtocolSpec& spec, const Profile& profile,
                            ProtocolPlan* plan = nullptr);

/// The plan of a protocol that checkProtocol() accepted (throws std::invalid_argument with the
/// first problem otherwise).
ProtocolPlan expandProtocol(const ProtocolSpec& spec, const Profile& profile);

/// The plan after a skip at protocol time t_s: from t_s a move from the reference there to the
/// start of what comes next, and the rest of the plan shifted by the time saved. Rest: to the
/// next set's exercise (from a rest or the move into it); Set: to the rest after the
/// current set, or the next block's lead-in when there is no rest; Session: a move to rest at
/// the angle of t_s, and the end. The plan unchanged when there is nothing to skip (a rest skip
/// outside a rest, anything after the end); compare duration_s() or segments().
ProtocolPlan skipAhead(const ProtocolPlan& plan, double t_s, ProtocolSkip what,
                       const MotionLimits& limits);
/// Why skipAhead at t_s would change nothing ("no rest to skip here ...", "the session has
/// ended"), or "" when it skips.
std::string skipRefusal(const ProtocolPlan& plan, double t_s, ProtocolSkip what);

/// Minutes and seconds of a time, "14:32" (h:mm:ss from an hour on), rounded down to the second.
std::string clockText(double t_s);

/// A place in words for reasons and tables: "block 2 (Seated extension), set 3, rep 7, t = 14:32"
/// (1-based; "rest after set 3", "move into set 4", "approach", "after the end"). t_run_s is in
/// run time; start_s is when the protocol starts in it (the approach's length, or 0).
std::string describePlace(const ProtocolPlan& plan, double t_run_s, double start_s);
/// The same place with its numbers apart, for the GUI's language (describePlace is its english()).
Phrase placePhrase(const ProtocolPlan& plan, double t_run_s, double start_s);
/// The templates (Phrase ids) a place is made of.
const std::vector<std::string_view>& placeTemplates();
/// The rules checkScenario() adds for a protocol run (simulator_protocol.cpp).
namespace protocol_words {
inline constexpr const char* kProtocolLength = "a protocol run has the protocol's length";
inline constexpr const char* kApproachPlusProtocol = "must be the approach plus the protocol, %1";
}  // namespace protocol_words
/// The templates checkProtocol()'s own rules are filled from (FieldProblem::rule), and the
/// protocol run's rules of checkScenario() ("must be the approach plus the protocol, %1 s").
const std::vector<std::string_view>& protocolProblemTemplates();

}  // namespace kjosim
