#include "engine/control/fractional.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace kjosim {
namespace {

constexpr double kPi = 3.14159265358979323846;

void checkOrder(double beta, double h) {
  if (!(beta > 0.0 && beta < 1.0)) {
    throw std::invalid_argument("fractional order beta must be in (0, 1), got " +
                                std::to_string(beta));
  }
  if (!(h > 0.0) || !std::isfinite(h)) {
    throw std::invalid_argument("fractional step must be > 0 s, got " + std::to_string(h));
  }
}

// sum_{k >= kmin} C(p, k) x^k, i.e. (1 + x)^p minus its first kmin Taylor terms, computed
// without the cancellation a direct subtraction suffers when x is small (|x| = 1/m, m large).
long double binomialTail(long double p, long double x, int kmin) {
  long double term = 1.0L;  // C(p, k) x^k for k = 0
  long double head = 0.0L;
  for (int k = 0; k < kmin; ++k) {
    head += term;
    term *= (p - k) / (k + 1) * x;
  }
  if (std::fabs(x) > 0.125L) return std::pow(1.0L + x, p) - head;
  long double sum = 0.0L;
  for (int k = kmin; k < kmin + 60; ++k) {
    sum += term;
    if (std::fabs(term) <= 1e-21L * std::fabs(sum)) break;
    term *= (p - k) / (k + 1) * x;
  }
  return sum;
}

}  // namespace

FractionalMemory::FractionalMemory(double beta, double h) : beta_(beta), h_(h) {
  checkOrder(beta, h);
}

// ---------------------------------------------------------------- reference path

ReferenceFractionalMemory::ReferenceFractionalMemory(double beta, double step_s)
    : FractionalMemory(beta, step_s) {}

void ReferenceFractionalMemory::push(double g) {
  g_.push_back(g);
}

void ReferenceFractionalMemory::growWeights(std::size_t n) const {
  const long double gamma = 1.0L - beta_;
  const long double p = gamma + 1.0L;
  // b_j = (j+1)^gamma - j^gamma  (L1 weights), trap_j = (m+1)^p - 2 m^p + (m-1)^p.
  while (l1_weight_.size() <= n) {
    const std::size_t j = l1_weight_.size();
    if (j == 0) {
      l1_weight_.push_back(1.0);
      trap_weight_.push_back(0.0);  // unused: m = 0 is the newest sample, weight 1
      continue;
    }
    const long double m = static_cast<long double>(j);
    const long double x = 1.0L / m;
    l1_weight_.push_back(static_cast<double>(std::pow(m, gamma) * binomialTail(gamma, x, 1)));
    const long double even = binomialTail(p, x, 2) + binomialTail(p, -x, 2);
    trap_weight_.push_back(static_cast<double>(std::pow(m, p) * even));
  }
}

double ReferenceFractionalMemory::integral() const {
  const std::size_t count = g_.size();
  if (count < 2) return 0.0;
  const std::size_t n = count - 1;
  growWeights(n);
  const long double gamma = 1.0L - beta_;
  const long double p = gamma + 1.0L;
  // Oldest sample: a_0 = (n-1)^p - (n-1-gamma) n^gamma = n^p [(1-x)^p - 1 + p x], x = 1/n.
  const long double nn = static_cast<long double>(n);
  const long double a0 = std::pow(nn, p) * binomialTail(p, -1.0L / nn, 2);
  long double sum = a0 * g_[0] + g_[n];
  for (std::size_t j = 1; j < n; ++j) sum += trap_weight_[n - j] * g_[j];
  return static_cast<double>(sum * std::pow(static_cast<long double>(h_), gamma) /
                             std::tgamma(gamma + 2.0L));
}

double ReferenceFractionalMemory::derivative() const {
  const std::size_t count = g_.size();
  if (count < 2) return 0.0;
  const std::size_t n = count - 1;
  growWeights(n);
  long double sum = 0.0L;
  for (std::size_t j = 0; j < n; ++j) sum += l1_weight_[j] * (g_[n - j] - g_[n - j - 1]);
  return static_cast<double>(sum * std::pow(static_cast<long double>(h_), -beta_) /
                             std::tgamma(2.0L - beta_));
}

