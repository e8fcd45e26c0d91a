#include "study_emit.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "kjosim/io.h"
#include "kjosim/study_io.h"

namespace kjosim::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitOk = 0;
constexpr int kExitInvalid = 2;
constexpr long long kMaxShards = 10000;  // parseShard's bound for --shard K/N

/// One shell word: '…' with every ' written as '\''.
std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// A job name Slurm and a shell accept: letters, digits, '-', '_', '.' from the study's name.
std::string jobName(const Study& st) {
  std::string out = "kjosim";
  std::string word;
  for (char c : st.name) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '_' || c == '.') {
      word += static_cast<char>(std::tolower(u));
    } else if (!word.empty()) {
      out += "-" + word;
      word.clear();
    }
    if (out.size() + word.size() > 40) break;
  }
  if (!word.empty()) out += "-" + word;
  return out.substr(0, 48);
}

long long shardRunsMax(const Study& st, long long shards) {
  return (st.runs() + shards - 1) / shards;
}

/// An #SBATCH line's key and value, in order; --sbatch KEY=VALUE replaces or adds.
struct SbatchLines {
  std::vector<std::pair<std::string, std::string>> lines;
  void set(const std::string& key, const std::string& value) {
    for (auto& [k, v] : lines) {
      if (k == key) {
        v = value;
        return;
      }
    }
    lines.emplace_back(key, value);
  }
  std::string text() const {
    std::string out;
    for (const auto& [k, v] : lines) out += "#SBATCH --" + k + (v.empty() ? "" : "=" + v) + "\n";
    return out;
  }
};

/// Keys of --sbatch that concern the array's tasks only; the others (partition, account, qos,
/// mail-user, constraint, ...) apply to the merge job too.
bool arrayOnlyKey(const std::string& key) {
  return key == "array" || key == "cpus-per-task" || key == "time" || key == "output" ||
         key == "error" || key == "job-name" || key == "mem-per-cpu" || key == "mem";
}

std::string setupLines(const EmitOptions& o) {
  std::string out;
  for (const auto& line : o.setup) out += line + "\n";
  return out;
}

std::string header(const Study& st, long long shards, const std::string& what) {
  return "#!/bin/bash\n# " + what + "\n# Study \"" + st.name + "\": " + std::to_string(st.runs()) +
         " runs (" + std::to_string(st.members) + " members x " + std::to_string(st.gridPoints()) +
         " grid points) of " + std::to_string(st.stepsPerRun()) + " control steps each, in " +
         std::to_string(shards) + " shards of at most " + std::to_string(shardRunsMax(st, shards)) +
         " runs (run r is in shard K if r % N = K - 1).\n"
         "# Written by `kjosim-cli study --emit` (docs/cluster.md); every task reads only the "
         "binary and study.json.\n";
}

/// The merge of every shard folder into DIR/merged.
std::string mergeCommand(const std::string& cli, long long shards) {
  return "shards=()\nfor k in $(seq 1 " + std::to_string(shards) +
         "); do shards+=(\"$dir/shards/$k\"); done\n" + "exec " + shellQuote(cli) +
         " study-merge \"${shards[@]}\" --out \"$dir/merged\"\n";
}

bool writeScript(const fs::path& path, const std::string& text, bool executable,
                 Problems& problems) {
  std::string err;
  if (!writeFileAtomically(path.string(), text, &err)) {
    problems.push_back({"", "", err});
    return false;
  }
  std::error_code ec;
  if (executable)
    fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add, ec);
  return true;
}

