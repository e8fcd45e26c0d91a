#include "kjosim/ui/chart_events.h"

#include <QChart>
#include <QFontMetrics>
#include <QGraphicsItem>
#include <QPainter>
#include <QValueAxis>

#include "kjosim/ui/live_chart.h"

namespace kjosim::ui {

namespace {

// One event line, in chart coordinates: a few pixels wide for the mouse (tooltip), a 1 px line
// (2 px for STOP) at its centre, and its label at the top of the plot area.
class EventLineItem final : public QGraphicsItem {
 public:
  EventLineItem(const ChartEvent& e, QGraphicsItem* parent) : QGraphicsItem(parent), event_(e) {
    setToolTip(e.tooltip);
    setZValue(20);  // above the traces and the series
    setAcceptHoverEvents(true);
  }
  void setGeometry(qreal x, qreal top, qreal height) {
    prepareGeometryChange();
    setPos(x, top);
    height_ = height;
  }
  QRectF boundingRect() const override {
    const QFontMetrics fm(font());
    const qreal label_w = fm.horizontalAdvance(event_.label) + 6;
    return QRectF(-kHalfWidth, 0, kHalfWidth * 2 + label_w, height_);
  }
  QPainterPath shape() const override {
    QPainterPath p;
    p.addRect(QRectF(-kHalfWidth, 0, kHalfWidth * 2, height_));
    return p;
  }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
    const bool stop = event_.kind == ChartEvent::Kind::Stop;
    // Changes in a neutral dark grey: no colour of a trace, overlay or the surface markers.
    QPen pen(stop ? QColor(192, 57, 43) : QColor(85, 85, 85));
    pen.setCosmetic(true);
    pen.setWidthF(stop ? 2.0 : 1.0);
    pen.setStyle(stop ? Qt::SolidLine : Qt::DashLine);
    painter->setPen(pen);
    painter->drawLine(QPointF(0, 0), QPointF(0, height_));
    QFont f = font();
    f.setBold(stop);
    painter->setFont(f);
    painter->setPen(pen.color());
    painter->drawText(QPointF(3, QFontMetrics(f).ascent() + 1), event_.label);
  }

 private:
  static QFont font() {
    QFont f;
    f.setPointSizeF(8.0);
    return f;
  }
  static constexpr qreal kHalfWidth = 3.5;
  ChartEvent event_;
  qreal height_ = 0;
};

}  // namespace

ChartEventMarkers::ChartEventMarkers(LiveChart* chart) : chart_(chart) {
  QObject::connect(chart_->chart(), &QChart::plotAreaChanged, chart_, [this] { reposition(); });
}

ChartEventMarkers::~ChartEventMarkers() {
  for (QGraphicsItem* item : items_) delete item;
}

void ChartEventMarkers::setEvents(const QList<ChartEvent>& events) {
  if (events == events_) return;
  events_ = events;
  for (QGraphicsItem* item : items_) delete item;
  items_.clear();
  for (const ChartEvent& e : events_) items_.push_back(new EventLineItem(e, chart_->chart()));
  reposition();
}

void ChartEventMarkers::reposition() {
  if (items_.empty()) return;
  const QList<QAbstractAxis*> axes = chart_->chart()->axes(Qt::Horizontal);
  auto* x = axes.isEmpty() ? nullptr : qobject_cast<QValueAxis*>(axes.front());
  const QRectF plot = chart_->chart()->plotArea();
  for (int i = 0; i < events_.size(); ++i) {
    auto* item = static_cast<EventLineItem*>(items_[static_cast<std::size_t>(i)]);
    const double t = events_[i].t_s;
    const bool inside = x && x->max() > x->min() && t >= x->min() && t <= x->max();
    item->setVisible(inside);
    if (!inside) continue;
    const qreal px = plot.left() + (t - x->min()) / (x->max() - x->min()) * plot.width();
    item->setGeometry(px, plot.top(), plot.height());
  }
}

}  // namespace kjosim::ui
