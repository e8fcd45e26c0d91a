// ChartsPanel and the setup shown in the tabs when it is not the run drawn: the stale note in
// every chart's title, and θd of the setup shown (before its first run) as a dashed grey line.
#include <QString>

#include "ui/run/charts_panel.h"

namespace kjosim::ui {

void ChartsPanel::addSetupTrace(Built& b) {
  // θd of the setup in the tabs before its first run (setNextReference), under the run's lines.
  for (const Line& l : b.main_lines) {
    if (l.channel != Signal::AngleRef || b.next_trace >= 0) continue;
    b.next_trace =
        b.chart->addTrace(tr("θd of the setup shown"), palette::kGrey, Qt::DashLine, 1.5, false, 0);
    b.chart->setTraceVisible(b.next_trace, false);
  }
}

void ChartsPanel::setStaleNote(const QString& note) {
  for (Built& b : charts_) {
    b.chart->chart()->setTitle(note.isEmpty() ? b.spec.title : b.spec.title + "  (" + note + ")");
    if (b.legend) b.legend->refresh();  // the title leads the legend, not the plot
  }
}

void ChartsPanel::setNextReference(const QList<QPointF>& theta_d_deg) {
  next_reference_ = theta_d_deg;
  for (Built& b : charts_) {
    if (b.next_trace < 0) continue;
    b.chart->setTracePoints(b.next_trace, theta_d_deg);
    b.chart->setTraceVisible(b.next_trace, !theta_d_deg.isEmpty());
  }
  dirty_ = true;
}

int ChartsPanel::nextReferencePointCount(ChartId id) const {
  const Built& b = charts_[indexOf(id)];
  return b.next_trace < 0 ? 0 : b.chart->tracePointCount(b.next_trace);
}

}  // namespace kjosim::ui