int emitSlurm(const EmitOptions& o, const Study& st, const std::string& cli, const fs::path& dir,
              unsigned jobs, Problems& problems) {
  const std::string n = std::to_string(o.shards), d = dir.string();
  const double limit_s = shardTimeLimitSeconds(st, o.shards, jobs);
  SbatchLines array, merge;
  array.set("job-name", jobName(st));
  array.set("array", "1-" + n);
  array.set("ntasks", "1");
  array.set("cpus-per-task", std::to_string(jobs));
  array.set("time", slurmDuration(limit_s));
  array.set("output", d + "/logs/shard-%a-job%A.out");
  merge.set("job-name", jobName(st) + "-merge");
  merge.set("ntasks", "1");
  merge.set("cpus-per-task", "1");
  // Reading and writing the files: ~1e5 runs per second; 10 minutes is ample up to 1e6 runs.
  merge.set("time", slurmDuration(600.0));
  merge.set("output", d + "/logs/merge-job%j.out");
  for (const auto& kv : o.sbatch) {
    const auto eq = kv.find('=');
    std::string key = kv.substr(0, eq);
    while (!key.empty() && key.front() == '-') key.erase(0, 1);
    const std::string value = eq == std::string::npos ? "" : kv.substr(eq + 1);
    if (key.empty() || key.find_first_of(" \t\n") != std::string::npos ||
        value.find('\n') != std::string::npos) {
      problems.push_back(
          {"", "--sbatch", "must be KEY=VALUE, e.g. partition=short (got \"" + kv + "\")"});
      return kExitInvalid;
    }
    array.set(key, value);
    if (!arrayOnlyKey(key)) merge.set(key, value);
  }
  const std::string time_note =
      "# --time: " + std::to_string(shardRunsMax(st, o.shards)) + " runs x " +
      std::to_string(st.stepsPerRun()) + " steps at " + formatNumber(kStudyStepsPerCoreSecond) +
      " steps/s per core on " + std::to_string(jobs) + (jobs == 1 ? " core, x " : " cores, x ") +
      formatNumber(kTimeSafetyFactor) + ", + " + formatNumber(kTaskStartSeconds) +
      " s (docs/cluster.md); cpus-per-task is the shard's --jobs.\n";
  const std::string study_sbatch =
      header(st, o.shards, "Slurm job array: task K runs shard K/" + n + ".") + "# --array=1-" + n +
      " because --shard K/N counts from 1: the task id is the shard number.\n" +
      "# Every #SBATCH line may be changed (here, with --sbatch KEY=VALUE when emitting, or by\n" +
      "# sbatch options and SBATCH_* variables at submission, which take precedence).\n" +
      time_note + array.text() + "set -euo pipefail\n" + setupLines(o) + "dir=" + shellQuote(d) +
      "\nexec " + shellQuote(cli) + " study \"$dir/study.json\" --shard \"${SLURM_ARRAY_TASK_ID}/" +
      n + "\" --jobs \"${SLURM_CPUS_PER_TASK:-" + std::to_string(jobs) +
      "}\" --out \"$dir/shards/${SLURM_ARRAY_TASK_ID}\"\n";
  const std::string merge_sbatch = header(st, o.shards,
                                          "Slurm job: merges the " + n +
                                              " shards into merged/ (submit.sh runs it after "
                                              "every task of the array succeeded).") +
                                   merge.text() + "set -euo pipefail\n" + setupLines(o) +
                                   "dir=" + shellQuote(d) + "\n" + mergeCommand(cli, o.shards);
  const std::string submit =
      "#!/bin/bash\n"
      "# Submits the study's job array and its merge job (--dependency=afterok: it runs once\n"
      "# every task succeeded) and prints both job ids (docs/cluster.md).\n"
      "#   bash submit.sh          every shard, then the merge\n"
      "#   bash submit.sh 3,7      shards 3 and 7 only (after they failed), then the merge\n"
      "# sbatch options for both jobs: SBATCH_* variables, e.g. SBATCH_PARTITION=short.\n"
      "set -euo pipefail\n"
      "dir=" +
      shellQuote(d) +
      "\n"
      "array_opt=()\n"
      "if [ $# -gt 0 ]; then array_opt=(\"--array=$1\"); fi\n"
      "array_id=$(sbatch --parsable \"${array_opt[@]}\" \"$dir/study.sbatch\")\n"
      "array_id=${array_id%%;*}  # \"id;cluster\" on a federated site\n"
      "merge_id=$(sbatch --parsable --dependency=afterok:\"$array_id\" \"$dir/merge.sbatch\")\n"
      "merge_id=${merge_id%%;*}\n"
      "echo \"array job: $array_id (task K = shard K/" +
      n +
      ", log $dir/logs/shard-K-job$array_id.out)\"\n"
      "echo \"merge job: $merge_id (after every task succeeded; the study in $dir/merged)\"\n";
  if (!writeScript(dir / "study.sbatch", study_sbatch, false, problems) ||
      !writeScript(dir / "merge.sbatch", merge_sbatch, false, problems) ||
      !writeScript(dir / "submit.sh", submit, true, problems))
    return kExitInvalid;
  std::cout << "wrote " << d << "/study.sbatch (" << n << " tasks x " << jobs
            << (jobs == 1 ? " core" : " cores") << ", --time=" << slurmDuration(limit_s)
            << " each), " << d << "/merge.sbatch, " << d << "/submit.sh\nsubmit with: bash "
            << shellQuote(d + "/submit.sh") << "\n";
  return kExitOk;
}

int emitParallel(const EmitOptions& o, const Study& st, const std::string& cli, const fs::path& dir,
                 unsigned jobs, Problems& problems) {
  const std::string n = std::to_string(o.shards), d = dir.string();
  // Shards at once per machine: every core busy, each shard using `jobs` of them.
  const std::string per_host = std::to_string(std::max(1u, 100u / jobs)) + "%";
  std::string line =
      "parallel --joblog \"$dir/parallel.joblog\" --halt now,fail=1 --jobs " + per_host;
  if (!o.hosts.empty()) line += " --sshlogin " + shellQuote(o.hosts);
  line += " \"$@\" -q " + shellQuote(cli) + " study \"$dir/study.json\" --shard {}/" + n +
          " --jobs " + std::to_string(jobs) + " --out \"$dir/shards/{}\" ::: $(seq 1 " + n + ")";
  const std::string script =
      header(st, o.shards, "GNU Parallel: the " + n + " shards, then their merge into merged/.") +
      "#   bash parallel.sh                  every shard, then the merge\n"
      "#   bash parallel.sh --resume-failed  after a failure: only the failed or unfinished "
      "shards\n"
      "# The first failing shard stops the others (--halt now,fail=1); parallel.joblog records\n"
      "# every shard's exit code, which --resume-failed reads." +
      (o.hosts.empty() ? std::string()
                       : std::string("\n# On ssh hosts the paths below must be the same on every "
                                     "host (a shared file system).")) +
      "\nset -euo pipefail\n" + setupLines(o) + "dir=" + shellQuote(d) + "\n" + line + "\n" +
      mergeCommand(cli, o.shards);
  if (!writeScript(dir / "parallel.sh", script, true, problems)) return kExitInvalid;
  std::cout << "wrote " << d << "/parallel.sh: " << n << " shards x " << jobs
            << (jobs == 1 ? " core" : " cores") << ", then the merge into " << d
            << "/merged\ndir=" << shellQuote(d) << "\n"
            << line << "\nrun with: bash " << shellQuote(d + "/parallel.sh")
            << "  (after a failure: bash " << shellQuote(d + "/parallel.sh")
            << " --resume-failed)\n";
  return kExitOk;
}

}  // namespace

