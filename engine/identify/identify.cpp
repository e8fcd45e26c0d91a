#include "engine/identify/identify.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/identify/fit_parts.h"
#include "engine/identify/identify_words.h"
#include "engine/identify/zero_phase.h"
#include "engine/schema/phrase.h"
#include "engine/schema/problem.h"

namespace kjosim {

namespace {

using namespace identify_detail;

constexpr double kZ975 = 1.959963984540054;  // the 97.5 % point of N(0, 1): a 95 % interval
// The cutoff is this many times the motion's bandwidth (docs/identification.md: the bias of J
// against the noise in theta'').
constexpr double kCutoffPerBandwidth = 5.0;
constexpr double kMinCutoff_Hz = 2.0;
// Most of the cutoff relative to the sampling rate: 1 kHz -> 50 Hz.
constexpr double kMaxCutoffPerRate = 0.05;
constexpr double kMaxCondition = 1e3;  // of the column-scaled regressor
constexpr long long kMinUsed = 500;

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
      return fillTemplate(
          identify_words::kNotUniform,
          {fmt(t[k], 4), fmt(t[k + 1], 4), fmt(dt[k] * 1e3, 3), fmt(period_s * 1e3, 3)});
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

// The first `count` characters of UTF-8 text (a text field's limit counts characters, and a cut
// must not split one).
std::string leadingCharacters(const std::string& text, std::size_t count) {
  std::size_t end = 0, seen = 0;
  while (end < text.size()) {
    if ((static_cast<unsigned char>(text[end]) & 0xC0) != 0x80 && seen++ == count) break;
    ++end;
  }
  return text.substr(0, end);
}

}  // namespace

const char* leftOutName(LeftOut reason) {
  switch (reason) {
    case LeftOut::Window:
      return identify_words::kOutsideWindow;
    case LeftOut::Startup:
      return identify_words::kStartup;
    case LeftOut::FilterEdge:
      return identify_words::kFilterEdge;
    case LeftOut::Stop:
      return identify_words::kAtStop;
    case LeftOut::Saturated:
      return identify_words::kSaturated;
    case LeftOut::Slow:
      return identify_words::kTooSlow;
    case LeftOut::Count:
      break;
  }
  return "";
}

const std::vector<std::string_view>& identifyTemplates() {
  using namespace identify_words;
  static const std::vector<std::string_view> all = {kTooFewRows,         kNoTorqueConstant,
                                                    kNotUniform,         kEmptyWindow,
                                                    kCutoffTooHigh,      kTooFewUsed,
                                                    kCannotSeparate,     kNotPhysical,
                                                    kInertiaNotPositive, kGravityNotPositive,
                                                    kViscousNegative,    kSolidNegative,
                                                    kIllConditioned,     kOnlyFlexion,
                                                    kOnlyExtension,      kNeverFast,
                                                    kNarrowRange,        kNeverQuick,
                                                    kPoorlyDetermined,   kLowRSquared,
                                                    kBurstOne,           kBursts,
                                                    kDampingGrows,       kShortMotion,
                                                    kOutsideWindowCount, kStartupCount,
                                                    kFilterEdgeCount,    kAtStopCount,
                                                    kSaturatedCount,     kTooSlowCount};
  return all;
}

const char* leftOutCountTemplate(LeftOut reason) {
  switch (reason) {
    case LeftOut::Window:
      return identify_words::kOutsideWindowCount;
    case LeftOut::Startup:
      return identify_words::kStartupCount;
    case LeftOut::FilterEdge:
      return identify_words::kFilterEdgeCount;
    case LeftOut::Stop:
      return identify_words::kAtStopCount;
    case LeftOut::Saturated:
      return identify_words::kSaturatedCount;
    case LeftOut::Slow:
    case LeftOut::Count:
      break;
  }
  return identify_words::kTooSlowCount;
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
    out.refusal = identify_words::kTooFewRows;
    return out;
  }
  if (!(o.km_Nm_per_A > 0.0)) {
    out.refusal = identify_words::kNoTorqueConstant;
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
    out.refusal =
        fillTemplate(identify_words::kEmptyWindow,
                     {fmt(fit.from_s), fmt(fit.to_s), fmt(rec.t_s.front()), fmt(rec.t_s.back())});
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
    out.refusal = fillTemplate(identify_words::kCutoffTooHigh,
                               {fmt(fit.cutoff_Hz), fmt(0.4 / h), fmt(h * 1e3)});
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
                      fillTemplate(leftOutCountTemplate(static_cast<LeftOut>(r)),
                                   {std::to_string(fit.left_out[static_cast<std::size_t>(r)])});
  }
  if (fit.samples_used < kMinUsed) {
    out.refusal = fillTemplate(identify_words::kTooFewUsed,
                               {std::to_string(fit.samples_used), std::to_string(n), left_out_words,
                                fmt(o.min_speed_deg_s, 0)});
    return out;
  }
  if (std::string why =
          missingMotion(rec.theta_rad, f.omega, f.alpha, fit.used, fit.samples_used, o);
      !why.empty()) {
    out.refusal = fillTemplate(identify_words::kCannotSeparate, {why});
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
  // the cutoff (the fit at half and twice the cutoff, on the same rows): half of each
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
      !(J.value > 0.0)   ? fillTemplate(identify_words::kInertiaNotPositive, {fmt(J.value, 4)})
      : !(G.value > 0.0) ? fillTemplate(identify_words::kGravityNotPositive, {fmt(G.value)})
      : B.value < 0.0    ? fillTemplate(identify_words::kViscousNegative, {fmt(B.value)})
      : A.value < 0.0    ? fillTemplate(identify_words::kSolidNegative, {fmt(A.value)})
                         : "";
  if (!physical.empty()) {
    out.refusal = fillTemplate(identify_words::kNotPhysical, {physical});
    return out;
  }
  if (fit.condition_number > kMaxCondition) {
    out.refusal = fillTemplate(identify_words::kIllConditioned, {fmt(fit.condition_number, 0)});
    return out;
  }
  for (const ParameterFit& p : fit.parameters) {
    if (p.high - p.low > p.value) {
      fit.warnings.push_back(fillTemplate(identify_words::kPoorlyDetermined,
                                          {p.symbol, fmt(p.low, 4), fmt(p.high, 4), p.unit}));
    }
  }
  if (fit.r_squared < 0.9) {
    fit.warnings.push_back(fillTemplate(identify_words::kLowRSquared,
                                        {fmt(100.0 * fit.r_squared, 1), fmt(fit.r_squared)}));
  }
  if (const std::string burst = residualBurst(e, rows, rec.t_s, o.km_Nm_per_A); !burst.empty())
    fit.warnings.push_back(burst);
  if (const std::string reflex = speedDependence(problem, f, rows, h, fc, beta(1)); !reflex.empty())
    fit.warnings.push_back(reflex);
  const double used_s = static_cast<double>(fit.samples_used) * h;
  if (used_s < 20.0) {
    fit.warnings.push_back(fillTemplate(identify_words::kShortMotion, {fmt(used_s, 1)}));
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
  p.name = leadingCharacters(base.name, 80 - suffix.size()) + suffix;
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
  p.description = leadingCharacters(d, 2000);
  return p;
}

}  // namespace kjosim
