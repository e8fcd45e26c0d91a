// The Leg tab driven as a user drives it (issue 25): a mouse drag on the drawn shank during a run,
// Spasm now, Patient resists / helps held down; each changes τext in the recorded rows the way
// the input pushes and ends when it ends, and the run saved as a session and rerun by
// `kjosim-cli run --session` gives the same rows and metrics. Replay draws the recorded angle at
// the replayed time (from the view's own geometry); nothing moves under the pointer when the tab
// appears, a pose changes or the window is resized.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QPushButton>
#include <QSlider>
#include <QTabWidget>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/process.h"
#include "../support/test_paths.h"
#include "engine/run/metrics.h"
#include "engine/run/suggestions.h"
#include "ui/leg/leg_panel.h"
#include "ui_test_support.h"

using kjosim::SagittalPoint;
using kjosim::ui::LegPanel;
using kjosim::ui::LegView;
using kjosim::ui::test::ShownWindow;
using kjosim::ui::test::spin;
using kjosim::ui::test::waitUntil;

namespace {

/// One column of a run CSV by its name, every row.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    std::size_t c = 0;
    while (c < header.size() && header[c] != name) ++c;
    REQUIRE(c < header.size());
    std::vector<double> out;
    for (const auto& r : rows) out.push_back(r[c]);
    return out;
  }
};

Csv readCsv(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  Csv csv;
  std::string line;
  REQUIRE(std::getline(in, line));
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

LegPanel* legPanel(kjosim::ui::MainWindow& w) {
  auto* panel = w.findChild<LegPanel*>("legPanel");
  REQUIRE(panel);
  return panel;
}

/// Starts the default run for `duration_s` at real time with the Leg tab shown; returns when
/// `warmup_s` of it has run.
void startAtRealTime(kjosim::ui::MainWindow& w, double duration_s, double warmup_s) {
  w.setDuration_s(duration_s);
  w.setSpeedFactor(1.0);
  w.startRun();
  REQUIRE(w.showTab("leg"));
  REQUIRE(waitUntil([&] { return w.bridge().simTime_s() >= warmup_s; }, 20000));
}

/// Lets the run finish at full speed and waits for its end.
void finishFast(kjosim::ui::MainWindow& w) {
  w.setSpeedFactor(0.0);
  REQUIRE(waitUntil([&] { return kjosim::ui::test::runEnded(w); }, 30000));
  spin(100);
}

/// The pixel of the drawn ankle turned by `turn_rad` about the drawn knee (towards flexion for
/// turn_rad > 0), at the shank's length.
QPoint turnedAnkle(const LegView* view, double turn_rad) {
  const double theta = view->pose().theta_rad + turn_rad;
  return view->layout().toPixel(kjosim::anklePoint(view->scene().leg, theta)).toPoint();
}

/// The run as a session, rerun by the CLI: its CSV must be the GUI's recording byte for byte,
/// its metrics the GUI's (every key but the wall time).
void requireCliReproduces(kjosim::ui::MainWindow& w, const QString& dir) {
  const QString session = dir + "/pushed.session.json";
  QString error;
  REQUIRE(w.saveRunAsSession(session, &error));
  const QString gui_csv = dir + "/gui.csv";
  REQUIRE(w.exportCsv(gui_csv, &error));
  const auto r = kjosim::test::runShell(
      dir.toStdString(), "'" + kjosim::test::cliProgram() + "' run --session '" +
                             session.toStdString() + "' --out cli.csv --metrics cli.json");
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK(kjosim::test::slurp((dir + "/cli.csv").toStdString()) ==
        kjosim::test::slurp(gui_csv.toStdString()));
  const auto cli = nlohmann::json::parse(kjosim::test::slurp((dir + "/cli.json").toStdString()));
  const auto gui = nlohmann::json::parse(
      kjosim::metricsToJsonWithSuggestions(w.bridge().metrics(), w.scenario(), 0.0));
  for (const auto& [key, value] : cli.items()) {
    if (key == "wall_time_s") continue;
    INFO("metric " << key);
    REQUIRE(gui.contains(key));
    CHECK(gui.at(key) == value);
  }
}

/// The τext rows of the run's recording, with their times.
struct Pushes {
  std::vector<double> t_s, tau_Nm, omega_d_rad_s;
};
Pushes recordedPushes(kjosim::ui::MainWindow& w, const QString& dir) {
  const QString path = dir + "/rows.csv";
  QString error;
  REQUIRE(w.exportCsv(path, &error));
  const Csv csv = readCsv(path.toStdString());
  return {csv.column("t_s"), csv.column("tau_ext_Nm"), csv.column("omega_d_rad_s")};
}

}  // namespace

