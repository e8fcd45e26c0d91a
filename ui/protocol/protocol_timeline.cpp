#include "ui/protocol/protocol_timeline.h"

#include <QFontMetrics>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <array>

#include "ui/widgets/live_chart.h"

namespace kjosim::ui {

namespace {
constexpr double kTotalWidth_px = 78.0;  // room at the right for "total 1:23:45"
constexpr double kNameRow_px = 16.0;     // the block names above the bar
constexpr double kTickRow_px = 14.0;     // the times under it
}  // namespace

QColor protocolBlockColour(int index) {
  // The charts' colour-blind-safe palette, without black and grey (moves and rests use those).
  static const std::array<QColor, 6> kColours = {palette::kBlue,    palette::kOrange,
                                                 palette::kGreen,   palette::kPurple,
                                                 palette::kSkyBlue, palette::kVermillion};
  return kColours[static_cast<std::size_t>(std::max(index, 0)) % kColours.size()];
}

ProtocolTimeline::ProtocolTimeline(QWidget* parent) : QWidget(parent) {
  setObjectName("protocolTimeline");
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setFixedHeight(sizeHint().height());
  setMouseTracking(true);
}

void ProtocolTimeline::setPlan(std::shared_ptr<const ProtocolPlan> plan,
                               const QString& empty_text) {
  plan_ = std::move(plan);
  empty_text_ = empty_text;
  if (plan_ && selected_ >= static_cast<int>(plan_->blocks().size())) selected_ = -1;
  update();
}

void ProtocolTimeline::setNow(std::optional<double> t_s) {
  now_s_ = t_s;
  update();
}

void ProtocolTimeline::setSelectedBlock(int block) {
  selected_ = block;
  update();
}

QRectF ProtocolTimeline::barRect() const {
  return QRectF(2.0, kNameRow_px, std::max(20.0, width() - kTotalWidth_px - 6.0),
                height() - kNameRow_px - kTickRow_px);
}

double ProtocolTimeline::xOf(double t_s) const {
  const QRectF bar = barRect();
  const double total = plan_ && plan_->duration_s() > 0.0 ? plan_->duration_s() : 1.0;
  return bar.left() + bar.width() * std::clamp(t_s / total, 0.0, 1.0);
}

std::vector<ProtocolTimeline::Drawn> ProtocolTimeline::drawnSegments() const {
  std::vector<Drawn> out;
  if (!plan_) return out;
  const QRectF bar = barRect();
  for (std::size_t b = 0; b < plan_->blocks().size(); ++b) {
    const ProtocolBlockPlan& block = plan_->blocks()[b];
    out.push_back({static_cast<int>(b), true, ProtocolPhase::Move,
                   QRectF(QPointF(xOf(block.t_begin_s), bar.top()),
                          QPointF(xOf(block.t_end_s), bar.bottom()))});
  }
  for (const ProtocolSegment& s : plan_->segments()) {
    // A move is a thin band in the middle, a rest a little lower than an exercise.
    const double inset = s.phase == ProtocolPhase::Exercise ? 3.0
                         : s.phase == ProtocolPhase::Rest   ? 7.0
                                                            : bar.height() / 2.0 - 1.5;
    out.push_back({s.block, false, s.phase,
                   QRectF(QPointF(xOf(s.t_begin_s), bar.top() + inset),
                          QPointF(xOf(s.t_end_s), bar.bottom() - inset))});
  }
  return out;
}

int ProtocolTimeline::blockAt(const QPointF& pos) const {
  for (const Drawn& d : drawnSegments()) {
    if (d.is_block && pos.x() >= d.rect.left() && pos.x() <= d.rect.right()) return d.block;
  }
  return -1;
}

QString ProtocolTimeline::totalText() const {
  return plan_ ? tr("total %1").arg(QString::fromStdString(clockText(plan_->duration_s())))
               : QString();
}

void ProtocolTimeline::mousePressEvent(QMouseEvent* event) {
  const int b = blockAt(event->position());
  if (b >= 0) emit blockClicked(b);
  QWidget::mousePressEvent(event);
}

void ProtocolTimeline::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing, true);
  QRectF bar = barRect();
  QFont small = font();
  small.setPointSizeF(std::max(7.0, font().pointSizeF() - 1.5));
  p.setFont(small);
  const QFontMetrics fm(small);
  if (plan_) p.fillRect(bar, QColor(238, 240, 243));
  if (!plan_) {
    bar = QRectF(2.0, 2.0, width() - 4.0, height() - 4.0);  // the whole widget for the words
    p.fillRect(bar, QColor(238, 240, 243));
    p.setPen(QColor(90, 96, 104));
    p.drawText(bar.adjusted(4.0, 0.0, -4.0, 0.0), Qt::AlignCenter | Qt::TextWordWrap,
               empty_text_.isEmpty() ? tr("No protocol") : empty_text_);
    return;
  }
  const std::vector<Drawn> drawn = drawnSegments();
  for (const Drawn& d : drawn) {
    const QColor c = protocolBlockColour(d.block);
    if (d.is_block) {
      QColor pale = c;
      pale.setAlpha(45);
      p.fillRect(d.rect, pale);
      continue;
    }
    QColor fill = c;
    if (d.phase == ProtocolPhase::Rest) fill = c.lighter(160);
    if (d.phase == ProtocolPhase::Move) fill = QColor(120, 126, 134);
    p.fillRect(d.rect, fill);
  }
  // Block outlines, names and durations (elided to the block's width).
  for (const Drawn& d : drawn) {
    if (!d.is_block) continue;
    const ProtocolBlockPlan& block = plan_->blocks()[static_cast<std::size_t>(d.block)];
    p.setPen(QPen(QColor(255, 255, 255), 1.0));
    p.drawLine(d.rect.topLeft(), d.rect.bottomLeft());
    const QString label =
        QString("%1 %2 · %3")
            .arg(d.block + 1)
            .arg(QString::fromStdString(block.name))
            .arg(QString::fromStdString(clockText(block.t_end_s - block.t_begin_s)));
    p.setPen(protocolBlockColour(d.block).darker(140));
    const QRectF name_rect(d.rect.left() + 2.0, 0.0, std::max(0.0, d.rect.width() - 3.0),
                           kNameRow_px);
    p.drawText(name_rect, Qt::AlignLeft | Qt::AlignVCenter,
               fm.elidedText(label, Qt::ElideRight, static_cast<int>(name_rect.width())));
    if (d.block == selected_) {
      p.setPen(QPen(QColor(26, 26, 26), 2.0));
      p.setBrush(Qt::NoBrush);
      p.drawRect(d.rect.adjusted(1.0, 1.0, -1.0, -1.0));
    }
  }
  // Time ticks: the start, each block's start and the end.
  p.setPen(QColor(90, 96, 104));
  double last_right = -1e9;
  for (const Drawn& d : drawn) {
    if (!d.is_block) continue;
    const QString t = QString::fromStdString(
        clockText(plan_->blocks()[static_cast<std::size_t>(d.block)].t_begin_s));
    const double x = d.rect.left();
    if (x < last_right + 4.0) continue;
    p.drawText(QPointF(x + 1.0, bar.bottom() + fm.ascent() + 1.0), t);
    last_right = x + fm.horizontalAdvance(t);
  }
  // Now: the part done shaded, a line at now.
  if (now_s_) {
    const double x = xOf(*now_s_);
    p.fillRect(QRectF(QPointF(bar.left(), bar.top()), QPointF(x, bar.bottom())),
               QColor(26, 26, 26, 40));
    p.setPen(QPen(QColor(26, 26, 26), 2.0));
    p.drawLine(QPointF(x, bar.top() - 2.0), QPointF(x, bar.bottom() + 2.0));
  }
  QFont bold = small;
  bold.setBold(true);
  p.setFont(bold);
  p.setPen(QColor(26, 26, 26));
  p.drawText(QRectF(bar.right() + 4.0, bar.top(), kTotalWidth_px, bar.height()),
             Qt::AlignLeft | Qt::AlignVCenter, totalText());
}

}  // namespace kjosim::ui
