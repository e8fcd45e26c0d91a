#include "ui/leg/leg_painter.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QLocale>
#include <QPainter>
#include <algorithm>
#include <array>
#include <cmath>

#include "ui/widgets/live_chart.h"

namespace kjosim::ui {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kShownTorque_Nm = 0.005;  // below this a torque prints as 0.00: no arrow
constexpr double kShownCurrent_A = 0.005;
// τk is small beside km i_max: its arrow is at least 25° long so that its direction reads (its
// size is in words, on the readout's first line).
constexpr double kMinHumanSweep_rad = 25.0 / kRadToDeg;

// The house's colours for the body and the device (the data colours are Okabe-Ito's).
const QColor kSkin{219, 212, 204};  // skin-neutral grey
const QColor kSkinLine{105, 98, 92};
const QColor kSeat{232, 234, 237};
const QColor kSeatLine{150, 154, 160};
const QColor kBar{62, 68, 76};  // the orthosis's bars and cuffs
const QColor kMotor{38, 40, 44};
const QColor kFreeRange{150, 150, 150, 110};     // the 0–120° arc
const QColor kExerciseRange{86, 180, 233, 150};  // sky blue, lighter
const QColor& kHumanColour = palette::kGreen;
const QColor& kExternalColour = palette::kPurple;
const QColor kHumanText{0, 110, 80};  // bluish green, darker for text on white

/// A one-pixel outline: the raster engine's fast path (a wider pen is stroked as a path over
/// its whole bounding box, 1.5 ms for the seat at 1920×1080).
QPen hairline(const QColor& colour, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(colour, 1.0, style);
  pen.setCosmetic(true);
  return pen;
}

/// The body's widths and the device's sizes, from the leg (ratios of the height that Winter's
/// thigh ratio gives back), metres; the arcs' radii from the shank.
struct Body {
  double thigh_half, knee_half, ankle_half, motor_r, bar_w, cuff_w;
  double seat_front, seat_back, seat_thick, backrest_w;
  double range_r, exercise_r, motor_arrow_r, human_arrow_r;
};

Body bodyOf(const LegGeometry& leg) {
  const double h = leg.thigh_m > 0.0 ? leg.thigh_m / kThighLengthRatio : 1.7;
  Body b{};
  b.thigh_half = 0.042 * h;
  b.knee_half = 0.030 * h;
  b.ankle_half = 0.020 * h;
  b.motor_r = 0.026 * h;
  b.bar_w = 0.011 * h;
  b.cuff_w = 0.016 * h;
  // The seat's front edge far enough behind the knee that the calf clears it at 120°.
  b.seat_front = -0.36 * leg.thigh_m;
  b.seat_back = -leg.thigh_m - 0.05 * h;
  b.seat_thick = 0.035 * h;
  b.backrest_w = 0.02 * h;
  b.range_r = 0.62 * leg.shank_m;
  b.exercise_r = 0.55 * leg.shank_m;
  b.motor_arrow_r = 0.060 * h;
  b.human_arrow_r = 0.085 * h;
  return b;
}

/// A point u along the shank and v towards the toes (the foot's forward) at θ.
SagittalPoint onShank(double theta, double u, double v) {
  const SagittalPoint d = shankDirection(theta);
  return {u * d.x_m + v * std::sin(theta), u * d.y_m + v * std::cos(theta)};
}

/// The outline of shank and foot at θ, from the knee's front round to its back.
std::array<SagittalPoint, 9> shankOutline(const LegGeometry& leg, const Body& b, double theta) {
  const double l = leg.shank_m, ah = leg.ankle_height_m, sole = l + ah;
  const double toe = 0.75 * leg.foot_m, heel = 0.25 * leg.foot_m;  // toePoint()'s foot
  return {onShank(theta, 0.0, b.knee_half),
          onShank(theta, l, b.ankle_half),
          onShank(theta, l + 0.45 * ah, 0.45 * toe),
          onShank(theta, sole - 0.35 * ah, toe),
          onShank(theta, sole, toe),
          onShank(theta, sole, -heel),
          onShank(theta, l + 0.25 * ah, -heel),
          onShank(theta, l, -b.ankle_half),
          onShank(theta, 0.0, -b.knee_half)};
}

QRectF figureBox(const LegScene& scene) {
  const Body b = bodyOf(scene.leg);
  double x0 = b.seat_back - b.backrest_w, x1 = b.human_arrow_r;
  double y0 = -b.human_arrow_r, y1 = std::max(b.thigh_half, b.human_arrow_r);
  // Every pose between the stops (and a little past them: a stop gives), 1° apart.
  const double lo = std::min(0.0, scene.theta_min_rad) - 5.0 / kRadToDeg;
  const double hi = std::max(120.0 / kRadToDeg, scene.theta_max_rad) + 5.0 / kRadToDeg;
  for (double th = lo; th <= hi + 1e-12; th += 1.0 / kRadToDeg) {
    for (const SagittalPoint& p : shankOutline(scene.leg, b, th)) {
      x0 = std::min(x0, p.x_m);
      x1 = std::max(x1, p.x_m);
      y0 = std::min(y0, p.y_m);
      y1 = std::max(y1, p.y_m);
    }
  }
  const double margin = 0.03 * (x1 - x0);
  return QRectF(x0 - margin, y0 - margin, x1 - x0 + 2 * margin, y1 - y0 + 2 * margin);
}

QString signedNumber(double v, int decimals) {
  const QString s = QLocale().toString(std::abs(v), 'f', decimals);  // "12,3" in German
  // No minus on a value that reads as zero ("−0.0"); judged on the number, not its text, which
  // in German does not parse as a C number.
  const bool reads_zero = std::round(std::abs(v) * std::pow(10.0, decimals)) == 0.0;
  return v < 0.0 && !reads_zero ? QString::fromUtf8("\u2212") + s : s;
}

LegArcArrow arcArrow(const LegLayout& layout, double theta, double torque_fraction, double radius_m,
                     const QColor& colour, double min_sweep_rad = 0.0) {
  LegArcArrow a;
  a.shown = true;
  a.radius_px = radius_m * layout.pixelsPerMetre();
  a.start_theta_rad = theta;
  const double sweep =
      std::max(min_sweep_rad, std::min(1.0, std::abs(torque_fraction)) * kFullSweep_rad);
  a.end_theta_rad = theta + (torque_fraction < 0.0 ? -sweep : sweep);
  const QPointF k = layout.knee();
  a.head_px = k + a.radius_px * QPointF(std::cos(a.end_theta_rad), std::sin(a.end_theta_rad));
  a.colour = colour;
  return a;
}

void polygon(QPainter& p, const LegLayout& layout, const SagittalPoint* points, int n) {
  std::array<QPointF, 12> px;
  for (int i = 0; i < n; ++i) px[static_cast<std::size_t>(i)] = layout.toPixel(points[i]);
  p.drawPolygon(px.data(), n);
}

/// A filled triangle pointing along `dir` (unit, pixels) with its tip `length` past `at`.
void arrowHead(QPainter& p, QPointF at, QPointF dir, double length, const QColor& colour) {
  const QPointF n(-dir.y(), dir.x());
  const std::array<QPointF, 3> tri{at + dir * (0.6 * length),
                                   at - dir * (0.4 * length) + n * (0.45 * length),
                                   at - dir * (0.4 * length) - n * (0.45 * length)};
  p.setPen(QPen(Qt::white, 1.0));
  p.setBrush(colour);
  p.drawPolygon(tri.data(), 3);
}

void drawArcArrow(QPainter& p, const LegLayout& layout, const LegArcArrow& a, double stroke) {
  if (!a.shown) return;
  const QPointF k = layout.knee();
  const QRectF box(k.x() - a.radius_px, k.y() - a.radius_px, 2 * a.radius_px, 2 * a.radius_px);
  // Qt's angles run counter-clockwise from 3 o'clock in 1/16°; the shank at θ is at −θ there.
  const int start = static_cast<int>(std::lround(-a.start_theta_rad * kRadToDeg * 16.0));
  const int span =
      static_cast<int>(std::lround(-(a.end_theta_rad - a.start_theta_rad) * kRadToDeg * 16.0));
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(a.colour, stroke, Qt::SolidLine, Qt::FlatCap));
  p.drawArc(box, start, span);
  const double s = a.end_theta_rad >= a.start_theta_rad ? 1.0 : -1.0;
  const QPointF tangent(-std::sin(a.end_theta_rad) * s, std::cos(a.end_theta_rad) * s);
  arrowHead(p, a.head_px, tangent, std::max(7.0, 3.2 * stroke), a.colour);
}

