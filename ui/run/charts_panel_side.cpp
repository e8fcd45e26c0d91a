// ChartsPanel: where the side widget (the live metrics) goes in the grid the chart table built,
// and the cursor the charts share with the leg view.
#include <QGridLayout>
#include <QScrollArea>
#include <QStackedLayout>
#include <QTabBar>
#include <QVBoxLayout>
#include <algorithm>
#include <set>

#include "ui/run/charts_panel.h"

namespace kjosim::ui {

namespace {
/// Rows and columns of the grid that `view` lays its charts in (from the table's cells).
template <class Charts>
std::pair<int, int> gridSize(const Charts& charts, ChartView view) {
  int rows = 0, columns = 0;
  for (const auto& b : charts) {
    const auto [r, c] = b.spec.cell(view);
    rows = std::max(rows, r + 1);
    columns = std::max(columns, c + 1);
  }
  return {rows, columns};
}
}  // namespace

void ChartsPanel::setSideWidget(QWidget* widget) {
  // In a scroll area so its height never squeezes the charts on a small screen.
  auto* scroll = new QScrollArea(grid_widget_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(widget);
  scroll->setMinimumSize(260, 120);
  side_ = scroll;
  // The engineering view's table may leave no cell free: then the side widget shares the last
  // chart's cell, under tabs (the metrics first, what the window showed there before the chart
  // was added): a seventh cell does not fit 1024x700 with every axis labelled. Both pages stay
  // laid out and shown, the current one raised over the other (StackAll), so the hidden one
  // keeps its geometry, plot area and markers up to date and a tab switch is instant; Qt does
  // not paint the covered, opaque page.
  std::set<std::pair<int, int>> used;
  for (int i = 0; i < chartCount(); ++i) {
    const std::pair<int, int> cell =
        charts_[static_cast<std::size_t>(i)].spec.cell(ChartView::Engineering);
    if (cell.first >= 0) {
      used.insert(cell);
      shared_chart_ = i;  // the last chart the engineering view shows
    }
  }
  const auto [rows, columns] = gridSize(charts_, ChartView::Engineering);
  if (static_cast<int>(used.size()) < rows * columns) shared_chart_ = -1;
  if (shared_chart_ >= 0) {
    Built& last = charts_[static_cast<std::size_t>(shared_chart_)];
    shared_cell_ = new QWidget(grid_widget_);
    auto* v = new QVBoxLayout(shared_cell_);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(0);
    shared_tabs_ = new QTabBar(shared_cell_);
    shared_tabs_->setObjectName("sharedChartTabs");
    shared_tabs_->setDocumentMode(true);
    shared_tabs_->setExpanding(false);
    shared_tabs_->addTab(tr("Live metrics"));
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
    connect(shared_tabs_, &QTabBar::currentChanged, this, [this](int index) {
      shared_pages_->setCurrentIndex(index);
      dirty_ = true;
    });
  }
  layoutGrid();
}

void ChartsPanel::layoutGrid() {
  const ChartView view = chart_view_;
  for (Built& b : charts_) grid_->removeWidget(b.frame);
  if (shared_cell_) grid_->removeWidget(shared_cell_);
  if (side_ && !shared_cell_) grid_->removeWidget(side_);
  const auto [rows, columns] = gridSize(charts_, view);
  std::set<std::pair<int, int>> used;
  for (int i = 0; i < chartCount(); ++i) {
    Built& b = charts_[static_cast<std::size_t>(i)];
    const auto [r, c] = b.spec.cell(view);
    const bool under_tabs = i == shared_chart_;
    if (r < 0) {
      if (!under_tabs) b.frame->hide();
      continue;
    }
    used.insert({r, c});
    // One time axis for all: its title under the bottom row, the others say "5 s" (their title
    // rows were cut off on a 700 px screen).
    b.chart->setCompactTimeAxis(r < rows - 1);
    if (under_tabs) {
      grid_->addWidget(shared_cell_, r, c);
    } else {
      grid_->addWidget(b.frame, r, c);
      b.frame->show();
    }
  }
  // A view that leaves a cell free (the clinical one) shows the side widget there, the shared
  // cell's tabs hidden with the metrics raised: the chart under them is not of this view.
  if (shared_cell_) {
    const bool tabs_shown =
        shared_chart_ >= 0 &&
        charts_[static_cast<std::size_t>(shared_chart_)].spec.cell(view).first >= 0;
    shared_tabs_->setVisible(tabs_shown);
    if (!tabs_shown) shared_tabs_->setCurrentIndex(0);
    charts_[static_cast<std::size_t>(shared_chart_)].frame->setVisible(tabs_shown);
  }
  QWidget* side = shared_cell_ ? shared_cell_ : side_;
  if (side && (!shared_cell_ || shared_tabs_->isHidden())) {
    bool placed = false;
    for (int r = 0; r < rows && !placed; ++r) {
      for (int c = 0; c < columns && !placed; ++c) {
        if (!used.count({r, c})) {
          grid_->addWidget(side, r, c);
          placed = true;
        }
      }
    }
    if (!placed) grid_->addWidget(side, rows, 0, 1, std::max(1, columns));
  }
  // The grid keeps the rows and columns an earlier view used (QGridLayout never shrinks): those
  // beyond this view's get no stretch, so they take no room.
  for (int r = 0; r < grid_->rowCount(); ++r) grid_->setRowStretch(r, r < rows ? 1 : 0);
  for (int c = 0; c < grid_->columnCount(); ++c) grid_->setColumnStretch(c, c < columns ? 1 : 0);
  dirty_ = true;
}

void ChartsPanel::setChartView(ChartView view) {
  if (view == chart_view_) return;
  chart_view_ = view;
  layoutGrid();
  redraw(false);
}

bool ChartsPanel::chartShown(ChartId id) const {
  return shown(charts_[indexOf(id)]);
}

void ChartsPanel::showChart(ChartId id) {
  if (!shared_pages_ || shared_tabs_->isHidden()) return;  // the view hides the chart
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
