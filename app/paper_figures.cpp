#include "paper_figures.h"

#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <array>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <vector>

#include "cli_common.h"
#include "engine/io/io.h"
#include "engine/paper/paper.h"
#include "engine/run/signals.h"
#include "engine/run/simulator.h"
#include "engine/schema/schema.h"

namespace kjosim::cli {
namespace {

namespace fs = std::filesystem;
using kjosim::paper::FigureParams;

/// One figure: its data file, gnuplot script, caption and what differs from the paper.
struct Figure {
  std::string name;  // "fig3"
  std::string csv;   // file name
  std::string title, caption, differs;
  std::string script;  // gnuplot commands; the PNG is name + ".png"
};

/// A figure's data file, written by the project's file rules (engine/io/io.h FileWriter: a
/// temporary file renamed into place, never through a planted link). A failure is added to
/// `failed` when the file is committed, at the end of its scope.
class CsvFile {
 public:
  CsvFile(const fs::path& path, const std::string& header, std::vector<std::string>& failed)
      : out_(path.string()), failed_(failed), buffer_(header + "\n") {}
  ~CsvFile() {
    if (std::uncaught_exceptions() > exceptions_) return;  // a failed run: no half file
    if (!out_.write(buffer_) || !out_.commit()) failed_.push_back(out_.error());
  }
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  void row(const std::vector<double>& values) {
    bool first = true;
    for (double v : values) {
      if (!first) buffer_ += ',';
      buffer_ += formatNumber(v);
      first = false;
    }
    buffer_ += '\n';
    if (buffer_.size() >= kBlockBytes) {
      out_.write(buffer_);
      buffer_.clear();
    }
  }

