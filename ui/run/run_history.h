// What the charts draw: the rows of one run in display units (one float per channel of the
// channel table, channels.h), kept in bounded memory.
//
// Two stores, both of fixed maximum size whatever the run length:
//  - recent: the last `recent_rows` rows at full rate (a ring), for the live window and zooms;
//  - overview: min/max buckets over the whole run; when kMaxBuckets are used, neighbours merge
//    and the bucket width doubles, so an hour-long run still fits in a few hundred kB.
// decimate() turns either store into about two points per pixel column (min and max of each
// column, in time order), which is what a QLineSeries::replace() per frame gets.
//
// Not thread-safe: one thread owns a RunHistory (the UI thread for the live run; a comparison
// worker builds its own and hands it over when done).
#pragma once

#include <QList>
#include <QPointF>
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "engine/run/simulator.h"
#include "ui/run/channels.h"

namespace kjosim::ui {

class RunHistory {
 public:
  static constexpr std::size_t kDefaultRecentRows = std::size_t{1} << 18;  // 262 s at 1 ms
  static constexpr std::size_t kMaxBuckets = 4096;

  explicit RunHistory(std::size_t recent_rows = kDefaultRecentRows);

  void append(const Sample& row);
  /// A row given as channel values in display units (a recorded CSV read back for replay).
  void appendValues(double t_s, const ChannelValues& values);
  /// Allocates the full-rate store for `rows` rows (at most its capacity) now, so that a run
  /// never waits on a reallocation (and its page faults) in mid-flight.
  void reserve(std::size_t rows);
  /// Forgets the rows; keeps the memory for the next run.
  void clear();

  bool empty() const { return rows_ == 0; }
  long long rowCount() const { return rows_; }
  double startTime_s() const { return start_t_s_; }
  double endTime_s() const { return end_t_s_; }
  /// Earliest time still held at full rate.
  double recentStart_s() const;

  /// About two points per column over [t0_s, t1_s] (plus one neighbour each side so the line
  /// reaches the plot edges). Full-rate rows when the range is still in the recent store,
  /// overview buckets otherwise.
  QList<QPointF> decimate(Signal channel, double t0_s, double t1_s, int columns) const;
  /// The same for every channel whose bit (channelBit(channel)) is set in mask, in one pass.
  std::array<QList<QPointF>, kChannelCount> decimateChannels(unsigned mask, double t0_s,
                                                             double t1_s, int columns) const;

  struct ValueAt {
    double t_s;
    ChannelValues values;
    bool exact;  // false: from an overview bucket (mean of its min and max)
  };
  std::optional<ValueAt> valueAt(double t_s) const;

  /// Memory held, for the boundedness test (rows + buckets, whatever their size).
  std::size_t recentCapacity() const { return recent_capacity_; }
  std::size_t recentSize() const { return recent_.size(); }
  std::size_t bucketCount() const { return buckets_.size(); }
  double bucketWidth_s() const { return bucket_width_s_; }

 private:
  struct Row {
    double t_s;
    ChannelValues v;
  };
  struct Bucket {
    double t0_s;
    double t1_s;
    ChannelValues lo;
    ChannelValues hi;
  };
  const Row& recentAt(std::size_t logical) const {
    return recent_[(recent_begin_ + logical) % recent_.size()];
  }
  std::size_t lowerBound(double t_s) const;  // first recent row with t >= t_s
  double bucketIndex(double t_s) const;
  void addToOverview(double t_s, const ChannelValues& v);
  void mergeBuckets();

  std::size_t recent_capacity_;
  std::vector<Row> recent_;  // ring once full; recent_begin_ is the oldest row
  std::size_t recent_begin_ = 0;
  std::vector<Bucket> buckets_;
  double bucket_width_s_ = 0.01;
  long long rows_ = 0;
  double start_t_s_ = 0.0;
  double end_t_s_ = 0.0;
};

}  // namespace kjosim::ui
