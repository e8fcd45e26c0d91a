// The charts of the charts panel, as one table (defaultCharts(), in ui/run/chart_table.cpp):
// each row is one chart -- its title, the channels it draws (channels.h), its y axis (title with
// the unit, and how the scale is chosen), its reference lines and where it sits in the grid.
// ChartsPanel builds every chart, legend, overlay line and grid cell from these rows; nothing
// else knows which chart shows what. Adding a chart is adding a row.
//
// Plain data: build and read it on any thread; ChartsPanel (UI thread) copies it.
#pragma once

#include <QColor>
#include <QString>
#include <utility>
#include <vector>

#include "ui/run/channels.h"

namespace kjosim::ui {

/// Names the charts of the default table (tests, PNG export). A row of a test-local table may
/// use any id; ChartsPanel::chart(id) gives the first chart with it.
enum class ChartId { Angle, Error, Surface, Current, Estimates, HumanTorque, Effort };

/// The window's two views of a run (view_mode.h): which charts each shows, and where.
enum class ChartView { Clinical, Engineering };

/// One line of the main run.
struct TraceSpec {
  Signal channel;
  QColor color;
  Qt::PenStyle style = Qt::SolidLine;
  double width_px = 1.5;
  /// Also drawn for each comparison run (dashed, under the main run). A chart with one compared
  /// trace draws a comparison in the controller's colour and renames the main line after its run
  /// once there is a comparison; with several (the estimates) colours name the traces and only
  /// the dash tells runs apart.
  bool compared = true;
  /// Drawn as |value| in percent of the drive's current limit (the motor's effort, 100 % = the
  /// limit i_max) instead of the value itself: the clinical view's effort chart.
  bool percent_of_current_limit = false;
  QString name = {};  // the legend's name; "": the channel's label (signals.h)
};

/// How the y scale follows the data.
enum class YFit {
  Fixed,         // [fixed_lo, fixed_hi], never changed
  Symmetric,     // centred on 0, fitted to the visible data, at least min_span
  Free,          // fitted to the visible data, at least min_span
  CurrentLimit,  // +-ceil(1.15 i_max): the drive's limit lines always in view
};

struct YAxisSpec {
  QString title;           // with the unit, e.g. "i [A]"
  QString title_extended;  // used instead when the run has the 5-column regressor ("": same)
  YFit fit = YFit::Free;
  double min_span = 1.0;  // in the axis unit (Symmetric, Free)
  double fixed_lo = 0.0, fixed_hi = 1.0;
  double tick_interval = 0.0;  // > 0: ticks at k * interval (Fixed); 0: round ticks for the range
  /// The fit leaves out the start-up transient (the panel's "Error scale after start-up" box).
  bool fit_after_startup = false;
};

/// A horizontal reference line.
struct ReferenceLineSpec {
  enum class Value { Constant, PlusCurrentLimit, MinusCurrentLimit };
  Value value = Value::Constant;
  double constant = 0.0;  // Value::Constant, in the axis unit
  QString name;           // "%1" is replaced by the limit's value
  QColor color;
  bool in_legend = false;
};

struct ChartSpec {
  ChartId id;
  QString title;
  std::vector<TraceSpec> traces;
  YAxisSpec y;
  std::vector<ReferenceLineSpec> lines;
  /// Vertical lines at the Ts bound and the measured reaching time (the sliding surface).
  bool reaching_markers = false;
  /// Comparison runs are named in this chart's legend (one chart names them: the same colour and
  /// dash mean the same run in every chart).
  bool names_comparisons = false;
  QString legend_tooltip;  // explains the chart on hover; "" none
  /// The cursor readout: "" prints each channel as symbol, value and unit; otherwise this
  /// prefix and then the values (the estimates, whose units differ and sit on the axis).
  QString readout_group;
  int row = 0, column = 0;  // cell of the panel's grid in the engineering view (-1: not shown)
  /// Cell in the clinical view; -1: not shown there (the control-engineering charts).
  int clinical_row = -1, clinical_column = -1;

  // Chainable setters, so that a row of the table is one expression.
  ChartSpec(ChartId chart_id, QString chart_title) : id(chart_id), title(std::move(chart_title)) {}
  ChartSpec& trace(TraceSpec t) {
    traces.push_back(std::move(t));
    return *this;
  }
  ChartSpec& axis(QString y_title, YFit fit, double min_span = 1.0) {
    y.title = std::move(y_title);
    y.fit = fit;
    y.min_span = min_span;
    return *this;
  }
  ChartSpec& line(ReferenceLineSpec l) {
    lines.push_back(std::move(l));
    return *this;
  }
  ChartSpec& tooltip(QString text) {
    legend_tooltip = std::move(text);
    return *this;
  }
  ChartSpec& at(int grid_row, int grid_column) {
    row = grid_row;
    column = grid_column;
    return *this;
  }
  ChartSpec& clinicalAt(int grid_row, int grid_column) {
    clinical_row = grid_row;
    clinical_column = grid_column;
    return *this;
  }
  /// The cell in `view` (row -1: the view does not show this chart).
  std::pair<int, int> cell(ChartView view) const {
    return view == ChartView::Clinical ? std::pair{clinical_row, clinical_column}
                                       : std::pair{row, column};
  }
};

/// The charts of the window, in reading order, in the words of the language installed
/// (installLanguage()): a table per language, built on its first use and kept, so a reference
/// stays valid. GUI thread only.
const std::vector<ChartSpec>& defaultCharts();

/// A signal's legend label (the engine's signal table: "θd desired") in the language installed,
/// looked up in the "kjosim::signal" context; the engine's text where there is none. GUI thread.
QString signalLabel(Signal signal);
/// The label of every chart signal, listed for lupdate (ui.channels keeps it complete). Any
/// thread (a constant list).
const std::vector<const char*>& signalLabelsForTranslation();

}  // namespace kjosim::ui
