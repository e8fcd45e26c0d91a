// A recorded signal as chart points: about two per pixel column (the minimum and the maximum of
// each column, in time order), so a 60 s recording at 1 kHz draws as fast as a short one and
// keeps its peaks. Rows whose value is not finite (left out of a fit) are skipped.
//
// Plain function, any thread.
#pragma once

#include <QList>
#include <QPointF>
#include <vector>

namespace kjosim::ui {

/// Points (t, scale·y) of the rows with t in [t0_s, t1_s], at most 2·columns of them.
QList<QPointF> tracePoints(const std::vector<double>& t_s, const std::vector<double>& y,
                           double t0_s, double t1_s, int columns, double scale = 1.0);

}  // namespace kjosim::ui
