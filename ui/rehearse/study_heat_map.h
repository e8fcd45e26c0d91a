// The pass-rate map of a study with a controller grid: the share of OK runs at each grid point
// over two chosen grid axes (columns, rows), the other axes held at a chosen value. Each cell is
// labelled with its pass rate ("95 %") and its count ("38/40"), coloured on a scale from
// vermillion (0 %) through yellow to bluish green (100 %) drawn as a legend under the map.
// Clicking a cell chooses that grid point (gridPointChosen), e.g. for the fan charts.
//
// UI thread only.
#pragma once

#include <QWidget>
#include <vector>

#include "engine/study/study.h"

class QComboBox;
class QGridLayout;
class QLabel;

namespace kjosim::ui {

class HeatMapCanvas;

/// OK runs and runs per grid point (the "grid" list of summary.json).
struct GridPassCount {
  long long ok = 0, runs = 0;
  double rate() const { return runs ? static_cast<double>(ok) / static_cast<double>(runs) : 0.0; }
};
std::vector<GridPassCount> gridPassCounts(const Study& study,
                                          const std::vector<MemberResult>& results);
/// The colour of a pass rate in [0, 1] on the map's scale.
QColor passRateColour(double rate);

class StudyHeatMap : public QWidget {
  Q_OBJECT

 public:
  explicit StudyHeatMap(QWidget* parent = nullptr);
  /// Keeps a copy of the grid axes and the counts.
  void showResults(const Study& study, const std::vector<MemberResult>& results);
  void clearMap();
  /// Marks the chosen grid point's cell (when it is in the slice shown).
  void setCurrentGridPoint(long long grid_point);

  QComboBox* columnAxisBox() const { return column_box_; }
  QComboBox* rowAxisBox() const { return row_box_; }
  /// The "at" drop-down of grid axis `axis` (nullptr when it is a map axis or absent).
  QComboBox* fixedValueBox(int axis) const;
  int columnAxis() const;
  int rowAxis() const;  // -1: one grid axis only (one row)
  int columns() const;
  int rows() const;
  /// The grid point of a cell (column, row; row 0 at the top), its rate and its label.
  long long cellGridPoint(int column, int row) const;
  double cellRate(int column, int row) const;
  QString cellText(int column, int row) const;
  /// Centre of a cell in the canvas's coordinates, and the canvas (for mouse clicks in tests).
  QPoint cellCentre(int column, int row) const;
  QRect cellRect(int column, int row) const;
  QWidget* canvas() const;

 signals:
  void gridPointChosen(long long grid_point);

 private:
  friend class HeatMapCanvas;
  void rebuildFixedBoxes();
  QString axisValueText(int axis, int index) const;
  std::vector<int> fixedIndices() const;
  std::vector<StudyGridAxis> axes_;
  std::vector<GridPassCount> counts_;
  QComboBox* column_box_ = nullptr;
  QComboBox* row_box_ = nullptr;
  QGridLayout* fixed_layout_ = nullptr;
  std::vector<QComboBox*> fixed_boxes_;  // per axis; nullptr for the two map axes
  std::vector<QLabel*> fixed_labels_;
  HeatMapCanvas* canvas_ = nullptr;
  long long current_ = -1;
  bool filling_ = false;
};

}  // namespace kjosim::ui
