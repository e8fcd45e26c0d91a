// The preview of a protocol's expanded reference: θd in degrees over the whole session (protocol
// time), on the 0–120° band, the blocks' boundaries marked. Time is in seconds for a session
// under kMinutesFrom_s, in minutes from then on; both axes carry their unit. The reference is
// sampled finely and reduced to its minimum and maximum per pixel column, so a long session of
// short repetitions shows its envelope, not an aliased line.
//
// UI thread only.
#pragma once

#include <QChartView>
#include <memory>

#include "engine/model/protocol.h"

class QLineSeries;
class QValueAxis;

namespace kjosim::ui {

class ProtocolPreview : public QChartView {
  Q_OBJECT

 public:
  /// Sessions at least this long are drawn over minutes, s.
  static constexpr double kMinutesFrom_s = 180.0;

  explicit ProtocolPreview(QWidget* parent = nullptr);
  /// Draws `plan` (null: an empty chart). Only [t0_s, t1_s] of protocol time when given.
  void setPlan(std::shared_ptr<const ProtocolPlan> plan, double t0_s = 0.0, double t1_s = -1.0);
  /// The points of the θd line (the x in the axis' unit), for tests.
  int pointCount() const;
  QString timeAxisTitle() const;

 private:
  QLineSeries* theta_ = nullptr;
  QLineSeries* bounds_ = nullptr;  // block boundaries (vertical lines)
  QLineSeries* band_low_ = nullptr;
  QLineSeries* band_high_ = nullptr;
  QValueAxis* x_axis_ = nullptr;
  QValueAxis* y_axis_ = nullptr;
};

}  // namespace kjosim::ui
