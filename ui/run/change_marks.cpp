#include "ui/run/change_marks.h"

#include <QString>
#include <algorithm>

namespace kjosim::ui {

namespace {

QString fmt(double v, int decimals) {
  return QString::number(v, 'f', decimals);
}

}  // namespace

QList<ChartEvent> runEventMarks(const std::vector<ControllerChange>& changes,
                                std::optional<double> stop_s) {
  QList<ChartEvent> events;
  if (changes.size() <= kMaxChangeMarks) {
    for (const ControllerChange& c : changes) {
      const QString name = QString::fromStdString(c.name),
                    value = QString::fromStdString(c.valueText());
      events.append({ChartEvent::Kind::Change, c.t_s, name + " " + value,
                     QString("%1 = %2 from t = %3 s (applied during the run)")
                         .arg(name, value, fmt(c.t_s, 3))});
    }
  } else {
    // Many changes: one mark per stretch of 1/kMaxChangeMarks of their time span.
    const double t0_s = changes.front().t_s, span_s = changes.back().t_s - t0_s;
    std::size_t first = 0;
    for (std::size_t i = 1; i <= changes.size(); ++i) {
      const auto stretch = [&](std::size_t k) {
        return span_s > 0.0 ? std::min<std::size_t>(
                                  static_cast<std::size_t>((changes[k].t_s - t0_s) / span_s *
                                                           static_cast<double>(kMaxChangeMarks)),
                                  kMaxChangeMarks - 1)
                            : 0;
      };
      if (i < changes.size() && stretch(i) == stretch(first)) continue;
      const double from_s = changes[first].t_s, to_s = changes[i - 1].t_s;
      const QString count = QString::number(i - first);
      events.append({ChartEvent::Kind::Change, from_s,
                     i - first == 1 ? QString::fromStdString(changes[first].name + " " +
                                                             changes[first].valueText())
                                    : count + " changes",
                     QString("%1 controller change(s) from t = %2 s to %3 s (of %4 in the run, "
                             "marked in at most %5 groups)")
                         .arg(count, fmt(from_s, 3), fmt(to_s, 3))
                         .arg(changes.size())
                         .arg(kMaxChangeMarks)});
      first = i;
    }
  }
  if (stop_s) {
    events.append(
        {ChartEvent::Kind::Stop, *stop_s, "STOP",
         QString("Emergency stop at t = %1 s: motor current set to 0 A").arg(fmt(*stop_s, 3))});
  }
  return events;
}

}  // namespace kjosim::ui
