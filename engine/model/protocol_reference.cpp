#include "engine/model/protocol_reference.h"

#include <algorithm>
#include <cmath>

namespace kjosim {

ProtocolReference::Piece ProtocolReference::exercisePiece(
    std::shared_ptr<const Trajectory> exercise, double speed, double low_rad, double scale,
    double cycle_s, bool wrap) {
  Piece p;
  p.kind = Piece::Kind::Exercise;
  p.exercise = std::move(exercise);
  p.speed = speed;
  p.low_rad = low_rad;
  p.scale = scale;
  p.cycle_s = cycle_s;
  p.wrap = wrap;
  return p;
}

ProtocolReference::Piece ProtocolReference::movePiece(double t_begin_s,
                                                      const MinimumJerkApproach& move) {
  Piece p;
  p.kind = Piece::Kind::Move;
  p.t_begin_s = t_begin_s;
  p.t_end_s = t_begin_s + move.duration_s();
  p.move = move;
  return p;
}

ProtocolReference::Piece ProtocolReference::holdPiece(double t_begin_s, double t_end_s,
                                                      double angle_rad) {
  Piece p;
  p.kind = Piece::Kind::Hold;
  p.t_begin_s = t_begin_s;
  p.t_end_s = t_end_s;
  p.angle_rad = angle_rad;
  return p;
}

Reference ProtocolReference::sampleAt(const Piece& p, double local_s) {
  switch (p.kind) {
    case Piece::Kind::Exercise: {
      // At the end exactly the exercise's own end: speed * (cycle / speed) may round below the
      // cycle, inside a spline's last interval instead of at its end.
      double tau = p.tau_end >= 0.0 && local_s >= p.t_end_s - p.t_begin_s
                       ? p.tau_end
                       : p.speed * std::max(local_s, 0.0);
      // Only past a whole cycle: the end of a one-cycle piece is the cycle's end, not its start.
      if (p.wrap && tau > p.cycle_s) tau = std::fmod(tau, p.cycle_s);
      const Reference q = p.exercise->sample(tau);
      // Scale 1 keeps the exercise's own bits (a set as designed runs as the exercise alone).
      return {p.scale == 1.0 ? q.angle_rad : p.low_rad + (q.angle_rad - p.low_rad) * p.scale,
              q.velocity_rad_s * p.speed * p.scale,
              q.acceleration_rad_s2 * p.speed * p.speed * p.scale};
    }
    case Piece::Kind::Move:
      return p.move->sample(local_s);
    case Piece::Kind::Hold:
      break;
  }
  return {p.angle_rad, 0.0, 0.0};
}

ProtocolReference::ProtocolReference(std::vector<Piece> pieces) : pieces_(std::move(pieces)) {
  begins_.reserve(pieces_.size());
  for (const Piece& p : pieces_) begins_.push_back(p.t_begin_s);
}

Reference ProtocolReference::sample(double t_s) const {
  if (pieces_.empty()) return {};
  if (t_s >= pieces_.back().t_end_s) {
    const Piece& last = pieces_.back();
    return sampleAt(last, last.t_end_s - last.t_begin_s);
  }
  auto it = std::upper_bound(begins_.begin(), begins_.end(), t_s);
  const std::size_t i =
      it == begins_.begin() ? 0 : static_cast<std::size_t>(it - begins_.begin()) - 1;
  return sampleAt(pieces_[i], t_s - pieces_[i].t_begin_s);
}

void ProtocolReference::criticalTimes(double window_s, std::vector<double>& out) const {
  std::vector<double> local;
  for (const Piece& p : pieces_) {
    if (p.t_begin_s > window_s) break;
    out.push_back(p.t_begin_s);
    out.push_back(std::min(p.t_end_s, window_s));
    local.clear();
    const double length = p.t_end_s - p.t_begin_s;
    switch (p.kind) {
      case Piece::Kind::Exercise:
        if (p.wrap) {
          // Every cycle peaks where the first does.
          p.exercise->criticalTimes(p.cycle_s, local);
          const double cycles = std::ceil(length * p.speed / p.cycle_s - 1e-9);
          for (double c = 0.0; c < cycles; c += 1.0) {
            for (double tau : local) {
              const double t = p.t_begin_s + (c * p.cycle_s + tau) / p.speed;
              if (t <= p.t_end_s && t <= window_s) out.push_back(t);
            }
          }
        } else {
          p.exercise->criticalTimes(std::min(length, window_s - p.t_begin_s) * p.speed, local);
          for (double tau : local) out.push_back(p.t_begin_s + tau / p.speed);
        }
        break;
      case Piece::Kind::Move:
        p.move->criticalTimes(local);
        for (double tau : local) {
          if (p.t_begin_s + tau <= window_s) out.push_back(p.t_begin_s + tau);
        }
        break;
      case Piece::Kind::Hold:
        break;
    }
  }
}

}  // namespace kjosim
