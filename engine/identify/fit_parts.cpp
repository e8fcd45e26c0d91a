#include "engine/identify/fit_parts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/identify/fit_parts.h"
#include "engine/identify/identify_words.h"
#include "engine/identify/zero_phase.h"
#include "engine/schema/phrase.h"
#include "engine/schema/problem.h"

namespace kjosim::identify_detail {

std::string fmt(double v, int digits) {
  return formatNumber(std::round(v * std::pow(10.0, digits)) / std::pow(10.0, digits));
}

// What motion the used samples lack, as the user reads it; "" when they can separate the four
// parameters.
std::string missingMotion(const std::vector<double>& theta, const std::vector<double>& omega,
                          const std::vector<double>& alpha, const std::vector<std::uint8_t>& used,
                          long long used_count, const IdentifyOptions& o) {
  long long flexing = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::vector<double> speeds, accelerations;
  for (std::size_t k = 0; k < used.size(); ++k) {
    if (!used[k]) continue;
    if (omega[k] > 0.0) ++flexing;
    lo = std::min(lo, theta[k]);
    hi = std::max(hi, theta[k]);
    speeds.push_back(std::abs(omega[k]) * kRadToDeg);
    accelerations.push_back(std::abs(alpha[k]) * kRadToDeg);
  }
  const auto percentile = [](std::vector<double>& v, double p) {
    const auto at = v.begin() + static_cast<std::ptrdiff_t>(p * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), at, v.end());
    return *at;
  };
  const double share = static_cast<double>(flexing) / static_cast<double>(used_count);
  if (share < 0.1 || share > 0.9) {
    return fillTemplate(share > 0.5 ? identify_words::kOnlyFlexion : identify_words::kOnlyExtension,
                        {fmt(100.0 * std::max(share, 1.0 - share), 0)});
  }
  const double fast_deg_s = percentile(speeds, 0.9);
  if (fast_deg_s < 5.0 * o.min_speed_deg_s) {
    return fillTemplate(identify_words::kNeverFast,
                        {fmt(fast_deg_s, 0), fmt(5.0 * o.min_speed_deg_s, 0)});
  }
  if (hi - lo < 30.0 * kDegToRad) {
    return fillTemplate(
        identify_words::kNarrowRange,
        {fmt((hi - lo) * kRadToDeg, 0), fmt(lo * kRadToDeg, 0), fmt(hi * kRadToDeg, 0)});
  }
  const double quick_deg_s2 = percentile(accelerations, 0.9);
  if (quick_deg_s2 < 60.0) {
    return fillTemplate(identify_words::kNeverQuick, {fmt(quick_deg_s2, 0)});
  }
  return {};
}

// A burst in the residual: a second of the recording whose residual RMS is over 4 times the
// median second's. A spasm, the patient's effort or a bump on the cuff is a torque the model has
// no term for; the fit still runs, but the user is told where to look. "" when there is none.
std::string residualBurst(const Eigen::VectorXd& e, const std::vector<long long>& rows,
                          const std::vector<double>& t_s, double km) {
  std::vector<double> sums, times;
  std::vector<long long> counts;
  double block_start = -1e300;
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const double t = t_s[static_cast<std::size_t>(rows[j])];
    if (t >= block_start + 1.0) {
      block_start = t;
      sums.push_back(0.0);
      counts.push_back(0);
      times.push_back(t);
    }
    sums.back() += e(static_cast<Eigen::Index>(j)) * e(static_cast<Eigen::Index>(j));
    ++counts.back();
  }
  std::vector<double> rms;
  for (std::size_t b = 0; b < sums.size(); ++b) {
    if (counts[b] >= 100)
      rms.push_back(std::sqrt(sums[b] / static_cast<double>(counts[b])));
    else
      rms.push_back(0.0);
  }
  if (rms.size() < 5) return {};
  std::vector<double> sorted = rms;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::size_t worst = 0;
  int bursts = 0;
  for (std::size_t b = 0; b < rms.size(); ++b) {
    if (rms[b] > 4.0 * median) ++bursts;
    if (rms[b] > rms[worst]) worst = b;
  }
  if (bursts == 0) return {};
  const std::string worst_t = fmt(times[worst], 1), worst_mA = fmt(rms[worst] / km * 1e3, 0),
                    typical_mA = fmt(median / km * 1e3, 0);
  if (bursts == 1) return fillTemplate(identify_words::kBurstOne, {worst_t, worst_mA, typical_mA});
  return fillTemplate(identify_words::kBursts,
                      {std::to_string(bursts), worst_t, worst_mA, typical_mA});
}

// The long-run covariance of the score sum sum_t phi_t e_t (Newey-West, Bartlett weights): the
// filter makes neighbouring residuals alike, so the textbook sigma^2 (Phi^T Phi)^-1 would be too
// narrow. Computed on every `stride`-th row (the sum of autocovariances at multiples of the
// stride, times the stride, approximates the sum over every lag when the correlation spans many
// strides), with lags up to `lags` strides.
Matrix4 scoreCovariance(const Matrix& phi, const Eigen::VectorXd& e,
                        const std::vector<long long>& rows, long long stride, long long lags) {
  // rows[j]: the recording row of phi's row j, increasing.
  std::vector<Vector4> g;
  std::vector<long long> at;
  for (std::size_t j = 0; j < rows.size(); ++j) {
    if (rows[j] % stride != 0) continue;
    g.push_back(phi.row(static_cast<Eigen::Index>(j)).transpose() *
                e(static_cast<Eigen::Index>(j)));
    at.push_back(rows[j] / stride);
  }
  Matrix4 s = Matrix4::Zero();
  for (std::size_t a = 0; a < g.size(); ++a) {
    s += g[a] * g[a].transpose();
    for (std::size_t b = a + 1; b < g.size() && at[b] - at[a] <= lags; ++b) {
      const double w = 1.0 - static_cast<double>(at[b] - at[a]) / static_cast<double>(lags + 1);
      const Matrix4 c = g[a] * g[b].transpose();
      s += w * (c + c.transpose());
    }
  }
  return s * static_cast<double>(stride);
}