AffineDerivative ReferenceFractionalMemory::nextDerivative() const {
  if (g_.empty()) throw std::logic_error("nextDerivative needs at least one sample");
  const std::size_t n = g_.size();  // index of the next sample
  growWeights(n);
  const long double scale =
      std::pow(static_cast<long double>(h_), -beta_) / std::tgamma(2.0L - beta_);
  long double rest = -static_cast<long double>(g_[n - 1]);
  for (std::size_t j = 1; j < n; ++j) rest += l1_weight_[j] * (g_[n - j] - g_[n - j - 1]);
  return {static_cast<double>(scale), static_cast<double>(scale * rest)};
}

// ---------------------------------------------------------------- sum of exponentials

namespace {

SumOfExponentials fitPowerKernelOnce(double beta, double delta_s, double horizon_s,
                                     double tolerance) {
  // t^-beta = 1/Gamma(beta) int_R exp(-t e^u + beta u) du, discretised by the trapezoid rule in u,
  // which converges geometrically for this analytic integrand. Tails are cut at tolerance/4:
  //  lower: int_{-inf}^{u0} e^{beta u} du = e^{beta u0}/beta  <= tol/4 * Gamma(beta) T^-beta
  //  upper: Gamma(beta, x)/Gamma(beta) <= tol/4 with x = delta e^{u1}
  const double u_lo =
      std::log(0.25 * tolerance * std::tgamma(beta + 1.0)) / beta - std::log(horizon_s);
  const double u_hi = std::log((std::log(4.6 / tolerance) + 2.0) / delta_s);
  const double prefactor = std::sin(kPi * beta) / kPi;  // 1/(Gamma(beta) Gamma(1-beta))

  const double inv_gamma = 1.0 / std::tgamma(1.0 - beta);
  const double lt0 = std::log(delta_s), lt1 = std::log(horizon_s);

  // Worst relative error of an approximation on a log grid of [delta, horizon]. The trapezoid
  // error oscillates with period du in ln t: sample it 12 times a period.
  auto worstError = [&](const SumOfExponentials& f, double du) {
    const int samples = static_cast<int>(std::ceil((lt1 - lt0) / (du / 12.0))) + 1;
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
      const double t = std::exp(lt0 + (lt1 - lt0) * i / (samples - 1));
      double approx = 0.0;
      for (std::size_t j = 0; j < f.rate.size(); ++j)
        approx += f.weight[j] * std::exp(-f.rate[j] * t);
      worst = std::max(worst, std::fabs(approx / (std::pow(t, -beta) * inv_gamma) - 1.0));
    }
    return worst;
  };

  // Reduction: the nodes with rate below 1/horizon barely decay over the horizon, and the family
  // exp(-s t), s in [0, 1/T], t in [0, T] has low numerical rank. They are replaced by m nodes at
  // Chebyshev points of [0, 1/T], each old exponential interpolated in s (Lagrange, barycentric):
  // exp(-s_j t) ~= sum_k L_k(s_j) exp(-sigma_k t), error ~ (1/2)^m / m! (m = 12: 5e-13).
  auto reduce = [&](const std::vector<double>& rate, const std::vector<double>& weight, int m) {
    const double x0 = 1.0 / horizon_s;
    std::vector<double> sigma(m), lambda(m), merged(m, 0.0);
    for (int k = 0; k < m; ++k) {
      const double theta = (2.0 * k + 1.0) * kPi / (2.0 * m);
      sigma[k] = 0.5 * x0 * (1.0 + std::cos(theta));
      lambda[k] = (k % 2 ? -1.0 : 1.0) * std::sin(theta);
    }
    SumOfExponentials out;
    for (std::size_t j = 0; j < rate.size(); ++j) {
      if (rate[j] >= x0) {
        out.rate.push_back(rate[j]);
        out.weight.push_back(weight[j]);
        continue;
      }
      double denominator = 0.0;
      int exact = -1;
      for (int k = 0; k < m; ++k) {
        if (rate[j] == sigma[k]) exact = k;
        denominator += lambda[k] / (rate[j] - sigma[k]);
      }
      for (int k = 0; k < m; ++k) {
        const double basis =
            exact >= 0 ? (k == exact ? 1.0 : 0.0) : lambda[k] / (rate[j] - sigma[k]) / denominator;
        merged[k] += weight[j] * basis;
      }
    }
    out.rate.insert(out.rate.begin(), sigma.begin(), sigma.end());
    out.weight.insert(out.weight.begin(), merged.begin(), merged.end());
    return out;
  };

