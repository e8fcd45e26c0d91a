// The leg view (ui/leg/leg_view.h, leg_painter.h) as a user meets it: the drawn shank is at the
// pose's angle, the figure does not move when the pose changes or the view is resized back, a
// press on the shank starts a drag and a press beside it does not, and every arrow points the
// way its torque turns the knee (positive = flexion, θ grows).
#include <QImage>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "ui/leg/leg_view.h"
#include "ui/widgets/live_chart.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {

constexpr double kPi = 3.14159265358979323846;

LegScene defaultScene() {
  return legScene(test::defaultScenario());
}

/// The angle of the knee-to-point direction in the knee-angle convention (angleOfPoint on
/// pixels: y grows downwards on screen, upwards in the sagittal frame).
double pixelAngle(QPointF knee, QPointF p) {
  return std::atan2(p.y() - knee.y(), p.x() - knee.x());
}

/// a - b wrapped into (-pi, pi].
double wrapped(double a) {
  return std::remainder(a, 2.0 * kPi);
}

bool near(const QColor& a, const QColor& b, int tolerance = 12) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

struct ShownView {
  explicit ShownView(QSize size = {420, 240}) {
    view.setScene(defaultScene());
    view.resize(size);
    view.show();
    REQUIRE(QTest::qWaitForWindowExposed(&view));
  }
  LegView view;
};

}  // namespace

TEST_CASE("the drawn shank lies at the pose's angle", "[leg]") {
  ShownView s;
  for (double theta : {0.0, 0.3, 1.0, kPi / 2, 2.0, 2.0943951023931953, 2.2}) {
    LegPose pose;
    pose.theta_rad = theta;
    s.view.setPose(pose);
    const QPointF k = s.view.drawnKnee(), a = s.view.drawnAnkle();
    // The same layout the painter uses; the drawn angle is θ to rounding (1e-9 rad).
    CHECK(std::abs(wrapped(pixelAngle(k, a) - theta)) < 1e-9);
    const double length_px = std::hypot(a.x() - k.x(), a.y() - k.y());
    CHECK(length_px == Approx(s.view.scene().leg.shank_m * s.view.layout().pixelsPerMetre()));
  }
}

TEST_CASE("the knee's place and the scale depend on the view's size only", "[leg]") {
  ShownView s({420, 240});
  const QPointF knee = s.view.drawnKnee();
  const double scale = s.view.layout().pixelsPerMetre();
  const QSize hint = s.view.sizeHint(), min_hint = s.view.minimumSizeHint();
  for (double theta : {0.0, 0.8, 2.1, 2.3}) {
    LegPose pose;
    pose.theta_rad = theta;
    pose.theta_d_rad = theta - 0.4;
    pose.current_A = 7.9;
    pose.human_torque_Nm = -4.0;
    pose.external_torque_Nm = 9.0;
    pose.stop_contact = theta > 2.1;
    s.view.setPose(pose);
    CHECK(s.view.drawnKnee() == knee);
    CHECK(s.view.layout().pixelsPerMetre() == scale);
    CHECK(s.view.sizeHint() == hint);
    CHECK(s.view.minimumSizeHint() == min_hint);
  }
  s.view.resize(900, 500);
  QCoreApplication::processEvents();
  CHECK(s.view.drawnKnee() != knee);  // a new size, a new fit
  s.view.resize(420, 240);
  QCoreApplication::processEvents();
  CHECK(s.view.drawnKnee() == knee);
  // Another view of the same size, in another pose, puts the knee at the same pixel.
  LegView other;
  other.setScene(defaultScene());
  LegPose flexed;
  flexed.theta_rad = 2.0;
  other.setPose(flexed);
  other.resize(420, 240);
  CHECK(other.drawnKnee() == knee);
  // The whole sweep fits: the foot at 0° and at 120° is inside the view, under the words.
  for (double theta : {0.0, kPi / 2, 2.0943951023931953}) {
    LegPose pose;
    pose.theta_rad = theta;
    other.setPose(pose);
    const QRectF figure =
        other.rect().toRectF().adjusted(0, other.layout().textBand().height(), 0, 0);
    CHECK(figure.contains(other.figure().toe_px));
    CHECK(figure.contains(other.figure().ankle_px));
  }
}

