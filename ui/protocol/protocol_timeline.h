// The session timeline of a protocol (engine/model/protocol.h): the whole plan as one bar, each
// block a coloured segment with its name and duration, and inside it the plan's segments (an
// exercise solid, a rest pale, a move thin grey), with the total time at the right end. During
// a run it marks where the session is now (setNow, protocol time) with a line and the time
// passed shaded; a selected block is outlined. A click on a block emits blockClicked().
//
// The geometry is computed from the plan alone (drawnSegments(): tests compare it with the
// plan), so the same widget draws the Protocol tab, the strip above the charts and the report.
//
// UI thread only.
#pragma once

#include <QColor>
#include <QRectF>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "engine/model/protocol.h"

namespace kjosim::ui {

/// The colour of block `index` in every protocol view (the timeline, the results, the report).
QColor protocolBlockColour(int index);

class ProtocolTimeline : public QWidget {
  Q_OBJECT

 public:
  explicit ProtocolTimeline(QWidget* parent = nullptr);

  /// The plan drawn (null: an empty bar saying why, `empty_text`).
  void setPlan(std::shared_ptr<const ProtocolPlan> plan, const QString& empty_text = {});
  const ProtocolPlan* plan() const { return plan_.get(); }
  /// Protocol time now (a line and the part done shaded); nullopt: no run.
  void setNow(std::optional<double> t_s);
  std::optional<double> now() const { return now_s_; }
  /// The block outlined (-1: none).
  void setSelectedBlock(int block);
  int selectedBlock() const { return selected_; }

  /// What paintEvent draws for the plan, in widget coordinates: one entry per block, then one
  /// per plan segment.
  struct Drawn {
    int block = 0;
    bool is_block = true;                       // a block's bar, else one of its segments
    ProtocolPhase phase = ProtocolPhase::Move;  // segments only
    QRectF rect;
  };
  std::vector<Drawn> drawnSegments() const;
  /// The block under a point of the widget, or -1.
  int blockAt(const QPointF& pos) const;
  /// The total time as drawn ("total 12:30").
  QString totalText() const;

  QSize sizeHint() const override { return {480, 62}; }
  QSize minimumSizeHint() const override { return {200, 52}; }

 signals:
  void blockClicked(int block);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  QRectF barRect() const;
  double xOf(double t_s) const;

  std::shared_ptr<const ProtocolPlan> plan_;
  QString empty_text_;
  std::optional<double> now_s_;
  int selected_ = -1;
};

}  // namespace kjosim::ui