  // Largest trapezoid step that meets the tolerance (fewest nodes), then the fewest Chebyshev
  // nodes for the reduced low-rate part.
  for (double du = 1.0; du > 0.01; du *= 0.92) {
    const int count = static_cast<int>(std::ceil((u_hi - u_lo) / du)) + 1;
    std::vector<double> rate(count), weight(count);
    for (int j = 0; j < count; ++j) {
      const double u = u_lo + j * du;
      rate[j] = std::exp(u);
      weight[j] = prefactor * du * std::exp(beta * u);
    }
    constexpr int kMaxLow = 24;
    SumOfExponentials best = reduce(rate, weight, kMaxLow);
    double best_error = worstError(best, du);
    if (best_error > tolerance) continue;
    int lo = 4, hi = kMaxLow;  // binary search for the smallest m that still meets the tolerance
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      SumOfExponentials trial = reduce(rate, weight, mid);
      const double e = worstError(trial, du);
      if (e <= tolerance) {
        hi = mid;
        best = std::move(trial);
        best_error = e;
      } else {
        lo = mid + 1;
      }
    }
    best.max_relative_error = best_error;
    return best;
  }
  throw std::runtime_error("sum-of-exponentials fit did not reach the tolerance");
}

}  // namespace

SumOfExponentials fitPowerKernel(double beta, double delta_s, double horizon_s, double tolerance) {
  checkOrder(beta, delta_s);
  if (!(horizon_s > delta_s) || !std::isfinite(horizon_s)) {
    throw std::invalid_argument("SOE horizon must be finite and greater than the step");
  }
  if (!(tolerance >= 1e-14 && tolerance <= 1e-2)) {
    throw std::invalid_argument("SOE tolerance must be in [1e-14, 1e-2], got " +
                                std::to_string(tolerance));
  }
  // The fit is a pure function of its four arguments and costs a few milliseconds (the error
  // search evaluates the kernel on a dense grid for every candidate), as much as ~2000 control
  // steps: every run of a study asks for the same kernel, so fits are kept, per process, under
  // a lock (any thread may call). The cached copy is the same bits as a new fit.
  static std::mutex mutex;
  static std::map<std::array<double, 4>, SumOfExponentials> cache;
  constexpr std::size_t kMaxCached = 64;  // distinct (beta, h, horizon, tolerance) kept
  const std::array<double, 4> key = {beta, delta_s, horizon_s, tolerance};
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  SumOfExponentials fit = fitPowerKernelOnce(beta, delta_s, horizon_s, tolerance);
  std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() < kMaxCached) cache.emplace(key, fit);
  return fit;
}

SoeFractionalMemory::SoeFractionalMemory(double beta, double step_s, SoeSettings settings)
    : FractionalMemory(beta, step_s),
      soe_(fitPowerKernel(beta, step_s, std::max(settings.horizon_s, 2.0 * step_s),
                          settings.tolerance)) {
  const std::size_t count = soe_.rate.size();
  decay_.resize(count);
  in_new_.resize(count);
  in_old_.resize(count);
  rate_ = soe_.rate;
  history_.assign(count, 0.0);
  const double h = h_;
  for (std::size_t l = 0; l < count; ++l) {
    const double z = soe_.rate[l] * h;
    const double e = std::exp(-z);
    // phi0 = int_0^1 e^{-z r} dr, phi1 = int_0^1 r e^{-z r} dr, in forms that stay exact for small
    // z.
    const double phi0 = z < 1e-8 ? 1.0 - 0.5 * z : -std::expm1(-z) / z;
    double phi1;
    if (z < 1e-2) {
      phi1 = 0.5 - z / 3.0 + z * z / 8.0 - z * z * z / 30.0 + z * z * z * z / 144.0;
    } else {
      phi1 = (1.0 - (1.0 + z) * e) / (z * z);
    }
    const double w = soe_.weight[l];
    decay_[l] = e;
    // The interval [t_(n-2), t_(n-1)] seen from t_n: g linear from g_(n-2) to g_(n-1).
    in_new_[l] = w * e * h * (phi0 - phi1);
    in_old_[l] = w * e * h * phi1;
    decay_weight_sum_ += w * e;
  }
  const double gamma = 1.0 - beta;
  local_i_new_ = std::pow(h, gamma) / std::tgamma(gamma + 2.0);
  local_i_old_ = gamma * local_i_new_;
  gamma_one_plus_gamma_ = std::tgamma(2.0 - beta);
  local_d_ = std::pow(h, -beta) / gamma_one_plus_gamma_;
  binomial_[0] = 1.0;
  for (int k = 1; k < kSeriesTerms; ++k) binomial_[k] = binomial_[k - 1] * (gamma - (k - 1)) / k;
}

