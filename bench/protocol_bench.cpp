// A whole therapy session's run, as `kjosim-cli run --protocol` does it: the 45-minute protocol of
// bench/data/protocol-45min.json (or FILE) at its dt, metrics only and then with the CSV streamed
// to a temporary file. Prints the wall time, steps/s and the peak RSS (getrusage), which must
// stay bounded whatever the session's length (docs/protocols.md).
//   build/default/bench/protocol_bench [FILE.json]
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "bench_util.h"
#include "engine/io/protocol_io.h"
#include "engine/io/recorder.h"

using namespace kjosim;
namespace fs = std::filesystem;

namespace {

/// One run as the CLI's: the Simulation stepped to its end, each row to the CSV when given.
void runOnce(const Scenario& sc, const std::string& csv_path, const char* label) {
  const double rss_before = bench::peakRssMiB();
  const double t0 = bench::nowSeconds();
  Simulation sim(sc);
  std::optional<CsvRecorder> recorder;
  if (!csv_path.empty()) recorder.emplace(csv_path, sim.regressorSize());
  while (sim.advance()) {
    if (recorder) recorder->write(sim.sample());
  }
  if (recorder) recorder->commit();
  const RunMetrics m = sim.metrics();
  const double wall_s = bench::nowSeconds() - t0;
  std::printf("%-22s %10lld %9.3f %12.3g %9.1f %9.1f  %s\n", label, m.steps, wall_s,
              static_cast<double>(m.steps) / wall_s, rss_before, bench::peakRssMiB(),
              std::string(verdictWords(m.verdict.level)).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1]
                                    : (fs::path(defaultProfileDirs().bundled).parent_path() /
                                       "bench" / "data" / "protocol-45min.json")
                                          .string();
  Problems problems;
  const auto sc = loadProtocol(file, defaultProfileDirs(), problems);
  if (!sc) {
    for (const Problem& p : problems) std::fprintf(stderr, "%s\n", p.str().c_str());
    return 2;
  }
  std::printf("%s: %s, %zu blocks, %.1f min simulated at dt %.3g s\n", file.c_str(),
              sc->protocol->name.c_str(), sc->protocol->blocks.size(), sc->run.duration_s / 60.0,
              sc->run.dt_s);
  std::printf("%-22s %10s %9s %12s %9s %9s  %s\n", "run", "steps", "wall_s", "steps/s", "rss0_MiB",
              "peak_MiB", "verdict");
  runOnce(*sc, "", "metrics only");
  const std::string csv = (fs::temp_directory_path() / "kjosim-protocol-bench.csv").string();
  runOnce(*sc, csv, "CSV streamed");
  std::error_code ec;
  std::printf("CSV: %.1f MiB\n", static_cast<double>(fs::file_size(csv, ec)) / (1 << 20));
  fs::remove(csv, ec);
  return 0;
}
