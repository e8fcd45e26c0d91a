// Counts the frames the window actually redrew and when, for the redraw rate it reports (tests
// and --stats): frames since restart(), over which wall time, and the rate over the last ~5 s.
//
// UI thread only (not locked).
#pragma once

#include <QElapsedTimer>
#include <array>

namespace kjosim::ui {

class FrameMeter {
 public:
  /// Starts counting again from 0 now (a new run).
  void restart();
  /// One frame was redrawn now.
  void tick();
  long long count() const { return frames_; }
  double elapsed_s() const { return clock_.elapsed() / 1000.0; }
  /// Frames per second over the last ~5 s of drawing (0 when fewer than five frames).
  double recentRate_Hz() const;

 private:
  QElapsedTimer clock_;
  long long frames_ = 0;
  std::array<qint64, 256> times_ms_{};  // ring of the last frames' times
};

}  // namespace kjosim::ui