Filtered filterAt(const Recording& rec, double h, double fc) {
  const std::size_t n = rec.t_s.size();
  Filtered f;
  const std::vector<double> theta_f = zeroPhaseLowPass(rec.theta_rad, h, fc);
  f.omega = centralDerivative(theta_f, h);
  f.alpha.assign(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k)
    f.alpha[k] = (theta_f[k + 1] - 2.0 * theta_f[k] + theta_f[k - 1]) / (h * h);
  // The sign of the velocity from a wider low-pass: the fit's own would move the zero crossings
  // (it attenuates the faster tones), and the sign column is filtered afterwards anyway.
  f.omega_wide =
      centralDerivative(zeroPhaseLowPass(rec.theta_rad, h, std::min(4.0 * fc, 0.2 / h)), h);
  std::vector<double> sign(n), cosine(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double w = f.omega_wide[k];
    sign[k] = w > 0.0 ? 1.0 : w < 0.0 ? -1.0 : 0.0;
    cosine[k] = std::cos(rec.theta_rad[k]);
  }
  f.sign = zeroPhaseLowPass(sign, h, fc);
  f.cosine = zeroPhaseLowPass(cosine, h, fc);
  f.current = zeroPhaseLowPass(rec.current_A, h, fc);
  f.current_rate = centralDerivative(f.current, h);
  return f;
}

Problem4 problemOf(const Filtered& f, const std::vector<long long>& rows, double km, double h,
                   double shift) {
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size());
  Problem4 p{Matrix(m, kParams), Eigen::VectorXd(m)};
  for (Eigen::Index j = 0; j < m; ++j) {
    const std::size_t k = static_cast<std::size_t>(rows[static_cast<std::size_t>(j)]);
    p.phi.row(j) << f.alpha[k], f.omega[k], f.sign[k], -f.cosine[k];
    p.y(j) = km * (f.current[k] + shift * h * f.current_rate[k]);
  }
  return p;
}

// Column-pivoting QR on columns scaled to unit norm; the condition number of the scaled columns.
Vector4 solveScaled(const Problem4& p, double* condition) {
  const Vector4 scale = p.phi.colwise().norm().transpose();
  const Matrix scaled = p.phi * scale.cwiseInverse().asDiagonal();
  if (condition) {
    const Eigen::SelfAdjointEigenSolver<Matrix4> gram(scaled.transpose() * scaled);
    *condition =
        std::sqrt(gram.eigenvalues().maxCoeff() / std::max(gram.eigenvalues().minCoeff(), 1e-300));
  }
  return scaled.colPivHouseholderQr().solve(p.y).cwiseQuotient(scale);
}

// A damping that grows with speed: the fit again with a fifth column, the speed above the used
// samples' median speed (with the motion's sign), through the same filter. A relaxed knee needs
// none (its coefficient stays near 0); a stretch reflex above a threshold speed, or a patient
// resisting fast motion, needs one, and B alone then holds it. "" when the extra damping is under
// a quarter of B.
std::string speedDependence(const Problem4& p, const Filtered& f,
                            const std::vector<long long>& rows, double h, double fc,
                            double viscous) {
  std::vector<double> speeds;
  for (long long k : rows) speeds.push_back(std::abs(f.omega[static_cast<std::size_t>(k)]));
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2),
                   speeds.end());
  const double median_rad_s = speeds[speeds.size() / 2];
  std::vector<double> excess(f.omega_wide.size());
  for (std::size_t k = 0; k < excess.size(); ++k) {
    const double w = f.omega_wide[k];
    excess[k] = std::max(std::abs(w) - median_rad_s, 0.0) * (w > 0.0 ? 1.0 : -1.0);
  }
  const std::vector<double> excess_f = zeroPhaseLowPass(excess, h, fc);
  Eigen::MatrixXd phi(p.phi.rows(), kParams + 1);
  phi.leftCols(kParams) = p.phi;
  for (Eigen::Index j = 0; j < phi.rows(); ++j)
    phi(j, kParams) = excess_f[static_cast<std::size_t>(rows[static_cast<std::size_t>(j)])];
  const Eigen::VectorXd scale = phi.colwise().norm().transpose();
  if (!(scale(kParams) > 0.0)) return {};
  const Eigen::VectorXd beta = (phi * scale.cwiseInverse().asDiagonal())
                                   .colPivHouseholderQr()
                                   .solve(p.y)
                                   .cwiseQuotient(scale);
  const double extra = beta(kParams);
  if (!(extra > 0.25 * viscous) || !(extra > 0.05)) return {};
  return fillTemplate(identify_words::kDampingGrows,
                      {fmt(median_rad_s * kRadToDeg, 0), fmt(extra, 2), fmt(viscous, 2)});
}

}  // namespace kjosim::identify_detail
