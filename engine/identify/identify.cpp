#include "engine/identify/identify.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/identify/zero_phase.h"
#include "engine/schema/problem.h"

namespace kjosim {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr double kZ975 = 1.959963984540054;  // the 97.5 % point of N(0, 1): a 95 % interval
constexpr int kParams = 4;
// The cutoff is this many times the motion's bandwidth (docs/identification.md: the bias of J
// against the noise in theta'').
constexpr double kCutoffPerBandwidth = 5.0;
constexpr double kMinCutoff_Hz = 2.0;
// Most of the cutoff relative to the sampling rate: 1 kHz -> 50 Hz.
constexpr double kMaxCutoffPerRate = 0.05;
constexpr double kMaxCondition = 1e3;  // of the column-scaled regressor
constexpr long long kMinUsed = 500;

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, kParams>;
using Vector4 = Eigen::Matrix<double, kParams, 1>;
using Matrix4 = Eigen::Matrix<double, kParams, kParams>;

std::string fmt(double v, int digits = 3) {
  return formatNumber(std::round(v * std::pow(10.0, digits)) / std::pow(10.0, digits));
}

bool cancelled(const std::atomic<bool>* cancel) {
  return cancel && cancel->load(std::memory_order_relaxed);
}

// The sampling period; "" or why the recording is not uniformly sampled.
std::string samplePeriod(const std::vector<double>& t, double& period_s) {
  std::vector<double> dt(t.size() - 1);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) dt[k] = t[k + 1] - t[k];
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  period_s = sorted[sorted.size() / 2];
  for (std::size_t k = 0; k < dt.size(); ++k) {
    if (std::abs(dt[k] - period_s) > 0.05 * period_s) {
      return "the recording is not sampled uniformly: the rows at t = " + fmt(t[k], 4) + " s and " +
             fmt(t[k + 1], 4) + " s are " + fmt(dt[k] * 1e3, 3) + " ms apart, the others about " +
             fmt(period_s * 1e3, 3) +
             " ms (the filter needs one sample period: resample the recording, or fit a window "
             "without the gap with --from and --to)";
    }
  }
  return {};
}