void drawLabel(QPainter& p, QPointF anchor, const QString& text, const QColor& colour,
               const QRectF& clip) {
  const QFontMetricsF fm(p.font());
  const double w = fm.horizontalAdvance(text), h = fm.height();
  QRectF r(anchor.x() - w / 2, anchor.y() - h / 2, w, h);
  // Kept inside the view: a label near an edge moves in rather than being cut.
  r.moveLeft(std::clamp(r.left(), clip.left(), std::max(clip.left(), clip.right() - w)));
  r.moveTop(std::clamp(r.top(), clip.top(), std::max(clip.top(), clip.bottom() - h)));
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(255, 255, 255, 200));
  p.drawRect(r.adjusted(-1, 0, 1, 0));
  p.setPen(colour);
  p.drawText(r, Qt::AlignCenter, text);
}

void drawSeatAndThigh(QPainter& p, const LegLayout& layout, const LegGeometry& leg, const Body& b) {
  // figureBox_m() is a QRectF in metres: its top() is the lowest y, its bottom() the highest.
  const double floor_y = layout.figureBox_m().top(), top_y = layout.figureBox_m().bottom();
  const double seat_top = -b.thigh_half, seat_bottom = seat_top - b.seat_thick;
  const double x0 = b.seat_back - b.backrest_w;
  p.setPen(hairline(kSeatLine));
  p.setBrush(kSeat);
  const SagittalPoint leg_of_chair[4] = {
      {x0, floor_y}, {b.seat_back, floor_y}, {b.seat_back, seat_bottom}, {x0, seat_bottom}};
  polygon(p, layout, leg_of_chair, 4);
  const SagittalPoint rest[4] = {
      {x0, seat_top}, {b.seat_back, seat_top}, {b.seat_back, top_y}, {x0, top_y}};
  polygon(p, layout, rest, 4);  // the backrest
  const SagittalPoint seat[4] = {{b.seat_back, seat_bottom},
                                 {b.seat_front, seat_bottom},
                                 {b.seat_front, seat_top},
                                 {b.seat_back, seat_top}};
  polygon(p, layout, seat, 4);
  p.setPen(hairline(kSkinLine));
  p.setBrush(kSkin);
  const double r = b.thigh_half * layout.pixelsPerMetre();
  p.drawEllipse(layout.toPixel({-leg.thigh_m, 0.0}), r, r);  // the buttock round the hip
  const SagittalPoint thigh[4] = {{-leg.thigh_m, b.thigh_half},
                                  {-leg.thigh_m, -b.thigh_half},
                                  {0.0, -b.knee_half},
                                  {0.0, b.knee_half}};
  polygon(p, layout, thigh, 4);
}

