#include "study_shards_check.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "engine/study/study.h"
#include "engine/study/study_folder.h"
#include "engine/study/study_io.h"

namespace kjosim::cli {
namespace {

namespace fs = std::filesystem;

struct Folder {
  std::string dir;
  std::string study_text, members, state, summary, manifest;
  long long k = 0, n = 0;  // the shard K/N its summary.json says (1/1: a whole study); 0: none
  bool usable = true;      // complete, of the first folder's study, not corrupt
  std::string label() const { return std::to_string(k) + "/" + std::to_string(n); }
};

/// "K/N" from the line `"shard": "K/N",` of a shard's summary.json; 1/1 when it has none (a
/// whole study). False when the text is there but is not K/N.
bool readLabel(Folder& f) {
  const std::string key = "\"shard\": \"";
  const auto at = f.summary.find(key);
  if (at == std::string::npos) {
    f.k = f.n = 1;
    return true;
  }
  const char* p = f.summary.data() + at + key.size();
  const char* end = f.summary.data() + f.summary.size();
  auto r1 = std::from_chars(p, end, f.k);
  if (r1.ec != std::errc() || r1.ptr == end || *r1.ptr != '/') return false;
  auto r2 = std::from_chars(r1.ptr + 1, end, f.n);
  return r2.ec == std::errc() && r2.ptr != end && *r2.ptr == '"' && f.n >= 1 && f.k >= 1 &&
         f.k <= f.n;
}

/// Line number (from 1) of the first difference of two texts.
std::size_t firstDifferentLine(const std::string& a, const std::string& b) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < a.size() && i < b.size() && a[i] == b[i]; ++i) line += a[i] == '\n';
  return line;
}

std::string listed(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < 10; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > 10) out += " and " + std::to_string(items.size() - 10) + " more";
  return out;
}

/// Checks that the folder's files are exactly what the study writes for its shard.
void checkContent(Folder& f, const Study& st, const StudySamples& samples,
                  std::vector<MemberResult>& local, Problems& problems) {
  const fs::path d(f.dir);
  const auto corrupt = [&](const std::string& file, const std::string& what) {
    problems.push_back({(d / file).string(), "", "is corrupt (shard " + f.label() + "): " + what});
    f.usable = false;
  };
  if (!parseMembersCsv(f.members, (d / "members.csv").string(), st, local, problems)) {
    f.usable = false;
  } else {
    const StudyShard shard{f.k, f.n};
    long long foreign = -1, absent = -1, absent_count = 0;
    for (long long r = 0; r < st.runs(); ++r) {
      const bool ran = local[static_cast<std::size_t>(r)].ran();
      if (ran && !shard.contains(r) && foreign < 0) foreign = r;
      if (!ran && shard.contains(r) && absent_count++ == 0) absent = r;
    }
    if (foreign >= 0) {
      corrupt("members.csv",
              "it holds run " + std::to_string(foreign) + ", which is not in shard " + f.label());
    } else if (absent_count > 0) {
      corrupt("members.csv", "it lacks " + std::to_string(absent_count) +
                                 " of the shard's runs "
                                 "(first: run " +
                                 std::to_string(absent) + "); was it cut?");
    } else if (const std::string again = membersCsv(st, samples, local); again != f.members) {
      corrupt("members.csv", "line " + std::to_string(firstDifferentLine(again, f.members)) +
                                 " is not what the study wrote (edited or cut)");
    } else {
      StudyEnvelope part(st.gridPoints(), st.envelopeBins());
      if (!parseEnvelopeState(f.state, (d / "envelope-state.csv").string(), part, problems)) {
        f.usable = false;
      } else if (const std::string env = envelopeStateCsv(part); env != f.state) {
        corrupt("envelope-state.csv", "line " + std::to_string(firstDifferentLine(env, f.state)) +
                                          " is not what the study wrote (edited or cut)");
      } else if (const std::string sum =
                     summaryJson(st, samples, local, f.n > 1 ? f.label() : std::string());
                 sum != f.summary) {
        corrupt("summary.json", "it does not match the shard's members.csv (line " +
                                    std::to_string(firstDifferentLine(sum, f.summary)) + ")");
      }
    }
  }
  for (auto& r : local) r = MemberResult{};
}

/// Checks every file the folder's manifest lists against its line count and checksum: finds a
/// cut or edited file that still reads as a valid one (head -n 20 of envelope-state.csv).
void checkManifest(Folder& f, Problems& problems) {
  const fs::path d(f.dir);
  const auto manifest = parseStudyManifest(f.manifest, (d / kStudyManifestName).string(), problems);
  if (!manifest) {
    f.usable = false;
    return;
  }
  const std::string writer = f.n > 1 ? "the shard" : "the study";
  const std::string rerun = f.n > 1 ? "rerun shard " + f.label() : "rerun the study";
  const std::map<std::string, const std::string*> held = {{"study.json", &f.study_text},
                                                          {"members.csv", &f.members},
                                                          {"envelope-state.csv", &f.state},
                                                          {"summary.json", &f.summary}};
  for (const auto& [name, text] : held) {
    const bool listed_file = std::any_of(manifest->begin(), manifest->end(),
                                         [&, n = name](const auto& e) { return e.name == n; });
    if (!listed_file) {
      problems.push_back({(d / kStudyManifestName).string(), "",
                          "does not list " + name + " (edited file); " + rerun});
      f.usable = false;
    }
  }
  for (const StudyManifestEntry& e : *manifest) {
    std::optional<std::string> content;
    if (const auto it = held.find(e.name); it != held.end()) {
      content = *it->second;
    } else {
      Problems unread;
      content = readTextFile((d / e.name).string(), unread);
      if (!content) {
        problems.push_back(
            {(d / e.name).string(), "", "cannot be read, but " + writer + " wrote it; " + rerun});
        f.usable = false;
        continue;
      }
    }
    if (const std::string why = studyManifestMismatch(e, *content, writer); !why.empty()) {
      problems.push_back({(d / e.name).string(), "", why + "; " + rerun});
      f.usable = false;
    }
  }
}

}  // namespace

