// The results of a protocol run per block (RunMetrics::blocks): block, sets run, its time span,
// RMS and max error (°), peak current (A), and its verdict with the reasons and where they
// happened (VerdictReason::where), each row coloured like the verdict banner. Live during the
// run (the blocks not reached yet say so) and final after it. Selecting a row emits
// blockSelected() with the block's window in run time (the window zooms the charts to it).
//
// UI thread only.
#pragma once

#include <QTableWidget>
#include <vector>

#include "engine/run/metrics.h"

namespace kjosim::ui {

class ProtocolResults : public QTableWidget {
  Q_OBJECT

 public:
  enum Column { kBlock, kSets, kSpan, kRms, kMax, kPeak, kVerdict, kColumns };

  explicit ProtocolResults(QWidget* parent = nullptr);
  /// The blocks of `metrics` (none: the table says that no protocol run is there yet).
  void showResults(const std::vector<BlockMetrics>& blocks);
  void clearResults(const QString& why);
  /// The blocks shown, as given.
  const std::vector<BlockMetrics>& blocks() const { return blocks_; }

 signals:
  void blockSelected(int block, double t_begin_s, double t_end_s);

 private:
  std::vector<BlockMetrics> blocks_;
};

/// "Caution: current at 85 % of i_max (block 2, set 3, rep 7, t = 14:32)" one reason a line.
QString blockVerdictText(const Verdict& verdict);

}  // namespace kjosim::ui