 private:
  static constexpr std::size_t kBlockBytes = 256 * 1024;
  FileWriter out_;
  std::vector<std::string>& failed_;
  std::string buffer_;
  int exceptions_ = std::uncaught_exceptions();
};

// The figures' columns that are signals of the run, named and read by the signal table.
constexpr std::array kFig5Signals = {Signal::Time, Signal::AngleRef, Signal::Angle,
                                     Signal::VelocityRef, Signal::Velocity};
constexpr std::array kFig7Signals = {Signal::Time, Signal::Surface, Signal::Error};  // fig6 too
constexpr std::array kFig8Signals = {Signal::Time, Signal::Psi1, Signal::Psi2, Signal::Psi3,
                                     Signal::Psi4};
constexpr std::array kFig9Signals = {Signal::Time, Signal::Current, Signal::CurrentCommand};

/// "t_s,s,error_rad": the signals' CSV columns.
template <std::size_t N>
std::string signalColumns(const std::array<Signal, N>& signals) {
  std::string out;
  for (Signal s : signals) out += (out.empty() ? "" : ",") + std::string(signalSpec(s).column);
  return out;
}

/// The signals' values in a row, in their SI units.
template <std::size_t N>
std::vector<double> signalValues(const Sample& x, const std::array<Signal, N>& signals) {
  std::vector<double> out;
  for (Signal s : signals) out.push_back(signalSpec(s).read(x));
  return out;
}

/// Runs a scenario and hands every row to `each`; throws on a fault.
RunMetrics runRows(const Scenario& sc, const std::function<void(const Sample&)>& each) {
  Simulation sim(sc);
  while (sim.advance()) each(sim.sample());
  if (sim.fault()) throw std::runtime_error(sim.fault()->message());
  return sim.metrics();
}

/// 3 significant digits, for captions.
std::string fig(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string plotHeader(const std::string& name, const std::string& title, int w, int h,
                       const std::string& layout) {
  return "set terminal pngcairo size " + std::to_string(w) + "," + std::to_string(h) +
         " font \"DejaVu Sans,11\" noenhanced\nset output \"" + name +
         ".png\"\nset datafile separator \",\"\nset grid\nset key top right\nd = 180/pi\n" +
         "set multiplot layout " + layout + " title \"" + title + "\"\n";
}

/// Runs gnuplot on `script` inside `dir`. Returns the exit status; 127 = gnuplot not found.
int runGnuplot(const fs::path& dir, const std::string& script) {
  const char* env = std::getenv("KJOSIM_GNUPLOT");
  const std::string program = env && *env ? env : "gnuplot";
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    execlp(program.c_str(), program.c_str(), script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::vector<Figure> writeFigureData(const fs::path& dir, const Profile& profile,
                                    std::vector<std::string>& failed) {
  const FigureParams fp;
  std::vector<Figure> figs;
  const std::string num_k = formatNumber(fp.fig3_k), num_a = formatNumber(fp.fig3_alpha),
                    num_b = formatNumber(fp.fig3_beta);

  // Fig. 3: error dynamics on the sliding surface.
  {
    const auto f3 = paper::slidingModeErrorDynamics(
        fp.fig3_k, fp.fig3_alpha, fp.fig3_beta, fp.fig3_e0_rad, fp.fig3_step_s, fp.fig3_duration_s);
    CsvFile csv(dir / "fig3_sliding_mode_error.csv", "t_s,e_integer_rad,e_fractional_rad", failed);
    for (std::size_t i = 0; i < f3.t_s.size(); ++i)
      csv.row({f3.t_s[i], f3.integer_rad[i], f3.fractional_rad[i]});
    const double from = fp.fig3_layer_from_s;
    const double li = paper::chatteringLayer(f3.t_s, f3.integer_rad, from);
    const double lf = paper::chatteringLayer(f3.t_s, f3.fractional_rad, from);
    Figure f{
        "fig3",
        "fig3_sliding_mode_error.csv",
        "Fig. 3: error on the sliding surface, integer vs fractional order (k = " + num_k +
            ", alpha = " + num_a + ", beta = " + num_b + ")",
        "The tracking error once s = 0: integer order e' = -k sig(e)^alpha against "
        "fractional order e' = -k I^(1-beta)[sig(e)^alpha] (Remark 3), k = " +
            num_k + ", alpha = " + num_a + ", beta = " + num_b + ", from e(0) = pi/4 rad.",
        "The paper gives neither e(0) nor the step; we use e(0) = pi/4 (the paper "
        "scenario's initial error) and explicit Euler at h = 1 ms, as the controller runs. "
        "The paper says the fractional layer is narrower; here max |e| over the last second is " +
            formatNumber(li) + " rad (integer) and " + formatNumber(lf) +
            " rad (fractional), see docs/paper-claims.md.",
        ""};
    f.script = plotHeader("fig3", f.title, 1400, 600, "1,2") +
               "set xlabel \"time (s)\"\nset ylabel \"error e (rad)\"\n"
               "plot \"" +
               f.csv +
               "\" using 1:2 with lines lw 2 lc rgb \"#E69F00\" title "
               "\"integer order\", \"\" using 1:3 with lines lw 2 dt 2 lc rgb \"#0072B2\" "
               "title \"fractional order\"\n"
               "set title \"zoom: t >= 1.5 s (the chattering layer)\"\nset xrange [1.5:*]\n"
               "set format y \"%.1e\"\n"
               "plot \"" +
               f.csv +
               "\" using 1:2 with lines lw 2 lc rgb \"#E69F00\" title "
               "\"integer order\", \"\" using 1:3 with lines lw 2 dt 2 lc rgb \"#0072B2\" "
               "title \"fractional order\"\nunset multiplot\n";
    figs.push_back(f);
  }
  // Fig. 4: 2-D decay.
  {
    const auto f4 = paper::decay2D(fp.fig4_order, fp.fig4_k1, fp.fig4_k2, fp.fig4_start_a,
                                   fp.fig4_start_b, fp.fig4_step_s, fp.fig4_duration_s);
    CsvFile csv(dir / "fig4_decay_2d.csv",
                "t_s,a_e1_integer,a_e2_integer,a_e1_fractional,a_e2_fractional,b_e1_integer,"
                "b_e2_integer,b_e1_fractional,b_e2_fractional",
                failed);
    for (std::size_t i = 0; i < f4.t_s.size(); i += 10) {  // every 10 ms
      csv.row({f4.t_s[i], f4.integer[0][0][i], f4.integer[0][1][i], f4.fractional[0][0][i],
               f4.fractional[0][1][i], f4.integer[1][0][i], f4.integer[1][1][i],
               f4.fractional[1][0][i], f4.fractional[1][1][i]});
    }
    const std::string order = formatNumber(fp.fig4_order);
    Figure f{"fig4",
             "fig4_decay_2d.csv",
             "Fig. 4: decay of a 2-D error, fractional (D^" + order +
                 " e = -K e) vs integer "
                 "(e' = -K e), K = diag(1, 2)",
             "Two starts, A = (1, 1) and B = (-1, 0.5), of e in R^2 under the integer-order "
             "system e' = -K e and the Caputo fractional-order system D^" +
                 order +
                 " e = -K e, K = diag(1, 2) (Remark 4): left the phase plane (e1, e2), right "
                 "|e1| of start A against t on log-log axes, where t^(-" +
                 order + ") is a straight line.",
             "The paper prints neither the order, K, nor the starts; ours are stated above. "
             "The fractional solution is the implicit L1 scheme at h = 1 ms (saved every "
             "10 ms), the integer one the exact exponential. The figure shows the fractional "
             "error decaying slower (t^(-alpha)) than the exponential; it measures no "
             "chattering layer.",
             ""};
    f.script = plotHeader("fig4", f.title, 1400, 650, "1,2") +
               "set size ratio -1\nset xlabel \"e1\"\nset ylabel \"e2\"\n"
               "plot \"" +
               f.csv +
               "\" using 2:3 with lines lw 2 lc rgb \"#E69F00\" title "
               "\"integer, A\", \"\" using 4:5 with lines lw 2 dt 2 lc rgb \"#0072B2\" title "
               "\"fractional, A\", \"\" using 6:7 with lines lw 2 lc rgb \"#D55E00\" title "
               "\"integer, B\", \"\" using 8:9 with lines lw 2 dt 2 lc rgb \"#009E73\" title "
               "\"fractional, B\"\n"
               "set size noratio\nset logscale xy\nset yrange [1e-6:2]\n"
               "set format y \"%.0e\"\nset xlabel \"time (s)\"\nset ylabel \"|e1|, start A\"\n"
               "set key bottom left\nset xrange [0.01:" +
               formatNumber(fp.fig4_duration_s) +
               "]\n"
               "plot \"\" using 1:(abs($2)) with lines lw 2 lc rgb \"#E69F00\" title "
               "\"integer: exp(-t)\", \"\" using 1:(abs($4)) with lines lw 2 dt 2 lc rgb "
               "\"#0072B2\" title \"fractional\", 1/(gamma(1-" +
               order + ")*x**" + order + ") with lines dt 3 lc rgb \"#555555\" title \"t^(-" +
               order + ")/Gamma(1-" + order + ")\"\nunset multiplot\n";
    figs.push_back(f);
  }

  // Figs. 5-9: the paper scenario (and its variants) through the closed loop.
  Scenario base;
  base.profile = profile;
  const PlantParameters plant = derivePlant(profile);
  Scenario matched = base;
  matched.controller.Mbar = plant.normalised_inertia;
  Scenario sign = base;
  sign.controller.switching = SwitchingFunction::Sign;
  std::vector<Sample> rows_matched;
  RunMetrics pseudo_metrics, sign_metrics;
  double peak_cmd_A = 0.0, peak_cmd_t_s = 0.0;
  double late_max_e_rad = 0.0, late_max_s = 0.0, late_max_e_matched_rad = 0.0;  // t >= 10 s
  runRows(matched, [&](const Sample& x) { rows_matched.push_back(x); });
  {
    CsvFile f5(dir / "fig5_position.csv", signalColumns(kFig5Signals), failed);
    CsvFile f6(dir / "fig6_surface_error.csv",
               signalColumns(kFig7Signals) + ",s_matched_Mbar,error_matched_Mbar_rad", failed);
    CsvFile f8(dir / "fig8_estimates.csv", signalColumns(kFig8Signals), failed);
    CsvFile f9(dir / "fig9_current.csv", signalColumns(kFig9Signals), failed);
    std::size_t n = 0;
    pseudo_metrics = runRows(base, [&](const Sample& x) {
      const Sample& m = rows_matched.at(n++);
      f5.row(signalValues(x, kFig5Signals));
      std::vector<double> f6_row = signalValues(x, kFig7Signals);
      f6_row.insert(f6_row.end(), {m.surface_rad_s, m.error_rad});
      f6.row(f6_row);
      f8.row(signalValues(x, kFig8Signals));
      f9.row(signalValues(x, kFig9Signals));
      if (x.t_s >= 10.0) {  // after the start-up transient, as in docs/paper-claims.md
        late_max_e_rad = std::max(late_max_e_rad, std::abs(x.error_rad));
        late_max_s = std::max(late_max_s, std::abs(x.surface_rad_s));
        late_max_e_matched_rad = std::max(late_max_e_matched_rad, std::abs(m.error_rad));
      }
      if (std::abs(x.current_cmd_A) > peak_cmd_A) {
        peak_cmd_A = std::abs(x.current_cmd_A);
        peak_cmd_t_s = x.t_s;
      }
    });
    CsvFile f7(dir / "fig7_sign.csv", signalColumns(kFig7Signals), failed);
    sign_metrics = runRows(sign, [&](const Sample& x) { f7.row(signalValues(x, kFig7Signals)); });
  }
  const std::string M = fig(plant.normalised_inertia);
  const std::string paper_scenario =
      "reference-adult, theta_d = pi/6 sin(2 pi 0.16 t) + pi/4, theta(0) = 0, FFOASMC with the "
      "paper's gains (rho 3, k 1.5, alpha 0.8, Mbar 5, lambda 0.9, beta 0.99, eta 0.1, Gamma 3 I, "
      "our mu = 1), pseudo-sign, 20 s at h = 1 ms";
  const double kDeg = 180 / 3.141592653589793;
  const std::string late_e = fig(late_max_e_rad * kDeg) + " deg";
  const std::string plant_gap =
      " Our plant is the bundled reference-adult profile (the paper does not print its plant "
      "values), with M = J/km = " +
      M +
      " against the paper's Mbar = 5: the regressor lacks "
      "(M - Mbar) theta'', so after 10 s the error still reaches " +
      late_e + " and s " + fig(late_max_s) + " rad/s, where the paper shows both going to zero.";
  {
    Figure f{"fig5",
             "fig5_position.csv",
             "Fig. 5: knee angle and velocity tracking (FFOASMC)",
             "Position (top) and velocity (bottom) of the knee, desired and actual, on the paper "
             "scenario: " +
                 paper_scenario + ".",
             "The shank catches the reference within about 2 s and then follows it up to " +
                 late_e + " behind or ahead; the paper shows convergence to the reference." +
                 plant_gap,
             ""};
    f.script = plotHeader("fig5", f.title, 1200, 900, "2,1") +
               "set xlabel \"time (s)\"\nset ylabel \"knee angle (deg)\"\n"
               "plot \"" +
               f.csv +
               "\" every 10 using 1:($2*d) with lines lw 2 lc rgb "
               "\"#000000\" dt 2 title \"theta_d\", \"\" every 10 using 1:($3*d) with lines "
               "lw 2 lc rgb \"#0072B2\" title \"theta\"\n"
               "set ylabel \"knee velocity (deg/s)\"\nset yrange [-100:100]\n"
               "plot \"\" every 10 using 1:($4*d) with lines lw 2 lc rgb \"#000000\" dt 2 title "
               "\"omega_d\", \"\" every 10 using 1:($5*d) with lines lw 2 lc rgb \"#0072B2\" "
               "title \"omega\"\nunset multiplot\n";
    figs.push_back(f);
  }
  {
    Figure f{"fig6",
             "fig6_surface_error.csv",
             "Fig. 6: (a) sliding surface, (b) tracking error, with chattering avoidance",
             "(a) the sliding surface s and (b) the tracking error on the paper scenario with "
             "the pseudo-sign (blue), and the same run with Mbar = M = " +
                 M + " (green dashed, beyond the paper's figure).",
             "s does not reach zero with the paper's Mbar = 5, for the reason given under Fig. 5; "
             "with Mbar = M the error after 10 s stays below " +
                 fig(late_max_e_matched_rad * kDeg) +
                 " deg, and s still spikes at each velocity reversal while the estimates "
                 "adapt.",
             ""};
    f.script = plotHeader("fig6", f.title, 1200, 900, "2,1") +
               "set xlabel \"time (s)\"\nset ylabel \"s (rad/s)\"\nset yrange [-0.5:1.6]\n"
               "plot \"" +
               f.csv +
               "\" every 5 using 1:2 with lines lw 2 lc rgb \"#0072B2\" "
               "title \"s, Mbar = 5\", \"\" every 5 using 1:4 with lines lw 1.5 dt 2 lc rgb "
               "\"#009E73\" title \"s, Mbar = M\"\n"
               "set ylabel \"error (deg)\"\nset yrange [-5:46]\n"
               "plot \"\" every 5 using 1:($3*d) with lines lw 2 lc rgb \"#0072B2\" title "
               "\"error, Mbar = 5\", \"\" every 5 using 1:($5*d) with lines lw 1.5 dt 2 lc rgb "
               "\"#009E73\" title \"error, Mbar = M\"\nunset multiplot\n";
    figs.push_back(f);
  }
  {
    Figure f{"fig7",
             "fig7_sign.csv",
             "Fig. 7: (a) sliding surface, (b) tracking error, without chattering avoidance",
             "The paper scenario with sign(s) in place of the pseudo-sign: (a) s, (b) the "
             "tracking error.",
             "As in the paper, s chatters once it is small; the tracking error is as large as "
             "with the pseudo-sign, for the reason given under Fig. 5. The chattering "
             "shows most in the current: chattering index " +
                 fig(sign_metrics.chattering_index_A_per_s) + " A/s against " +
                 fig(pseudo_metrics.chattering_index_A_per_s) + " A/s with the pseudo-sign.",
             ""};
    f.script = plotHeader("fig7", f.title, 1200, 900, "2,1") +
               "set xlabel \"time (s)\"\nset ylabel \"s (rad/s)\"\nset yrange [-0.5:1.6]\n"
               "plot \"" +
               f.csv +
               "\" using 1:2 with lines lw 1 lc rgb \"#D55E00\" title "
               "\"s, sign(s)\"\nset ylabel \"error (deg)\"\nset yrange [-5:46]\n"
               "plot \"\" using 1:($3*d) with lines lw 1 lc rgb \"#D55E00\" title "
               "\"error, sign(s)\"\nunset multiplot\n";
    figs.push_back(f);
  }
  {
    const double km = plant.km_Nm_per_A;
    const std::string p1 = formatNumber(plant.viscous_Nms_per_rad / km),
                      p2 = formatNumber(-plant.gravity_Nm / km),
                      p3 = formatNumber(plant.coulomb_Nm / km);
    Figure f{"fig8",
             "fig8_estimates.csv",
             "Fig. 8: adaptive estimates psi_hat (FFOASMC)",
             "The four outputs of the adaptive law psi_hat' = (1/Mbar) Gamma Y^T s on the paper "
             "scenario, with the true values (dotted) B/km = " +
                 fig(plant.viscous_Nms_per_rad / km) +
                 ", -tau_g/km = " + fig(-plant.gravity_Nm / km) +
                 ", A/km = " + fig(plant.coulomb_Nm / km) + ", -tau_k/km = 0.",
             "Bounded, as in the paper, but not settled at 20 s and not at the true values: "
             "the regressor is not persistently exciting, and psi_hat_2 and psi_hat_4 absorb "
             "part of the missing (M - Mbar) theta'' term.",
             ""};
    f.script = plotHeader("fig8", f.title, 1200, 700, "1,1") +
               "set xlabel \"time (s)\"\nset ylabel \"psi_hat\"\nset key outside right\n"
               "plot \"" +
               f.csv +
               "\" every 10 using 1:2 with lines lw 2 lc rgb \"#0072B2\" "
               "title \"psi_1\", \"\" every 10 using 1:3 with lines lw 2 lc rgb \"#E69F00\" "
               "title \"psi_2\", \"\" every 10 using 1:4 with lines lw 2 lc rgb \"#009E73\" "
               "title \"psi_3\", \"\" every 10 using 1:5 with lines lw 2 lc rgb \"#CC79A7\" "
               "title \"psi_4\", " +
               p1 + " with lines dt 3 lc rgb \"#0072B2\" title \"B/km\", " + p2 +
               " with lines dt 3 lc rgb \"#E69F00\" title \"-tau_g/km\", " + p3 +
               " with lines dt 3 lc rgb \"#009E73\" title \"A/km\"\nunset multiplot\n";
    figs.push_back(f);
  }
  {
    const std::string i_max = formatNumber(profile.drive.i_max_A);
    Figure f{"fig9",
             "fig9_current.csv",
             "Fig. 9: motor current (FFOASMC)",
             "The BLDC motor current on the paper scenario: applied (after the drive's +-" + i_max +
                 " A limit) and commanded f = Mbar u + Y psi_hat; right, the first "
                 "50 ms.",
             "The command exceeds the limit at start-up: " + fig(peak_cmd_A) +
                 " A at t = " + fig(peak_cmd_t_s) +
                 " s (the 45 deg initial error, and the surface jumping to "
                 "about 1.5 rad/s as I^(1-beta)[g] rises like t^(1-beta)), so the current is "
                 "clipped at " +
                 i_max + " A for " + fig(pseudo_metrics.saturation_time_s) +
                 " s. The paper shows a bounded input without a stated limit and names input "
                 "saturation as future work. Holding the shank above 90 deg costs a negative "
                 "current (-1.5 to -0.4 A).",
             ""};
    const std::string plot = "plot \"" + f.csv +
                             "\" every STEP using 1:3 with lines lw 1 dt 2 "
                             "lc rgb \"#555555\" title \"commanded f\", \"\" every STEP using "
                             "1:2 with lines lw 2 lc rgb \"#D55E00\" title \"applied\", " +
                             i_max + " with lines dt 3 lc rgb \"#000000\" title \"+-i_max\", -" +
                             i_max + " with lines dt 3 lc rgb \"#000000\" notitle\n";
    auto every = [&](const std::string& step) {
      std::string p = plot;
      for (std::size_t i = 0; (i = p.find("STEP", i)) != std::string::npos;) p.replace(i, 4, step);
      return p;
    };
    f.script = plotHeader("fig9", f.title, 1400, 650, "1,2") +
               "set xlabel \"time (s)\"\nset ylabel \"current (A)\"\nset yrange [-" + i_max +
               "-3:" + i_max + "+4]\n" + every("2") +
               "set title \"start-up\"\nset xrange [0:0.05]\nset autoscale y\n" + every("1") +
               "unset multiplot\n";
    figs.push_back(f);
  }
  return figs;
}

}  // namespace

CLI::App* addPaperCommand(CLI::App& app, PaperOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "paper", "The paper's claims checked, and the data and figures of its Figs. 3-9");
  cmd->add_option("--out", o.out_dir,
                  "Write the CSVs, gnuplot scripts, PNGs, README.md and claims.md to DIR");
  cmd->add_flag("--claims", o.claims, "Print the claims table (Markdown) on stdout");
  return cmd;
}

int paperCommand(const PaperOptions& o) {
  if (o.out_dir.empty() && !o.claims) {
    std::cerr << "kjosim-cli paper: give --out DIR (figures and data) and/or --claims\n";
    return kExitInvalid;
  }
  Problems problems;
  const auto profile = resolveProfile("reference-adult", defaultProfileDirs(), problems);
  if (!profile) return reportProblems(problems);
  std::vector<paper::NamedProfile> others;  // the other bundled patients (robustness row)
  for (const auto& e : listProfiles(defaultProfileDirs()))
    if (e.bundled && e.profile && e.name != "reference-adult")
      others.emplace_back(e.name, *e.profile);
  const auto claims = paper::checkPaperClaims(*profile, others);
  const std::string table = paper::claimsMarkdown(claims);
  if (o.claims) std::cout << table;
  if (o.out_dir.empty()) return kExitOk;

  const fs::path dir(o.out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) {
    std::cerr << o.out_dir << ": cannot be written: not a folder and cannot be created\n";
    return kExitInvalid;
  }
  std::vector<std::string> failed;  // "path: reason" of each file that could not be written
  auto writeOrNote = [&failed](const fs::path& path, const std::string& text) {
    std::string err;
    if (!writeFileAtomically(path.string(), text, &err)) failed.push_back(err);
  };
  const std::vector<Figure> figs = writeFigureData(dir, *profile, failed);
  std::ostringstream readme;
  readme << "# The paper's Figures 3 to 9, regenerated by KJO Sim\n\n"
         << "Written by `kjosim-cli paper --out DIR`. Each figure has its data (`.csv`, SI units, "
            "one header row), its gnuplot script (`.gp`; rerun with `gnuplot figN.gp` in this "
            "folder) and, when gnuplot is installed, its picture (`.png`). The verdict on each "
            "claim is in `claims.md`.\n";
  for (const Figure& f : figs) {
    readme << "\n## " << f.title << "\n\n"
           << "Files: `" << f.csv << "`, `" << f.name << ".gp`, `" << f.name << ".png`\n\n"
           << "**Caption.** " << f.caption << "\n\n**What differs from the paper.** " << f.differs
           << "\n";
    writeOrNote(dir / (f.name + ".gp"), f.script);
  }
  writeOrNote(dir / "README.md", readme.str());
  writeOrNote(dir / "claims.md", "# The paper's claims, checked\n\n" + table);
  if (!failed.empty()) {
    for (const std::string& why : failed) std::cerr << "kjosim-cli paper: " << why << "\n";
    return kExitInvalid;
  }

  int drawn = 0;
  for (const Figure& f : figs) {
    // gnuplot opens "<name>.png" itself and would write through a link planted there.
    if (fs::is_symlink(dir / (f.name + ".png"), ec)) fs::remove(dir / (f.name + ".png"), ec);
    const int rc = runGnuplot(dir, f.name + ".gp");
    if (rc == 127) {
      std::cerr << "kjosim-cli paper: gnuplot was not found, so no PNG was drawn. The data "
                   "(.csv) and scripts (.gp) are in "
                << o.out_dir
                << "; install gnuplot (Debian: apt-get install gnuplot-nox) and run "
                   "`gnuplot figN.gp` there, or rerun this command.\n";
      break;
    }
    if (rc != 0) {
      std::cerr << "kjosim-cli paper: gnuplot failed on " << f.name << ".gp (exit " << rc << ")\n";
      continue;
    }
    ++drawn;
  }
  std::cerr << "kjosim-cli paper: wrote " << figs.size() << " CSVs and scripts, " << drawn
            << " PNGs, README.md and claims.md to " << o.out_dir << "\n";
  return kExitOk;
}

}  // namespace kjosim::cli
