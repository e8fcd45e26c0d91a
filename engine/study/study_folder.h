// A study folder (kjosim-cli study, study-merge, a shard) written whole or not at all, and the
// manifest that lets a reader find a cut or edited file (docs/studies.md, "What a study
// writes"; docs/cluster.md, "study-merge refuses").
//
// The files go into a temporary sibling folder made exclusively (mkdtemp in the parent), which
// is then renamed into place; an existing folder is replaced only when it holds nothing but
// files a study writes (so a user's folder, e.g. $HOME, is never removed). manifest.json,
// written last, records each file's line count, byte count and FNV-1a 64 checksum.
// Reentrant; no shared state; any thread (but two writers of one folder race: the last wins).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/schema/problem.h"

namespace kjosim {

/// The manifest's file name: the last file of a study folder.
inline constexpr const char* kStudyManifestName = "manifest.json";

struct StudyFile {
  std::string name;  // a plain file name, no folder
  std::string content;
};

/// FNV-1a, 64 bits, of the bytes (not cryptographic: it finds cuts, damage and careless edits;
/// a deliberate forger can recompute it).
std::uint64_t fnv1a64(const std::string& bytes);

struct StudyManifestEntry {
  std::string name;
  long long lines = 0;  // '\n' characters
  long long bytes = 0;
  std::uint64_t fnv1a64 = 0;
};

/// manifest.json of `files` (in their order).
std::string studyManifestJson(const std::vector<StudyFile>& files);
/// Reads manifest.json; nullopt and a problem naming `file` when it is not one.
std::optional<std::vector<StudyManifestEntry>> parseStudyManifest(const std::string& text,
                                                                  const std::string& file,
                                                                  Problems& problems);
/// "" when `content` is what the manifest recorded for it, else why not ("has 20 lines but
/// the shard wrote 41 (cut or edited file)"). `writer` names who wrote it ("the shard").
std::string studyManifestMismatch(const StudyManifestEntry& entry, const std::string& content,
                                  const std::string& writer);

/// True for the names a study folder may hold: its files, member-ID.json, manifest.json and
/// the hidden temporaries of an interrupted atomic write of one of them.
bool isStudyFileName(const std::string& name);

/// "" when `dir` may be (re)written as a study folder: it does not exist, or is a folder that
/// holds only files of a study (isStudyFileName; no subfolders). Else the reason, for a
/// message "DIR: REASON".
std::string studyFolderRefusal(const std::string& dir);

/// For tests: the write of file `name` stops after `bytes` bytes as if the disk were full.
struct StudyWriteFault {
  std::string name;
  long long bytes = 0;
};

/// Writes `files` and then manifest.json as the folder `dir`, whole or not at all: into a
/// temporary sibling folder, renamed into place (an old study folder at `dir` is swapped out
/// and removed). On failure `dir` is untouched (the old study byte-identical, or still
/// absent), the temporary folder removed, and `problems` says why.
bool writeStudyFolder(const std::string& dir, const std::vector<StudyFile>& files,
                      Problems& problems, const StudyWriteFault* fault = nullptr);

}  // namespace kjosim