void drawShank(QPainter& p, const LegLayout& layout, const LegGeometry& leg, const Body& b,
               double theta) {
  const std::array<SagittalPoint, 9> outline = shankOutline(leg, b, theta);
  polygon(p, layout, outline.data(), static_cast<int>(outline.size()));
}

void drawOrthosis(QPainter& p, const LegLayout& layout, const LegGeometry& leg, const Body& b,
                  double theta, bool drive_off) {
  const double s = layout.pixelsPerMetre();
  const QPointF knee = layout.knee();
  QPen bar(kBar, std::max(2.0, b.bar_w * s), Qt::SolidLine, Qt::RoundCap);
  p.setPen(bar);
  p.drawLine(knee, layout.toPixel({-leg.thigh_bar_m, 0.0}));
  p.drawLine(knee, layout.toPixel(onShank(theta, leg.orthosis_m, 0.0)));
  // A cuff near each bar's end, across the limb.
  QPen cuff(kBar, std::max(2.0, b.cuff_w * s), Qt::SolidLine, Qt::FlatCap);
  p.setPen(cuff);
  const double tx = -0.85 * leg.thigh_bar_m;
  p.drawLine(layout.toPixel({tx, b.thigh_half}), layout.toPixel({tx, -b.thigh_half}));
  const double u = 0.85 * leg.orthosis_m;
  const double half = b.knee_half + (b.ankle_half - b.knee_half) * u / leg.shank_m;
  p.drawLine(layout.toPixel(onShank(theta, u, half)), layout.toPixel(onShank(theta, u, -half)));
  const double r = b.motor_r * s;
  p.setPen(QPen(drive_off ? palette::kGrey : QColor(200, 200, 200), std::max(1.5, 0.2 * r)));
  p.setBrush(drive_off ? QColor(205, 205, 205) : kMotor);
  p.drawEllipse(knee, r, r);
  if (drive_off) {
    p.setPen(QPen(Qt::black, std::max(1.5, 0.18 * r), Qt::SolidLine, Qt::RoundCap));
    const double c = 0.62 * r;
    p.drawLine(knee + QPointF(-c, -c), knee + QPointF(c, c));
    p.drawLine(knee + QPointF(-c, c), knee + QPointF(c, -c));
  }
}

