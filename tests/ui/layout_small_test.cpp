// Layout at 1024x700 and 1920x1080 (issue 23 item 8), driven as a user would: the waypoint table
// and its buttons, drop-down texts, the verdict's reasons through Details, run-event labels, the
// tuning box after Apply. The rest of the layout tests: layout_test.cpp, layout_fit_test.cpp.
#include <catch2/catch.hpp>

#include <QComboBox>
#include <QGraphicsItem>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QStyle>
#include <QStyleOptionComboBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include "layout_support.h"
#include "ui/run/charts_panel.h"
#include "ui/run/compare.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/run_history.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/start_angle_default.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/tune/tune_box_editor.h"
#include "ui/widgets/chart_events.h"
#include "ui/widgets/chart_legend.h"
#include "ui/widgets/live_chart.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::button;
using test::fullyVisible;
using test::inWindow;
using test::kSmallH;
using test::kSmallW;
using test::showSmall;
using test::spin;
using test::window_contains;

TEST_CASE("the waypoint table shows three rows and both buttons at 1024x700 and 1920x1080",
          "[layout]") {
  for (const QSize size : {QSize(kSmallW, kSmallH), QSize(1920, 1080)}) {
    INFO("window " << size.width() << "x" << size.height());
    QTemporaryDir dir;
    MainWindow w(test::windowOptions(dir));
    w.resize(size);
    w.show();
    REQUIRE(QTest::qWaitForWindowExposed(&w));
    w.showTab("exercise");
    TrajectoryPanel* panel = w.trajectoryPanel();
    panel->form()->setText("type", "waypoints");
    spin(100);
    REQUIRE(w.height() <= size.height());
    auto* table = panel->findChild<QTableWidget*>();  // the waypoint table
    REQUIRE(table);
    auto* add = panel->findChild<QPushButton*>("addWaypoint");
    REQUIRE(add);
    while (table->rowCount() < 5) QTest::mouseClick(add, Qt::LeftButton);
    spin(50);
    // Three rows wholly in the table's viewport, and the viewport wholly on screen.
    CHECK(fullyVisible(table->viewport()));
    const int third_bottom = table->rowViewportPosition(2) + table->rowHeight(2);
    CHECK(third_bottom <= table->viewport()->height());
    for (const char* name : {"addWaypoint", "removeWaypoint"}) {
      INFO(name);
      auto* b = panel->findChild<QPushButton*>(name);
      REQUIRE(b);
      CHECK(fullyVisible(b));
    }
    // The preview below still has a plot to drag in, its ticks and the limit messages.
    CHECK(panel->preview()->chart()->plotArea().height() >= 60);
    CHECK(fullyVisible(panel->preview()));
    auto* messages = panel->findChild<QLabel*>("limitMessages");
    REQUIRE(messages);
    CHECK(window_contains(w, messages->parentWidget()->parentWidget()));
  }
}

TEST_CASE("no drop-down's text is cut at 1024x700 or 1920x1080", "[layout]") {
  for (const QSize size : {QSize(kSmallW, kSmallH), QSize(1920, 1080)}) {
    QTemporaryDir dir;
    MainWindow w(test::windowOptions(dir));
    w.resize(size);
    w.show();
    REQUIRE(QTest::qWaitForWindowExposed(&w));
    for (const char* tab : {"patient", "exercise", "controller", "compare", "rehearse"}) {
      w.showTab(tab);
      spin(50);
      for (QComboBox* box : w.findChildren<QComboBox*>()) {
        if (!box->isVisible() || box->isEditable()) continue;
        // The text area of the closed box, as the style draws it.
        QStyleOptionComboBox opt;
        opt.initFrom(box);
        opt.editable = false;
        opt.currentText = box->currentText();
        const QRect field = box->style()->subControlRect(QStyle::CC_ComboBox, &opt,
                                                         QStyle::SC_ComboBoxEditField, box);
        INFO("window " << size.width() << "x" << size.height() << ", tab " << tab << ", box '"
                       << box->objectName().toStdString() << "' text '"
                       << box->currentText().toStdString() << "' field " << field.width());
        CHECK(box->fontMetrics().horizontalAdvance(box->currentText()) <= field.width());
      }
      // ... and the form labels beside the fields keep to two lines (a wide drop-down in the
      // editor column squeezed them into three or four).
      for (QLabel* label : w.findChildren<QLabel*>()) {
        if (!label->isVisible() || !label->buddy() || !label->wordWrap()) continue;
        INFO("tab " << tab << ", label '" << label->text().toStdString() << "'");
        CHECK(label->height() <= 2 * label->fontMetrics().lineSpacing() + 6);
      }
    }
  }
}