bool checkShardFolders(const std::vector<std::string>& dirs, const ProfileDirs& profile_dirs,
                       Problems& problems, std::vector<ShardFolderText>* verified) {
  const std::size_t before = problems.size();
  std::vector<Folder> folders;
  for (const std::string& dir : dirs) {
    Folder f;
    f.dir = dir;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      problems.push_back({dir, "", "is not a folder (a shard folder of kjosim-cli study)"});
      continue;
    }
    for (auto [name, text] : {std::pair{"study.json", &f.study_text},
                              {"members.csv", &f.members},
                              {"envelope-state.csv", &f.state},
                              {"summary.json", &f.summary},
                              {kStudyManifestName, &f.manifest}}) {
      Problems unread;
      const fs::path path = fs::path(dir) / name;
      const auto content =
          fs::exists(path, ec) ? readTextFile(path.string(), unread) : std::nullopt;
      if (content) {
        *text = *content;
      } else if (f.usable) {
        problems.push_back({dir, "",
                            std::string("is not a finished shard: ") + name +
                                (fs::exists(path, ec) ? " cannot be read" : " is missing") +
                                (name == std::string(kStudyManifestName)
                                     ? " (its job failed, or a kjosim-cli older than the "
                                       "manifest wrote it: rerun the shard)"
                                     : " (its job failed or is still running?)")});
        f.usable = false;
      }
    }
    if (f.usable && !readLabel(f)) {
      problems.push_back(
          {(fs::path(dir) / "summary.json").string(), "", "is corrupt: its \"shard\" is not K/N"});
      f.usable = false;
    }
    folders.push_back(std::move(f));
  }
  const Folder* first = nullptr;
  for (const auto& f : folders) {
    if (f.usable) {
      first = &f;
      break;
    }
  }
  if (first == nullptr) return problems.size() == before;
  const std::string first_study = (fs::path(first->dir) / "study.json").string();
  const auto study = parseStudy(first->study_text, first_study, profile_dirs, problems);
  if (!study) return false;
  const StudySamples samples = sampleStudy(*study);
  std::vector<MemberResult> local(static_cast<std::size_t>(study->runs()));
  std::map<std::string, const Folder*> seen;
  std::set<long long> splits;
  for (auto& f : folders) {
    if (!f.usable) continue;
    if (f.study_text != first->study_text) {
      Problems ignored;
      const auto other = parseStudy(f.study_text, "", profile_dirs, ignored);
      const std::string name = other ? other->name : std::string("unreadable");
      problems.push_back(
          {(fs::path(f.dir) / "study.json").string(), "",
           "is another study than " + first_study +
               (name != study->name ? " (\"" + name + "\", not \"" + study->name + "\")"
                                    : " (same name, other settings)") +
               ": " + f.dir + " is not a shard of this study"});
      f.usable = false;
      continue;
    }
    checkContent(f, *study, samples, local, problems);
    if (f.usable) checkManifest(f, problems);
    if (const auto it = seen.find(f.label()); it != seen.end()) {
      problems.push_back({f.dir, "",
                          "is shard " + f.label() + " again (so is " + it->second->dir + "): run " +
                              std::to_string(f.k - 1) + " appears twice; give each shard once"});
      continue;
    }
    seen[f.label()] = &f;
    splits.insert(f.n);
  }
  if (splits.size() > 1) {
    std::vector<std::string> all;
    for (const auto& [label, f] : seen) all.push_back(f->dir + " is " + label);
    problems.push_back({"", "study-merge",
                        "the folders are shards of different splits (" + listed(all) +
                            "): give the N shards of one split"});
  } else if (splits.size() == 1) {
    const long long n = *splits.begin();
    std::vector<std::string> missing;
    long long missing_runs = 0, first_run = -1;
    for (long long k = 1; k <= n; ++k) {
      if (seen.count(std::to_string(k) + "/" + std::to_string(n))) continue;
      missing.push_back(std::to_string(k) + "/" + std::to_string(n));
      missing_runs += (study->runs() - (k - 1) + n - 1) / n;
      if (first_run < 0) first_run = k - 1;
    }
    if (!missing.empty()) {
      problems.push_back(
          {"", "study-merge",
           std::string(missing.size() == 1 ? "shard " : "shards ") + listed(missing) +
               (missing.size() == 1 ? " is" : " are") + " missing: " +
               std::to_string(missing_runs) + " of " + std::to_string(study->runs()) +
               " runs are in none of the folders (first: run " + std::to_string(first_run) +
               "); give every shard (rerun the missing ones, docs/cluster.md)"});
    }
  }
  if (problems.size() != before) return false;
  if (verified != nullptr) {
    for (const auto& f : folders) verified->push_back({f.dir, f.study_text, f.members, f.state});
  }
  return true;
}

}  // namespace kjosim::cli