void drawRanges(QPainter& p, const LegLayout& layout, const LegScene& scene, const Body& b) {
  const double s = layout.pixelsPerMetre();
  const QPointF k = layout.knee();
  auto arc = [&](double radius_m, double from, double to, const QColor& c, double width) {
    const double r = radius_m * s;
    p.setPen(QPen(c, width, Qt::SolidLine, Qt::FlatCap));
    p.setBrush(Qt::NoBrush);
    p.drawArc(QRectF(k.x() - r, k.y() - r, 2 * r, 2 * r),
              static_cast<int>(std::lround(-from * kRadToDeg * 16.0)),
              static_cast<int>(std::lround(-(to - from) * kRadToDeg * 16.0)));
  };
  arc(b.range_r, scene.theta_min_rad, scene.theta_max_rad, kFreeRange, std::max(3.0, 0.012 * s));
  if (scene.exercise_min_rad && scene.exercise_max_rad)
    arc(b.exercise_r, *scene.exercise_min_rad, *scene.exercise_max_rad, kExerciseRange,
        std::max(3.0, 0.012 * s));
}

void drawStops(QPainter& p, const LegLayout& layout, const LegScene& scene, const LegFigure& fig,
               const Body& b, const LegTexts& texts, const LegPaintOptions& options) {
  const double s = layout.pixelsPerMetre();
  for (int i = 0; i < 2; ++i) {
    const double th = i == 0 ? scene.theta_min_rad : scene.theta_max_rad;
    const bool hit = fig.stop_hit == i;
    const SagittalPoint d = shankDirection(th);
    const double r0 = b.range_r - 0.05 * scene.leg.shank_m,
                 r1 = b.range_r + 0.05 * scene.leg.shank_m;
    if (hit) {
      // The wall past the stop, where the shank now is: a vermillion wedge 12° wide.
      constexpr int kSteps = 8;
      const double beyond = (i == 0 ? -12.0 : 12.0) / kRadToDeg;
      std::array<QPointF, 2 * (kSteps + 1)> wedge;
      for (int k = 0; k <= kSteps; ++k) {
        const SagittalPoint u = shankDirection(th + beyond * k / kSteps);
        const double inner = 0.2 * scene.leg.shank_m, outer = scene.leg.shank_m;
        wedge[static_cast<std::size_t>(k)] = layout.toPixel({outer * u.x_m, outer * u.y_m});
        wedge[static_cast<std::size_t>(2 * kSteps + 1 - k)] =
            layout.toPixel({inner * u.x_m, inner * u.y_m});
      }
      p.setPen(Qt::NoPen);
      p.setBrush(QColor(213, 94, 0, 80));
      p.drawPolygon(wedge.data(), static_cast<int>(wedge.size()));
    }
    p.setPen(QPen(hit ? palette::kVermillion : QColor(90, 90, 90),
                  hit ? std::max(4.0, 0.016 * s) : 2.0, Qt::SolidLine, Qt::FlatCap));
    p.drawLine(layout.toPixel({r0 * d.x_m, r0 * d.y_m}), layout.toPixel({r1 * d.x_m, r1 * d.y_m}));
    const QFont& f = hit ? options.bold : options.font;
    p.setFont(f);
    const QString& text = texts.stops[i];
    // 0° above its tick (the shank lies on it at the stop); the other beyond its tick's end, by
    // half the label's extent along the tick.
    const QFontMetricsF fm(f);
    const QPointF u(d.x_m, -d.y_m);  // the tick's direction on screen
    const double reach =
        0.5 * (fm.horizontalAdvance(text) * std::abs(u.x()) + fm.height() * std::abs(u.y())) + 3.0;
    const QPointF at = i == 0 ? layout.toPixel({b.range_r, 0.0}) - QPointF(0, fm.height())
                              : layout.toPixel({r1 * d.x_m, r1 * d.y_m}) + reach * u;
    drawLabel(p, at, text, hit ? palette::kVermillion : QColor(70, 70, 70), layout.rect());
  }
  p.setFont(options.font);
}