TEST_CASE("a press on the drawn shank starts a drag, a press beside it does nothing", "[leg]") {
  ShownView s;
  LegPose pose;
  pose.theta_rad = 1.2;
  s.view.setPose(pose);
  std::vector<SagittalPoint> moved;
  int released = 0;
  QObject::connect(&s.view, &LegView::dragMoved, [&](SagittalPoint p) { moved.push_back(p); });
  QObject::connect(&s.view, &LegView::dragReleased, [&] { ++released; });
  const QPointF k = s.view.drawnKnee(), a = s.view.drawnAnkle();
  const QPoint on_shank = (k + 0.7 * (a - k)).toPoint();

  // Touch off (no run): nothing.
  QTest::mousePress(&s.view, Qt::LeftButton, {}, on_shank);
  QTest::mouseRelease(&s.view, Qt::LeftButton, {}, on_shank);
  CHECK(moved.empty());
  CHECK(released == 0);

  s.view.setTouchEnabled(true);
  // Beside the leg (the top right corner, far from shank and foot): nothing.
  QTest::mousePress(&s.view, Qt::LeftButton, {}, QPoint(s.view.width() - 3, 3));
  QTest::mouseRelease(&s.view, Qt::LeftButton, {}, QPoint(s.view.width() - 3, 3));
  CHECK(moved.empty());
  CHECK(released == 0);

  QTest::mousePress(&s.view, Qt::LeftButton, {}, on_shank);
  REQUIRE(moved.size() == 1);
  CHECK(s.view.dragging());
  const SagittalPoint expected = s.view.layout().toSagittal(QPointF(on_shank));
  CHECK(angleOfPoint(moved[0]) == Approx(angleOfPoint(expected)).margin(1e-12));
  CHECK(moved[0].x_m == Approx(expected.x_m).margin(1e-12));
  CHECK(moved[0].y_m == Approx(expected.y_m).margin(1e-12));
  // On the shank: the pointer's angle is the shank's, to the rounding of the press to a pixel.
  CHECK(angleOfPoint(moved[0]) == Approx(1.2).margin(0.02));

  const QPoint further = on_shank + QPoint(-30, 10);
  QTest::mouseMove(&s.view, further);
  REQUIRE(moved.size() == 2);
  CHECK(angleOfPoint(moved[1]) ==
        Approx(angleOfPoint(s.view.layout().toSagittal(QPointF(further)))).margin(1e-12));
  REQUIRE(s.view.figure().drag_pointer_px);
  CHECK(*s.view.figure().drag_pointer_px == QPointF(further));
  QTest::mouseRelease(&s.view, Qt::LeftButton, {}, further);
  CHECK(released == 1);
  CHECK(!s.view.dragging());
  CHECK(!s.view.figure().drag_pointer_px);

  // On the foot too; Escape lets go.
  const QPointF foot = 0.5 * (s.view.figure().ankle_px + s.view.figure().toe_px);
  QTest::mousePress(&s.view, Qt::LeftButton, {}, foot.toPoint());
  CHECK(moved.size() == 3);
  QTest::keyClick(&s.view, Qt::Key_Escape);
  CHECK(released == 2);
  CHECK(!s.view.dragging());
  // The pointer leaving the view lets go.
  QTest::mousePress(&s.view, Qt::LeftButton, {}, on_shank);
  CHECK(s.view.dragging());
  QTest::mouseMove(&s.view, QPoint(s.view.width() + 20, on_shank.y()));
  CHECK(released == 3);
  CHECK(!s.view.dragging());
  QTest::mouseRelease(&s.view, Qt::LeftButton, {}, QPoint(s.view.width() + 20, on_shank.y()));
  CHECK(released == 3);  // once
  // Touch switched off mid-drag lets go as well.
  QTest::mousePress(&s.view, Qt::LeftButton, {}, on_shank);
  s.view.setTouchEnabled(false);
  CHECK(released == 4);
}

