// The parts of the identification's fit (identify.cpp): the filtered signals at one cutoff, the
// least-squares problem and its solution, the covariance of its scores, and the checks that say
// what a recording lacks or where it departs from the model. Internal to engine/identify.
//
// Pure functions; reentrant, any thread.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/identify/identify.h"

namespace kjosim::identify_detail {

inline constexpr int kParams = 4;
inline constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
inline constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, kParams>;
using Vector4 = Eigen::Matrix<double, kParams, 1>;
using Matrix4 = Eigen::Matrix<double, kParams, kParams>;

/// v rounded to `digits` decimals in its shortest form, for messages.
std::string fmt(double v, int digits = 3);

/// The fit's signals at one cutoff: the angle's derivatives, the two nonlinear regressors and
/// the current, all through the same zero-phase low-pass, so the filtered equation holds where
/// the unfiltered one does (docs/identification.md, "The filter").
struct Filtered {
  std::vector<double> omega, alpha, sign, cosine, current, current_rate;
  std::vector<double> omega_wide;  // the velocity the sign is taken from (unfiltered by fc)
};
Filtered filterAt(const Recording& rec, double h, double fc);

/// The least-squares problem on the used rows, the current taken `shift` samples later than the
/// angle (the recording does not say where inside its period a current sample lies).
struct Problem4 {
  Matrix phi;
  Eigen::VectorXd y;
};
Problem4 problemOf(const Filtered& f, const std::vector<long long>& rows, double km, double h,
                   double shift);

/// Column-pivoting QR on columns scaled to unit norm; the condition number of the scaled columns
/// into *condition when it is not null.
Vector4 solveScaled(const Problem4& p, double* condition);

/// The long-run covariance of the score sum sum_t phi_t e_t (Newey-West, Bartlett weights) on
/// every `stride`-th recording row with lags up to `lags` strides; rows[j] is phi's row j's row.
Matrix4 scoreCovariance(const Matrix& phi, const Eigen::VectorXd& e,
                        const std::vector<long long>& rows, long long stride, long long lags);

/// What motion the used samples lack, as the user reads it; "" when they can separate the four.
std::string missingMotion(const std::vector<double>& theta, const std::vector<double>& omega,
                          const std::vector<double>& alpha, const std::vector<std::uint8_t>& used,
                          long long used_count, const IdentifyOptions& o);

/// A warning when a second of the residual is over 4 times the median second's, else "".
std::string residualBurst(const Eigen::VectorXd& e, const std::vector<long long>& rows,
                          const std::vector<double>& t_s, double km);

/// A warning when a fifth column, the speed above the median, needs over a quarter of B, else "".
std::string speedDependence(const Problem4& p, const Filtered& f,
                            const std::vector<long long>& rows, double h, double fc,
                            double viscous);

}  // namespace kjosim::identify_detail
