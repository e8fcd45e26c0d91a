#include "ui/identify/trace_points.h"

#include <algorithm>
#include <cmath>

namespace kjosim::ui {

QList<QPointF> tracePoints(const std::vector<double>& t_s, const std::vector<double>& y,
                           double t0_s, double t1_s, int columns, double scale) {
  QList<QPointF> out;
  const std::size_t n = std::min(t_s.size(), y.size());
  if (n == 0 || !(t1_s > t0_s)) return out;
  columns = std::max(columns, 1);
  const double column_s = (t1_s - t0_s) / columns;
  std::size_t k = static_cast<std::size_t>(
      std::lower_bound(t_s.begin(), t_s.begin() + static_cast<std::ptrdiff_t>(n), t0_s) -
      t_s.begin());
  out.reserve(2 * columns + 2);
  while (k < n && t_s[k] <= t1_s) {
    const int column = static_cast<int>((t_s[k] - t0_s) / column_s);
    std::size_t lo = n, hi = n;  // the rows of the column's minimum and maximum
    for (; k < n && t_s[k] <= t1_s && static_cast<int>((t_s[k] - t0_s) / column_s) == column; ++k) {
      if (!std::isfinite(y[k])) continue;
      if (lo == n || y[k] < y[lo]) lo = k;
      if (hi == n || y[k] > y[hi]) hi = k;
    }
    if (lo == n) continue;
    const std::size_t first = std::min(lo, hi), second = std::max(lo, hi);
    out.append(QPointF(t_s[first], scale * y[first]));
    if (second != first) out.append(QPointF(t_s[second], scale * y[second]));
  }
  return out;
}

}  // namespace kjosim::ui
