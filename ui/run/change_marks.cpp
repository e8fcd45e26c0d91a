#include "ui/run/change_marks.h"

#include <QCoreApplication>
#include <QLocale>
#include <QString>
#include <algorithm>
#include <cmath>

namespace kjosim::ui {

namespace {

QString fmt(double v, int decimals) {
  return QLocale().toString(v, 'f', decimals);  // the language's decimal mark, no groups
}

}  // namespace

void extendPushSpans(std::vector<PushSpan>& spans, const std::vector<ExternalTorqueRow>& rows,
                     std::size_t from) {
  for (std::size_t i = from; i < rows.size(); ++i) {
    const ExternalTorqueRow& r = rows[i];
    const bool open = !spans.empty() && !spans.back().end_s;
    if (r.torque_Nm == 0.0) {
      if (open) spans.back().end_s = r.t_s;
      continue;
    }
    if (!open) spans.push_back({r.t_s, std::nullopt, 0.0});
    if (std::abs(r.torque_Nm) > std::abs(spans.back().peak_Nm)) spans.back().peak_Nm = r.torque_Nm;
  }
}

namespace {

QString pushWords(const PushSpan& p) {
  QString until = QCoreApplication::translate("ChangeMarks", " on");
  if (p.end_s) until = QCoreApplication::translate("ChangeMarks", " to %1 s").arg(fmt(*p.end_s, 3));
  QString direction = QCoreApplication::translate("ChangeMarks", "towards extension");
  if (p.peak_Nm > 0.0) direction = QCoreApplication::translate("ChangeMarks", "towards flexion");
  return QCoreApplication::translate("ChangeMarks",
                                     "Push on the knee from t = %1 s%2, peak %3 N·m (%4)")
      .arg(fmt(p.start_s, 3), until, fmt(p.peak_Nm, 1), direction);
}

void appendPushMarks(QList<ChartEvent>& events, const std::vector<PushSpan>& pushes) {
  if (pushes.empty()) return;
  if (pushes.size() <= kMaxChangeMarks) {
    for (const PushSpan& p : pushes) {
      events.append(
          {ChartEvent::Kind::Change, p.start_s,
           QCoreApplication::translate("ChangeMarks", "push %1 N·m").arg(fmt(p.peak_Nm, 1)),
           pushWords(p)});
    }
    return;
  }
  // Many pushes: one mark per stretch of 1/kMaxChangeMarks of their time span.
  const double t0_s = pushes.front().start_s, span_s = pushes.back().start_s - t0_s;
  auto stretch = [&](std::size_t k) {
    return span_s > 0.0 ? std::min<std::size_t>(
                              static_cast<std::size_t>((pushes[k].start_s - t0_s) / span_s *
                                                       static_cast<double>(kMaxChangeMarks)),
                              kMaxChangeMarks - 1)
                        : 0;
  };
  std::size_t first = 0;
  for (std::size_t i = 1; i <= pushes.size(); ++i) {
    if (i < pushes.size() && stretch(i) == stretch(first)) continue;
    // Statements of their own: lupdate missed these as arguments after the comparisons above.
    const int n = static_cast<int>(i - first);
    const QString name = QCoreApplication::translate("ChangeMarks", "%n pushes", nullptr, n);
    const QString words =
        QCoreApplication::translate(
            "ChangeMarks", "%n push(es) from t = %1 s to %2 s (of %3 in the run)", nullptr, n)
            .arg(fmt(pushes[first].start_s, 3), fmt(pushes[i - 1].start_s, 3))
            .arg(pushes.size());
    events.append({ChartEvent::Kind::Change, pushes[first].start_s, name, words});
    first = i;
  }
}

}  // namespace

QList<ChartEvent> runEventMarks(const std::vector<ControllerChange>& changes,
                                std::optional<double> stop_s, const std::vector<PushSpan>& pushes) {
  QList<ChartEvent> events;
  if (changes.size() <= kMaxChangeMarks) {
    for (const ControllerChange& c : changes) {
      const QString name = QString::fromStdString(c.name),
                    value = QString::fromStdString(c.valueText());
      events.append({ChartEvent::Kind::Change, c.t_s, name + " " + value,
                     QCoreApplication::translate("ChangeMarks",
                                                 "%1 = %2 from t = %3 s (applied during the run)")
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
      const int n = static_cast<int>(i - first);
      events.append(
          {ChartEvent::Kind::Change, from_s,
           i - first == 1
               ? QString::fromStdString(changes[first].name + " " + changes[first].valueText())
               : QCoreApplication::translate("ChangeMarks", "%n changes", nullptr, n),
           QCoreApplication::translate(
               "ChangeMarks",
               "%n controller change(s) from t = %1 s to %2 s (of %3 in the run, "
               "marked in at most %4 groups)",
               nullptr, n)
               .arg(fmt(from_s, 3), fmt(to_s, 3))
               .arg(changes.size())
               .arg(kMaxChangeMarks)});
      first = i;
    }
  }
  appendPushMarks(events, pushes);
  if (stop_s) {
    events.append({ChartEvent::Kind::Stop, *stop_s,
                   QCoreApplication::translate("ChangeMarks", "STOP"),
                   QCoreApplication::translate(
                       "ChangeMarks", "Emergency stop at t = %1 s: motor current set to 0 A")
                       .arg(fmt(*stop_s, 3))});
  }
  return events;
}

}  // namespace kjosim::ui
