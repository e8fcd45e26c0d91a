// Fractional operators evaluated online on a uniform grid t_n = n h.
//
// Both operators share one kernel, k(t) = t^(-beta) / Gamma(1 - beta):
//   RL integral of order gamma = 1 - beta:  I[g](t_n) = int_0^t_n k(t_n - tau) g(tau) dtau
//   Caputo derivative of order beta:         D[g](t_n) = int_0^t_n k(t_n - tau) g'(tau) dtau
// g is taken piecewise linear between samples, which gives the product-integration trapezoid
// rule for I (order 2) and the L1 scheme for D (order 2 - beta). Both are exact for linear g.
//
// Two implementations with one interface:
//  - ReferenceFractionalMemory keeps every sample: O(n) work per query, exact weights.
//  - SoeFractionalMemory (the default) keeps O(K) state: the history part of the kernel,
//    t in [h, horizon], is a sum of K exponentials; the last interval is integrated exactly.
//    By integration by parts the Caputo history is a function of the RL history, so a single
//    history array serves both operators.
//
// Thread safety: an instance is owned by one thread; there is no shared state.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace kjosim {

/// D^beta at the next sample is affine in that sample: D = local * g_next + rest.
struct AffineDerivative {
  double local = 0.0;
  double rest = 0.0;
};

class FractionalMemory {
 public:
  virtual ~FractionalMemory() = default;
  /// Appends g(t_n), n = number of samples pushed so far (the first push is t_0 = 0).
  virtual void push(double g) = 0;
  /// I^(1-beta)[g](t_n) at the last pushed sample (0 before t_1).
  virtual double integral() const = 0;
  /// Caputo D^beta[g](t_n) at the last pushed sample (0 at t_0).
  virtual double derivative() const = 0;
  /// Coefficients of D^beta at t_(n+1) as a function of the not-yet-pushed g(t_(n+1)).
  /// Used by implicit solvers (e.g. fractional relaxation). Requires at least one push.
  virtual AffineDerivative nextDerivative() const = 0;
  virtual std::size_t samples() const = 0;
  double beta() const { return beta_; }
  double step() const { return h_; }

 protected:
  FractionalMemory(double beta, double h);
  double beta_;
  double h_;
};

/// Full-memory reference path. Keeps every sample; each query is O(n).
class ReferenceFractionalMemory final : public FractionalMemory {
 public:
  /// beta in (0, 1), step_s > 0.
  ReferenceFractionalMemory(double beta, double step_s);
  void push(double g) override;
  double integral() const override;
  double derivative() const override;
  AffineDerivative nextDerivative() const override;
  std::size_t samples() const override { return g_.size(); }

 private:
  void growWeights(std::size_t n) const;
  std::vector<double> g_;
  // Cached exact weights, computed without cancellation (see .cpp).
  mutable std::vector<double> l1_weight_;    // b_j = (j+1)^(1-beta) - j^(1-beta)
  mutable std::vector<double> trap_weight_;  // second differences of m^(2-beta)
};

/// Sum-of-exponentials approximation of k(t) on [delta, horizon]:
/// k(t) ~= sum_l weight[l] * exp(-rate[l] * t), max relative error <= tolerance.
struct SumOfExponentials {
  std::vector<double> rate;         // 1/s
  std::vector<double> weight;       // includes 1/Gamma(1-beta)
  double max_relative_error = 0.0;  // measured on a dense log grid
};

/// Builds the approximation of t^(-beta)/Gamma(1-beta). Throws std::invalid_argument on bad input.
SumOfExponentials fitPowerKernel(double beta, double delta_s, double horizon_s, double tolerance);

struct SoeSettings {
  double tolerance = 1e-10;    // max relative error of the kernel approximation on [h, horizon]
  double horizon_s = 86400.0;  // longest time the approximation is guaranteed for
};

/// Fast path: O(K) work and memory per step. Past the horizon the error grows slowly
/// (the slowest exponentials are missing); the simulator sizes the horizon to the run.
class SoeFractionalMemory final : public FractionalMemory {
 public:
  SoeFractionalMemory(double beta, double step_s, SoeSettings settings = {});
  void push(double g) override;
  double integral() const override { return integral_; }
  double derivative() const override { return derivative_; }
  AffineDerivative nextDerivative() const override;
  std::size_t samples() const override { return n_; }
  std::size_t exponentials() const { return soe_.rate.size(); }
  const SumOfExponentials& kernel() const { return soe_; }

 private:
  double advancePower(std::size_t n);  // (n h)^(1 - beta), updated step by step
  SumOfExponentials soe_;
  // Per exponential l (structure of arrays, no allocation after construction):
  std::vector<double> decay_;      // exp(-rate h)
  std::vector<double> in_new_;     // weight of g_(n-1) in the interval entering the history
  std::vector<double> in_old_;     // weight of g_(n-2)
  std::vector<double> rate_;       // rate (for the Caputo history, by parts)
  std::vector<double> history_;    // weighted RL history of g - g(0)
  double decay_weight_sum_ = 0.0;  // sum_l weight_l exp(-rate_l h)
  double g0_ = 0.0, g_prev_ = 0.0, g_prev2_ = 0.0;  // g(0), g_(n-1), g_(n-2) relative to g(0)
  std::size_t n_ = 0;
  double integral_ = 0.0, derivative_ = 0.0;
  double local_i_new_, local_i_old_, local_d_;  // exact last-interval weights
  double gamma_one_plus_gamma_;                 // Gamma(2 - beta)
  double power_ = 0.0;                          // (n h)^(1 - beta) at the last push
  static constexpr int kSeriesTerms = 10;
  double binomial_[kSeriesTerms];  // C(1 - beta, k)
};

enum class FractionalMethod { Fast, Reference };

std::unique_ptr<FractionalMemory> makeFractionalMemory(FractionalMethod method, double beta,
                                                       double step_s, SoeSettings settings = {});

}  // namespace kjosim
