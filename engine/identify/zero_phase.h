// The signal processing of the identification (docs/identification.md, "The filter"): a
// zero-phase low-pass (a second-order Butterworth run forward and backward, so its magnitude is
// squared and its phase cancels), the motion's bandwidth a cutoff is chosen from, and central
// differences of a uniformly sampled signal.
//
// Pure functions; reentrant, any thread.
#pragma once

#include <vector>

namespace kjosim {

/// `x` through a second-order Butterworth low-pass of cutoff_Hz (bilinear, prewarped) forward
/// then backward. Each end is padded with the signal's odd reflection (2 x its first/last value
/// minus the mirrored samples, zeroPhaseEdgeSamples() long: about 12 time constants) and the
/// filter starts at rest on the pad's first value, so a straight line passes unchanged but for
/// a few millionths of its change per second at the very ends.
/// Needs 0 < cutoff_Hz < 0.5 / period_s and at least 2 samples.
std::vector<double> zeroPhaseLowPass(const std::vector<double>& x, double period_s,
                                     double cutoff_Hz);

/// Samples at each end of a filtered signal that its start-up still reaches (the pad is a guess
/// of the signal beyond the recording): 2 / cutoff of time.
long long zeroPhaseEdgeSamples(double period_s, double cutoff_Hz);

/// The frequency below which `fraction` of the energy of x - mean(x) lies (its spectrum by FFT,
/// zero-padded to a power of two), in Hz; 0 for a constant signal.
double motionBandwidth_Hz(const std::vector<double>& x, double period_s, double fraction);

/// Central differences dx/dt (one-sided at the ends) of a signal sampled every period_s.
std::vector<double> centralDerivative(const std::vector<double>& x, double period_s);

}  // namespace kjosim
