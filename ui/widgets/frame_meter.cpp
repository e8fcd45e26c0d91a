#include "ui/widgets/frame_meter.h"

#include <algorithm>
#include <cstddef>

namespace kjosim::ui {

void FrameMeter::restart() {
  frames_ = 0;
  clock_.restart();
}

void FrameMeter::tick() {
  ++frames_;
  times_ms_[static_cast<std::size_t>(frames_) % times_ms_.size()] = clock_.elapsed();
}

double FrameMeter::recentRate_Hz() const {
  // Frames drawn in the last ~5 s (at most the ring's length), over the time they spanned.
  const qint64 now = clock_.elapsed();
  const long long n_max = std::min<long long>(frames_, static_cast<long long>(times_ms_.size()));
  long long n = 0;
  qint64 oldest = now;
  for (long long k = 0; k < n_max; ++k) {
    const qint64 t = times_ms_[static_cast<std::size_t>(frames_ - k) % times_ms_.size()];
    if (now - t > 5000) break;
    oldest = t;
    ++n;
  }
  return n >= 5 && now > oldest
             ? (n - 1) * 1000.0 /
                   static_cast<double>(
                       times_ms_[static_cast<std::size_t>(frames_) % times_ms_.size()] - oldest)
             : 0.0;
}

}  // namespace kjosim::ui