/// The stop in contact: 0 the extension stop, 1 the flexion stop, -1 none.
int stopInContact(const LegScene& scene, const LegPose& pose) {
  if (!pose.stop_contact) return -1;
  return pose.theta_rad < 0.5 * (scene.theta_min_rad + scene.theta_max_rad) ? 0 : 1;
}

}  // namespace

void LegPaintOptions::setFont(const QFont& f) {
  font = f;
  bold = f;
  bold.setBold(true);
}

QColor currentColour(double fraction) {
  if (fraction >= 0.98) return palette::kVermillion;
  if (fraction >= 0.70) return palette::kOrange;
  return palette::kBlue;
}

QString currentWord(double fraction) {
  if (fraction >= 0.98) return QCoreApplication::translate("LegPainter", "at the limit");
  if (fraction >= 0.70) return QCoreApplication::translate("LegPainter", "high", "motor current");
  return QString();
}

LegTexts legTexts(const LegScene& scene, const LegPose& pose) {
  LegTexts t;
  t.angle = QString::fromUtf8("θ %1°").arg(signedNumber(pose.theta_rad * kRadToDeg, 1));
  if (pose.theta_d_rad)
    t.angle += QString::fromUtf8("  e %1°").arg(
        signedNumber((*pose.theta_d_rad - pose.theta_rad) * kRadToDeg, 1));
  if (pose.drive_off) {
    t.current = QCoreApplication::translate("LegPainter", "Drive off (emergency stop)");
  } else {
    const double f = scene.i_max_A > 0.0 ? std::abs(pose.current_A) / scene.i_max_A : 0.0;
    t.current = QCoreApplication::translate("LegPainter", "i %1 A, %2 % of i_max")
                    .arg(signedNumber(pose.current_A, 1))
                    .arg(std::lround(100.0 * f));
    const QString word = currentWord(f);
    if (!word.isEmpty()) t.current += QString::fromUtf8(" — ") + word;
  }
  if (std::abs(pose.human_torque_Nm) >= kShownTorque_Nm)
    t.human = QString::fromUtf8("τk %1 N·m").arg(signedNumber(pose.human_torque_Nm, 1));
  if (std::abs(pose.external_torque_Nm) >= kShownTorque_Nm)
    t.external = QString::fromUtf8("τext %1 N·m").arg(signedNumber(pose.external_torque_Nm, 1));
  const int hit = stopInContact(scene, pose);
  for (int i = 0; i < 2; ++i) {
    const double th = i == 0 ? scene.theta_min_rad : scene.theta_max_rad;
    t.stops[i] = (hit == i ? QCoreApplication::translate("LegPainter", "stop %1°")
                           : QString::fromUtf8("%1°"))
                     .arg(std::lround(th * kRadToDeg));
  }
  t.ghost = QString::fromUtf8("θd");
  return t;
}

