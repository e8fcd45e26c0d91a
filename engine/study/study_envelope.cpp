// The study's envelope (study.h): per time bin an exact, mergeable summary of the population.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/study/study.h"

namespace kjosim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

int EnvelopeStats::cellOf(double x) {
  const double a = std::fabs(x);
  if (!(a >= 0x1.0p-20)) return kCellsPerSign;  // the zero cell (NaN too; never added)
  int e = 0;
  const double mant = std::frexp(a, &e);  // a = mant 2^e, mant in [0.5, 1)
  int cell = 0;
  if (e - kMinExponent >= kOctaves) {
    cell = kCellsPerSign - 1;
  } else {
    const int sub = std::min(kPerOctave - 1, static_cast<int>((mant - 0.5) * 2.0 * kPerOctave));
    cell = (e - kMinExponent) * kPerOctave + sub;
  }
  return x < 0 ? kCellsPerSign - 1 - cell : kCellsPerSign + 1 + cell;
}

double EnvelopeStats::cellValue(int c) {
  if (c == kCellsPerSign) return 0.0;
  const bool negative = c < kCellsPerSign;
  const int cell = negative ? kCellsPerSign - 1 - c : c - kCellsPerSign - 1;
  const int e = cell / kPerOctave + kMinExponent, sub = cell % kPerOctave;
  const double mid = std::ldexp(0.5 + (sub + 0.5) / (2.0 * kPerOctave), e);
  return negative ? -mid : mid;
}

void EnvelopeStats::add(double x) {
  if (!std::isfinite(x)) return;
  if (cells_.empty()) cells_.assign(kCells, 0);
  ++cells_[static_cast<std::size_t>(cellOf(x))];
  if (count_ == 0) {
    min_ = max_ = x;
  } else {
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
  }
  ++count_;
}

void EnvelopeStats::merge(const EnvelopeStats& o) {
  if (o.count_ == 0) return;
  if (count_ == 0) {
    *this = o;
    return;
  }
  for (std::size_t i = 0; i < cells_.size(); ++i) cells_[i] += o.cells_[i];
  min_ = std::min(min_, o.min_);
  max_ = std::max(max_, o.max_);
  count_ += o.count_;
}

double EnvelopeStats::quantile(double q) const {
  if (count_ == 0) return kNaN;
  if (q <= 0.0) return min_;
  if (q >= 1.0) return max_;
  const auto rank =
      std::max(1LL, static_cast<long long>(std::ceil(q * static_cast<double>(count_))));
  long long seen = 0;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    seen += cells_[c];
    if (seen >= rank) return std::clamp(cellValue(static_cast<int>(c)), min_, max_);
  }
  return max_;
}

void EnvelopeStats::restore(long long count, double min, double max,
                            std::vector<std::uint32_t> cells) {
  count_ = count;
  min_ = min;
  max_ = max;
  cells_ = std::move(cells);
  if (count_ > 0 && cells_.size() != static_cast<std::size_t>(kCells))
    throw std::invalid_argument("envelope state: wrong number of cells");
}

StudyEnvelope::StudyEnvelope(long long grid_points, long long bins)
    : grid_points_(grid_points),
      bins_(bins),
      stats_(static_cast<std::size_t>(grid_points * bins) * kEnvelopeSignals.size()) {}

void StudyEnvelope::merge(const StudyEnvelope& other) {
  if (other.grid_points_ != grid_points_ || other.bins_ != bins_)
    throw std::invalid_argument("envelopes of different shapes cannot be merged");
  for (std::size_t i = 0; i < stats_.size(); ++i) stats_[i].merge(other.stats_[i]);
}

}  // namespace kjosim