TEST_CASE("hovering the shank offers the hand and says what a drag does", "[leg]") {
  ShownView s;
  s.view.setTouchEnabled(true);
  const QPointF k = s.view.drawnKnee(), a = s.view.drawnAnkle();
  QTest::mouseMove(&s.view, (k + 0.6 * (a - k)).toPoint());
  CHECK(s.view.cursor().shape() == Qt::OpenHandCursor);
  CHECK(s.view.toolTip() == "Drag the shank to push");
  QTest::mouseMove(&s.view, QPoint(s.view.width() - 3, 3));
  CHECK(s.view.cursor().shape() == Qt::ArrowCursor);
  CHECK(s.view.toolTip().isEmpty());
}

TEST_CASE("every arrow points the way its torque turns the knee", "[leg]") {
  ShownView s({900, 500});
  const double theta = 1.0;
  for (double sign : {1.0, -1.0}) {
    LegPose pose;
    pose.theta_rad = theta;
    pose.current_A = sign * 3.2;         // 40 % of 8 A
    pose.human_torque_Nm = sign * 16.0;  // a quarter of km i_max = 64 N·m
    pose.external_torque_Nm = sign * 6.0;
    s.view.setPose(pose);
    const LegFigure f = s.view.figure();
    const QPointF k = f.knee_px;
    REQUIRE(f.motor.shown);
    CHECK(f.motor.start_theta_rad == theta);
    // |i| / i_max of the full sweep, towards flexion for a positive current.
    CHECK(f.motor.end_theta_rad - theta == Approx(sign * 0.4 * kFullSweep_rad));
    CHECK(wrapped(pixelAngle(k, f.motor.head_px) - f.motor.end_theta_rad) ==
          Approx(0).margin(1e-9));
    REQUIRE(f.human.shown);
    CHECK(f.human.end_theta_rad - theta == Approx(sign * 0.25 * kFullSweep_rad));
    CHECK(sign * wrapped(pixelAngle(k, f.human.head_px) - theta) > 0.0);
    // τext: tangential at the ankle, towards flexion when positive: d(ankle)/dθ on screen is
    // (−sin θ, cos θ).
    REQUIRE(f.external_shown);
    CHECK(f.external_tail_px == f.ankle_px);
    const QPointF d = f.external_head_px - f.external_tail_px;
    const QPointF flexion(-std::sin(theta), std::cos(theta));
    CHECK(sign * QPointF::dotProduct(d, flexion) > 0.9 * std::hypot(d.x(), d.y()));
    // What is painted is that geometry: the middle of each arrowhead has the arrow's colour.
    const QImage img = s.view.grab().toImage();
    const double sm = f.motor.end_theta_rad >= theta ? 1.0 : -1.0;
    const QPointF motor_tip = f.motor.head_px + 2.0 * QPointF(-std::sin(f.motor.end_theta_rad) * sm,
                                                              std::cos(f.motor.end_theta_rad) * sm);
    CHECK(near(img.pixelColor(motor_tip.toPoint()), currentColour(0.4)));
    const QPointF ext_tip = f.external_head_px + 2.0 * d / std::hypot(d.x(), d.y());
    CHECK(near(img.pixelColor(ext_tip.toPoint()), palette::kPurple));
  }
  // No torque, no arrow.
  LegPose still;
  still.theta_rad = theta;
  s.view.setPose(still);
  CHECK(!s.view.figure().motor.shown);
  CHECK(!s.view.figure().human.shown);
  CHECK(!s.view.figure().external_shown);
}

