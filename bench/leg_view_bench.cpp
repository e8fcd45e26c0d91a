// Paint time of the leg view (issue 25: ≤ 2 ms at 1920×1080): the median and the 99th
// percentile over 2000 poses of a 20 s run (every 10th row, with a push τext and a drag pointer
// added so every arrow is drawn), at the widget's full-screen size 1920×1080, at its chart cell
// in a 1920×1080 window (~700×330) and at the cell of the 1024×700 window (260×150); once
// straight into a QImage (ARGB32_Premultiplied, paintLeg()), once through the widget's own
// paintEvent (QWidget::render). Figures, not pass/fail. Offscreen unless QT_QPA_PLATFORM says
// otherwise.
//   build/default/bench/leg_view_bench [--quick] [--png DIR]   (DIR: the views as PNG files)
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "bench_util.h"
#include "engine/io/io.h"
#include "engine/run/simulator.h"
#include "ui/leg/leg_painter.h"
#include "ui/leg/leg_view.h"

using namespace kjosim;

namespace {

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

/// Poses of a run with a made-up push on them (the run has none) and the drag pointer's place.
std::vector<ui::LegPose> runPoses(const Scenario& sc, int count) {
  Simulation sim(sc);
  std::vector<ui::LegPose> poses;
  long long n = 0;
  while (sim.advance() && static_cast<int>(poses.size()) < count) {
    if (n++ % 10 != 0) continue;
    ui::LegPose pose = ui::legPose(sim.sample());
    pose.external_torque_Nm = 6.0 * std::sin(pose.t_s);
    pose.human_torque_Nm =
        pose.human_torque_Nm != 0.0 ? pose.human_torque_Nm : 3.0 * std::cos(pose.t_s);
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  const char* png_dir = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    if (std::strcmp(argv[i], "--png") == 0 && i + 1 < argc) png_dir = argv[++i];
  }
  if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);

  Problems problems;
  Scenario sc;
  sc.profile = *resolveProfile("reference-adult", defaultProfileDirs(), problems);
  sc.run.start = StartMode::Approach;
  const int count = quick ? 200 : 2000;
  const std::vector<ui::LegPose> poses = runPoses(sc, count);
  const ui::LegScene scene = ui::legScene(sc);

  std::printf("| size (px) | path | paints | median (ms) | p99 (ms) |\n|---|---|---|---|---|\n");
  for (const QSize size : {QSize(1920, 1080), QSize(700, 330), QSize(260, 150)}) {
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    ui::LegView view;
    view.setScene(scene);
    view.resize(size);
    ui::LegPaintOptions options;
    QFont font = view.font();
    font.setPointSizeF(std::max(9.0, font.pointSizeF()));
    options.setFont(font);
    const ui::LegLayout layout(scene, QRectF(QPointF(0, 0), QSizeF(size)), options.font);
    for (int path = 0; path < 2; ++path) {
      std::vector<double> ms;
      ms.reserve(poses.size());
      for (std::size_t i = 0; i < poses.size(); ++i) {
        const ui::LegPose& pose = poses[i];
        QElapsedTimer timer;
        timer.start();
        if (path == 0) {
          const SagittalPoint a = anklePoint(scene.leg, pose.theta_rad);
          options.drag_pointer_m = SagittalPoint{a.x_m + 0.1, a.y_m - 0.05};
          QPainter p(&image);
          ui::paintLeg(p, layout, scene, pose, options);
        } else {
          view.setPose(pose);
          view.render(&image);
        }
        ms.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
      }
      std::printf("| %d×%d | %s | %zu | %.3f | %.3f |\n", size.width(), size.height(),
                  path == 0 ? "paintLeg into QImage" : "LegView::paintEvent (render)", ms.size(),
                  bench::median(ms), percentile(ms, 0.99));
    }
  }

  if (png_dir) {
    // The views as a therapist sees them: a pose of the run, a push with a drag, a stop contact
    // and the drive off, each at the 1024×700 cell and at 900×500.
    struct Shot {
      const char* name;
      ui::LegPose pose;
      std::optional<SagittalPoint> drag;
    };
    ui::LegPose run = poses[poses.size() / 3];
    run.external_torque_Nm = 0.0;
    ui::LegPose push = poses[poses.size() / 2];
    push.external_torque_Nm = 7.5;
    const SagittalPoint a = anklePoint(scene.leg, push.theta_rad);
    ui::LegPose stop = run;
    stop.theta_rad = scene.theta_max_rad + 0.02;
    stop.theta_d_rad = scene.theta_max_rad - 0.1;
    stop.stop_contact = true;
    stop.current_A = 8.0;
    ui::LegPose off = run;
    off.drive_off = true;
    off.current_A = 0.0;
    const Shot shots[] = {{"run", run, std::nullopt},
                          {"push", push, SagittalPoint{a.x_m - 0.12, a.y_m - 0.1}},
                          {"stop", stop, std::nullopt},
                          {"drive-off", off, std::nullopt}};
    for (const QSize size : {QSize(260, 150), QSize(900, 500)}) {
      for (const Shot& s : shots) {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        ui::LegPaintOptions options;
        QFont font = QApplication::font();
        font.setPointSizeF(std::max(9.0, font.pointSizeF()));
        options.setFont(font);
        options.drag_pointer_m = s.drag;
        QPainter p(&image);
        ui::paintLeg(p, ui::LegLayout(scene, QRectF(QPointF(0, 0), QSizeF(size)), options.font),
                     scene, s.pose, options);
        p.end();
        const QString file = QString("%1/h25v-%2-%3x%4.png")
                                 .arg(png_dir, s.name)
                                 .arg(size.width())
                                 .arg(size.height());
        image.save(file);
        std::printf("wrote %s\n", qPrintable(file));
      }
    }
  }
  return 0;
}
