// The study's population (study.h, "Sampling"): portable uniform and normal draws from
// std::mt19937_64, Latin hypercube or random, member 0 nominal.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "engine/study/study.h"

namespace kjosim {

namespace {

double uniformOpen01(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
}

std::uint64_t uniformBelow(std::mt19937_64& rng, std::uint64_t n) {
  // Accept x < n floor(2^64 / n): every residue equally likely.
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                              (std::numeric_limits<std::uint64_t>::max() % n + 1) % n;
  for (;;) {
    const std::uint64_t x = rng();
    if (x <= limit) return x % n;
  }
}

double normalCdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

/// Inverse of the standard normal CDF (P. J. Acklam's rational approximation).
double normalQuantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  constexpr double lo = 0.02425, hi = 1.0 - lo;
  if (p < lo) {
    const double q = std::sqrt(-2.0 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  if (p > hi) {
    const double q = std::sqrt(-2.0 * std::log(1.0 - p));
    return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

double valueOf(const StudyVariation& v, double u) {
  if (v.distribution == StudyDistribution::Uniform) return v.low + u * (v.high - v.low);
  const double centre = v.relative ? v.nominal : 0.5 * (v.low + v.high);
  const double half = v.relative ? 0.5 * (v.high - v.low) : 0.5 * (v.high - v.low);
  const double k = v.sigmas;
  const double p_lo = normalCdf(-k), p_hi = normalCdf(k);
  const double z = normalQuantile(p_lo + u * (p_hi - p_lo));
  return std::clamp(centre + (half / k) * z, v.low, v.high);
}

}  // namespace

StudySamples sampleStudy(const Study& study) {
  const std::size_t n = static_cast<std::size_t>(std::max(1LL, study.members));
  const std::size_t dims = study.variations.size();
  StudySamples out;
  out.values.assign(n, std::vector<double>(dims));
  out.seeds.assign(n, study.base.profile.human_torque.seed);
  for (std::size_t d = 0; d < dims; ++d) out.values[0][d] = study.variations[d].nominal;
  std::mt19937_64 rng(study.seed);
  const std::size_t strata = n - 1;
  if (strata > 0 && study.sampling == StudySampling::LatinHypercube) {
    std::vector<std::uint64_t> perm(strata);
    for (std::size_t d = 0; d < dims; ++d) {
      for (std::size_t i = 0; i < strata; ++i) perm[i] = i;
      for (std::size_t i = strata - 1; i >= 1; --i) {
        std::swap(perm[i], perm[uniformBelow(rng, i + 1)]);
      }
      for (std::size_t i = 0; i < strata; ++i) {
        const double u =
            (static_cast<double>(perm[i]) + uniformOpen01(rng)) / static_cast<double>(strata);
        out.values[i + 1][d] = valueOf(study.variations[d], std::min(u, 1.0 - 0x1.0p-53));
      }
    }
  } else if (strata > 0) {
    for (std::size_t i = 1; i < n; ++i) {
      for (std::size_t d = 0; d < dims; ++d)
        out.values[i][d] = valueOf(study.variations[d], uniformOpen01(rng));
    }
  }
  if (study.spasm_seeds) {
    for (std::size_t i = 1; i < n; ++i) out.seeds[i] = static_cast<long long>(rng() >> 32);
  }
  return out;
}

}  // namespace kjosim
