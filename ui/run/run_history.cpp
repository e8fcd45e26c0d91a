#include "ui/run/run_history.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace kjosim::ui {

namespace {
template <std::size_t... I>
ChannelValues readChannels(const Sample& r, std::index_sequence<I...>) {
  // kChannels and kSignals are constexpr: each accessor is a direct, inlinable call.
  return {static_cast<float>(displayValue(signalSpec(kChannels[I]), r))...};
}
}  // namespace

ChannelValues toChannels(const Sample& r) {
  return readChannels(r, std::make_index_sequence<kChannelCount>{});
}

RunHistory::RunHistory(std::size_t recent_rows)
    : recent_capacity_(std::max<std::size_t>(recent_rows, 16)) {}

void RunHistory::reserve(std::size_t rows) {
  recent_.reserve(std::min(rows, recent_capacity_));
}

void RunHistory::clear() {
  recent_.clear();  // keeps the memory: touching fresh pages mid-run stalls the UI thread
  recent_begin_ = 0;
  buckets_.clear();
  bucket_width_s_ = 0.01;
  rows_ = 0;
  start_t_s_ = end_t_s_ = 0.0;
}

void RunHistory::append(const Sample& sample) {
  appendValues(sample.t_s, toChannels(sample));
}

void RunHistory::appendValues(double t_s, const ChannelValues& values) {
  const Row row{t_s, values};
  if (rows_ == 0) start_t_s_ = row.t_s;
  end_t_s_ = row.t_s;
  ++rows_;
  if (recent_.size() < recent_capacity_) {
    recent_.push_back(row);
  } else {
    recent_[recent_begin_] = row;
    recent_begin_ = (recent_begin_ + 1) % recent_.size();
  }
  addToOverview(row.t_s, row.v);
}

double RunHistory::bucketIndex(double t_s) const {
  // The small offset keeps t = k w (rounded down by a hair) in bucket k.
  return std::floor((t_s - start_t_s_) / bucket_width_s_ + 1e-9);
}

void RunHistory::addToOverview(double t_s, const ChannelValues& v) {
  if (!buckets_.empty() && bucketIndex(buckets_.back().t0_s) == bucketIndex(t_s)) {
    Bucket& b = buckets_.back();
    b.t1_s = t_s;
    for (int c = 0; c < kChannelCount; ++c) {
      b.lo[c] = std::min(b.lo[c], v[c]);
      b.hi[c] = std::max(b.hi[c], v[c]);
    }
    return;
  }
  if (buckets_.size() >= kMaxBuckets) {
    mergeBuckets();
    addToOverview(t_s, v);
    return;
  }
  buckets_.push_back({t_s, t_s, v, v});
}

void RunHistory::mergeBuckets() {
  bucket_width_s_ *= 2.0;
  std::vector<Bucket> merged;
  merged.reserve(kMaxBuckets);
  for (const Bucket& b : buckets_) {
    if (!merged.empty() && bucketIndex(merged.back().t0_s) == bucketIndex(b.t0_s)) {
      Bucket& m = merged.back();
      m.t1_s = b.t1_s;
      for (int c = 0; c < kChannelCount; ++c) {
        m.lo[c] = std::min(m.lo[c], b.lo[c]);
        m.hi[c] = std::max(m.hi[c], b.hi[c]);
      }
    } else {
      merged.push_back(b);
    }
  }
  buckets_.swap(merged);
}

double RunHistory::recentStart_s() const {
  return recent_.empty() ? 0.0 : recentAt(0).t_s;
}

