// `kjosim-cli study FILE --emit slurm|parallel --shards N --out DIR` (docs/cluster.md): writes
// the scripts that run a study's N shards on a Slurm cluster (a job array and a dependent merge
// job) or with GNU Parallel on a workstation or a set of ssh hosts, and the self-contained study
// file DIR/study.json they run. Nothing is run or submitted here. Called from
// study_command.cpp on the CLI's one thread.
#pragma once

#include <string>
#include <vector>

#include "engine/schema/problem.h"
#include "engine/study/study.h"
#include "study_scripts.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace kjosim::cli {

/// Registers --emit, --shards, --sbatch, --setup, --hosts and --cli on the study subcommand
/// (after its --shard and --export-member, which --emit excludes).
void addEmitOptions(CLI::App& study, EmitOptions& options);

/// Writes the scripts (slurm: DIR/study.sbatch, DIR/merge.sbatch, DIR/submit.sh; parallel:
/// DIR/parallel.sh), DIR/study.json, DIR/shards/ and DIR/logs/; prints what to run. `jobs` is
/// the worker threads per shard (0 = 1). Exit 0, or 2 with `problems` filled.
int emitStudy(const EmitOptions& options, const Study& study, const std::string& out_dir,
              unsigned jobs, Problems& problems);

}  // namespace kjosim::cli
