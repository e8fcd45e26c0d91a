// The live view of the leg in the orthosis: one pose of a scene painted by paintLeg()
// (leg_painter.h), and the shank as a handle to push. The layout (scale, the knee's place)
// follows the widget's size and the scene only, so neither a new pose nor a drag moves the figure
// under the pointer; its size hints do not change with the pose either.
//
// Touch (setTouchEnabled, during a run): a left press within kGrab_px of the drawn shank or foot
// starts a drag and emits dragMoved(pointer in the sagittal frame) at once; every move emits it
// again; the release, the pointer leaving the view, Escape, or touch being switched off end it
// with dragReleased(). While dragging the pointer is drawn with the spring line to the ankle.
// What a drag does (the spring, the torque) is the owner's: this view only reports the pointer.
//
// UI thread only.
#pragma once

#include <QImage>
#include <QWidget>

#include "ui/leg/leg_painter.h"
#include "ui/leg/leg_scene.h"

namespace kjosim::ui {

class LegView : public QWidget {
  Q_OBJECT

 public:
  /// How close to the drawn shank or foot a press grabs it, pixels.
  static constexpr double kGrab_px = 12.0;

  explicit LegView(QWidget* parent = nullptr);

  void setScene(const LegScene& scene);
  const LegScene& scene() const { return scene_; }
  /// Shows `pose` (formats its words once, then repaints).
  void setPose(const LegPose& pose);
  const LegPose& pose() const { return pose_; }
  /// The mapping the last paint used (and the next will, until a resize or a new scene).
  const LegLayout& layout() const;
  /// The pixel geometry of the pose shown: arrows, ankle, ghost, as painted.
  LegFigure figure() const;
  const LegTexts& texts() const { return texts_; }
  QPointF drawnKnee() const { return figure().knee_px; }
  QPointF drawnAnkle() const { return figure().ankle_px; }

  void setTouchEnabled(bool enabled);
  bool touchEnabled() const { return touch_; }
  bool dragging() const { return dragging_; }

  QSize sizeHint() const override { return {420, 240}; }
  QSize minimumSizeHint() const override { return {200, 120}; }

 signals:
  void dragMoved(kjosim::SagittalPoint pointer_m);
  void dragReleased();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  /// Fits the layout to the view's size now if it is stale (a hidden view gets its resize
  /// event only when shown).
  void relayout() const;
  /// Within kGrab_px of the drawn shank (knee to ankle) or foot (ankle to toe).
  bool onLeg(QPointF px) const;
  void endDrag();
  LegScene scene_;
  LegPose pose_;
  LegTexts texts_;
  mutable LegLayout layout_;
  mutable LegPaintOptions options_;
  mutable QImage background_;  // paintLegScene() at this size: repainted on a resize, scene or font
  bool touch_ = false;
  bool dragging_ = false;
  bool hovering_ = false;
};

}  // namespace kjosim::ui
