// The chart legends as a user reads them: a combining mark (the hat of ψ̂) drawn on its letter,
// not on the title line above it (issue 23 item 11, "Ȧdaptive estimȧtes" at 1024x700).
#include <QImage>
#include <QRegularExpression>
#include <catch2/catch.hpp>

#include "ui/run/chart_table.h"
#include "ui/run/charts_panel.h"
#include "ui/widgets/chart_legend.h"

using namespace kjosim::ui;

namespace {

bool rowHasInk(const QImage& img, int y) {
  for (int x = 0; x < img.width(); ++x) {
    if (qGray(img.pixel(x, y)) < 200) return true;
  }
  return false;
}

/// The last row of the first run of rows with ink (the title line), or -1.
int firstLineBottom(const QImage& img) {
  int y = 0;
  while (y < img.height() && !rowHasInk(img, y)) ++y;
  while (y < img.height() && rowHasInk(img, y)) ++y;
  return y < img.height() ? y - 1 : -1;
}

}  // namespace

TEST_CASE("the hats of the estimates' legend sit on their letters, not on the title above",
          "[chart_legend]") {
  ChartsPanel panel(defaultCharts());
  ChartLegend* legend = panel.legend(ChartId::Estimates);
  REQUIRE(legend->text().contains(QString::fromUtf8("ψ̂₁")));
  // The legend's width in a 1024x700 window: the title on one line, the entries below it.
  const int width_px = 270;
  legend->resize(width_px, legend->heightForWidth(width_px));
  // Left-aligned, a line's pixels do not depend on how wide the lines below it are.
  legend->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  const QImage with_marks = legend->grab().toImage();

  legend->setText(legend->text().remove(QRegularExpression("[\\x{0300}-\\x{036F}]")));
  const QImage without_marks = legend->grab().toImage();
  REQUIRE(with_marks.size() == without_marks.size());

  const int title_bottom = firstLineBottom(without_marks);
  REQUIRE(title_bottom > 0);
  REQUIRE(title_bottom < without_marks.height() / 2);  // the entries wrapped below the title
  int first_changed_row = -1;
  for (int y = 0; y < with_marks.height() && first_changed_row < 0; ++y) {
    for (int x = 0; x < with_marks.width(); ++x) {
      if (with_marks.pixel(x, y) != without_marks.pixel(x, y)) {
        first_changed_row = y;
        break;
      }
    }
  }
  INFO("title rows 0.." << title_bottom << ", first row the marks change: " << first_changed_row);
  // The hats are drawn (Qt 6.4's shaping put them out of sight above the label)...
  REQUIRE(first_changed_row >= 0);
  // ...and below the title line (it put them a line too high, over "What" and "estimates").
  CHECK(first_changed_row > title_bottom);
}
