#include "ui/rehearse/study_nominal.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace kjosim::ui {

namespace {

constexpr double kRadToDeg = 57.295779513082320876798;
/// Points of the nominal line: min and max per chunk, about two per pixel column of a wide chart.
constexpr long long kNominalChunks = 1500;

/// The lowest and highest point of one chunk of steps.
struct Chunk {
  NominalPoint lo{0.0, INFINITY}, hi{0.0, -INFINITY};
  void add(double t_s, double v) {
    if (v < lo.value) lo = {t_s, v};
    if (v > hi.value) hi = {t_s, v};
  }
  void flush(std::vector<NominalPoint>& out) {
    if (!std::isfinite(lo.value)) return;
    // One sample can be both (a chunk of one step, or a flat one): drawn once.
    const bool same = lo.t_s == hi.t_s && lo.value == hi.value;
    if (lo.t_s <= hi.t_s) {
      out.push_back(lo);
      if (!same) out.push_back(hi);
    } else {
      out.push_back(hi);
      out.push_back(lo);
    }
    *this = Chunk();
  }
};

}  // namespace

NominalLines simulateNominal(const Scenario& scenario, const std::atomic<bool>* stop) {
  NominalLines out;
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(scenario);
  } catch (const std::exception&) {
    return out;
  }
  const long long chunk = std::max(1LL, sim->plannedSteps() / kNominalChunks);
  long long in_chunk = 0;
  Chunk error, current;
  // Until done, or faulted (the rows so far).
  while (!(stop && *stop) && !sim->finished() && sim->advance()) {
    const Sample& s = sim->sample();
    error.add(s.t_s, s.error_rad * kRadToDeg);
    current.add(s.t_s, s.current_A);
    if (++in_chunk >= chunk) {
      error.flush(out.error_deg);
      current.flush(out.current_A);
      in_chunk = 0;
    }
  }
  error.flush(out.error_deg);
  current.flush(out.current_A);
  out.ran = true;
  return out;
}

QList<QPointF> chartPoints(const std::vector<NominalPoint>& line) {
  QList<QPointF> points;
  points.reserve(static_cast<qsizetype>(line.size()));
  for (const NominalPoint& p : line) points << QPointF(p.t_s, p.value);
  return points;
}

}  // namespace kjosim::ui
