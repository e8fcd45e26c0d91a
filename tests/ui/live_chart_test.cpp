// LiveChart axes: y tick labels are the round numbers a reader expects, zero printed as "0".
#include <catch2/catch.hpp>

#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QStringList>
#include <QTest>
#include <cmath>

#include "ui/widgets/live_chart.h"
#include "ui_test_support.h"

using kjosim::ui::LiveChart;

TEST_CASE("y tick labels are exact round numbers, zero included", "[live_chart]") {
  LiveChart chart("Adaptive estimates", "psi");
  // Qt's own value axis summed 0.2 from -0.6 and printed the zero tick as "-5.55e-17".
  chart.setYRange(-0.6, 0.2);
  CHECK(chart.yTickLabels() == QStringList{"-0.6", "-0.4", "-0.2", "0", "0.2"});
  chart.setYRange(-0.3, 0.7);
  CHECK(chart.yTickLabels() == QStringList{"-0.2", "0", "0.2", "0.4", "0.6"});
  chart.setYRange(-1500.0, 2500.0);
  CHECK(chart.yTickLabels() == QStringList{"-1000", "0", "1000", "2000"});
  chart.setYRange(10000.0, 10010.0);  // neighbouring ticks still differ
  CHECK(chart.yTickLabels() == QStringList{"10000", "10002", "10004", "10006", "10008", "10010"});

  // Many fitted ranges: every label is a multiple of the tick interval, never exponent notation.
  for (double lo = -0.93; lo < 0.0; lo += 0.0731) {
    for (double hi = 0.011; hi < 1.3; hi += 0.097) {
      chart.fitY(lo, hi, false, 1e-3);
      const QStringList labels = chart.yTickLabels();
      CAPTURE(lo, hi, labels.join(' ').toStdString());
      REQUIRE(labels.size() >= 3);
      for (const QString& l : labels) CHECK_FALSE(l.contains('e'));
      CHECK_FALSE(labels.contains("-0"));
    }
  }

  // Fixed ticks (the knee angle chart: every 30 deg from 0).
  chart.setFixedYTicks(0.0, 30.0);
  chart.setYRange(-5.0, 125.0);
  CHECK(chart.yTickLabels() == QStringList{"0", "30", "60", "90", "120"});
}

TEST_CASE("in German the axes' labels have the decimal comma", "[live_chart]") {
  const kjosim::ui::test::LanguageScope german("de");
  LiveChart chart("Adaptive estimates", "psi");
  chart.setYRange(-0.6, 0.2);
  CHECK(chart.yTickLabels() == QStringList{"-0,6", "-0,4", "-0,2", "0", "0,2"});
  // The time axis: Qt's value axis, in the chart's locale ("0,5" for 0.5 s), as drawn.
  chart.setXRange(0.0, 2.0);
  chart.resize(600, 300);
  chart.show();
  REQUIRE(QTest::qWaitForWindowExposed(&chart));
  kjosim::ui::test::spin(50);
  QStringList drawn;
  for (QGraphicsItem* item : chart.scene()->items()) {
    auto* text = dynamic_cast<QGraphicsTextItem*>(item);
    if (text && text->isVisible()) drawn << text->toPlainText();
  }
  INFO(drawn.join(" | ").toStdString());
  CHECK(drawn.contains("0,5"));
  CHECK_FALSE(drawn.contains("0.5"));
}