// Marks `out` true within `reach` samples of every flagged sample.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& flags, long long reach) {
  const long long n = static_cast<long long>(flags.size());
  std::vector<std::uint8_t> out(flags.size(), 0);
  long long last = std::numeric_limits<long long>::min() / 2;
  for (long long k = 0; k < n; ++k) {
    if (flags[static_cast<std::size_t>(k)]) last = k;
    if (k - last <= reach) out[static_cast<std::size_t>(k)] = 1;
  }
  last = std::numeric_limits<long long>::max() / 2;
  for (long long k = n - 1; k >= 0; --k) {
    if (flags[static_cast<std::size_t>(k)]) last = k;
    if (last - k <= reach) out[static_cast<std::size_t>(k)] = 1;
  }
  return out;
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
    return std::string("it moves only in ") + (share > 0.5 ? "flexion" : "extension") +
           " (the knee " + (share > 0.5 ? "bends" : "straightens") + " in " +
           fmt(100.0 * std::max(share, 1.0 - share), 0) +
           " % of the samples it moves in): record both directions, so the solid friction A "
           "can be told from gravity and from the motor's effort";
  }
  const double fast_deg_s = percentile(speeds, 0.9);
  if (fast_deg_s < 5.0 * o.min_speed_deg_s) {
    return "it never moves fast (90 % of its motion is slower than " + fmt(fast_deg_s, 0) +
           " deg/s): include fast motion, above " + fmt(5.0 * o.min_speed_deg_s, 0) +
           " deg/s, so the viscous friction B can be told from the solid friction A";
  }
  if (hi - lo < 30.0 * kDegToRad) {
    return "it covers only " + fmt((hi - lo) * kRadToDeg, 0) + " deg (" + fmt(lo * kRadToDeg, 0) +
           " to " + fmt(hi * kRadToDeg, 0) +
           " deg): move through a wide range, at least 30 deg and better 20 to 100 deg, so "
           "gravity tau_g can be told from friction";
  }
  const double quick_deg_s2 = percentile(accelerations, 0.9);
  if (quick_deg_s2 < 60.0) {
    return "it never changes speed quickly (90 % of its accelerations are below " +
           fmt(quick_deg_s2, 0) +
           " deg/s^2): include quick changes of direction, so the inertia J can be measured";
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
  return "the current departs from the model in " + std::to_string(bursts) +
         (bursts == 1 ? " second" : " seconds") +
         " of the recording (the worst from t = " + fmt(times[worst], 1) + " s, " +
         fmt(rms[worst] / km * 1e3, 0) + " mA RMS against " + fmt(median / km * 1e3, 0) +
         " mA in a typical second): a spasm, the patient's own effort or a bump on the cuff is "
         "a torque the model has no term for; fit a window without it (--from, --to) or record "
         "again with the patient relaxed";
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

// The fit's signals at one cutoff: the angle's derivatives, the two nonlinear regressors and
// the current, all through the same zero-phase low-pass, so the filtered equation holds where
// the unfiltered one does (docs/identification.md, "The filter").
struct Filtered {
  std::vector<double> omega, alpha, sign, cosine, current, current_rate;
  std::vector<double> omega_wide;  // the velocity the sign is taken from (unfiltered by fc)
};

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

// The least-squares problem on the used rows, the current taken `shift` samples later than the
// angle (the recording does not say where inside its period a current sample lies).
struct Problem4 {
  Matrix phi;
  Eigen::VectorXd y;
};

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
  return "the damping grows with speed: above " + fmt(median_rad_s * kRadToDeg, 0) +
         " deg/s the knee resists " + fmt(extra, 2) +
         " N m s/rad more than the fit's B = " + fmt(viscous, 2) +
         " N m s/rad. A stretch reflex (spasticity) or the patient resisting fast motion does "
         "this; B then holds it, which is what the controller meets at these speeds but not the "
         "passive knee";
}

}  // namespace

const char* leftOutName(LeftOut reason) {
  switch (reason) {
    case LeftOut::Window:
      return "outside the window";
    case LeftOut::Startup:
      return "start-up";
    case LeftOut::FilterEdge:
      return "filter edge";
    case LeftOut::Stop:
      return "at a mechanical stop";
    case LeftOut::Saturated:
      return "drive saturated";
    case LeftOut::Slow:
      return "too slow (static friction)";
    case LeftOut::Count:
      break;
  }
  return "";
}

IdentifyOptions identifyOptionsFor(const Profile& base) {
  IdentifyOptions o;
  const PlantParameters p = derivePlant(base);
  o.km_Nm_per_A = p.km_Nm_per_A;
  o.i_max_A = base.drive.i_max_A;
  o.theta_min_rad = p.theta_min_rad;
  o.theta_max_rad = p.theta_max_rad;
  return o;
}