std::size_t RunHistory::lowerBound(double t_s) const {
  std::size_t lo = 0, hi = recent_.size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (recentAt(mid).t_s < t_s) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

QList<QPointF> RunHistory::decimate(Signal channel, double t0_s, double t1_s, int columns) const {
  return std::move(decimateChannels(channelBit(channel), t0_s, t1_s,
                                    columns)[static_cast<std::size_t>(channelIndex(channel))]);
}

std::array<QList<QPointF>, kChannelCount> RunHistory::decimateChannels(unsigned mask, double t0_s,
                                                                       double t1_s,
                                                                       int columns) const {
  std::array<QList<QPointF>, kChannelCount> out;
  if (rows_ == 0 || !(t1_s > t0_s) || columns < 1 || mask == 0) return out;
  int used[kChannelCount];
  int n_used = 0;
  for (int c = 0; c < kChannelCount; ++c) {
    if (mask & (1u << c)) used[n_used++] = c;
  }
  const double col_width = (t1_s - t0_s) / columns;
  // Nothing evicted yet, or the range starts inside the full-rate store: exact rows.
  if (rows_ == static_cast<long long>(recent_.size()) || t0_s >= recentStart_s()) {
    std::size_t first = lowerBound(t0_s);
    std::size_t last = lowerBound(t1_s);  // one past the last row <= t1 (or the first > t1)
    if (first > 0) --first;
    if (last < recent_.size()) ++last;
    const std::size_t n = last - first;
    if (n <= static_cast<std::size_t>(2 * columns)) {
      for (int k = 0; k < n_used; ++k) out[used[k]].reserve(static_cast<int>(n));
      for (std::size_t i = first; i < last; ++i) {
        const Row& r = recentAt(i);
        for (int k = 0; k < n_used; ++k) out[used[k]].append(QPointF(r.t_s, r.v[used[k]]));
      }
      return out;
    }
    for (int k = 0; k < n_used; ++k) out[used[k]].reserve(2 * columns + 4);
    // One walk over the ring for all channels (physical index, no modulo per row); a column
    // ends at a time boundary and gives each channel its min and max, in time order.
    const std::size_t size = recent_.size();
    // The small offset keeps a row at exactly k column widths (rounded down by a hair) in
    // column k, so rounding never splits a column in two.
    auto columnEnd = [&](double t) {
      return t0_s + (std::floor((t - t0_s) / col_width + 1e-9) + 1.0) * col_width;
    };
    std::size_t phys = (recent_begin_ + first) % size;
    double boundary = columnEnd(recent_[phys].t_s);
    const Row* lo[kChannelCount];
    const Row* hi[kChannelCount];
    for (int k = 0; k < n_used; ++k) lo[k] = hi[k] = &recent_[phys];
    auto emitColumn = [&] {
      for (int k = 0; k < n_used; ++k) {
        const int c = used[k];
        const Row* a = lo[k]->t_s <= hi[k]->t_s ? lo[k] : hi[k];
        const Row* b = lo[k]->t_s <= hi[k]->t_s ? hi[k] : lo[k];
        out[c].append(QPointF(a->t_s, a->v[c]));
        if (b != a) out[c].append(QPointF(b->t_s, b->v[c]));
      }
    };
    for (std::size_t i = first + 1; i < last; ++i) {
      if (++phys == size) phys = 0;
      const Row& r = recent_[phys];
      if (r.t_s >= boundary) {
        emitColumn();
        for (int k = 0; k < n_used; ++k) lo[k] = hi[k] = &r;
        boundary = columnEnd(r.t_s);
        continue;
      }
      for (int k = 0; k < n_used; ++k) {
        const float v = r.v[used[k]];
        if (v < lo[k]->v[used[k]]) lo[k] = &r;
        if (v > hi[k]->v[used[k]]) hi[k] = &r;
      }
    }
    emitColumn();
    return out;
  }
  // Overview buckets: the min and max of the buckets in each column.
  auto first = std::lower_bound(buckets_.begin(), buckets_.end(), t0_s,
                                [](const Bucket& b, double t) { return b.t1_s < t; });
  auto last = std::upper_bound(buckets_.begin(), buckets_.end(), t1_s,
                               [](double t, const Bucket& b) { return t < b.t0_s; });
  if (first != buckets_.begin()) --first;
  if (last != buckets_.end()) ++last;
  double col = -1e300;
  float lo[kChannelCount] = {}, hi[kChannelCount] = {};
  double t_lo[kChannelCount] = {}, t_hi[kChannelCount] = {};
  auto flush = [&]() {
    if (col == -1e300) return;
    for (int k = 0; k < n_used; ++k) {
      QList<QPointF>& o = out[used[k]];
      if (t_lo[k] <= t_hi[k]) {
        o.append(QPointF(t_lo[k], lo[k]));
        o.append(QPointF(t_hi[k], hi[k]));
      } else {
        o.append(QPointF(t_hi[k], hi[k]));
        o.append(QPointF(t_lo[k], lo[k]));
      }
    }
  };
  for (auto it = first; it != last; ++it) {
    const double this_col = std::floor((0.5 * (it->t0_s + it->t1_s) - t0_s) / col_width);
    const bool new_column = this_col != col;
    if (new_column) {
      flush();
      col = this_col;
    }
    for (int k = 0; k < n_used; ++k) {
      const int c = used[k];
      if (new_column || it->lo[c] < lo[k]) {
        lo[k] = it->lo[c];
        t_lo[k] = it->t0_s;
      }
      if (new_column || it->hi[c] > hi[k]) {
        hi[k] = it->hi[c];
        t_hi[k] = it->t1_s;
      }
    }
  }
  flush();
  return out;
}

std::optional<RunHistory::ValueAt> RunHistory::valueAt(double t_s) const {
  if (rows_ == 0) return std::nullopt;
  if (!recent_.empty() && t_s >= recentStart_s()) {
    std::size_t i = lowerBound(t_s);
    if (i >= recent_.size()) i = recent_.size() - 1;
    if (i > 0 && std::fabs(recentAt(i - 1).t_s - t_s) < std::fabs(recentAt(i).t_s - t_s)) --i;
    return ValueAt{recentAt(i).t_s, recentAt(i).v, true};
  }
  auto it = std::lower_bound(buckets_.begin(), buckets_.end(), t_s,
                             [](const Bucket& b, double t) { return b.t1_s < t; });
  if (it == buckets_.end()) return std::nullopt;
  ValueAt out{0.5 * (it->t0_s + it->t1_s), {}, false};
  for (int c = 0; c < kChannelCount; ++c) out.values[c] = 0.5f * (it->lo[c] + it->hi[c]);
  return out;
}

}  // namespace kjosim::ui
