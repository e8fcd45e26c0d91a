#include "ui/leg/leg_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace kjosim::ui {

namespace {
double distanceToSegment(QPointF p, QPointF a, QPointF b) {
  const QPointF ab = b - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const QPointF d = p - (a + t * ab);
  return std::hypot(d.x(), d.y());
}
}  // namespace

LegView::LegView(QWidget* parent) : QWidget(parent) {
  setObjectName("legView");
  setMouseTracking(true);  // the open hand over the shank
  setFocusPolicy(Qt::ClickFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);  // paintLeg() fills every pixel
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  texts_ = legTexts(scene_, pose_);
  relayout();
}

void LegView::setScene(const LegScene& scene) {
  scene_ = scene;
  texts_ = legTexts(scene_, pose_);
  relayout();
  update();
}

void LegView::setPose(const LegPose& pose) {
  pose_ = pose;
  texts_ = legTexts(scene_, pose_);
  update();
}

LegFigure LegView::figure() const {
  return legFigure(layout(), scene_, pose_, options_);
}

void LegView::setTouchEnabled(bool enabled) {
  touch_ = enabled;
  if (!enabled) {
    endDrag();
    unsetCursor();
    setToolTip(QString());
    hovering_ = false;
  }
}

const LegLayout& LegView::layout() const {
  if (layout_.rect() != QRectF(rect())) relayout();
  return layout_;
}

void LegView::relayout() const {
  ensurePolished();  // the style sheet's font, which sets the text band
  QFont f = font();
  f.setPointSizeF(std::max(9.0, f.pointSizeF()));  // readable in the small chart cell
  options_.setFont(f);
  layout_ = LegLayout(scene_, QRectF(rect()), f);
  background_ = QImage();  // made again by the next paint, at the device's pixel ratio
}

void LegView::paintEvent(QPaintEvent*) {
  layout();  // fitted to this size
  const qreal dpr = devicePixelRatioF();
  if (background_.isNull() || background_.devicePixelRatio() != dpr) {
    background_ = QImage((QSizeF(size()) * dpr).toSize(), QImage::Format_ARGB32_Premultiplied);
    background_.setDevicePixelRatio(dpr);
    QPainter b(&background_);
    paintLegScene(b, layout_, scene_, options_);
  }
  QPainter p(this);
  p.drawImage(QPointF(0, 0), background_);
  options_.texts = &texts_;
  paintLegPose(p, layout_, scene_, pose_, options_);
}

void LegView::resizeEvent(QResizeEvent* event) {
  relayout();
  QWidget::resizeEvent(event);
}

void LegView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::FontChange) relayout();
  QWidget::changeEvent(event);
}

bool LegView::onLeg(QPointF px) const {
  const LegFigure f = figure();
  return distanceToSegment(px, f.knee_px, f.ankle_px) <= kGrab_px ||
         distanceToSegment(px, f.ankle_px, f.toe_px) <= kGrab_px;
}

void LegView::mousePressEvent(QMouseEvent* event) {
  if (touch_ && event->button() == Qt::LeftButton && onLeg(event->position())) {
    dragging_ = true;
    setFocus(Qt::MouseFocusReason);  // so that Escape reaches the view
    setCursor(Qt::ClosedHandCursor);
    options_.drag_pointer_m = layout().toSagittal(event->position());
    update();
    emit dragMoved(*options_.drag_pointer_m);
    event->accept();
    return;
  }
  QWidget::mousePressEvent(event);
}

void LegView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  if (dragging_) {
    if (!rect().contains(pos.toPoint())) {  // the pointer left the view: let go
      endDrag();
      return;
    }
    options_.drag_pointer_m = layout().toSagittal(pos);
    update();
    emit dragMoved(*options_.drag_pointer_m);
    return;
  }
  const bool near = touch_ && onLeg(pos);
  if (near != hovering_) {
    hovering_ = near;
    if (near) {
      setCursor(Qt::OpenHandCursor);
      setToolTip(tr("Drag the shank to push"));
    } else {
      unsetCursor();
      setToolTip(QString());
      QToolTip::hideText();
    }
  }
  QWidget::mouseMoveEvent(event);
}

void LegView::mouseReleaseEvent(QMouseEvent* event) {
  if (dragging_ && event->button() == Qt::LeftButton) {
    endDrag();
    return;
  }
  QWidget::mouseReleaseEvent(event);
}

void LegView::leaveEvent(QEvent* event) {
  endDrag();
  QWidget::leaveEvent(event);
}

void LegView::keyPressEvent(QKeyEvent* event) {
  if (dragging_ && event->key() == Qt::Key_Escape) {
    endDrag();
    return;
  }
  QWidget::keyPressEvent(event);
}

void LegView::endDrag() {
  if (!dragging_) return;
  dragging_ = false;
  options_.drag_pointer_m.reset();
  setCursor(hovering_ ? Qt::OpenHandCursor : Qt::ArrowCursor);
  update();
  emit dragReleased();
}

}  // namespace kjosim::ui
