// MainWindow's PNG export of the charts (File > Export PNG, a chart's context menu and the
// tests): kept apart from main_window.cpp, which wires the window (docs/architecture.md).
#include <QPixmap>

#include "ui/run/charts_panel.h"
#include "ui/run/run_controller.h"
#include "ui/run/verdict_banner.h"
#include "ui/window/main_window.h"

namespace kjosim::ui {

bool MainWindow::exportChartPng(ChartId id, const QString& path) {
  return saveWithVerdict(charts_->chartFrame(id)->grab(),
                         run_->hasRun() ? &run_->bridge() : nullptr, run_->mainLabel(),
                         path);  // with its legend and the verdict band
}

bool MainWindow::exportAllChartsPng(const QString& path) {
  return saveWithVerdict(charts_->chartGrid()->grab(), run_->hasRun() ? &run_->bridge() : nullptr,
                         run_->mainLabel(), path);
}

}  // namespace kjosim::ui
