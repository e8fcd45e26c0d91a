#include "ui/widgets/chart_events.h"

#include <QChart>
#include <QFontMetrics>
#include <QGraphicsItem>
#include <QPainter>
#include <QValueAxis>
#include <algorithm>

#include "ui/widgets/live_chart.h"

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
  /// Which row of labels at the top of the plot this one is on; -1: none (it would overlap
  /// another, so it is left to the tooltip).
  void setLabelRow(int row) {
    prepareGeometryChange();
    row_ = row;
    update();
  }
  int labelRow() const { return row_; }
  /// The label's box in item coordinates at `row` (width of its text, one line high).
  QRectF labelRect(int row) const {
    const QFontMetrics fm(labelFont());
    return QRectF(3, 1 + row * (fm.height() + 1), fm.horizontalAdvance(event_.label) + 3,
                  fm.height());
  }
  QRectF boundingRect() const override {
    const QFontMetrics fm(labelFont());
    const qreal label_w = row_ >= 0 ? fm.horizontalAdvance(event_.label) + 6 : 0.0;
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
    if (row_ < 0) return;
    painter->setFont(labelFont());
    painter->setPen(pen.color());
    const QRectF r = labelRect(row_);
    painter->drawText(QPointF(r.left(), r.top() + QFontMetrics(labelFont()).ascent()),
                      event_.label);
  }

 private:
  QFont labelFont() const {
    QFont f;
    f.setPointSizeF(8.0);
    f.setBold(event_.kind == ChartEvent::Kind::Stop);  // measured as drawn
    return f;
  }
  static constexpr qreal kHalfWidth = 3.5;
  ChartEvent event_;
  qreal height_ = 0;
  int row_ = 0;
};

constexpr int kLabelRows = 2;  // rows of labels at the top of the plot before one is dropped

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
  // Labels are placed left to right, each on the first row where it overlaps no label (nor the
  // approach band's word) already there; with no free row it is dropped, its line and tooltip
  // stay ("k 2" and "STOP" 0.05 s apart read "k 2.STOP").
  std::vector<QRectF> taken;  // chart coordinates
  if (const QRectF word = chart_->bandLabelRect(); !word.isEmpty()) taken.push_back(word);
  std::vector<int> order(items_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [this](int a, int b) { return events_[a].t_s < events_[b].t_s; });
  for (int i : order) {
    auto* item = static_cast<EventLineItem*>(items_[static_cast<std::size_t>(i)]);
    const double t = events_[i].t_s;
    const bool inside = x && x->max() > x->min() && t >= x->min() && t <= x->max();
    item->setVisible(inside);
    if (!inside) continue;
    const qreal px = plot.left() + (t - x->min()) / (x->max() - x->min()) * plot.width();
    item->setGeometry(px, plot.top(), plot.height());
    int row = -1;
    for (int r = 0; r < kLabelRows && row < 0; ++r) {
      const QRectF box = item->labelRect(r).translated(px, plot.top());
      bool free = box.right() <= plot.right() + 20;  // a little past the plot's edge is fine
      for (const QRectF& other : taken) free = free && !other.intersects(box);
      if (free) {
        row = r;
        taken.push_back(box);
      }
    }
    item->setLabelRow(row);
  }
}

QList<QRectF> ChartEventMarkers::labelRects() const {
  QList<QRectF> out;
  for (QGraphicsItem* g : items_) {
    auto* item = static_cast<EventLineItem*>(g);
    out.append(item->isVisible() && item->labelRow() >= 0
                   ? item->labelRect(item->labelRow()).translated(item->pos())
                   : QRectF());
  }
  return out;
}

}  // namespace kjosim::ui