TEST_CASE("at 1024x700 the verdict's cut reasons can be read in full with Details", "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  Verdict v;
  v.level = VerdictLevel::NotOk;
  v.final = true;
  for (int i = 0; i < 3; ++i) {
    VerdictReason r;
    r.level = VerdictLevel::NotOk;
    r.what = "error";
    r.t_s = 4.0 + i;
    r.text =
        "Tracking error above the patient's limit after the approach: " + std::to_string(6 + i) +
        ".5 deg against 5 deg allowed, for 1.2 s of the exercise, " + "reason number " +
        std::to_string(i + 1) + " of three";
    v.reasons.push_back(r);
  }
  v.summary = "Not OK: three reasons.";
  VerdictBanner* banner = w.verdictBanner();
  banner->showVerdict(v, "FFOASMC, pseudo-sign");
  spin(50);
  REQUIRE(banner->detailText().contains(QString::fromUtf8("…")));  // cut on the two lines
  QToolButton* details = banner->detailsButton();
  REQUIRE(details);
  CHECK(inWindow(details).right() < kSmallW);
  REQUIRE(details->isEnabled());
  QTest::mouseClick(details, Qt::LeftButton);
  spin(50);
  QFrame* popup = banner->detailsPopup();
  REQUIRE(popup);
  CHECK(popup->isVisible());
  auto* text = popup->findChild<QLabel*>("verdictDetailsText");
  REQUIRE(text);
  for (const VerdictReason& r : v.reasons) {
    INFO(r.text);
    CHECK(text->text().simplified().contains(QString::fromStdString(r.text).simplified()));
  }
  // Wrapped, all of it inside the popup: nothing cut there.
  CHECK(text->wordWrap());
  CHECK(text->heightForWidth(text->width()) <= text->height());
  CHECK(popup->geometry().contains(text->geometry().translated(popup->pos()).topLeft()));
  QTest::keyClick(popup, Qt::Key_Escape);
  spin(20);
  CHECK_FALSE(popup->isVisible());
  // No verdict, nothing to detail.
  banner->clear(false);
  CHECK_FALSE(details->isEnabled());
}

TEST_CASE("at 1024x700 run-event labels never overlap each other or the approach's word",
          "[layout]") {
  ChartsPanel panel;
  panel.resize(560, 600);  // the charts' share of a 1024x700 window
  panel.show();
  REQUIRE(QTest::qWaitForWindowExposed(&panel));
  Scenario sc = test::defaultScenario();
  sc.run.start = StartMode::Approach;
  sc.run.duration_s = 20.0;
  RunHistory history;
  Simulation sim(sc);
  while (sim.advance()) history.append(sim.sample());
  panel.setMainHistory(&history, "FFOASMC");
  panel.setApproach(3.0);
  // A change inside the approach's word, two changes and the STOP within 0.1 s (as a user who
  // changes k twice and presses STOP), and one alone later.
  std::vector<ControllerChange> changes{
      {0.3, "k", 2.0, {}}, {8.0, "k", 2.5, {}}, {8.03, "rho", 4.0, {}}, {15.0, "k", 1.5, {}}};
  panel.setRunEvents(changes, 8.06);
  panel.setView(ChartsPanel::View::Whole);
  panel.markDirty();
  panel.redraw(false);
  spin(50);
  for (int c = 0; c < panel.chartCount(); ++c) {
    if (!panel.chartShown(panel.specAt(c).id)) continue;  // the clinical view's effort chart
    LiveChart* chart = panel.chartAt(c);
    const ChartEventMarkers& markers = panel.eventMarkers(panel.specAt(c).id);
    const QList<QRectF> labels = markers.labelRects();
    REQUIRE(labels.size() == markers.events().size());
    const QRectF word = chart->bandLabelRect();
    INFO("chart " << panel.specAt(c).title.toStdString());
    // "approach" (in the language shown) is drawn whole, though the band (3 of 20 s) is narrower
    // than the word here.
    REQUIRE_FALSE(word.isEmpty());
    CHECK(word.width() >=
          QFontMetricsF(chart->bandLabelFont()).horizontalAdvance(ChartsPanel::tr("approach")));
    int shown = 0;
    for (int i = 0; i < labels.size(); ++i) {
      if (labels[i].isEmpty()) continue;
      ++shown;
      INFO("label " << markers.events()[i].label.toStdString());
      CHECK_FALSE(labels[i].intersects(word));
      for (int j = i + 1; j < labels.size(); ++j) CHECK_FALSE(labels[i].intersects(labels[j]));
    }
    CHECK(shown >= 3);  // the lone ones and at least one of the bunch keep their label
    // A dropped label is still in its line's tooltip.
    for (QGraphicsItem* item : markers.items()) CHECK_FALSE(item->toolTip().isEmpty());
  }
}

TEST_CASE("at 1024x700 Apply's tuned values do not reflow the tuning box", "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  w.showTab("controller");
  auto* controller = w.findChild<ControllerPanel*>();
  REQUIRE(controller);
  controller->showTunePage(true);  // what "Tune for this patient…" opens
  spin(50);
  auto* editor = w.findChild<TuneBoxEditor*>();
  REQUIRE(editor);
  REQUIRE(editor->isVisible());
  ControllerParams params = w.scenario().controller;
  auto geometry = [&] {
    std::vector<QRect> out;
    for (const QString& key : editor->keys()) out.push_back(inWindow(editor->currentLabel(key)));
    for (QLabel* l : editor->findChildren<QLabel*>()) out.push_back(l->geometry());
    return out;
  };
  const std::vector<QRect> before = geometry();
  // A tuned set as the tuner returns it: values with all their digits.
  params.rho = 79.30161234567;
  params.Mbar = 0.0130948123456;
  params.k = 3.0234987654;
  params.eta = 0.50117281;
  editor->showCurrent(params);
  spin(50);
  CHECK(geometry() == before);
  for (const QString& key : editor->keys()) {
    QLabel* now = editor->currentLabel(key);
    INFO(key.toStdString() << ": " << now->text().toStdString());
    const QString value = now->text().section(' ', 0, 0);
    // ≤ 4 significant digits, in the language's format ("0,01309" in German).
    bool read = false;
    const double v = QLocale().toDouble(value, &read);
    CHECK(read);
    CHECK(QLocale().toString(v, 'g', 4) == value);
    CHECK(now->fontMetrics().horizontalAdvance(now->text()) <= now->contentsRect().width());
  }
}
