// The live charts of a run on one shared time axis, plus the cursor readout and the view
// controls. Which charts, with which channels, axes and reference lines, and where in the grid,
// comes from a chart table (chart_table.h; defaultCharts(): knee angle, tracking error, sliding
// surface, motor current, adaptive estimates ψ̂, human torque); this class knows no chart by
// name.
//
// View: Follow (the last `window` seconds, while running), Whole (the whole run, when paused or
// finished) or Manual (after a zoom or pan, until reset). redraw() decimates every series to the
// plot width and hands it over with one replace() per series -- call it from a 25-60 Hz timer.
// Comparison runs are drawn as dashed overlays.
//
// UI thread only. The histories are borrowed: they must outlive their use here.
#pragma once

#include <QList>
#include <QPointer>
#include <QString>
#include <QWidget>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "engine/control/controller_changes.h"
#include "ui/run/change_marks.h"
#include "ui/run/chart_table.h"
#include "ui/run/run_history.h"
#include "ui/widgets/chart_events.h"
#include "ui/widgets/chart_legend.h"
#include "ui/widgets/live_chart.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QGridLayout;
class QStackedLayout;
class QTabBar;

namespace kjosim::ui {

/// The number of charts of the default table (defaultCharts()). A function, not a constant: a
/// namespace-scope constant built the table before main() installed the translator, so in English.
inline int defaultChartCount() {
  return static_cast<int>(defaultCharts().size());
}

struct Overlay {
  std::shared_ptr<const RunHistory> history;
  QString label;  // e.g. "ITSMC, sign"
};

/// How a comparison line with this label is drawn, in words ("reddish purple, dotted",
/// "bluish green, solid"): the report names each line with it, so text and charts agree.
QString overlayLineWords(const QString& label);

class ChartsPanel : public QWidget {
  Q_OBJECT

 public:
  enum class View { Follow, Whole, Manual };
  static constexpr int kMaxOverlays = 3;

  /// The charts of defaultCharts().
  explicit ChartsPanel(QWidget* parent = nullptr);
  /// The charts of `charts` (a test-local table; every chart table row becomes a chart).
  explicit ChartsPanel(std::vector<ChartSpec> charts, QWidget* parent = nullptr);

  void setMainHistory(const RunHistory* history, const QString& label);
  void setOverlays(const QList<Overlay>& overlays);
  void setRegressorSize(std::size_t columns);
  void setCurrentLimit_A(double i_max_A);
  void setSurfaceMarkers(std::optional<double> ts_bound_s, std::optional<double> reached_s);
  /// At most this many change marks on a chart: more changes are marked in groups.
  static constexpr std::size_t kMaxChangeMarks = ui::kMaxChangeMarks;
  /// Marks every applied controller change and the emergency stop (if any) on every chart; more
  /// than kMaxChangeMarks changes are marked in at most that many groups ("12 changes", one
  /// per equal stretch of their time span), each at its first change.
  /// After a stop the automatic views end a little after the stop time, so the drop to 0 A is
  /// inside the plot, not on its last pixel column.
  /// The run's pushes on the knee (PushSpan) are marked too, after the changes.
  void setRunEvents(const std::vector<ControllerChange>& changes, std::optional<double> stop_s,
                    const std::vector<PushSpan>& pushes = {});
  const ChartEventMarkers& eventMarkers(ChartId id) const { return *charts_[indexOf(id)].markers; }
  /// The error chart's y scale leaves out the start-up transient (t < startupEnd_s()).
  bool errorScaleAfterStartup() const;
  void setErrorScaleAfterStartup(bool on);
  /// End of the start-up transient: the end of the device's approach when the run has one,
  /// else the measured reaching time, else the Ts bound, else 2 s.
  double startupEnd_s() const;
  /// The run's approach [0, end_s] (start = approach), shaded and labelled "approach" on every
  /// chart; nullopt: none (a paper start).
  void setApproach(std::optional<double> end_s);
  std::optional<double> approachEnd_s() const { return approach_end_s_; }
  /// The run drawn is of another setup than the tabs show: `note` in every chart's title ("":
  /// it is the setup shown).
  void setStaleNote(const QString& note);
  /// θd of the setup shown over its run (run time), dashed grey on the charts that draw θd, under
  /// the run's lines; empty removes it. Before a run the views span it.
  void setNextReference(const QList<QPointF>& theta_d_deg);
  int nextReferencePointCount(ChartId id) const;
  void setView(View view);
  View view() const { return view_; }
  /// The Manual view of [t0_s, t1_s] of run time (a chart's zoom, a protocol block's window).
  void setManualRange(double t0_s, double t1_s);
  void setWindow_s(double window_s);
  double window_s() const;
  /// The widget shown beside the charts (the live metrics): in the first grid cell no chart
  /// uses, else as the first tab of the last chart's cell (tab bar "sharedChartTabs").
  void setSideWidget(QWidget* widget);
  /// Something changed: the next redraw() repaints even when no new rows arrived.
  void markDirty() { dirty_ = true; }
  /// Applies the view and replaces every series' points. Returns false if nothing was to do.
  bool redraw(bool new_rows);

