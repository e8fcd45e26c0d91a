// "Identify from a recording…" (issue 26) as a user drives it: the Patient tab's button, the
// recording's path typed, Fit clicked, the table read, "Use for this patient" clicked and taken
// back with Ctrl+Z, "Save as profile…" answered in its file dialog, a CSV of other columns named
// in the drop-downs, bad files, a recording that cannot be identified, and Cancel.
#include <catch2/catch.hpp>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <fstream>
#include <sstream>

#include "identify_support.h"
#include "ui/identify/identify_runner.h"
#include "ui/setup/edit_history.h"
#include "ui/widgets/live_chart.h"

using namespace kjosim;
using namespace kjosim::ui;
using ui::test::waitUntil;

namespace {

/// The run CSV rewritten as another device's log: its own column names and order, the angle
/// in degrees, a column the fit does not read.
void writeForeignCsv(const std::string& run_csv, const std::string& path) {
  std::ifstream in(run_csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  auto col = [&](const std::string& name) {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return c;
    }
    FAIL("no column " << name);
    return std::size_t{0};
  };
  const std::size_t t = col("t_s"), a = col("theta_meas_rad"), i = col("current_A");
  std::ofstream out(path);
  out << "# exported by another device\nmotor_amps,temperature_C,knee_deg,time\n";
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) f.push_back(line);
    out << f[i] << ",31.5," << std::stod(f[a]) * 57.29577951308232 << "," << f[t] << "\n";
  }
}

QLabel* label(QWidget* w, const char* name) {
  auto* l = w->findChild<QLabel*>(name);
  REQUIRE(l);
  return l;
}
QPushButton* button(QWidget* w, const char* name) {
  auto* b = w->findChild<QPushButton*>(name);
  REQUIRE(b);
  return b;
}

}  // namespace

TEST_CASE("a run recording is fitted; Use for this patient is one undo step", "[identify]") {
  ui::test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  QString error;
  REQUIRE(w.loadSessionFile(QString::fromStdString(ui::test::identificationSessionPath()), &error));
  const Profile truth = w.scenario().profile;
  REQUIRE_FALSE(truth.identification);
  IdentifyDialog* dialog = ui::test::openIdentifyDialog(w);
  auto* fit = button(dialog, "fitButton");
  CHECK_FALSE(fit->isEnabled());  // nothing to fit yet

  ui::test::typeRecordingPath(dialog, QString::fromStdString(ui::test::identificationRecording()));
  REQUIRE(dialog->picker()->recording());
  // The run CSV is read without asking for columns; θ and i are drawn over the whole recording.
  CHECK_FALSE(dialog->findChild<QComboBox*>("columnTime")->isVisible());
  const Recording& rec = *dialog->picker()->recording();
  CHECK(rec.theta_column == "theta_meas_rad");
  auto* angle = dialog->findChild<LiveChart*>("recordingAngleChart");
  auto* current = dialog->findChild<LiveChart*>("recordingCurrentChart");
  REQUIRE(angle);
  REQUIRE(current);
  CHECK(angle->tracePointCount(0) > 100);
  CHECK(current->tracePointCount(0) > 100);
  CHECK(angle->yAxis()->titleText().contains(QString::fromUtf8("[°]")));
  CHECK(current->yAxis()->titleText().contains("[A]"));
  auto* from = dialog->findChild<QDoubleSpinBox*>("fitFrom");
  auto* to = dialog->findChild<QDoubleSpinBox*>("fitTo");
  CHECK(from->value() == Approx(rec.t_s.front()));
  CHECK(to->value() == Approx(rec.t_s.back()));

  ui::test::clickFit(dialog);
  REQUIRE(dialog->identified());
  ui::test::checkRecovered(ui::test::shownEstimates(dialog), truth);
  QTableWidget* table = dialog->results()->table();
  CHECK(table->item(0, 0)->text() == "J");
  CHECK(table->item(0, 4)->text() == QString::fromUtf8("kg·m²"));
  CHECK(ui::test::tableNumber(table->item(0, 1)->text()) ==
        Approx(derivePlant(truth).inertia_kgm2).epsilon(1e-3));
  CHECK(table->item(3, 3)->text().contains(QString::fromUtf8("…")));
  const QString figures = label(dialog, "fitFigures")->text();
  CHECK(figures.contains(QString::fromUtf8("R²")));
  CHECK(figures.contains("condition number"));
  CHECK(figures.contains("used of"));
  CHECK(dialog->results()->fitChart()->tracePointCount(0) > 100);
  CHECK(dialog->results()->fitChart()->tracePointCount(1) > 100);
  CHECK(dialog->results()->residualChart()->tracePointCount(0) > 100);
  CHECK_FALSE(label(dialog, "fitRefusal")->isVisible());

  // Use for this patient: the overrides and the identification, one step of the edit history.
  QUndoStack* undo = w.editHistory()->stack();
  const int steps = undo->count();
  QTest::mouseClick(button(dialog, "identifyUse"), Qt::LeftButton);
  ui::test::spin(50);  // the edit history records the step once the click is handled
  const Profile used = w.scenario().profile;
  REQUIRE(used.identification);
  REQUIRE(used.overrides.inertia_kgm2);
  CHECK(*used.overrides.inertia_kgm2 == dialog->identified()->overrides.inertia_kgm2);
  CHECK(used.identification->recording_sha256 == rec.sha256);
  CHECK(undo->count() == steps + 1);
  CHECK(undo->undoText() == "Use identified plant");

  // Ctrl+Z in the dialog (Edit > Undo is one of its actions) restores the profile as it was.
  QTest::keyClick(dialog, Qt::Key_Z, Qt::ControlModifier);
  ui::test::spin(50);
  CHECK_FALSE(w.scenario().profile.identification);
  CHECK(profileToJson(w.scenario().profile) == profileToJson(truth));

  // Used again, the dialog closed: Ctrl+Z in the main window does the same.
  QTest::mouseClick(button(dialog, "identifyUse"), Qt::LeftButton);
  ui::test::spin(50);
  REQUIRE(w.scenario().profile.identification);
  dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Close)->click();
  REQUIRE(waitUntil([&] { return !dialog->isVisible(); }, 2000));
  w.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  ui::test::spin(50);
  CHECK_FALSE(w.scenario().profile.identification);
  CHECK(profileToJson(w.scenario().profile) == profileToJson(truth));
}