TEST_CASE("the words of a pose", "[leg]") {
  const LegScene scene = defaultScene();  // i_max 8 A
  constexpr double kDeg = kPi / 180.0;
  LegPose pose;
  pose.theta_rad = 62.4 * kDeg;
  pose.theta_d_rad = 61.1 * kDeg;
  pose.current_A = 3.2;
  LegTexts t = legTexts(scene, pose);
  CHECK(t.angle == QString::fromUtf8("θ 62.4°  e −1.3°"));
  CHECK(t.current == "i 3.2 A, 40 % of i_max");
  CHECK(t.human.isEmpty());
  CHECK(t.external.isEmpty());
  pose.current_A = -8.0;
  pose.human_torque_Nm = 2.5;
  pose.external_torque_Nm = -5.0;
  t = legTexts(scene, pose);
  CHECK(t.current == QString::fromUtf8("i −8.0 A, 100 % of i_max — at the limit"));
  CHECK(t.human == QString::fromUtf8("τk 2.5 N·m"));
  CHECK(t.external == QString::fromUtf8("τext −5.0 N·m"));
  CHECK(t.stops[0] == QString::fromUtf8("0°"));
  CHECK(t.stops[1] == QString::fromUtf8("120°"));
  pose.theta_rad = scene.theta_max_rad + 0.01;
  pose.stop_contact = true;
  CHECK(legTexts(scene, pose).stops[1] == QString::fromUtf8("stop 120°"));
  CHECK(legTexts(scene, pose).stops[0] == QString::fromUtf8("0°"));
  pose.drive_off = true;
  pose.current_A = 0.0;
  CHECK(legTexts(scene, pose).current == "Drive off (emergency stop)");
  CHECK(currentColour(0.4) == palette::kBlue);
  CHECK(currentColour(1.0) == palette::kVermillion);
}

TEST_CASE("the words of a pose in German: the decimal comma, no minus on a zero", "[leg]") {
  const LegScene scene = defaultScene();
  constexpr double kDeg = kPi / 180.0;
  LegPose pose;
  pose.theta_rad = 62.4 * kDeg;
  pose.theta_d_rad = 61.1 * kDeg;
  pose.current_A = -0.04;  // reads as 0,0
  pose.human_torque_Nm = 2.5;
  pose.external_torque_Nm = -5.0;
  LegTexts t;
  {
    const test::LanguageScope german("de");
    t = legTexts(scene, pose);
  }
  CHECK(t.angle == QString::fromUtf8("θ 62,4°  e −1,3°"));
  CHECK(t.current.startsWith(QString::fromUtf8("i 0,0 A")));
  CHECK(t.human == QString::fromUtf8("τk 2,5 N·m"));
  CHECK(t.external == QString::fromUtf8("τext −5,0 N·m"));
}

TEST_CASE("a stop contact marks the stop; an emergency stop greys the motor", "[leg]") {
  ShownView s({900, 500});
  LegPose pose;
  pose.theta_rad = 1.5;
  s.view.setPose(pose);
  QImage img = s.view.grab().toImage();
  const QPointF stop_120 = s.view.figure().stop_mark_px[1];
  CHECK(s.view.figure().stop_hit == -1);
  CHECK(!near(img.pixelColor(stop_120.toPoint()), palette::kVermillion, 30));
  const QPointF beside_motor = s.view.drawnKnee() + QPointF(4, 0);
  CHECK(qGray(img.pixel(beside_motor.toPoint())) < 90);  // the motor: a dark disc

  pose.theta_rad = s.view.scene().theta_max_rad + 0.03;
  pose.stop_contact = true;
  pose.drive_off = true;
  s.view.setPose(pose);
  img = s.view.grab().toImage();
  CHECK(s.view.figure().stop_hit == 1);
  CHECK(near(img.pixelColor(s.view.figure().stop_mark_px[1].toPoint()), palette::kVermillion, 30));
  CHECK(qGray(img.pixel(beside_motor.toPoint())) > 150);  // greyed, crossed
  CHECK(!s.view.figure().motor.shown);
}
