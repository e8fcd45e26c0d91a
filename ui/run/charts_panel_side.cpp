// ChartsPanel: where the side widget (the live metrics) goes in the grid the chart table built,
// and the cursor the charts share with the leg view.
#include <QGridLayout>
#include <QScrollArea>
#include <QStackedLayout>
#include <QTabBar>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/run/charts_panel.h"

namespace kjosim::ui {

void ChartsPanel::setSideWidget(QWidget* widget) {
  // In a scroll area so its height never squeezes the charts on a small screen.
  auto* scroll = new QScrollArea(grid_widget_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(widget);
  scroll->setMinimumSize(260, 120);
  // The first free cell of the grid, if the table leaves one.
  for (int r = 0; r < grid_rows_; ++r) {
    for (int c = 0; c < grid_columns_; ++c) {
      if (!grid_->itemAtPosition(r, c)) {
        grid_->addWidget(scroll, r, c);
        return;
      }
    }
  }
  // Else it shares the last chart's cell, under tabs (the metrics first, what the window showed
  // there before the chart was added): a seventh cell does not fit 1024x700 with every axis
  // labelled. Both pages stay laid out and shown, the current one raised over the other
  // (StackAll), so the hidden one keeps its geometry, plot area and markers up to date and a
  // tab switch is instant; Qt does not paint the covered, opaque page.
  Built& last = charts_.back();
  grid_->removeWidget(last.frame);
  shared_cell_ = new QWidget(grid_widget_);
  auto* v = new QVBoxLayout(shared_cell_);
  v->setContentsMargins(0, 0, 0, 0);
  v->setSpacing(0);
  shared_tabs_ = new QTabBar(shared_cell_);
  shared_tabs_->setObjectName("sharedChartTabs");
  shared_tabs_->setDocumentMode(true);
  shared_tabs_->setExpanding(false);
  shared_tabs_->addTab("Live metrics");
  shared_tabs_->addTab(last.spec.title);
  auto* pages = new QWidget(shared_cell_);
  shared_pages_ = new QStackedLayout(pages);
  shared_pages_->setStackingMode(QStackedLayout::StackAll);
  shared_pages_->addWidget(scroll);
  shared_pages_->addWidget(last.frame);
  shared_pages_->setCurrentIndex(0);
  v->addWidget(shared_tabs_);
  v->addWidget(pages, 1);
  // The tab row is the chart's title row here: the chart gives up that height, so the cell is
  // no taller than its neighbours.
  last.chart->setMinimumHeight(
      std::max(80, last.chart->minimumHeight() - shared_tabs_->sizeHint().height()));
  grid_->addWidget(shared_cell_, last.spec.row, last.spec.column);
  connect(shared_tabs_, &QTabBar::currentChanged, this, [this](int index) {
    shared_pages_->setCurrentIndex(index);
    dirty_ = true;
  });
}

void ChartsPanel::showChart(ChartId id) {
  if (!shared_pages_) return;
  const int tab = shared_pages_->indexOf(charts_[indexOf(id)].frame);
  if (tab >= 0) shared_tabs_->setCurrentIndex(tab);
}

void ChartsPanel::setCursorTime(std::optional<double> t_s) {
  cursor_t_s_ = t_s;
  if (t_s) {
    showReadout(*t_s);
  } else {
    for (const Built& c : charts_) c.chart->setCursorTime(std::nullopt);
  }
}

void ChartsPanel::hoverAt(std::optional<double> t_s) {
  setCursorTime(t_s);
  emit cursorMoved(t_s);
}

}  // namespace kjosim::ui
