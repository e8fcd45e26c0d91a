// What `kjosim-cli study-merge` checks before it combines shard folders (docs/cluster.md,
// "When a task fails"): every folder must be a finished shard (study.json, members.csv,
// envelope-state.csv and summary.json present), all of the same study, each shard given once,
// all of one split N, none missing, and none corrupt: members.csv, envelope-state.csv and
// summary.json must read back to exactly the bytes the study writes for that shard, and hold
// exactly the shard's runs. Every problem names its folder (or file and line) and the shard.
// Called on the CLI's one thread.
#pragma once

#include <string>
#include <vector>

#include "kjosim/io.h"

namespace kjosim::cli {

/// True when the folders make the whole study exactly once; else `problems` says why, one
/// problem per folder (or missing shard).
bool checkShardFolders(const std::vector<std::string>& dirs, const ProfileDirs& profile_dirs,
                       Problems& problems);

}  // namespace kjosim::cli
