// The clinic report of a 20 s run (ui/report/report.h): wall time of writeReport() as the
// headless `kjosim --session S --report OUT.pdf` calls it (the run, both layout passes, the
// atomic write), and of its parts. Issue 15 asks <= 3 s on the 2-core machine. Offscreen unless
// QT_QPA_PLATFORM says otherwise. The first report also pays for the fonts; the figure is the
// first one and the median of the next.
//   build/default/bench/report_bench [--repeats N] [--compare]
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_util.h"
#include "engine/io/io.h"
#include "ui/report/report.h"

using namespace kjosim;

int main(int argc, char** argv) {
  int repeats = 5;
  bool compare = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) repeats = std::atoi(argv[++i]);
    if (std::strcmp(argv[i], "--compare") == 0) compare = true;
  }
  if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);

  Problems problems;
  ui::ReportInputs in;
  in.scenario.profile = *resolveProfile("reference-adult", defaultProfileDirs(), problems);
  in.scenario.run.duration_s = 20.0;
  in.session_json = QByteArray::fromStdString(sessionToJson(in.scenario));
  in.session_file_name = "bench.json";
  if (compare) {
    ui::ComparisonInput c;
    c.scenario = in.scenario;
    c.scenario.controller.type = ControllerType::Itsmc;
    in.comparisons.push_back(c);
  }
  const QString pdf = QDir::temp().filePath("kjosim-report-bench.pdf");
  QString error;

  const double first_s = bench::medianTime(1, [&] {
    if (!ui::writeReport(in, pdf, &error)) std::fprintf(stderr, "failed: %s\n", qPrintable(error));
  });
  const double rerun_s = bench::medianTime(repeats, [&] { ui::rerunForReport(in.scenario); });
  int pages = 0;
  ui::ReportInputs with_run = in;
  with_run.run = ui::rerunForReport(in.scenario);
  for (auto& c : with_run.comparisons) c.run = ui::rerunForReport(c.scenario);
  const double render_s =
      bench::medianTime(repeats, [&] { ui::renderReport(with_run, &error, &pages); });
  const double write_s = bench::medianTime(repeats, [&] { ui::writeReport(in, pdf, &error); });
  std::printf("report of a 20 s run%s: %d pages, %.0f kB\n", compare ? " + 1 comparison" : "",
              pages, QFileInfo(pdf).size() / 1024.0);
  std::printf("  writeReport, first call (fonts loaded): %7.3f s\n", first_s);
  std::printf("  writeReport, median of %d:              %7.3f s   (issue 15: <= 3 s)\n", repeats,
              write_s);
  std::printf("    of which the run (rerunForReport):    %7.3f s\n", rerun_s);
  std::printf("    of which both layout passes:          %7.3f s\n", render_s);
  std::printf("  peak RSS %.0f MiB\n", bench::peakRssMiB());
  QFile::remove(pdf);
  return 0;
}