TEST_CASE("a drag on the drawn shank pushes the knee its way and ends at the release",
          "[leg_panel]") {
  ShownWindow s(QSize(1280, 800));
  auto& w = s.window;
  const double turn_rad = GENERATE(0.35, -0.35);  // towards flexion, towards extension
  startAtRealTime(w, 6.0, 1.0);
  LegView* view = legPanel(w)->view();
  REQUIRE(view->touchEnabled());
  const QPoint knee_before = view->drawnKnee().toPoint();

  QTest::mousePress(view, Qt::LeftButton, {}, view->drawnAnkle().toPoint());
  REQUIRE(view->dragging());
  const double pressed_s = w.bridge().simTime_s();
  for (int i = 0; i < 10; ++i) {  // the hand holds the pointer ahead of the ankle
    QTest::mouseMove(view, turnedAnkle(view, turn_rad));
    spin(30);
  }
  CHECK(view->drawnKnee().toPoint() == knee_before);  // the figure does not move under the hand
  QTest::mouseRelease(view, Qt::LeftButton, {}, turnedAnkle(view, turn_rad));
  const double released_s = w.bridge().simTime_s();
  CHECK_FALSE(view->dragging());
  spin(150);
  finishFast(w);

  const Pushes p = recordedPushes(w, s.dir.path());
  int pushed = 0;
  for (std::size_t i = 0; i < p.t_s.size(); ++i) {
    if (p.t_s[i] < pressed_s) CHECK(p.tau_Nm[i] == 0.0);
    if (p.t_s[i] > released_s + 0.1) CHECK(p.tau_Nm[i] == 0.0);  // released: the push ended
    if (p.tau_Nm[i] != 0.0) {
      CHECK((p.tau_Nm[i] > 0.0) == (turn_rad > 0.0));  // the drag's direction
      ++pushed;
    }
  }
  CHECK(pushed > 100);  // rows at the control period while the drag lasted (~300 ms)
  requireCliReproduces(w, s.dir.path());
}

TEST_CASE("Spasm now pushes with the profile's pulse, flexor or extensor", "[leg_panel]") {
  ShownWindow s(QSize(1280, 800));
  auto& w = s.window;
  const int kind = GENERATE(0, 1);  // flexor, extensor
  startAtRealTime(w, 5.0, 1.0);
  LegPanel* panel = legPanel(w);
  panel->spasmKind()->setCurrentIndex(kind);
  QTest::mouseClick(panel->spasmButton(), Qt::LeftButton);
  spin(700);  // longer than the 0.4 s pulse
  finishFast(w);
  const Pushes p = recordedPushes(w, s.dir.path());
  double peak = 0.0;
  int rows = 0;
  for (double tau : p.tau_Nm) {
    if (tau == 0.0) continue;
    ++rows;
    CHECK((tau > 0.0) == (kind == 0));
    peak = std::max(peak, std::abs(tau));
  }
  const auto& shape = w.scenario().profile.human_torque;
  CHECK(peak == Approx(std::abs(shape.spasm_amplitude_Nm)).epsilon(1e-3));
  CHECK(rows == Approx(shape.spasm_duration_s / 1e-3).margin(2));  // one pulse, row by row
  requireCliReproduces(w, s.dir.path());
}

TEST_CASE("Patient resists / helps push against / with the exercise while held", "[leg_panel]") {
  ShownWindow s(QSize(1280, 800));
  auto& w = s.window;
  const bool resists = GENERATE(true, false);
  startAtRealTime(w, 5.0, 1.0);
  LegPanel* panel = legPanel(w);
  panel->effortSize()->setValue(4.0);
  QPushButton* button = resists ? panel->resistButton() : panel->helpButton();
  QTest::mousePress(button, Qt::LeftButton);
  spin(400);
  QTest::mouseRelease(button, Qt::LeftButton);
  const double released_s = w.bridge().simTime_s();
  spin(150);
  finishFast(w);
  const Pushes p = recordedPushes(w, s.dir.path());
  int rows = 0;
  for (std::size_t i = 0; i < p.t_s.size(); ++i) {
    if (p.tau_Nm[i] == 0.0) continue;
    ++rows;
    CHECK(p.t_s[i] <= released_s + 0.1);
    CHECK(std::abs(p.tau_Nm[i]) == 4.0);  // the size set, constant while held
    if (std::abs(p.omega_d_rad_s[i]) > 0.05) {
      const bool with_motion = (p.tau_Nm[i] > 0.0) == (p.omega_d_rad_s[i] > 0.0);
      CHECK(with_motion == !resists);
    }
  }
  CHECK(rows > 200);
  requireCliReproduces(w, s.dir.path());
}

namespace {

/// The angle the view draws, from its own pixels: the shank from the drawn knee to the drawn
/// ankle (y grows downwards on screen, upwards in the sagittal frame).
double drawnAngle(const LegView* view) {
  const QPointF d = view->drawnAnkle() - view->drawnKnee();
  return std::atan2(d.y(), d.x());
}

/// Moves the replay to `t_s` with the keyboard, as a user would: Home, then Page Up (1 s each).
void replayTo(LegPanel* panel, int seconds) {
  QSlider* slider = panel->slider();
  slider->setFocus();
  QTest::keyClick(slider, Qt::Key_Home);
  for (int i = 0; i < seconds; ++i) QTest::keyClick(slider, Qt::Key_PageUp);
  spin(50);
}

/// Chooses the replay source named `label` as a user does (the drop-down) and says whether the
/// charts get it as an overlay.
bool chartOverlayOf(LegPanel* panel, const QString& label) {
  QComboBox* box = panel->sourceBox();
  const int i = box->findText(label);
  REQUIRE(i >= 0);
  box->setCurrentIndex(i);
  emit box->activated(i);
  return panel->chartOverlay().has_value();
}

}  // namespace