LegLayout::LegLayout(const LegScene& scene, const QRectF& rect, const QFont& font)
    : rect_(rect), box_m_(figureBox(scene)) {
  const QFontMetricsF fm(font);
  const double band = std::min(rect.height(), std::ceil(2.0 * fm.lineSpacing() + 4.0));
  text_band_ = QRectF(rect.left(), rect.top(), rect.width(), band);
  const QRectF area(rect.left(), rect.top() + band, rect.width(),
                    std::max(1.0, rect.height() - band));
  scale_px_per_m_ =
      std::max(1e-6, std::min(area.width() / box_m_.width(), area.height() / box_m_.height()));
  const QPointF c = area.center(), m = box_m_.center();
  origin_px_ = QPointF(c.x() - scale_px_per_m_ * m.x(), c.y() + scale_px_per_m_ * m.y());
}

QPointF LegLayout::toPixel(SagittalPoint p) const {
  return {origin_px_.x() + scale_px_per_m_ * p.x_m, origin_px_.y() - scale_px_per_m_ * p.y_m};
}

SagittalPoint LegLayout::toSagittal(QPointF px) const {
  return {(px.x() - origin_px_.x()) / scale_px_per_m_, (origin_px_.y() - px.y()) / scale_px_per_m_};
}

LegFigure legFigure(const LegLayout& layout, const LegScene& scene, const LegPose& pose,
                    const LegPaintOptions& options) {
  const Body b = bodyOf(scene.leg);
  const double s = layout.pixelsPerMetre();
  LegFigure f;
  f.stroke_px = std::max(2.5, 0.010 * s);
  f.knee_px = layout.knee();
  f.ankle_px = layout.toPixel(anklePoint(scene.leg, pose.theta_rad));
  f.toe_px = layout.toPixel(toePoint(scene.leg, pose.theta_rad));
  if (pose.theta_d_rad) f.ghost_ankle_px = layout.toPixel(anklePoint(scene.leg, *pose.theta_d_rad));
  const double full_Nm = scene.maxMotorTorque_Nm() > 0.0 ? scene.maxMotorTorque_Nm() : 1.0;
  if (!pose.drive_off && std::abs(pose.current_A) >= kShownCurrent_A) {
    const double frac = scene.i_max_A > 0.0 ? pose.current_A / scene.i_max_A : 1.0;
    f.motor =
        arcArrow(layout, pose.theta_rad, frac, b.motor_arrow_r, currentColour(std::abs(frac)));
  }
  if (std::abs(pose.human_torque_Nm) >= kShownTorque_Nm)
    f.human = arcArrow(layout, pose.theta_rad, pose.human_torque_Nm / full_Nm, b.human_arrow_r,
                       kHumanColour, kMinHumanSweep_rad);
  if (std::abs(pose.external_torque_Nm) >= kShownTorque_Nm) {
    // Tangential at the ankle, the way the push turns the shank: d(ankle)/dθ for flexion.
    const double sign = pose.external_torque_Nm > 0.0 ? 1.0 : -1.0;
    const double frac = std::min(1.0, std::abs(pose.external_torque_Nm) / full_Nm);
    const double len_m = (0.12 + 0.5 * frac) * scene.leg.shank_m;
    const SagittalPoint a = anklePoint(scene.leg, pose.theta_rad);
    f.external_shown = true;
    f.external_tail_px = layout.toPixel(a);
    f.external_head_px = layout.toPixel({a.x_m - sign * len_m * std::sin(pose.theta_rad),
                                         a.y_m - sign * len_m * std::cos(pose.theta_rad)});
  }
  for (int i = 0; i < 2; ++i) {
    const double th = i == 0 ? scene.theta_min_rad : scene.theta_max_rad;
    const SagittalPoint d = shankDirection(th);
    f.stop_mark_px[i] = layout.toPixel({b.range_r * d.x_m, b.range_r * d.y_m});
  }
  f.stop_hit = stopInContact(scene, pose);
  if (options.drag_pointer_m) f.drag_pointer_px = layout.toPixel(*options.drag_pointer_m);
  return f;
}

