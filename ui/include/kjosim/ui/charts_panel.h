// The five live charts of a run on one shared time axis, plus the cursor readout and the view
// controls: knee angle (θd, θ, 0°/120° stops), tracking error, sliding surface (Ts bound and
// measured reaching time), motor current (±i_max) and the adaptive estimates ψ̂.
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

#include "kjosim/controller_changes.h"
#include "kjosim/ui/chart_events.h"
#include "kjosim/ui/chart_legend.h"
#include "kjosim/ui/live_chart.h"
#include "kjosim/ui/run_history.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QGridLayout;

namespace kjosim::ui {

enum class ChartId { Angle, Error, Surface, Current, Estimates };
inline constexpr int kChartCount = 5;

struct Overlay {
  std::shared_ptr<const RunHistory> history;
  QString label;  // e.g. "ITSMC, sign"
};

class ChartsPanel : public QWidget {
  Q_OBJECT

 public:
  enum class View { Follow, Whole, Manual };
  static constexpr int kMaxOverlays = 3;

  explicit ChartsPanel(QWidget* parent = nullptr);

  void setMainHistory(const RunHistory* history, const QString& label);
  void setOverlays(const QList<Overlay>& overlays);
  void setRegressorSize(std::size_t columns);
  void setCurrentLimit_A(double i_max_A);
  void setSurfaceMarkers(std::optional<double> ts_bound_s, std::optional<double> reached_s);
  /// Marks every applied controller change and the emergency stop (if any) on all five charts.
  /// After a stop the automatic views end a little after the stop time, so the drop to 0 A is
  /// inside the plot, not on its last pixel column.
  void setRunEvents(const std::vector<ControllerChange>& changes, std::optional<double> stop_s);
  const ChartEventMarkers& eventMarkers(ChartId id) const {
    return *event_markers_[static_cast<int>(id)];
  }
  /// The error chart's y scale leaves out the start-up transient (t < startupEnd_s()).
  bool errorScaleAfterStartup() const;
  void setErrorScaleAfterStartup(bool on);
  /// End of the start-up transient: the measured reaching time, else the Ts bound, else 2 s.
  double startupEnd_s() const;
  void setView(View view);
  View view() const { return view_; }
  void setWindow_s(double window_s);
  double window_s() const;
  /// The widget shown in the sixth cell of the grid (the live metrics).
  void setSideWidget(QWidget* widget);
  /// Something changed: the next redraw() repaints even when no new rows arrived.
  void markDirty() { dirty_ = true; }
  /// Applies the view and replaces every series' points. Returns false if nothing was to do.
  bool redraw(bool new_rows);

  LiveChart* chart(ChartId id) const { return charts_[static_cast<int>(id)]; }
  ChartLegend* legend(ChartId id) const { return legends_[static_cast<int>(id)]; }
  /// The chart with its legend (what a PNG export of one chart should show).
  QWidget* chartFrame(ChartId id) const { return chart(id)->parentWidget(); }
  /// Points currently given to the main-run series of a chart (tests, checks).
  int mainPointCount(ChartId id) const;
  int overlayPointCount(ChartId id, int overlay) const;
  QString readoutText() const;
  QWidget* chartGrid() const { return grid_widget_; }

 signals:
  void viewChanged(kjosim::ui::ChartsPanel::View view);
  void exportChartRequested(kjosim::ui::ChartId id);
  void windowChanged(double window_s);

 private:
  struct Line {
    int trace;  // LiveChart trace id
    Channel channel;
  };
  void showReadout(double t_s);
  void setManualRange(double t0_s, double t1_s);
  std::pair<double, double> xRange() const;
  double dataEnd_s() const;

  void refreshLegends();
  std::array<LiveChart*, kChartCount> charts_{};
  std::array<std::unique_ptr<ChartEventMarkers>, kChartCount> event_markers_;
  std::optional<double> stop_s_;
  std::array<ChartLegend*, kChartCount> legends_{};
  std::array<std::vector<Line>, kChartCount> main_lines_;
  std::array<std::vector<std::vector<Line>>, kChartCount> overlay_lines_;  // [chart][overlay]
  QLineSeries* stop_low_ = nullptr;
  QLineSeries* stop_high_ = nullptr;
  QLineSeries* i_max_pos_ = nullptr;
  QLineSeries* i_max_neg_ = nullptr;
  QLineSeries* ts_marker_ = nullptr;
  QLineSeries* reach_marker_ = nullptr;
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
  QDoubleSpinBox* window_box_ = nullptr;
  QPushButton* follow_button_ = nullptr;
  QPushButton* whole_button_ = nullptr;
};

}  // namespace kjosim::ui
