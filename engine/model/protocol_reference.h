// The expanded reference of a protocol (protocol.h): pieces in protocol time, each an exercise
// at a set's speed and range, a minimum-jerk move, or a hold. An implementation detail of
// protocol.cpp (the plan's segments are its public face), kept apart so that a skip can copy and
// shift the pieces. Immutable after construction; any thread may sample it.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "engine/model/approach.h"
#include "engine/model/trajectory.h"

namespace kjosim {

class ProtocolReference final : public Trajectory {
 public:
  struct Piece {
    enum class Kind { Exercise, Move, Hold } kind = Kind::Hold;
    double t_begin_s = 0.0, t_end_s = 0.0;  // protocol time
    // Exercise: angle = low + (q(speed * local) - low) * scale, local = t - t_begin_s. With
    // wrap (a finite exercise that ends as it starts) the exercise time restarts every cycle.
    std::shared_ptr<const Trajectory> exercise;
    double speed = 1.0, low_rad = 0.0, scale = 1.0, cycle_s = 0.0;
    bool wrap = false;
    double tau_end = -1.0;  // the exercise time at the piece's end, exactly (< 0: speed * length)
    std::optional<MinimumJerkApproach> move;  // Move: local time from t_begin_s
    double angle_rad = 0.0;                   // Hold
  };

  static Piece exercisePiece(std::shared_ptr<const Trajectory> exercise, double speed,
                             double low_rad, double scale, double cycle_s, bool wrap);
  static Piece movePiece(double t_begin_s, const MinimumJerkApproach& move);
  static Piece holdPiece(double t_begin_s, double t_end_s, double angle_rad);
  /// The piece at local time (from its start).
  static Reference sampleAt(const Piece& piece, double local_s);

  /// Pieces in time order, each starting where the one before ends.
  explicit ProtocolReference(std::vector<Piece> pieces);
  Reference sample(double t_s) const override;
  double span_s() const override { return pieces_.empty() ? 0.0 : pieces_.back().t_end_s; }
  bool periodic() const override { return false; }
  void criticalTimes(double window_s, std::vector<double>& out) const override;
  const std::vector<Piece>& pieces() const { return pieces_; }

 private:
  std::vector<Piece> pieces_;
  std::vector<double> begins_;  // t_begin_s of each piece, for the binary search
};

}  // namespace kjosim