void paintLegScene(QPainter& p, const LegLayout& layout, const LegScene& scene,
                   const LegPaintOptions& options) {
  const Body b = bodyOf(scene.leg);
  p.save();
  p.setClipRect(layout.rect());
  p.fillRect(layout.rect(), Qt::white);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setFont(options.font);
  drawSeatAndThigh(p, layout, scene.leg, b);
  drawRanges(p, layout, scene, b);

  // The legend of the arcs and the ghost, under the seat, when the view has room for it.
  const QFontMetricsF fm(options.font);
  const QPointF tl = layout.toPixel({b.seat_back, -b.thigh_half - b.seat_thick});
  const QPointF br = layout.toPixel({b.seat_front - 0.02, layout.figureBox_m().top()});
  const QRectF free(tl.x() + 4, tl.y() + 4, br.x() - tl.x() - 4, br.y() - tl.y() - 4);
  const QString lines[3] = {QCoreApplication::translate("LegPainter", "free range %1–%2°")
                                .arg(std::lround(scene.theta_min_rad * kRadToDeg))
                                .arg(std::lround(scene.theta_max_rad * kRadToDeg)),
                            scene.exercise_min_rad
                                ? QCoreApplication::translate("LegPainter", "exercise %1–%2°")
                                      .arg(std::lround(*scene.exercise_min_rad * kRadToDeg))
                                      .arg(std::lround(*scene.exercise_max_rad * kRadToDeg))
                                : QString(),
                            QCoreApplication::translate("LegPainter", "dashed: θd desired")};
  double widest = 0.0;
  for (const QString& l : lines) widest = std::max(widest, fm.horizontalAdvance(l));
  if (widest <= free.width() && 3.0 * fm.lineSpacing() <= free.height()) {
    const QColor colours[3] = {QColor(90, 90, 90), QColor(0, 95, 150), QColor(60, 60, 60)};
    for (int i = 0; i < 3; ++i) {
      p.setPen(colours[i]);
      p.drawText(
          QRectF(free.left(), free.top() + i * fm.lineSpacing(), free.width(), fm.lineSpacing()),
          Qt::AlignLeft | Qt::AlignVCenter, lines[i]);
    }
  }
  p.restore();
}