TEST_CASE("the replay draws the recorded angle at the replayed time", "[leg_panel]") {
  ShownWindow s(QSize(1280, 800));
  auto& w = s.window;
  w.setDuration_s(4.0);
  w.setSpeedFactor(0.0);
  w.startRun();
  REQUIRE(waitUntil([&] { return kjosim::ui::test::runEnded(w); }, 30000));
  spin(100);
  REQUIRE(w.showTab("leg"));
  LegPanel* panel = legPanel(w);
  REQUIRE(panel->mode() == LegPanel::Mode::Replay);
  const QString csv_path = s.dir.path() + "/replayed.csv";
  QString error;
  REQUIRE(w.exportCsv(csv_path, &error));
  const Csv csv = readCsv(csv_path.toStdString());
  const auto theta = csv.column("theta_rad");

  SECTION("this run") {
    replayTo(panel, 2);
    REQUIRE(panel->clock().time_s() == Approx(2.0).margin(1e-9));
    CHECK(drawnAngle(panel->view()) == Approx(theta[2000]).margin(1e-5));
    CHECK(w.charts()->cursorTime() == Approx(2.0).margin(1e-9));  // the charts' cursor follows
    panel->playButton()->click();
    spin(300);
    CHECK(panel->clock().time_s() > 2.1);  // playing at 1×
  }
  SECTION("a recorded CSV") {
    panel->replayRecording(csv_path, w.scenario());
    REQUIRE(waitUntil([&] { return panel->sourceBox()->currentText().startsWith("Recording"); },
                      10000));
    replayTo(panel, 3);
    CHECK(drawnAngle(panel->view()) == Approx(theta[3000]).margin(1e-5));
    // The charts do not draw a recording: it is drawn over them, dashed, while it is replayed.
    REQUIRE(panel->chartOverlay());
    w.charts()->redraw(false);
    CHECK(w.charts()->overlayPointCount(kjosim::ui::ChartId::Angle, 0) > 0);
    CHECK_FALSE(chartOverlayOf(panel, "This run"));
    // A second recording replaces the first: one entry of each kind.
    panel->replayRecording(csv_path, w.scenario());
    REQUIRE(waitUntil([&] { return panel->statusLabel()->text().startsWith("Replaying"); }, 10000));
    int recordings = 0;
    for (int i = 0; i < panel->sourceBox()->count(); ++i)
      recordings += panel->sourceBox()->itemText(i).startsWith("Recording") ? 1 : 0;
    CHECK(recordings == 1);
  }
  SECTION("a comparison, offered after This run, is on the charts already") {
    w.requestComparison(kjosim::ControllerType::Itsmc, kjosim::SwitchingFunction::Sign);
    REQUIRE(waitUntil([&] { return panel->sourceBox()->count() == 2; }, 20000));
    CHECK(panel->sourceBox()->itemText(0) == "This run");
    CHECK(panel->sourceBox()->itemText(1).startsWith("Comparison: ITSMC"));
    CHECK_FALSE(chartOverlayOf(panel, panel->sourceBox()->itemText(1)));
    replayTo(panel, 1);
    CHECK(panel->clock().time_s() == Approx(1.0).margin(1e-9));
  }
}

TEST_CASE(
    "nothing moves under the pointer when the leg tab appears, a pose changes or the window "
    "is resized",
    "[leg_panel]") {
  ShownWindow s(QSize(1024, 700));
  auto& w = s.window;
  auto* tabs = w.findChild<QTabWidget*>("setupTabs");
  REQUIRE(tabs);
  const QRect charts_before(w.charts()->mapTo(&w, QPoint(0, 0)), w.charts()->size());
  REQUIRE(w.showTab("leg"));
  spin(50);
  const QRect charts_after(w.charts()->mapTo(&w, QPoint(0, 0)), w.charts()->size());
  CHECK(charts_after == charts_before);
  LegView* view = legPanel(w)->view();
  CHECK(view->width() >= 300);  // room for the leg at 1024×700
  CHECK(view->height() >= 200);
  const QPointF knee = view->drawnKnee();
  kjosim::ui::LegPose pose = view->pose();
  for (double deg : {0.0, 45.0, 120.0}) {
    pose.theta_rad = deg * 0.017453292519943295;
    view->setPose(pose);
    CHECK(view->drawnKnee() == knee);  // the scale and the knee are the scene's and the size's
  }
  const QSize size = w.size();
  w.resize(1280, 800);
  spin(50);
  w.resize(size);
  spin(50);
  CHECK(view->drawnKnee() == knee);  // the same size, the same figure
}