  /// The first chart with this id (fails an assertion if there is none).
  LiveChart* chart(ChartId id) const { return charts_[indexOf(id)].chart; }
  ChartLegend* legend(ChartId id) const { return charts_[indexOf(id)].legend; }
  /// The chart with its legend (what a PNG export of one chart should show).
  QWidget* chartFrame(ChartId id) const { return chart(id)->parentWidget(); }
  bool hasChart(ChartId id) const;
  /// The charts in table order, and the row each was built from.
  int chartCount() const { return static_cast<int>(charts_.size()); }
  LiveChart* chartAt(int index) const { return charts_[static_cast<std::size_t>(index)].chart; }
  const ChartSpec& specAt(int index) const { return charts_[static_cast<std::size_t>(index)].spec; }
  /// Shows the tab holding this chart when it shares its cell with the side widget.
  void showChart(ChartId id);
  /// Which charts are shown, and where (ChartSpec::cell): the clinical view shows the knee
  /// angle, the error and the motor's effort beside the live metrics; the engineering view the
  /// table's six charts. The charts of the other view are hidden, not dropped: their series
  /// stay filled, so a switch shows them at once.
  void setChartView(ChartView view);
  ChartView chartView() const { return chart_view_; }
  /// The chart is in a cell of the current view (hidden charts keep their data).
  bool chartShown(ChartId id) const;
  /// The shared cursor: a line at t on every chart and the readout of t; nullopt hides it. The
  /// leg view's replay moves it; hovering a chart moves it too (and emits cursorMoved()).
  void setCursorTime(std::optional<double> t_s);
  std::optional<double> cursorTime() const { return cursor_t_s_; }
  /// Points currently given to the main-run series of a chart (tests, checks).
  int mainPointCount(ChartId id) const;
  int overlayPointCount(ChartId id, int overlay) const;
  QString readoutText() const;
  QWidget* chartGrid() const { return grid_widget_; }

 signals:
  void viewChanged(kjosim::ui::ChartsPanel::View view);
  void exportChartRequested(kjosim::ui::ChartId id);
  void windowChanged(double window_s);
  /// The pointer hovers a chart at t (the leg view shows the pose there); nullopt: it left.
  void cursorMoved(std::optional<double> t_s);

 private:
  struct Line {
    int trace;  // LiveChart trace id
    Signal channel;
    int regressor_column;  // -1, or the psi column (drawn only when the regressor has it)
    QColor color;          // the table's colour of the line
    bool percent = false;  // drawn as |value| in % of i_max (TraceSpec::percent_of_current_limit)
  };
  /// One chart of the table and what was built from its row.
  struct Built {
    explicit Built(ChartSpec row) : spec(std::move(row)) {}
    ChartSpec spec;
    LiveChart* chart = nullptr;
    ChartLegend* legend = nullptr;
    QWidget* frame = nullptr;
    std::unique_ptr<ChartEventMarkers> markers;
    std::vector<Line> main_lines;
    std::vector<std::vector<Line>> overlay_lines;  // [overlay][compared trace]
    std::vector<QLineSeries*> reference_lines;     // one per spec.lines row
    QLineSeries* ts_marker = nullptr;              // spec.reaching_markers only
    QLineSeries* reach_marker = nullptr;
    int renamed_trace = -1;  // the main line named after its run when compared; -1 none
    int next_trace = -1;     // θd of the setup shown (setNextReference); -1 none
  };
  void build(const std::vector<ChartSpec>& charts);
  void buildChart(Built& b);
  void addSetupTrace(Built& b);  // θd of the setup shown (charts_panel_setup.cpp)
  std::size_t indexOf(ChartId id) const;
  bool lineVisible(const Line& line) const;
  void applyCurrentLimit();
  void showReadout(double t_s);
  void hoverAt(std::optional<double> t_s);  // a chart's hover: the cursor, then cursorMoved()
  std::pair<double, double> xRange() const;
  double dataEnd_s() const;

  void refreshLegends();
  void layoutGrid();  // every chart and the side widget into the current view's cells
  bool shown(const Built& b) const { return b.spec.cell(chart_view_).first >= 0; }
  std::vector<Built> charts_;
  ChartView chart_view_ = ChartView::Engineering;
  QWidget* side_ = nullptr;  // the side widget's scroll area (setSideWidget)
  int shared_chart_ = -1;    // the chart under the side widget's tabs, or -1
  std::optional<double> stop_s_;
  std::optional<double> cursor_t_s_;
  // The side widget's tabs, when it shares a chart's cell (else all null).
  QWidget* shared_cell_ = nullptr;
  QTabBar* shared_tabs_ = nullptr;
  QStackedLayout* shared_pages_ = nullptr;
  const RunHistory* main_ = nullptr;
  QString main_label_;
  QList<Overlay> overlays_;
  std::size_t regressor_size_ = 4;
  double i_max_A_ = 8.0;
  View view_ = View::Follow;
  double manual_t0_s_ = 0.0, manual_t1_s_ = 10.0;
  bool dirty_ = true;
  QGridLayout* grid_ = nullptr;
  QWidget* grid_widget_ = nullptr;
  QLabel* readout_ = nullptr;
  QCheckBox* startup_box_ = nullptr;
  std::optional<double> ts_bound_s_, reached_s_;
  std::optional<double> approach_end_s_;
  QList<QPointF> next_reference_;
  QDoubleSpinBox* window_box_ = nullptr;
  QPushButton* follow_button_ = nullptr;
  QPushButton* whole_button_ = nullptr;
};

}  // namespace kjosim::ui
