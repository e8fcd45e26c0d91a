// The results of a finished study (issue 11), for the Rehearse tab: fan charts of the angle
// error and the motor current (median and 5-95 % band per time bin over the nominal run), the
// metric percentiles (summary.json's numbers in the metrics panel's words), a scatter of the
// varied value that matters most against the failing metric, and -- for a study with a
// controller grid -- the pass-rate map over two chosen grid settings. Decisions (layout at
// 1024x700, what "matters most" means, the nominal run) are in docs/gui.md "Study results".
//
// The view keeps its own copy of the study, the samples and the results (so the caller may
// discard them); "Open in a window" shows the same results in a separate, resizable window
// (the side pane is ~400 px wide at 1024x700), a child of the view: it closes with the main
// window and is deleted with the view. The nominal run (member 0 at the shown grid
// point: the base scenario with that point's settings) is simulated on a background job
// (worker_mailbox.h; a 20 s run at 1 ms takes ~50 ms), so the UI never waits for it; the fan
// charts show the band at once and the nominal line when it is done. Choosing another grid
// point, clearing or destroying the view abandons a nominal run still going.
//
// UI thread only.
#pragma once

#include <QWidget>
#include <memory>

#include "engine/study/study.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTabWidget;

namespace kjosim::ui {

class StudyFanChart;
class StudyHeatMap;
class StudyPercentileTable;
class StudyScatter;
class NominalRun;

class StudyResultsView : public QWidget {
  Q_OBJECT

 public:
  explicit StudyResultsView(QWidget* parent = nullptr);
  ~StudyResultsView() override;

  /// Shows a finished study: `result` as runStudy() returned it for `study` and `samples`
  /// (= sampleStudy(study)). Runs that did not run (cancelled) are left out everywhere.
  void showResults(const Study& study, const StudySamples& samples, const StudyRunResult& result);
  /// Nothing to show ("No study results yet").
  void clear();
  /// Marks the results as made from an earlier setup (a notice above them; they stay readable).
  void setStale(bool stale);

  bool hasResults() const { return data_ != nullptr; }
  bool isStale() const { return stale_; }
  /// The grid point the fan charts and the scatter show (0 without a grid). Default: the grid
  /// point of the study's worst run.
  long long gridPoint() const { return grid_point_; }
  void setGridPoint(long long grid_point);
  /// The nominal run's line is drawn (it is simulated after showResults, in the background).
  bool nominalReady() const;

  // The parts (tests, screenshots).
  QTabWidget* pages() const { return pages_; }
  StudyFanChart* errorChart() const { return error_chart_; }
  StudyFanChart* currentChart() const { return current_chart_; }
  StudyPercentileTable* percentileTable() const { return table_; }
  StudyScatter* scatter() const { return scatter_; }
  StudyHeatMap* heatMap() const { return heat_map_; }
  QComboBox* gridPointBox() const { return grid_box_; }
  QPushButton* openWindowButton() const { return window_button_; }
  /// The view in the separate window, once opened (nullptr before).
  StudyResultsView* windowView() const { return window_view_; }

 signals:
  /// The nominal run's line was drawn.
  void nominalShown();

 private:
  struct Data;
  void showData(std::shared_ptr<const Data> data);
  void showGridPoint();
  void showMapPage(bool shown);  // the pass-rate page: on the tab bar only for a grid
  void startNominal();
  void openWindow();
  std::shared_ptr<const Data> data_;
  long long grid_point_ = 0;
  bool stale_ = false;
  QLabel* title_ = nullptr;
  QLabel* stale_note_ = nullptr;
  QLabel* grid_label_ = nullptr;
  QComboBox* grid_box_ = nullptr;
  QPushButton* window_button_ = nullptr;
  QTabWidget* pages_ = nullptr;
  QWidget* map_page_ = nullptr;
  StudyFanChart* error_chart_ = nullptr;
  StudyFanChart* current_chart_ = nullptr;
  QLabel* fan_note_ = nullptr;
  StudyPercentileTable* table_ = nullptr;
  StudyScatter* scatter_ = nullptr;
  StudyHeatMap* heat_map_ = nullptr;
  std::unique_ptr<NominalRun> nominal_;
  QWidget* window_ = nullptr;
  StudyResultsView* window_view_ = nullptr;
};

}  // namespace kjosim::ui