TEST_CASE("the window is typed into its spin boxes or dragged across a chart", "[identify]") {
  ui::test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  IdentifyDialog* dialog = ui::test::openIdentifyDialog(w);
  ui::test::typeRecordingPath(dialog, QString::fromStdString(ui::test::identificationRecording()));
  auto* from = dialog->findChild<QDoubleSpinBox*>("fitFrom");
  auto* to = dialog->findChild<QDoubleSpinBox*>("fitTo");
  auto* angle = dialog->findChild<LiveChart*>("recordingAngleChart");
  const double t_end = to->value();

  // A left-drag across the angle chart, from a quarter to a half of its plot.
  const QRectF plot = angle->chart()->plotArea();
  const auto at = [&](double share) {
    return angle->mapFromScene(
        angle->chart()->mapToScene(QPointF(plot.left() + share * plot.width(), plot.center().y())));
  };
  QTest::mousePress(angle->viewport(), Qt::LeftButton, {}, at(0.25));
  QTest::mouseMove(angle->viewport(), at(0.4));
  QTest::mouseRelease(angle->viewport(), Qt::LeftButton, {}, at(0.5));
  const double span = angle->xMax() - angle->xMin();
  CHECK(from->value() == Approx(angle->xMin() + 0.25 * span).margin(0.02 * span));
  CHECK(to->value() == Approx(angle->xMin() + 0.5 * span).margin(0.02 * span));
  CHECK(angle->band());  // the window is shaded
  // A right-drag pans: the window stays.
  const double kept = from->value();
  QTest::mousePress(angle->viewport(), Qt::RightButton, {}, at(0.6));
  QTest::mouseMove(angle->viewport(), at(0.7));
  QTest::mouseRelease(angle->viewport(), Qt::RightButton, {}, at(0.7));
  CHECK(from->value() == kept);

  // Typed: 10 s to 30 s, and the fit is of that window.
  from->setFocus();
  QTest::keyClick(from, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(from, "10");
  QTest::keyClick(from, Qt::Key_Tab);
  QTest::keyClick(to, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(to, "30");
  QTest::keyClick(to, Qt::Key_Tab);
  CHECK(from->value() == 10.0);
  CHECK(to->value() == 30.0);
  ui::test::clickFit(dialog);
  REQUIRE(dialog->identified());
  REQUIRE(dialog->identified()->identification);
  CHECK(dialog->identified()->identification->from_s == Approx(10.0).margin(0.01));
  CHECK(dialog->identified()->identification->to_s == Approx(30.0).margin(0.01));
  CHECK(label(dialog, "fitFigures")->text().contains(QString::fromUtf8("window 10–30 s")));

  // A double-click on a chart takes the whole recording again.
  QTest::mouseDClick(angle->viewport(), Qt::LeftButton, {}, at(0.5));
  CHECK(to->value() == t_end);
  CHECK_FALSE(angle->band());
}

TEST_CASE("Save as profile… writes a profile that reloads with the estimates", "[identify]") {
  ui::test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  QString error;
  REQUIRE(w.loadSessionFile(QString::fromStdString(ui::test::identificationSessionPath()), &error));
  IdentifyDialog* dialog = ui::test::openIdentifyDialog(w);
  ui::test::typeRecordingPath(dialog, QString::fromStdString(ui::test::identificationRecording()));
  ui::test::clickFit(dialog);
  REQUIRE(dialog->identified());
  auto* save = button(dialog, "identifySave");
  REQUIRE(save->isEnabled());
  const QString path = s.dir.path() + "/identified.json";
  ui::test::answerFileDialog(path);
  QTest::mouseClick(save, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return QFileInfo::exists(path); }, 10000));
  CHECK(label(dialog, "identifyNote")->text().startsWith("Saved to"));
  Problems problems;
  const auto loaded = loadProfile(path.toStdString(), problems);
  INFO((problems.empty() ? std::string() : problems.front().str()));
  REQUIRE(loaded);
  const Profile& want = *dialog->identified();
  REQUIRE(loaded->overrides.inertia_kgm2);
  CHECK(*loaded->overrides.inertia_kgm2 == Approx(*want.overrides.inertia_kgm2));
  CHECK(*loaded->overrides.viscous_Nms_per_rad == Approx(*want.overrides.viscous_Nms_per_rad));
  CHECK(*loaded->overrides.coulomb_Nm == Approx(*want.overrides.coulomb_Nm));
  CHECK(*loaded->overrides.gravity_Nm == Approx(*want.overrides.gravity_Nm));
  CHECK(loaded->name == want.name);
  REQUIRE(loaded->identification);  // the record goes with the profile's file
  CHECK(loaded->identification->recording_sha256 == dialog->picker()->recording()->sha256);
  CHECK(loaded->identification->inertia_kgm2.low == Approx(want.identification->inertia_kgm2.low));
  CHECK(loaded->identification->fit_trace.size() == want.identification->fit_trace.size());
  CHECK(profileToJson(*loaded) == profileToJson(want));  // the writer's own round trip
}

