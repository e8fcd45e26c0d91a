// Whole-run chart redraw with an hour of 1 kHz data loaded (3.6e6 rows per series), paused:
// median frame time of the five charts (decimation + hand-over + paint), and of a zoom into the
// first minute. Offscreen unless QT_QPA_PLATFORM says otherwise.
//   build/default/bench/chart_redraw_bench [--quick]
#include <QApplication>
#include <QElapsedTimer>
#include <QPixmap>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "bench_util.h"
#include "engine/io/io.h"
#include "engine/run/simulator.h"
#include "ui/run/charts_panel.h"
#include "ui/run/run_history.h"

using namespace kjosim;

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);

  Problems problems;
  Scenario sc;
  sc.profile = *resolveProfile("reference-adult", defaultProfileDirs(), problems);
  sc.run.duration_s = quick ? 360.0 : 3600.0;
  ui::RunHistory history;
  Simulation sim(sc);
  const double t0 = bench::nowSeconds();
  while (sim.advance()) history.append(sim.sample());
  std::printf(
      "loaded %lld rows (%.0f s at 1 kHz) in %.1f s; the chart store keeps %zu full-rate "
      "rows and %zu min/max buckets of %.2f s; peak RSS %.0f MiB\n",
      history.rowCount(), sc.run.duration_s, bench::nowSeconds() - t0, history.recentSize(),
      history.bucketCount(), history.bucketWidth_s(), bench::peakRssMiB());

  ui::ChartsPanel panel;
  panel.resize(1500, 900);  // the chart area of a 1920x1080 window
  panel.setMainHistory(&history, "FFOASMC, pseudo-sign");
  panel.setCurrentLimit_A(sc.profile.drive.i_max_A);
  panel.show();
  app.processEvents();

  auto frames = [&](ui::ChartsPanel::View view, int count) {
    std::vector<double> ms;
    for (int i = 0; i < count; ++i) {
      QElapsedTimer timer;
      timer.start();
      panel.setView(view);
      panel.markDirty();
      panel.redraw(false);
      const QPixmap pixels = panel.grab();  // paints every chart now
      ms.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
      app.processEvents();
    }
    return ms;
  };
  const int count = quick ? 10 : 60;
  frames(ui::ChartsPanel::View::Whole, 3);  // warm-up
  const auto whole = frames(ui::ChartsPanel::View::Whole, count);
  std::printf("\n| view | frames | median frame (ms) | max (ms) | points per main series |\n");
  std::printf("|---|---|---|---|---|\n");
  std::printf("| whole run, %.0f s | %d | %.1f | %.1f | %d |\n", sc.run.duration_s, count,
              bench::median(whole), *std::max_element(whole.begin(), whole.end()),
              panel.mainPointCount(ui::ChartId::Angle));
  // A zoom into old data (overview buckets) and into the recent full-rate store.
  for (auto [a, b] : {std::pair{0.0, 60.0}, std::pair{sc.run.duration_s - 60, sc.run.duration_s}}) {
    std::vector<double> ms;
    for (int i = 0; i < count; ++i) {
      QElapsedTimer timer;
      timer.start();
      emit panel.chart(ui::ChartId::Angle)->zoomRequested(a, b);  // as a mouse zoom does
      panel.markDirty();
      panel.redraw(false);
      const QPixmap pixels = panel.grab();
      ms.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
      app.processEvents();
    }
    std::printf("| zoom %.0f-%.0f s | %d | %.1f | %.1f | %d |\n", a, b, count, bench::median(ms),
                *std::max_element(ms.begin(), ms.end()), panel.mainPointCount(ui::ChartId::Angle));
  }
  return 0;
}