IdentifyOutcome identifyPlant(const Recording& rec, const IdentifyOptions& o,
                              const std::atomic<bool>* cancel) {
  IdentifyOutcome out;
  const std::size_t n = rec.t_s.size();
  if (n < 100 || rec.theta_rad.size() != n || rec.current_A.size() != n) {
    out.refusal = "the recording needs at least 100 rows of time, angle and current";
    return out;
  }
  if (!(o.km_Nm_per_A > 0.0)) {
    out.refusal = "the base profile's torque constant km must be > 0 N m/A";
    return out;
  }
  double h = 0.0;
  if (std::string why = samplePeriod(rec.t_s, h); !why.empty()) {
    out.refusal = why;
    return out;
  }
  PlantFit fit;
  fit.sample_period_s = h;
  fit.samples_total = static_cast<long long>(n);
  fit.from_s = o.from_s.value_or(rec.t_s.front());
  fit.to_s = o.to_s.value_or(rec.t_s.back());
  if (!(fit.to_s > fit.from_s) || fit.to_s < rec.t_s.front() || fit.from_s > rec.t_s.back()) {
    out.refusal = "the window " + fmt(fit.from_s) + " to " + fmt(fit.to_s) +
                  " s holds no samples (the recording runs from " + fmt(rec.t_s.front()) + " to " +
                  fmt(rec.t_s.back()) + " s)";
    return out;
  }
  const auto inWindow = [&](std::size_t k) {
    return rec.t_s[k] >= fit.from_s && rec.t_s[k] <= fit.to_s;
  };

  // The cutoff: given, or from the bandwidth of the motion inside the window.
  std::vector<double> window_theta;
  for (std::size_t k = 0; k < n; ++k) {
    if (inWindow(k)) window_theta.push_back(rec.theta_rad[k]);
  }
  fit.motion_bandwidth_Hz = motionBandwidth_Hz(window_theta, h, 0.99);
  const double max_cutoff_Hz = kMaxCutoffPerRate / h;
  fit.cutoff_Hz = o.cutoff_Hz > 0.0
                      ? o.cutoff_Hz
                      : std::clamp(kCutoffPerBandwidth * fit.motion_bandwidth_Hz, kMinCutoff_Hz,
                                   std::max(kMinCutoff_Hz, max_cutoff_Hz));
  if (fit.cutoff_Hz >= 0.4 / h) {
    out.refusal = "the filter's cutoff " + fmt(fit.cutoff_Hz) + " Hz must be below " +
                  fmt(0.4 / h) + " Hz for a recording sampled every " + fmt(h * 1e3) + " ms";
    return out;
  }
  if (cancelled(cancel)) return {std::nullopt, "cancelled"};

  const double fc = fit.cutoff_Hz;
  const Filtered f = filterAt(rec, h, fc);
  if (cancelled(cancel)) return {std::nullopt, "cancelled"};

  // What is left out, each sample once, by the first reason that holds.
  const long long edge = zeroPhaseEdgeSamples(h, fc);
  std::vector<std::uint8_t> at_stop(n, 0), saturated(n, 0);
  const double margin_rad = o.stop_margin_deg * kDegToRad;
  for (std::size_t k = 0; k < n; ++k) {
    at_stop[k] = rec.theta_rad[k] < o.theta_min_rad + margin_rad ||
                 rec.theta_rad[k] > o.theta_max_rad - margin_rad ||
                 (!rec.stop_contact.empty() && rec.stop_contact[k]);
    saturated[k] = std::abs(rec.current_A[k]) >= 0.999 * o.i_max_A ||
                   (!rec.saturated.empty() && rec.saturated[k]);
  }
  // A stop's impulse and a clipped current reach the filtered signals within the filter's memory.
  at_stop = dilate(at_stop, edge);
  saturated = dilate(saturated, edge);
  const double min_speed_rad_s = o.min_speed_deg_s * kDegToRad;
  const double startup_end_s = rec.t_s.front() + (o.from_s ? 0.0 : o.startup_s);
  fit.used.assign(n, 0);
  std::vector<long long> rows;
  for (std::size_t k = 0; k < n; ++k) {
    LeftOut why = LeftOut::Count;
    const long long kk = static_cast<long long>(k);
    if (!inWindow(k))
      why = LeftOut::Window;
    else if (rec.t_s[k] < startup_end_s)
      why = LeftOut::Startup;
    else if (kk < edge || kk >= static_cast<long long>(n) - edge)
      why = LeftOut::FilterEdge;
    else if (at_stop[k])
      why = LeftOut::Stop;
    else if (saturated[k])
      why = LeftOut::Saturated;
    else if (std::abs(f.omega[k]) < min_speed_rad_s)
      why = LeftOut::Slow;
    if (why == LeftOut::Count) {
      fit.used[k] = 1;
      rows.push_back(kk);
    } else {
      ++fit.left_out[static_cast<std::size_t>(why)];
    }
  }
  fit.samples_used = static_cast<long long>(rows.size());
  std::string left_out_words;
  for (int r = 0; r < static_cast<int>(LeftOut::Count); ++r) {
    if (fit.left_out[static_cast<std::size_t>(r)] == 0) continue;
    left_out_words += (left_out_words.empty() ? "" : ", ") +
                      std::to_string(fit.left_out[static_cast<std::size_t>(r)]) + " " +
                      leftOutName(static_cast<LeftOut>(r));
  }
  if (fit.samples_used < kMinUsed) {
    out.refusal = "only " + std::to_string(fit.samples_used) + " of " + std::to_string(n) +
                  " samples are left that the model describes (left out: " + left_out_words +
                  "): record a longer stretch of motion away from the stops, moving faster than " +
                  fmt(o.min_speed_deg_s, 0) + " deg/s";
    return out;
  }
  if (std::string why =
          missingMotion(rec.theta_rad, f.omega, f.alpha, fit.used, fit.samples_used, o);
      !why.empty()) {
    out.refusal = "the recording cannot separate the four parameters: " + why;
    return out;
  }

  // km i = J theta'' + B theta' + A sgn(theta') - tau_g cos(theta), filtered, on the used rows.
  const Problem4 problem = problemOf(f, rows, o.km_Nm_per_A, h, 0.0);
  const Matrix& phi = problem.phi;
  const Eigen::VectorXd& y = problem.y;
  const Eigen::Index m = phi.rows();
  const Vector4 beta = solveScaled(problem, &fit.condition_number);
  if (cancelled(cancel)) return {std::nullopt, "cancelled"};
  const Eigen::VectorXd e = y - phi * beta;

  const double y_mean = y.mean();
  const double ss_tot = (y.array() - y_mean).square().sum();
  fit.r_squared = ss_tot > 0.0 ? 1.0 - e.squaredNorm() / ss_tot : 0.0;
  fit.residual_rms_A = std::sqrt(e.squaredNorm() / static_cast<double>(m)) / o.km_Nm_per_A;

  // 95 % intervals from the sandwich (Phi^T Phi)^-1 S (Phi^T Phi)^-1 with S the long-run
  // covariance of the scores over the filter's memory.
  const long long stride = std::max(1LL, static_cast<long long>(std::floor(0.125 / (fc * h))));
  const long long lags = std::max(
      1LL, static_cast<long long>(std::ceil(3.0 / (fc * h * static_cast<double>(stride)))));
  const Matrix4 bread = (phi.transpose() * phi).inverse();
  const Matrix4 cov = bread * scoreCovariance(phi, e, rows, stride, lags) * bread;
  // What the recording cannot decide, as bounds added to the statistical interval: where in its
  // period a current sample lies (the fit with the current half a sample earlier and later) and
  // the cutoff (the fit at 1.5 times lower and higher cutoffs, on the same rows): half of each
  // spread. Without them the intervals of a long clean recording are narrower than these effects.
  const Vector4 early = solveScaled(problemOf(f, rows, o.km_Nm_per_A, h, -0.5), nullptr);
  const Vector4 late = solveScaled(problemOf(f, rows, o.km_Nm_per_A, h, 0.5), nullptr);
  if (cancelled(cancel)) return {std::nullopt, "cancelled"};
  const Vector4 lower =
      solveScaled(problemOf(filterAt(rec, h, fc / 2.0), rows, o.km_Nm_per_A, h, 0.0), nullptr);
  if (cancelled(cancel)) return {std::nullopt, "cancelled"};
  const Vector4 higher = solveScaled(
      problemOf(filterAt(rec, h, std::min(2.0 * fc, 0.4 / h)), rows, o.km_Nm_per_A, h, 0.0),
      nullptr);
  const Vector4 systematic = 0.5 * ((late - early).cwiseAbs() + (higher - lower).cwiseAbs());
  static const char* kKeys[kParams] = {"inertia_kgm2", "viscous_Nms_per_rad", "coulomb_Nm",
                                       "gravity_Nm"};
  static const char* kSymbols[kParams] = {"J", "B", "A", "τg"};
  static const char* kUnits[kParams] = {"kg·m²", "N·m·s/rad", "N·m", "N·m"};
  for (int j = 0; j < kParams; ++j) {
    ParameterFit& p = fit.parameters[static_cast<std::size_t>(j)];
    p.key = kKeys[j];
    p.symbol = kSymbols[j];
    p.unit = kUnits[j];
    p.value = beta(j);
    p.std_error = std::sqrt(std::max(cov(j, j), 0.0));
    p.systematic = systematic(j);
    p.low = p.value - kZ975 * p.std_error - p.systematic;
    p.high = p.value + kZ975 * p.std_error + p.systematic;
  }

  // A fit that is no knee: refused, never written.
  const ParameterFit& J = fit.parameters[0];
  const ParameterFit& B = fit.parameters[1];
  const ParameterFit& A = fit.parameters[2];
  const ParameterFit& G = fit.parameters[3];
  const std::string physical =
      !(J.value > 0.0) ? "the inertia J came out " + fmt(J.value, 4) + " kg m^2 (it must be > 0)"
      : !(G.value > 0.0)
          ? "the gravity torque tau_g came out " + fmt(G.value) + " N m (it must be > 0)"
      : B.value < 0.0
          ? "the viscous friction B came out " + fmt(B.value) + " N m s/rad (it cannot be negative)"
      : A.value < 0.0
          ? "the solid friction A came out " + fmt(A.value) + " N m (it cannot be negative)"
          : "";
  if (!physical.empty()) {
    out.refusal = "the fit is not physically possible: " + physical +
                  ". Check that the current's sign drives flexion (+ angle), that the angle is "
                  "the knee's (0 deg extended) in the unit given, and that the patient was "
                  "relaxed";
    return out;
  }
  if (fit.condition_number > kMaxCondition) {
    out.refusal =
        "the recording cannot separate the four parameters (the regressor's condition "
        "number is " +
        fmt(fit.condition_number, 0) +
        "): record slow and fast motion, both directions, over a wide range (the "
        "bundled identification exercise does)";
    return out;
  }
  for (const ParameterFit& p : fit.parameters) {
    if (p.high - p.low > p.value) {
      fit.warnings.push_back(std::string(p.symbol) + " is poorly determined: its 95 % interval " +
                             fmt(p.low, 4) + " to " + fmt(p.high, 4) + " " + p.unit +
                             " is wider than the estimate");
    }
  }
  if (fit.r_squared < 0.9) {
    fit.warnings.push_back("the model explains only " + fmt(100.0 * fit.r_squared, 1) +
                           " % of the current's variation (R² " + fmt(fit.r_squared) +
                           "): was the patient relaxed? spasms, effort or a loose cuff break it");
  }
  if (const std::string burst = residualBurst(e, rows, rec.t_s, o.km_Nm_per_A); !burst.empty())
    fit.warnings.push_back(burst);
  if (const std::string reflex = speedDependence(problem, f, rows, h, fc, beta(1)); !reflex.empty())
    fit.warnings.push_back(reflex);
  const double used_s = static_cast<double>(fit.samples_used) * h;
  if (used_s < 20.0) {
    fit.warnings.push_back("only " + fmt(used_s, 1) +
                           " s of motion were used: a recording of 40 s or more gives tighter "
                           "intervals");
  }

  // The chart: every row's filtered current and the fit's prediction (NaN at the filter edges).
  fit.t_s = rec.t_s;
  fit.measured_A = f.current;
  fit.predicted_A.assign(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = static_cast<std::size_t>(edge); k + static_cast<std::size_t>(edge) < n;
       ++k) {
    const double torque =
        beta(0) * f.alpha[k] + beta(1) * f.omega[k] + beta(2) * f.sign[k] - beta(3) * f.cosine[k];
    fit.predicted_A[k] = torque / o.km_Nm_per_A;
  }
  out.fit = std::move(fit);
  return out;
}

