// CSV writing throughput: rows/s through CsvRecorder (formatting + buffered writes) to a file.
//   build/default/bench/csv_bench [--quick]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "bench_util.h"
#include "engine/io/recorder.h"

using namespace kjosim;

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const long long rows = quick ? 200000 : 2000000;
  const std::string path =
      (std::filesystem::temp_directory_path() / "kjosim-csv-bench.csv").string();
  std::vector<double> rates, format_rates;
  for (int r = 0; r < (quick ? 1 : 5); ++r) {
    Sample s{};
    // Realistic values: full-precision doubles, as a run writes them.
    const double t0 = bench::nowSeconds();
    {
      CsvRecorder rec(path, 4);
      for (long long i = 0; i < rows; ++i) {
        const double t = static_cast<double>(i) / 1000.0;
        s = {t,
             0.78 + 0.5 * std::sin(t),
             0.77 + 0.5 * std::sin(t - 0.01),
             0.5 * std::cos(t),
             0.49 * std::cos(t),
             0.01 * std::sin(3 * t),
             0.02 * std::cos(2 * t),
             -1.0 + 0.3 * std::sin(t),
             -1.01 + 0.3 * std::sin(t),
             {0.1 + 1e-6 * t, -0.3 - 1e-6 * t, 0.05, -0.2, 0.0},
             0.0,
             false,
             false,
             false,
             0.77 + 0.5 * std::sin(t - 0.01),  // theta_meas_rad: ideal sensing, = theta_rad
             0.49 * std::cos(t),               // omega_meas_rad_s
             0.0};                             // external_torque_Nm: no push
        rec.write(s);
      }
      rec.commit();
    }
    rates.push_back(static_cast<double>(rows) / (bench::nowSeconds() - t0));
    std::string buffer;
    buffer.reserve(1 << 20);
    const double f0 = bench::nowSeconds();
    for (long long i = 0; i < rows; ++i) {
      s.t_s = static_cast<double>(i) / 1000.0;
      appendCsvRow(buffer, s, 4);
      if (buffer.size() > (1 << 20)) buffer.clear();
    }
    format_rates.push_back(static_cast<double>(rows) / (bench::nowSeconds() - f0));
  }
  std::printf("CSV writing, %lld rows of 16 columns (median of %zu runs)\n\n", rows, rates.size());
  std::printf(
      "| what | rows/s |\n|---|---|\n| CsvRecorder to a file (format + write) | %.3g |\n"
      "| formatting alone (appendCsvRow) | %.3g |\n",
      bench::median(rates), bench::median(format_rates));
  std::printf("\nfile size: %.1f MiB for %lld rows\n",
              static_cast<double>(std::filesystem::file_size(path)) / (1 << 20), rows);
  std::filesystem::remove(path);
  return 0;
}
