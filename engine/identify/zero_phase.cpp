#include "engine/identify/zero_phase.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>

namespace kjosim {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Biquad {
  double b0, b1, b2, a1, a2;  // y = b0 x + b1 x1 + b2 x2 - a1 y1 - a2 y2
};

Biquad butterworth2(double period_s, double cutoff_Hz) {
  const double k = std::tan(kPi * cutoff_Hz * period_s);  // prewarped
  const double q = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + q * k + k * k);
  Biquad f;
  f.b0 = k * k * norm;
  f.b1 = 2.0 * f.b0;
  f.b2 = f.b0;
  f.a1 = 2.0 * (k * k - 1.0) * norm;
  f.a2 = (1.0 - q * k + k * k) * norm;
  return f;
}

// One pass in place, the filter at rest on x[0] (its steady state for a constant input: the DC
// gain is 1).
void runForward(const Biquad& f, std::vector<double>& x) {
  double x1 = x[0], x2 = x[0], y1 = x[0], y2 = x[0];
  for (double& v : x) {
    const double y = f.b0 * v + f.b1 * x1 + f.b2 * x2 - f.a1 * y1 - f.a2 * y2;
    x2 = x1;
    x1 = v;
    y2 = y1;
    y1 = y;
    v = y;
  }
}

}  // namespace

long long zeroPhaseEdgeSamples(double period_s, double cutoff_Hz) {
  return static_cast<long long>(std::ceil(2.0 / (cutoff_Hz * period_s)));
}

std::vector<double> zeroPhaseLowPass(const std::vector<double>& x, double period_s,
                                     double cutoff_Hz) {
  const std::size_t n = x.size();
  const std::size_t pad = std::min<std::size_t>(
      static_cast<std::size_t>(std::max(zeroPhaseEdgeSamples(period_s, cutoff_Hz), 1LL)), n - 1);
  std::vector<double> y;
  y.reserve(n + 2 * pad);
  for (std::size_t k = pad; k >= 1; --k) y.push_back(2.0 * x[0] - x[k]);
  y.insert(y.end(), x.begin(), x.end());
  for (std::size_t k = 1; k <= pad; ++k) y.push_back(2.0 * x[n - 1] - x[n - 1 - k]);
  const Biquad f = butterworth2(period_s, cutoff_Hz);
  runForward(f, y);
  std::reverse(y.begin(), y.end());
  runForward(f, y);
  std::reverse(y.begin(), y.end());
  return std::vector<double>(y.begin() + static_cast<std::ptrdiff_t>(pad),
                             y.begin() + static_cast<std::ptrdiff_t>(pad + n));
}

double motionBandwidth_Hz(const std::vector<double>& x, double period_s, double fraction) {
  if (x.size() < 2) return 0.0;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  std::size_t size = 1;
  while (size < x.size()) size *= 2;
  std::vector<double> padded(size, 0.0);
  for (std::size_t k = 0; k < x.size(); ++k) padded[k] = x[k] - mean;
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, padded);
  const std::size_t half = size / 2;
  std::vector<double> energy(half + 1);
  double total = 0.0;
  for (std::size_t k = 1; k <= half; ++k) {
    energy[k] = std::norm(spectrum[k]);
    total += energy[k];
  }
  if (!(total > 0.0)) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 1; k <= half; ++k) {
    sum += energy[k];
    if (sum >= fraction * total)
      return static_cast<double>(k) / (static_cast<double>(size) * period_s);
  }
  return 0.5 / period_s;
}

std::vector<double> centralDerivative(const std::vector<double>& x, double period_s) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  d[0] = (x[1] - x[0]) / period_s;
  d[n - 1] = (x[n - 1] - x[n - 2]) / period_s;
  for (std::size_t k = 1; k + 1 < n; ++k) d[k] = (x[k + 1] - x[k - 1]) / (2.0 * period_s);
  return d;
}

}  // namespace kjosim