IdentificationRecord identificationRecord(const PlantFit& fit, const Recording& recording,
                                          double km_Nm_per_A, const std::string& date) {
  IdentificationRecord r;
  const std::size_t slash = recording.file.find_last_of('/');
  r.recording = slash == std::string::npos ? recording.file : recording.file.substr(slash + 1);
  r.recording_sha256 = recording.sha256;
  r.date = date;
  r.from_s = fit.from_s;
  r.to_s = fit.to_s;
  r.km_Nm_per_A = km_Nm_per_A;
  IdentifiedValue* values[kParams] = {&r.inertia_kgm2, &r.viscous_Nms_per_rad, &r.coulomb_Nm,
                                      &r.gravity_Nm};
  for (int j = 0; j < kParams; ++j) {
    const ParameterFit& p = fit.parameters[static_cast<std::size_t>(j)];
    *values[j] = {p.value, p.low, p.high};
  }
  r.r_squared = fit.r_squared;
  r.residual_rms_A = fit.residual_rms_A;
  r.condition_number = fit.condition_number;
  r.filter_cutoff_Hz = fit.cutoff_Hz;
  r.samples_used = fit.samples_used;
  r.samples_left_out = fit.samples_total - fit.samples_used;
  // The used rows, evenly thinned to at most kMaxFitTraceRows.
  const long long stride =
      std::max(1LL, (fit.samples_used + static_cast<long long>(kMaxFitTraceRows) - 1) /
                        static_cast<long long>(kMaxFitTraceRows));
  long long seen = 0;
  for (std::size_t k = 0; k < fit.used.size(); ++k) {
    if (!fit.used[k]) continue;
    if (seen++ % stride == 0 && r.fit_trace.size() < kMaxFitTraceRows)
      r.fit_trace.push_back({fit.t_s[k], fit.measured_A[k], fit.predicted_A[k]});
  }
  return r;
}