void paintLegPose(QPainter& p, const LegLayout& layout, const LegScene& scene, const LegPose& pose,
                  const LegPaintOptions& options) {
  LegTexts own;
  if (!options.texts) own = legTexts(scene, pose);
  const LegTexts& texts = options.texts ? *options.texts : own;
  const LegFigure fig = legFigure(layout, scene, pose, options);
  const Body b = bodyOf(scene.leg);
  const double s = layout.pixelsPerMetre();
  p.save();
  p.setClipRect(layout.rect());
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setFont(options.font);

  if (pose.theta_d_rad) {  // the ghost: where the exercise wants the shank; an outline only
    p.setPen(hairline(QColor(0, 0, 0, 170), Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    drawShank(p, layout, scene.leg, b, *pose.theta_d_rad);
  }
  p.setPen(hairline(kSkinLine));
  p.setBrush(kSkin);
  drawShank(p, layout, scene.leg, b, pose.theta_rad);
  const double kr = b.knee_half * s;
  p.setPen(Qt::NoPen);
  p.drawEllipse(fig.knee_px, kr, kr);  // the knee joins thigh and shank
  drawOrthosis(p, layout, scene.leg, b, pose.theta_rad, pose.drive_off);
  drawStops(p, layout, scene, fig, b, texts, options);
  drawArcArrow(p, layout, fig.human, fig.stroke_px);
  drawArcArrow(p, layout, fig.motor, fig.stroke_px);

  if (fig.drag_pointer_px) {  // the spring from the ankle to the pointer
    p.setPen(QPen(kExternalColour, 1.5, Qt::DashLine));
    p.drawLine(fig.ankle_px, *fig.drag_pointer_px);
    p.setBrush(Qt::white);
    p.setPen(QPen(kExternalColour, 2.0));
    p.drawEllipse(*fig.drag_pointer_px, 5.0, 5.0);
  }
  const QFontMetricsF fm(options.font);
  if (fig.external_shown) {
    const QPointF d = fig.external_head_px - fig.external_tail_px;
    const double len = std::hypot(d.x(), d.y());
    const QPointF u = len > 0.0 ? d / len : QPointF(1, 0);
    p.setPen(QPen(kExternalColour, fig.stroke_px, Qt::SolidLine, Qt::FlatCap));
    p.drawLine(fig.external_tail_px, fig.external_head_px);
    arrowHead(p, fig.external_head_px, u, std::max(8.0, 3.4 * fig.stroke_px), kExternalColour);
    drawLabel(p, fig.external_head_px + u * (0.6 * fm.horizontalAdvance(texts.external) + 8.0),
              texts.external, kExternalColour, layout.rect());
  }
  if (pose.theta_d_rad && fig.ghost_ankle_px &&
      std::abs(*pose.theta_d_rad - pose.theta_rad) > 6.0 / kRadToDeg) {
    const QPointF out = *fig.ghost_ankle_px - fig.knee_px;
    const double len = std::hypot(out.x(), out.y());
    drawLabel(p, *fig.ghost_ankle_px + out / std::max(1.0, len) * 14.0, texts.ghost,
              QColor(60, 60, 60), layout.rect());
  }

  // The readout: the angle, the error and τk; the current (or the drive off).
  const QRectF band = layout.textBand().adjusted(4, 2, -4, 0);
  const QRectF line1(band.left(), band.top(), band.width(), fm.lineSpacing());
  const QRectF line2 = line1.translated(0, fm.lineSpacing());
  p.setPen(Qt::black);
  p.drawText(line1, Qt::AlignLeft | Qt::AlignVCenter, texts.angle);
  if (!texts.human.isEmpty()) {
    p.setPen(kHumanText);
    p.drawText(line1, Qt::AlignRight | Qt::AlignVCenter, texts.human);
  }
  const double frac = scene.i_max_A > 0.0 ? std::abs(pose.current_A) / scene.i_max_A : 0.0;
  p.setFont(pose.drive_off || frac >= 0.70 ? options.bold : options.font);
  p.setPen(pose.drive_off || frac >= 0.98 ? palette::kVermillion : QColor(Qt::black));
  p.drawText(line2, Qt::AlignLeft | Qt::AlignVCenter, texts.current);
  p.restore();
}

void paintLeg(QPainter& p, const LegLayout& layout, const LegScene& scene, const LegPose& pose,
              const LegPaintOptions& options) {
  paintLegScene(p, layout, scene, options);
  paintLegPose(p, layout, scene, pose, options);
}

}  // namespace kjosim::ui
