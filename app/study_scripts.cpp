#include "study_scripts.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "engine/io/io.h"
#include "script_text.h"

namespace kjosim::cli {
namespace {

/// A job name Slurm and a shell accept: letters, digits, '-', '_', '.' from the study's name
/// (the only study text that reaches a script, and only filtered to these characters).
std::string jobName(const Study& st) {
  std::string out = "kjosim";
  std::string word;
  for (char c : st.name) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x80 && (std::isalnum(u) || c == '-' || c == '_' || c == '.')) {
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

/// sbatch options that take no value (or an optional one): the only keys --sbatch accepts
/// without "=VALUE". Any other key alone would write an #SBATCH line sbatch refuses at
/// submission, far from the typo.
bool sbatchFlagKey(const std::string& key) {
  static const char* const kFlags[] = {"contiguous", "exclusive",  "hold",          "ignore-pbs",
                                       "no-kill",    "no-requeue", "overcommit",    "oversubscribe",
                                       "requeue",    "spread-job", "use-min-nodes", "get-user-env"};
  return std::find_if(std::begin(kFlags), std::end(kFlags),
                      [&](const char* f) { return key == f; }) != std::end(kFlags);
}

bool sbatchKeyChars(const std::string& key) {
  if (key.empty() || !std::islower(static_cast<unsigned char>(key.front()))) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

std::string setupLines(const EmitOptions& o) {
  std::string out;
  for (const auto& line : o.setup) out += line + "\n";
  return out;
}

std::string header(const Study& st, long long shards, const std::string& what) {
  return "#!/bin/bash\n# " + what + "\n# The study in study.json: " + std::to_string(st.runs()) +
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

/// Refuses `text` (what `what` names) if a script could not hold it as one literal word.
bool checkScriptText(const std::string& what, const std::string& text, std::string_view refused,
                     const std::string& why, Problems& problems) {
  const std::string problem = scriptTextProblem(text, refused);
  if (problem.empty()) return true;
  problems.push_back({"", what, problem + "; " + why});
  return false;
}

std::optional<EmittedScripts> slurmScripts(const EmitOptions& o, const Study& st,
                                           const std::string& cli, const std::string& d,
                                           unsigned jobs, Problems& problems) {
  // The folder is written into #SBATCH --output lines, which sbatch reads without shell
  // quoting and where '%' starts a file name pattern.
  if (!checkScriptText("--out", d, "% \"'\\`$",
                       "an #SBATCH --output line cannot hold it (choose a folder without white "
                       "space, quotes, '$', '`', '\\' or '%')",
                       problems))
    return std::nullopt;
  const std::string n = std::to_string(o.shards);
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
    if (!sbatchKeyChars(key) || !scriptTextProblem(value).empty()) {
      problems.push_back({"", "--sbatch",
                          "must be KEY=VALUE, e.g. partition=short: KEY of a-z, 0-9 and '-', "
                          "VALUE on one line without control characters (got \"" +
                              (scriptTextProblem(kv).empty() ? kv : std::string("…")) + "\")"});
      return std::nullopt;
    }
    if (eq == std::string::npos && !sbatchFlagKey(key)) {
      problems.push_back({"", "--sbatch",
                          "--" + key + " needs a value: write --sbatch " + key +
                              "=VALUE (only sbatch's flags, e.g. exclusive or requeue, go "
                              "without one)"});
      return std::nullopt;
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
  EmittedScripts out;
  out.files.push_back(
      {"study.sbatch",
       header(st, o.shards, "Slurm job array: task K runs shard K/" + n + ".") + "# --array=1-" +
           n + " because --shard K/N counts from 1: the task id is the shard number.\n" +
           "# Every #SBATCH line may be changed (here, with --sbatch KEY=VALUE when emitting, or "
           "by\n" +
           "# sbatch options and SBATCH_* variables at submission, which take precedence).\n" +
           time_note + array.text() + "set -euo pipefail\n" + setupLines(o) +
           "dir=" + shellQuote(d) + "\nexec " + shellQuote(cli) +
           " study \"$dir/study.json\" --shard \"${SLURM_ARRAY_TASK_ID}/" + n +
           "\" --jobs \"${SLURM_CPUS_PER_TASK:-" + std::to_string(jobs) +
           "}\" --out \"$dir/shards/${SLURM_ARRAY_TASK_ID}\"\n",
       false});
  out.files.push_back({"merge.sbatch",
                       header(st, o.shards,
                              "Slurm job: merges the " + n +
                                  " shards into merged/ (submit.sh runs it after "
                                  "every task of the array succeeded).") +
                           merge.text() + "set -euo pipefail\n" + setupLines(o) +
                           "dir=" + shellQuote(d) + "\n" + mergeCommand(cli, o.shards),
                       false});
  out.files.push_back(
      {"submit.sh",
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
           "merge_id=$(sbatch --parsable --dependency=afterok:\"$array_id\" "
           "\"$dir/merge.sbatch\")\n"
           "merge_id=${merge_id%%;*}\n"
           "echo \"array job: $array_id (task K = shard K/" +
           n +
           ", log $dir/logs/shard-K-job$array_id.out)\"\n"
           "echo \"merge job: $merge_id (after every task succeeded; the study in "
           "$dir/merged)\"\n",
       true});
  out.summary = "wrote " + d + "/study.sbatch (" + n + " tasks x " + std::to_string(jobs) +
                (jobs == 1 ? " core" : " cores") + ", --time=" + slurmDuration(limit_s) +
                " each), " + d + "/merge.sbatch, " + d + "/submit.sh\nsubmit with: bash " +
                shellQuote(d + "/submit.sh") + "\n";
  return out;
}

std::optional<EmittedScripts> parallelScripts(const EmitOptions& o, const Study& st,
                                              const std::string& cli, const std::string& d,
                                              unsigned jobs, Problems& problems) {
  // GNU Parallel expands {}, {.}, {= perl =} ... in every argument it is given, after the
  // shell: a brace in the folder or the binary's path would run Perl or misplace a shard.
  const std::string why = "GNU Parallel reads '{' and '}' in its arguments as replacement strings";
  if (!checkScriptText("--out", d, "{}", why, problems) ||
      !checkScriptText("--cli", cli, "{}", why, problems) ||
      !checkScriptText("--hosts", o.hosts, "{}", why, problems))
    return std::nullopt;
  const std::string n = std::to_string(o.shards);
  // Shards at once per machine: every core busy, each shard using `jobs` of them.
  const std::string per_host = std::to_string(std::max(1u, 100u / jobs)) + "%";
  std::string line =
      "parallel --joblog \"$dir/parallel.joblog\" --halt now,fail=1 --jobs " + per_host;
  if (!o.hosts.empty()) line += " --sshlogin " + shellQuote(o.hosts);
  line += " \"$@\" -q " + shellQuote(cli) + " study \"$dir/study.json\" --shard {}/" + n +
          " --jobs " + std::to_string(jobs) + " --out \"$dir/shards/{}\" ::: $(seq 1 " + n + ")";
  EmittedScripts out;
  out.files.push_back(
      {"parallel.sh",
       header(st, o.shards, "GNU Parallel: the " + n + " shards, then their merge into merged/.") +
           "#   bash parallel.sh                  every shard, then the merge\n"
           "#   bash parallel.sh --resume-failed  after a failure: only the failed or unfinished "
           "shards\n"
           "# The first failing shard stops the others (--halt now,fail=1); parallel.joblog "
           "records\n"
           "# every shard's exit code, which --resume-failed reads." +
           (o.hosts.empty() ? std::string()
                            : std::string("\n# On ssh hosts the paths below must be the same on "
                                          "every host (a shared file system).")) +
           "\nset -euo pipefail\n" + setupLines(o) + "dir=" + shellQuote(d) + "\n" + line + "\n" +
           mergeCommand(cli, o.shards),
       true});
  const std::string script = shellQuote(d + "/parallel.sh");
  out.summary = "wrote " + d + "/parallel.sh: " + n + " shards x " + std::to_string(jobs) +
                (jobs == 1 ? " core" : " cores") + ", then the merge into " + d +
                "/merged\ndir=" + shellQuote(d) + "\n" + line + "\nrun with: bash " + script +
                "  (after a failure: bash " + script + " --resume-failed)\n";
  return out;
}

}  // namespace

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

std::optional<EmittedScripts> studyScripts(const EmitOptions& o, const Study& st,
                                           const std::string& cli, const std::string& dir,
                                           unsigned jobs, Problems& problems) {
  if (jobs == 0) jobs = 1;
  // Every script holds these as single-quoted words; refuse what would make a script read
  // differently from what runs (a line break, a bidi override) before anything is written.
  if (!checkScriptText("--out", dir, {}, "a script's folder must be one line of text", problems) ||
      !checkScriptText("--cli", cli, {}, "a script's command must be one line of text", problems))
    return std::nullopt;
  return o.kind == "slurm" ? slurmScripts(o, st, cli, dir, jobs, problems)
                           : parallelScripts(o, st, cli, dir, jobs, problems);
}

}  // namespace kjosim::cli