TEST_CASE("a CSV of other columns is read with the columns picked in the drop-downs",
          "[identify]") {
  ui::test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  QString error;
  REQUIRE(w.loadSessionFile(QString::fromStdString(ui::test::identificationSessionPath()), &error));
  const Profile truth = w.scenario().profile;
  const std::string foreign = (s.dir.path() + "/device-log.csv").toStdString();
  writeForeignCsv(ui::test::identificationRecording(), foreign);
  IdentifyDialog* dialog = ui::test::openIdentifyDialog(w);
  ui::test::typeRecordingPath(dialog, QString::fromStdString(foreign));
  CHECK_FALSE(dialog->picker()->recording());  // not read until the columns are confirmed
  auto* time = dialog->findChild<QComboBox*>("columnTime");
  auto* theta = dialog->findChild<QComboBox*>("columnTheta");
  auto* unit = dialog->findChild<QComboBox*>("columnThetaUnit");
  auto* amps = dialog->findChild<QComboBox*>("columnCurrent");
  REQUIRE(time->isVisible());
  CHECK(time->count() == 4);  // the header's names
  ui::test::chooseInCombo(time, time->findText("time"));
  ui::test::chooseInCombo(theta, theta->findText("knee_deg"));
  ui::test::chooseInCombo(unit, unit->findText(QString::fromUtf8("°")));
  ui::test::chooseInCombo(amps, amps->findText("motor_amps"));
  QTest::mouseClick(button(dialog, "recordingRead"), Qt::LeftButton);
  REQUIRE(dialog->picker()->recording());
  CHECK(dialog->picker()->recording()->theta_column == "knee_deg");
  ui::test::clickFit(dialog);
  REQUIRE(dialog->identified());
  ui::test::checkRecovered(ui::test::shownEstimates(dialog), truth);
}

