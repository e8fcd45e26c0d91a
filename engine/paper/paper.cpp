// The data of the paper's Figures 3 and 4 (engine/paper/paper.h); the claims: paper_claims.cpp.
#include <cmath>
#include <memory>

#include "engine/control/fractional.h"
#include "engine/paper/paper.h"

namespace kjosim::paper {

SlidingModeErrorDynamics slidingModeErrorDynamics(double k, double alpha, double beta, double e0,
                                                  double h, double duration_s) {
  SlidingModeErrorDynamics out;
  ReferenceFractionalMemory memory(beta, h);
  const auto sig = [alpha](double e) { return std::copysign(std::pow(std::abs(e), alpha), e); };
  const long long steps = std::llround(duration_s / h);
  double e_int = e0, e_frac = e0;
  for (long long n = 0; n <= steps; ++n) {
    out.t_s.push_back(static_cast<double>(n) * h);
    out.integer_rad.push_back(e_int);
    out.fractional_rad.push_back(e_frac);
    memory.push(sig(e_frac));
    e_frac -= h * k * memory.integral();  // e' = -k I^(1-beta)[sig(e)^alpha]
    e_int -= h * k * sig(e_int);          // e' = -k sig(e)^alpha
  }
  return out;
}

double peakToPeak(const std::vector<double>& t, const std::vector<double>& e, double from) {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from) continue;
    lo = any ? std::min(lo, e[i]) : e[i];
    hi = any ? std::max(hi, e[i]) : e[i];
    any = true;
  }
  return hi - lo;
}

double chatteringLayer(const std::vector<double>& t, const std::vector<double>& e, double from) {
  double m = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from) m = std::max(m, std::abs(e[i]));
  return m;
}

Decay2D decay2D(double order, double k1, double k2, const double a[2], const double b[2], double h,
                double duration_s) {
  Decay2D out;
  const double k[2] = {k1, k2};
  const double* start[2] = {a, b};
  SoeSettings soe;
  soe.horizon_s = duration_s + 2 * h;
  std::vector<std::unique_ptr<FractionalMemory>> mem;
  for (int j = 0; j < 4; ++j)
    mem.push_back(makeFractionalMemory(FractionalMethod::Fast, order, h, soe));
  const long long steps = std::llround(duration_s / h);
  for (long long n = 0; n <= steps; ++n) {
    const double t = static_cast<double>(n) * h;
    out.t_s.push_back(t);
    for (int s = 0; s < 2; ++s) {
      for (int c = 0; c < 2; ++c) {
        out.integer[s][c].push_back(start[s][c] * std::exp(-k[c] * t));
        FractionalMemory& m = *mem[static_cast<std::size_t>(2 * s + c)];
        double e = start[s][c];
        if (n > 0) {
          // D^order e(t_n) = local e_n + rest = -k e_n  (implicit L1 step)
          const AffineDerivative d = m.nextDerivative();
          e = -d.rest / (d.local + k[c]);
        }
        m.push(e);
        out.fractional[s][c].push_back(e);
      }
    }
  }
  return out;
}

double logLogSlope(const std::vector<double>& t, const std::vector<double>& e, double from,
                   double to) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  double n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from || t[i] > to || e[i] <= 0.0) continue;
    const double x = std::log(t[i]), y = std::log(e[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    n += 1;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace kjosim::paper
