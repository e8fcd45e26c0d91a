#include "study_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "kjosim/io.h"
#include "kjosim/study.h"
#include "kjosim/study_io.h"
#include "study_shards_check.h"

namespace kjosim::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitOk = 0;
constexpr int kExitInvalid = 2;
constexpr int kExitCancelled = 130;  // the shell's code for "ended by SIGINT"

std::atomic<bool> g_cancel{false};  // lock-free: set from the signal handler
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onInterrupt(int) {
  g_cancel.store(true);
}

int report(const Problems& problems) {
  for (const auto& p : problems) std::cerr << p.str() << "\n";
  return kExitInvalid;
}

/// The output folder: made if missing (its parent must exist).
bool prepareOutDir(const std::string& dir, Problems& problems) {
  if (dir.empty()) {
    problems.push_back({"", "--out", "is required: the folder for the study's files"});
    return false;
  }
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return true;
  if (fs::exists(dir, ec)) {
    problems.push_back({dir, "", "is a file, not a folder"});
    return false;
  }
  if (!fs::create_directory(dir, ec)) {
    problems.push_back({dir, "", "cannot be made: " + ec.message()});
    return false;
  }
  return true;
}

bool writeFile(const fs::path& path, const std::string& content, Problems& problems) {
  std::string err;
  if (writeFileAtomically(path.string(), content, &err)) return true;
  problems.push_back({"", "", err});
  return false;
}

/// Every file of a study folder; summary.json last, so a folder with it is whole.
bool writeOutputs(const std::string& dir, const Study& st, const StudySamples& samples,
                  const std::vector<MemberResult>& results, const StudyEnvelope& envelope,
                  const std::string& shard, Problems& problems) {
  const fs::path d(dir);
  bool ok = writeFile(d / "study.json", studyToJson(st), problems) &&
            writeFile(d / "members.csv", membersCsv(st, samples, results), problems) &&
            writeFile(d / "envelope.csv", envelopeCsv(st, envelope), problems) &&
            writeFile(d / "envelope-state.csv", envelopeStateCsv(envelope), problems);
  const long long worst = worstRun(results);
  if (ok && worst >= 0)
    ok = writeFile(d / "worst-session.json", memberSessionJson(st, samples, worst), problems);
  return ok && writeFile(d / "summary.json", summaryJson(st, samples, results, shard), problems);
}

std::optional<StudyShard> parseShard(const std::string& text, Problems& problems) {
  StudyShard s;
  if (text.empty()) return s;
  const auto slash = text.find('/');
  try {
    std::size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    s.index = std::stoll(text.substr(0, slash), &a);
    s.count = std::stoll(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    problems.push_back({"", "--shard", "must be K/N, e.g. 1/4 (got \"" + text + "\")"});
    return std::nullopt;
  }
  if (s.count < 1 || s.count > 10000 || s.index < 1 || s.index > s.count) {
    problems.push_back(
        {"", "--shard", "must be K/N with 1 <= K <= N <= 10000 (got \"" + text + "\")"});
    return std::nullopt;
  }
  return s;
}

/// "120/200 runs, 85.3 runs/s, 0.9 s left" on one terminal line, at most 10 times a second.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  void update(long long done, long long total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
    const double left = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
    std::fprintf(stderr, "\rstudy: %lld/%lld runs, %.1f runs/s, %.1f s left   ", done, total, rate,
                 left);
    std::fflush(stderr);
    shown_ = true;
  }
  void end() {
    if (shown_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

}  // namespace

StudyCommands addStudyCommands(CLI::App& app, StudyOptions& o) {
  StudyCommands c;
  c.study = app.add_subcommand(
      "study",
      "Run a population study: members.csv, summary.json, envelope.csv, worst-session.json");
  c.study->add_option("FILE", o.file, "Study FILE.json (\"kind\": \"study\")")->required();
  c.study->add_option("--out", o.out_dir, "Folder for the study's files (made if missing)")
      ->required();
  c.study->add_option("--jobs", o.jobs, "Worker threads (default: every core)");
  c.study->add_option("--shard", o.shard, "Run only shard K of N (runs r with r % N = K - 1)");
  c.study->add_option("--export-member", o.export_member,
                      "Write DIR/member-ID.json, the session of run ID, without running");
  addEmitOptions(*c.study, o.emit);
  c.merge = app.add_subcommand("study-merge",
                               "Combine the folders of a study's shards into the whole study");
  c.merge->add_option("DIR", o.merge_dirs, "Shard folders (kjosim-cli study --shard K/N)")
      ->required();
  c.merge->add_option("--out", o.out_dir, "Folder for the merged study (made if missing)")
      ->required();
  return c;
}

int studyCommand(const StudyOptions& o) {
  Problems problems;
  const auto shard = parseShard(o.shard, problems);
  if (!shard) return report(problems);
  auto study = loadStudy(o.file, defaultProfileDirs(), problems);
  if (!study) return report(problems);
  if (!o.emit.kind.empty()) {
    const int code = emitStudy(o.emit, *study, o.out_dir, o.jobs, problems);
    return code == kExitOk ? code : report(problems);
  }
  if (!prepareOutDir(o.out_dir, problems)) return report(problems);
  const StudySamples samples = sampleStudy(*study);
  if (o.export_member != -1) {
    if (o.export_member >= study->runs() || o.export_member < 0) {
      problems.push_back({"", "--export-member",
                          "must be a run from 0 to " + std::to_string(study->runs() - 1) +
                              " (got " + std::to_string(o.export_member) + ")"});
      return report(problems);
    }
    const fs::path path =
        fs::path(o.out_dir) / ("member-" + std::to_string(o.export_member) + ".json");
    if (!writeFile(path, memberSessionJson(*study, samples, o.export_member), problems))
      return report(problems);
    std::cout << path.string() << "\n";
    return kExitOk;
  }

  StudyRunOptions run;
  run.jobs = o.jobs;
  run.shard = *shard;
  run.cancel = &g_cancel;
  ProgressLine line(::isatty(STDERR_FILENO) == 1);
  run.progress = [&line](long long done, long long total) { line.update(done, total); };
  g_cancel = false;
  struct sigaction action {
  }, previous{};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous);
  StudyRunResult result = runStudy(*study, run);
  sigaction(SIGINT, &previous, nullptr);
  line.end();
  if (result.cancelled) {
    std::cerr << "kjosim-cli: study cancelled after " << result.runs_done
              << " runs; nothing written to " << o.out_dir << "\n";
    return kExitCancelled;
  }
  const std::string shard_text =
      shard->count > 1 ? std::to_string(shard->index) + "/" + std::to_string(shard->count) : "";
  if (!writeOutputs(o.out_dir, *study, samples, result.results, result.envelope, shard_text,
                    problems))
    return report(problems);
  std::cout << studyVerdictWords(*study, samples, result.results) << "\n";
  return kExitOk;
}