void addEmitOptions(CLI::App& study, EmitOptions& o) {
  CLI::Option* emit =
      study
          .add_option("--emit", o.kind,
                      "Write the scripts that run the study's --shards on a cluster instead of "
                      "running it: slurm (job array + merge job) or parallel (GNU Parallel)")
          ->check(CLI::IsMember({"slurm", "parallel"}));
  if (CLI::Option* shard = study.get_option_no_throw("--shard")) emit->excludes(shard);
  if (CLI::Option* member = study.get_option_no_throw("--export-member")) emit->excludes(member);
  study.add_option("--shards", o.shards, "With --emit: the number of shards N")->needs(emit);
  study.add_option("--sbatch", o.sbatch, "With --emit slurm: KEY=VALUE sets #SBATCH --KEY=VALUE")
      ->needs(emit);
  study
      .add_option("--setup", o.setup,
                  "With --emit: a shell line run before kjosim-cli (e.g. \"module load gcc\")")
      ->needs(emit);
  study.add_option("--hosts", o.hosts, "With --emit parallel: ssh hosts (GNU Parallel --sshlogin)")
      ->needs(emit);
  study.add_option("--cli", o.cli_path, "With --emit: kjosim-cli's path on the nodes")->needs(emit);
}

double shardTimeLimitSeconds(const Study& st, long long shards, unsigned jobs) {
  const double steps =
      static_cast<double>(shardRunsMax(st, shards)) * static_cast<double>(st.stepsPerRun());
  const double cores = std::max(1u, jobs);
  const double s =
      steps / (kStudyStepsPerCoreSecond * cores) * kTimeSafetyFactor + kTaskStartSeconds;
  return std::ceil(std::max(s, kMinTaskSeconds) / 60.0) * 60.0;
}

std::string slurmDuration(double seconds) {
  const auto total = static_cast<long long>(std::ceil(seconds));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%lld-%02lld:%02lld:%02lld", total / 86400, total / 3600 % 24,
                total / 60 % 60, total % 60);
  return buf;
}

int emitStudy(const EmitOptions& o, const Study& st, const std::string& out_dir, unsigned jobs,
              Problems& problems) {
  if (o.shards < 1 || o.shards > kMaxShards || o.shards > st.runs()) {
    problems.push_back({"", "--shards",
                        "must be a number of shards from 1 to " +
                            std::to_string(std::min(kMaxShards, st.runs())) +
                            " (the study's runs, at most " + std::to_string(kMaxShards) +
                            ") (got " + std::to_string(o.shards) + ")"});
    return kExitInvalid;
  }
  if (!o.hosts.empty() && o.kind != "parallel") {
    problems.push_back({"", "--hosts", "is for --emit parallel (Slurm places the tasks itself)"});
    return kExitInvalid;
  }
  if (!o.sbatch.empty() && o.kind != "slurm") {
    problems.push_back({"", "--sbatch", "is for --emit slurm"});
    return kExitInvalid;
  }
  if (jobs == 0) jobs = 1;
  std::error_code ec;
  // Absolute paths: the scripts run from any folder, on any node that mounts them.
  const fs::path dir = fs::absolute(out_dir, ec).lexically_normal();
  std::string cli = o.cli_path;
  if (cli.empty()) cli = fs::read_symlink("/proc/self/exe", ec).string();
  if (cli.empty()) {
    problems.push_back(
        {"", "--cli", "is needed: this binary's path is unknown (" + ec.message() + ")"});
    return kExitInvalid;
  }
  for (const fs::path& p : {dir, dir / "shards", dir / "logs"}) {
    fs::create_directories(p, ec);
    if (!fs::is_directory(p)) {
      problems.push_back({p.string(), "", "cannot be made: " + ec.message()});
      return kExitInvalid;
    }
  }
  std::string err;
  if (!writeFileAtomically((dir / "study.json").string(), studyToJson(st), &err)) {
    problems.push_back({"", "", err});
    return kExitInvalid;
  }
  return o.kind == "slurm" ? emitSlurm(o, st, cli, dir, jobs, problems)
                           : emitParallel(o, st, cli, dir, jobs, problems);
}

}  // namespace kjosim::cli
