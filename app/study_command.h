// `kjosim-cli study` and `kjosim-cli study-merge` (docs/studies.md): a population study run on
// all cores, its members.csv, summary.json, envelope.csv and worst-session.json, and the merge
// of shards run separately. Called from kjosim_cli.cpp's main() on its one thread; the study's
// workers are runStudy()'s (engine/study/study.h). SIGINT during a study sets the cancel flag.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study_emit.h"

namespace CLI {
class App;
}

namespace kjosim::cli {

struct StudyOptions {
  std::string file;  // FILE.json, "kind": "study"; "" with --preset
  // --preset TOKEN rehearses a scenario (--session / --profile / --trajectory, or --protocol:
  // a whole therapy session, as `run` reads them) over a study preset, as the Rehearse tab
  // does, instead of a study file.
  std::string session, profile, trajectory, protocol, preset;
  std::optional<long long> members, seed;  // of the preset's study (default 200 and 1)
  std::string out_dir;                     // --out DIR
  unsigned jobs = 0;                       // --jobs N; 0 = every core
  std::string shard;                       // --shard K/N; "" = the whole study
  long long export_member = 0;             // --export-member ID: write that run's session only
  bool export_member_given = false;        // whether --export-member was given (any ID, even -1)
  std::vector<std::string> merge_dirs;     // study-merge DIR...
  EmitOptions emit;                        // --emit slurm|parallel --shards N (study_emit.h)
};

struct StudyCommands {
  CLI::App* study = nullptr;
  CLI::App* merge = nullptr;
};

/// Registers `study` and `study-merge` on `app`, filling `options`.
StudyCommands addStudyCommands(CLI::App& app, StudyOptions& options);

/// Exit 0 when the study ran to its end (whatever its verdict), 2 for bad usage, an invalid
/// study file or a preset that does not apply to the profile, 130 when cancelled (Ctrl-C;
/// nothing is written).
int studyCommand(const StudyOptions& options);
/// Exit 0 when the shards cover every run exactly once and agree on the study, else 2.
int studyMergeCommand(const StudyOptions& options);

}  // namespace kjosim::cli
