// `kjosim-cli study FILE --emit slurm|parallel --shards N --out DIR` (docs/cluster.md): writes
// the scripts that run a study's N shards on a Slurm cluster (a job array and a dependent merge
// job) or with GNU Parallel on a workstation or a set of ssh hosts, and the self-contained study
// file DIR/study.json they run. Nothing is run or submitted here. Called from
// study_command.cpp on the CLI's one thread.
#pragma once

#include <string>
#include <vector>

#include "kjosim/problem.h"
#include "kjosim/study.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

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

/// Registers --emit, --shards, --sbatch, --setup, --hosts and --cli on the study subcommand
/// (after its --shard and --export-member, which --emit excludes).
void addEmitOptions(CLI::App& study, EmitOptions& options);

/// The #SBATCH --time of one task: the shard's steps (its runs x steps per run) at
/// kStudyStepsPerCoreSecond per core on `jobs` cores, x kTimeSafetyFactor, + kTaskStartSeconds,
/// at least kMinTaskSeconds, rounded up to whole minutes.
double shardTimeLimitSeconds(const Study& study, long long shards, unsigned jobs);
/// Slurm's D-HH:MM:SS.
std::string slurmDuration(double seconds);

/// Writes the scripts (slurm: DIR/study.sbatch, DIR/merge.sbatch, DIR/submit.sh; parallel:
/// DIR/parallel.sh), DIR/study.json, DIR/shards/ and DIR/logs/; prints what to run. `jobs` is
/// the worker threads per shard (0 = 1). Exit 0, or 2 with `problems` filled.
int emitStudy(const EmitOptions& options, const Study& study, const std::string& out_dir,
              unsigned jobs, Problems& problems);

}  // namespace kjosim::cli