TEST_CASE("a bad file shows the reader's message and changes nothing", "[identify]") {
  ui::test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  IdentifyDialog* dialog = ui::test::openIdentifyDialog(w);
  ui::test::typeRecordingPath(dialog, QString::fromStdString(ui::test::identificationRecording()));
  REQUIRE(dialog->picker()->recording());
  const auto before = dialog->picker()->recording();
  auto* angle = dialog->findChild<LiveChart*>("recordingAngleChart");
  const int points = angle->tracePointCount(0);
  const double to = dialog->findChild<QDoubleSpinBox*>("fitTo")->value();
  QLabel* status = label(dialog, "recordingStatus");

  // A run CSV with a field that is not a number on its line 5.
  std::ifstream in(ui::test::identificationRecording());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t at = 0;
  for (int n = 0; n < 4; ++n) at = text.find('\n', at) + 1;
  text.replace(at, text.find(',', at) - at, "abc");
  const QString bad = s.dir.path() + "/bad.csv";
  std::ofstream(bad.toStdString()) << text;
  ui::test::typeRecordingPath(dialog, bad);
  CHECK(status->text().contains("line 5"));
  CHECK(status->text().contains("not a finite number"));
  CHECK(dialog->picker()->recording() == before);
  CHECK(angle->tracePointCount(0) == points);
  CHECK(dialog->findChild<QDoubleSpinBox*>("fitTo")->value() == to);

  // A file that is not there.
  ui::test::typeRecordingPath(dialog, s.dir.path() + "/missing.csv");
  CHECK(status->text().contains("missing.csv"));
  CHECK(dialog->picker()->recording() == before);
  CHECK(button(dialog, "fitButton")->isEnabled());
}

TEST_CASE("a recording that only moves slowly one way is refused in words", "[identify]") {
  ui::test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  const QString slow = s.dir.path() + "/slow.csv";
  {
    std::ofstream out(slow.toStdString());
    out << "t_s,theta_rad,current_A\n";
    for (int k = 0; k <= 20000; ++k) {  // 20 s at 1 kHz, 30 deg to 40 deg at 0.5 deg/s
      const double t = 1e-3 * k;
      out << t << "," << (30.0 + 0.5 * t) / 57.29577951308232 << "," << 0.9 + 1e-3 * (k % 7)
          << "\n";
    }
  }
  IdentifyDialog* dialog = ui::test::openIdentifyDialog(w);
  ui::test::typeRecordingPath(dialog, slow);
  REQUIRE(dialog->picker()->recording());
  ui::test::clickFit(dialog);
  CHECK_FALSE(dialog->identified());
  QLabel* refusal = label(dialog, "fitRefusal");
  CHECK(refusal->isVisible());
  CHECK(refusal->text().startsWith("No fit: "));
  CHECK(refusal->text().size() > 20);  // what motion is missing, in words
  CHECK_FALSE(dialog->results()->table()->isEnabled());
  CHECK_FALSE(button(dialog, "identifySave")->isEnabled());
  CHECK_FALSE(button(dialog, "identifyUse")->isEnabled());
}

TEST_CASE("a fit past 0.3 s shows a busy bar and Cancel, which stops it", "[identify]") {
  ui::test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  IdentifyDialog* dialog = ui::test::openIdentifyDialog(w);
  ui::test::typeRecordingPath(dialog, QString::fromStdString(ui::test::identificationRecording()));
  auto hold = std::make_shared<std::atomic<bool>>(true);  // the fit waits: surely still running
  dialog->runner()->holdForTests(hold);
  auto* fit = button(dialog, "fitButton");
  auto* cancel = button(dialog, "fitCancel");
  auto* bar = dialog->findChild<QProgressBar*>("fitProgress");
  bool done = false;
  QObject::connect(dialog, &IdentifyDialog::fitFinished, [&] { done = true; });
  QTest::mouseClick(fit, Qt::LeftButton);
  CHECK_FALSE(fit->isEnabled());
  ui::test::spin(100);
  CHECK_FALSE(cancel->isVisible());  // quiet for the first 0.3 s
  CHECK_FALSE(bar->isVisible());
  REQUIRE(waitUntil([&] { return cancel->isVisible(); }, 2000));
  CHECK(bar->isVisible());
  QTest::mouseClick(cancel, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return done; }, 2000));
  CHECK_FALSE(cancel->isVisible());
  CHECK_FALSE(bar->isVisible());
  CHECK(label(dialog, "fitRefusal")->text() == "The fit was cancelled.");
  CHECK_FALSE(dialog->identified());
  CHECK(fit->isEnabled());
  hold->store(false);
  done = false;
  QTest::mouseClick(fit, Qt::LeftButton);  // and the next fit runs to its end
  REQUIRE(waitUntil([&] { return done; }, 30000));
  CHECK(dialog->identified());
}
