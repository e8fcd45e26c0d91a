// The text of the scripts `kjosim-cli study --emit slurm|parallel` writes (docs/cluster.md):
// a Slurm job array with its dependent merge job and submit.sh, or one GNU Parallel script.
// Only text: nothing is written or run here (study_emit.h writes them). What enters a script
// from outside is the output folder, the binary's path, --hosts and --sbatch values, each
// checked by scriptTextProblem and quoted by shellQuote (script_text.h); of the study file only
// numbers and the job name filtered to [a-z0-9._-] enter, never its text. --setup lines are
// shell by design: the user types them. Pure functions; any thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/schema/problem.h"
#include "engine/study/study.h"

namespace kjosim::cli {

struct EmitOptions {
  std::string kind;                 // --emit slurm | parallel; "" = run the study here
  long long shards = 0;             // --shards N (1..10000, at most the study's runs)
  std::vector<std::string> sbatch;  // --sbatch KEY=VALUE: set or add "#SBATCH --KEY=VALUE"
  std::vector<std::string> setup;   // --setup LINE: shell lines before kjosim-cli (module load …)
  std::string hosts;                // --hosts LIST: GNU Parallel --sshlogin (parallel only)
  std::string cli_path;             // --cli PATH: kjosim-cli on the nodes (default: this binary)
};

/// Control steps per second that one core is assumed to run, for the #SBATCH --time estimate.
/// From docs/performance.md: closed_loop_bench 2.25e6 steps/s median on the quiet 2-vCPU CI
/// machine (1.70e6 the lowest of six runs); the seated extension costs ~1.5x the default
/// scenario per step and a study runs at 88 % of a lone Simulation per core, so a study core
/// does ~1.3e6 steps/s (1.0e6 from the lowest run). 1.0e6 is that low figure.
inline constexpr double kStudyStepsPerCoreSecond = 1.0e6;
/// The estimate is multiplied by this: a compute node's core may be slower or shared (the
/// loaded CI machine ran 3.9e5 steps/s per core, 2.6x below kStudyStepsPerCoreSecond), and a
/// task past its --time limit is killed, while a generous limit only delays scheduling a little.
inline constexpr double kTimeSafetyFactor = 3.0;
/// Added to every task's estimate: start-up of the job, reading the study, writing the files.
inline constexpr double kTaskStartSeconds = 60.0;
/// No task asks for less (schedulers round short limits up anyway).
inline constexpr double kMinTaskSeconds = 300.0;

/// The #SBATCH --time of one task: the shard's steps (its runs x steps per run) at
/// kStudyStepsPerCoreSecond per core on `jobs` cores, x kTimeSafetyFactor, + kTaskStartSeconds,
/// at least kMinTaskSeconds, rounded up to whole minutes.
double shardTimeLimitSeconds(const Study& study, long long shards, unsigned jobs);
/// Slurm's D-HH:MM:SS.
std::string slurmDuration(double seconds);

/// One emitted file: its name in the output folder, its text, whether it is made executable.
struct ScriptFile {
  std::string name;
  std::string text;
  bool executable = false;
};

/// What studyScripts made: the files, and what to tell the user (what was written, how to run it).
struct EmittedScripts {
  std::vector<ScriptFile> files;
  std::string summary;
};

/// The scripts of options.kind ("slurm": study.sbatch, merge.sbatch, submit.sh; "parallel":
/// parallel.sh) for the study in `dir`/study.json, run by the binary `cli` with `jobs` threads per
/// shard (0 = 1). `dir` is absolute. Refuses (nullopt, `problems` filled) a folder, binary, host
/// list or --sbatch item that a script could not hold as one literal word: see
/// scriptTextProblem, plus '{' '}' for GNU Parallel and '%', white space and quotes in the
/// folder for Slurm's #SBATCH lines.
std::optional<EmittedScripts> studyScripts(const EmitOptions& options, const Study& study,
                                           const std::string& cli, const std::string& dir,
                                           unsigned jobs, Problems& problems);

}  // namespace kjosim::cli
