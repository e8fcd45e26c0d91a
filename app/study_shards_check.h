// What `kjosim-cli study-merge` checks before it combines shard folders (docs/cluster.md,
// "When a task fails"): every folder must be a finished shard (study.json, members.csv,
// envelope-state.csv, summary.json and manifest.json present), all of the same study, each
// shard given once, all of one split N, none missing, and none corrupt: members.csv,
// envelope-state.csv and summary.json must read back to exactly the bytes the study writes for
// that shard, and hold exactly the shard's runs, and every file the shard's manifest lists must
// have the line count and checksum the shard wrote. Every problem names its folder (or file
// and line) and the shard. Called on the CLI's one thread.
#pragma once

#include <string>
#include <vector>

#include "engine/io/io.h"

namespace kjosim::cli {

/// The files of a checked shard folder that study-merge reads, as they were verified.
struct ShardFolderText {
  std::string dir, study, members, state;
};

/// True when the folders make the whole study exactly once; else `problems` says why, one
/// problem per folder (or missing shard). On success `verified` (when given) holds each
/// folder's texts in the order of `dirs`.
bool checkShardFolders(const std::vector<std::string>& dirs, const ProfileDirs& profile_dirs,
                       Problems& problems, std::vector<ShardFolderText>* verified = nullptr);

}  // namespace kjosim::cli