Profile identifiedProfile(const Profile& base, const IdentificationRecord& r) {
  Profile p = base;
  p.overrides.inertia_kgm2 = r.inertia_kgm2.value;
  p.overrides.viscous_Nms_per_rad = r.viscous_Nms_per_rad.value;
  p.overrides.coulomb_Nm = r.coulomb_Nm.value;
  p.overrides.gravity_Nm = r.gravity_Nm.value;
  p.identification = r;
  const std::string suffix = " (identified)";
  p.name = base.name.substr(0, 80 - suffix.size()) + suffix;
  const auto value = [](const IdentifiedValue& v, const char* unit) {
    return fmt(v.value, 4) + " " + unit + " (" + fmt(v.low, 4) + " to " + fmt(v.high, 4) + ")";
  };
  std::string d =
      "Identified from the recording " + r.recording + " (SHA-256 " +
      r.recording_sha256.substr(0, 16) + "...) on " + r.date + ", " + fmt(r.from_s, 2) + " to " +
      fmt(r.to_s, 2) + " s: J = " + value(r.inertia_kgm2, "kg m^2") +
      ", B = " + value(r.viscous_Nms_per_rad, "N m s/rad") + ", A = " + value(r.coulomb_Nm, "N m") +
      ", tau_g = " + value(r.gravity_Nm, "N m") + " (95 % intervals); R^2 " + fmt(r.r_squared, 4) +
      ", residual " + fmt(r.residual_rms_A, 4) + " A RMS, " + std::to_string(r.samples_used) +
      " samples used. Base profile: " + base.name + ".";
  p.description = d.substr(0, 2000);
  return p;
}

}  // namespace kjosim