void SoeFractionalMemory::push(double g) {
  const std::size_t n = n_++;
  if (n == 0) {
    g0_ = g;
    g_prev_ = 0.0;
    g_prev2_ = 0.0;
    integral_ = 0.0;
    derivative_ = 0.0;
    return;
  }
  const std::size_t count = history_.size();
  double* __restrict hist = history_.data();
  const double* __restrict decay = decay_.data();
  const double* __restrict a = in_new_.data();
  const double* __restrict b = in_old_.data();
  const double* __restrict rate = rate_.data();
  const double newer = g_prev_, older = g_prev2_;
  double sum = 0.0, rate_sum = 0.0;
  if (n >= 2) {
    // One fused pass: history update and both weighted sums. (Manual multi-accumulator and
    // 2-wide vector variants measured no faster here: the loop is bound by the three loads.)
#if defined(__GNUC__) && !defined(__clang__)  // clang would warn when it keeps the loop scalar
#pragma omp simd reduction(+ : sum, rate_sum)
#endif
    for (std::size_t l = 0; l < count; ++l) {
      const double v = decay[l] * hist[l] + a[l] * newer + b[l] * older;
      hist[l] = v;
      sum += v;
      rate_sum += rate[l] * v;
    }
  }
  const double ghat = g - g0_;
  // Constant part g(0) integrated exactly: I^gamma[1](t) = t^gamma / Gamma(1 + gamma).
  integral_ = g0_ * advancePower(n) / gamma_one_plus_gamma_ + local_i_new_ * ghat +
              local_i_old_ * newer + sum;
  // Caputo history by parts: int e^{-s(t_n - tau)} g'(tau) = e^{-s h} g_(n-1) - s * RL history.
  derivative_ = local_d_ * (ghat - newer) + decay_weight_sum_ * newer - rate_sum;
  g_prev2_ = newer;
  g_prev_ = ghat;
}

double SoeFractionalMemory::advancePower(std::size_t n) {
  // t_n^gamma without a pow() per step: t_n^gamma = t_(n-1)^gamma (1 + x)^gamma, x = 1/(n-1),
  // by its binomial series (|x| <= 1/64: 9 terms reach 1e-17). An exact pow() every 1024 steps
  // keeps the accumulated rounding below ~1e-13 relative.
  const double gamma = 1.0 - beta_;
  if (n < 64 || n % 1024 == 0) {
    power_ = std::pow(static_cast<double>(n) * h_, gamma);
    return power_;
  }
  const double x = 1.0 / static_cast<double>(n - 1);
  double series = 0.0;  // Horner form of sum_k C(gamma, k) x^k
  for (int k = kSeriesTerms - 1; k >= 0; --k) series = series * x + binomial_[k];
  power_ *= series;
  return power_;
}

AffineDerivative SoeFractionalMemory::nextDerivative() const {
  if (n_ == 0) throw std::logic_error("nextDerivative needs at least one sample");
  double rate_sum = 0.0;
  if (n_ >= 2) {
    for (std::size_t l = 0; l < history_.size(); ++l) {
      rate_sum +=
          rate_[l] * (decay_[l] * history_[l] + in_new_[l] * g_prev_ + in_old_[l] * g_prev2_);
    }
  }
  // D_(n+1) = local (g_next - g0 - ghat_n) + ghat_n sum(w e^{-z}) - sum(s H_(n+1)).
  return {local_d_, -local_d_ * (g0_ + g_prev_) + decay_weight_sum_ * g_prev_ - rate_sum};
}

std::unique_ptr<FractionalMemory> makeFractionalMemory(FractionalMethod method, double beta,
                                                       double step_s, SoeSettings settings) {
  if (method == FractionalMethod::Reference) {
    return std::make_unique<ReferenceFractionalMemory>(beta, step_s);
  }
  return std::make_unique<SoeFractionalMemory>(beta, step_s, settings);
}

}  // namespace kjosim