int studyMergeCommand(const StudyOptions& o) {
  Problems problems;
  if (!checkShardFolders(o.merge_dirs, defaultProfileDirs(), problems)) return report(problems);
  std::optional<Study> study;
  std::string study_text;
  std::vector<MemberResult> results;
  StudyEnvelope envelope;
  for (const std::string& dir : o.merge_dirs) {
    const fs::path d(dir);
    const auto text = readTextFile((d / "study.json").string(), problems);
    if (!text) return report(problems);
    if (!study) {
      study = parseStudy(*text, (d / "study.json").string(), defaultProfileDirs(), problems);
      if (!study) return report(problems);
      study_text = *text;
      results.resize(static_cast<std::size_t>(study->runs()));
      envelope = StudyEnvelope(study->gridPoints(), study->envelopeBins());
    } else if (*text != study_text) {
      problems.push_back({(d / "study.json").string(), "",
                          "is another study than " + o.merge_dirs.front() + "/study.json"});
      return report(problems);
    }
    const auto members = readTextFile((d / "members.csv").string(), problems);
    const auto state = readTextFile((d / "envelope-state.csv").string(), problems);
    if (!members || !state) return report(problems);
    StudyEnvelope part(study->gridPoints(), study->envelopeBins());
    if (!parseMembersCsv(*members, (d / "members.csv").string(), *study, results, problems) ||
        !parseEnvelopeState(*state, (d / "envelope-state.csv").string(), part, problems))
      return report(problems);
    envelope.merge(part);
  }
  long long missing = 0, first_missing = -1;
  for (std::size_t r = 0; r < results.size(); ++r) {
    if (results[r].ran()) continue;
    if (missing++ == 0) first_missing = static_cast<long long>(r);
  }
  if (missing > 0) {
    problems.push_back({"", "study-merge",
                        std::to_string(missing) + " of " + std::to_string(results.size()) +
                            " runs are in none of the folders (first: run " +
                            std::to_string(first_missing) + "); give every shard"});
    return report(problems);
  }
  if (!prepareOutDir(o.out_dir, problems)) return report(problems);
  const StudySamples samples = sampleStudy(*study);
  if (!writeOutputs(o.out_dir, *study, samples, results, envelope, "", problems))
    return report(problems);
  std::cout << studyVerdictWords(*study, samples, results) << "\n";
  return kExitOk;
}

}  // namespace kjosim::cli
