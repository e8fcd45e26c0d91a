// A chart's title and legend as a word-wrapping label above the chart (issue 8 item 2: Qt Charts'
// own legend is one row and elided "FFOASMC, pseudo-sign" to "FF…" at 1024 px). It lists the
// chart's visible legend markers (the same entries QLegend would show: name, colour, dash),
// wraps between entries, never inside one, and is as tall as its lines need.
//
// UI thread only. Call refresh() after a series was renamed, shown or hidden.
#pragma once

#include <QColor>
#include <QLabel>
#include <QList>
#include <QStringList>

class QChart;

namespace kjosim::ui {

class ChartLegend : public QLabel {
  Q_OBJECT

 public:
  /// Hides the chart's own legend and title and shows them here (the title first, bold).
  explicit ChartLegend(QChart* chart, QWidget* parent = nullptr);
  void refresh();
  /// The chart title shown first (tests), whole; elided(): its name is cut to the width.
  QString title() const { return title_; }
  bool elided() const { return elided_; }
  /// The entries shown, in order (tests).
  QStringList entries() const { return entries_; }
  /// The line colour of each entry.
  QList<QColor> entryColors() const { return colors_; }
  /// Widest single entry in pixels (swatch + name): what must fit the label's width.
  int widestEntry_px() const;
  /// As tall as the wrapped lines at the current width: a layout reserves them, so the chart
  /// below is made shorter instead of pushed past its cell (at 1024x700 a legend on three lines
  /// pushed the time labels out of sight).
  QSize minimumSizeHint() const override;

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void render();  // the text from the title and the entries, the name cut to the width
  bool elided_ = false;
  int name_px_ = 0;             // the name's width in bold, px
  QString tip_prefix_;          // the whole name at the head of the tooltip while it is cut
  int wrapped_height_px_ = -1;  // heightForWidth(width()) the layout was last told of
  QChart* chart_;
  QString title_;
  QString shown_title_;  // the title in the label's text
  QStringList entries_;
  QStringList entry_html_;
  QList<QColor> colors_;
};

}  // namespace kjosim::ui
