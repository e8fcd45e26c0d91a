// The tables of a tuning result in the Tune page (tune_panel.h), in a therapist's words and the
// GUI's units (° for angles): the gains before and after, the nominal run's figures before and
// after, and every constraint of the tuned set (name, value, limit, margin, ok). Each table is
// as tall as its rows (the page scrolls, not the table) and its words wrap, so it fits the side
// pane at 1024x700 without a horizontal scroll bar.
//
// UI thread only.
#pragma once

#include <QString>

#include "engine/run/simulator.h"
#include "engine/tune/tune.h"

class QTableWidget;
class QWidget;

namespace kjosim::ui {

/// A read-only table for the Tune page, named `object_name`.
QTableWidget* makeTuneTable(QWidget* parent, const QString& object_name);
/// Sets the table's height to its header and `rows` rows (0: the header only).
void fitTuneTable(QTableWidget* table, int rows);
/// Parameter | before | tuned: every parameter of the box, the switching function if it changed.
void fillGainsTable(QTableWidget* table, const ControllerParams& before, const TuneResult& r);
/// Figure | before | tuned: RMS and max error after start-up, peak current, chattering, verdict.
void fillFiguresTable(QTableWidget* table, const Scenario& base, const TuneOptions& options,
                      const TuneResult& r);
/// Check | value | limit | margin | ok, one row per TuneConstraint.
void fillConstraintTable(QTableWidget* table, const TuneResult& r);
/// "0.12°", "3.4 A", "OK" for a constraint's value or limit in its unit.
QString constraintValueText(double value, const std::string& unit);
/// The neutral look of the result frame before a result (grey, like "No run yet").
QString idleResultStyle();

}  // namespace kjosim::ui
