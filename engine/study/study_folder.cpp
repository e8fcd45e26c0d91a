// A study folder written whole or not at all, and its manifest (engine/study/study_folder.h).
#include "engine/study/study_folder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include "engine/io/io.h"
#include "engine/io/io_internal.h"

namespace kjosim {

using namespace io_detail;
namespace fs = std::filesystem;

namespace {

constexpr std::array<const char*, 7> kStudyFileNames = {
    "study.json",         "members.csv",  "envelope.csv",    "envelope-state.csv",
    "worst-session.json", "summary.json", kStudyManifestName};

bool isPlainStudyFileName(const std::string& name) {
  if (std::find(kStudyFileNames.begin(), kStudyFileNames.end(), name) != kStudyFileNames.end())
    return true;
  // member-ID.json of --export-member
  const std::string pre = "member-", post = ".json";
  if (name.size() <= pre.size() + post.size() || name.compare(0, pre.size(), pre) != 0 ||
      name.compare(name.size() - post.size(), post.size(), post) != 0)
    return false;
  return std::all_of(name.begin() + static_cast<long>(pre.size()),
                     name.end() - static_cast<long>(post.size()),
                     [](char c) { return c >= '0' && c <= '9'; });
}

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

long long countLines(const std::string& s) {
  return static_cast<long long>(std::count(s.begin(), s.end(), '\n'));
}

/// A folder PARENT/.BASE.TAG-XXXXXX made exclusively (mkdir fails if the name exists, so no
/// one else's folder or link is ever used), mode 0700 while it is filled. "" on failure.
std::string makeExclusiveFolder(const fs::path& parent, const std::string& base,
                                const std::string& tag, std::string& error, mode_t mode = 0700) {
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device rd;
  std::mt19937_64 gen((static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^
                      static_cast<std::uint64_t>(::getpid()));
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = "." + base + "." + tag + "-";
    for (int i = 0; i < 6; ++i) name += kChars[gen() % (sizeof kChars - 1)];
    const fs::path p = parent / name;
    if (::mkdir(p.c_str(), mode) == 0) return p.string();
    if (errno != EEXIST) {
      error = std::strerror(errno);
      return "";
    }
  }
  error = "no free temporary name";
  return "";
}

/// The permission bits a plain mkdir gives a new folder here (the umask, the parent's
/// set-group-id bit), read off a probe folder: umask() cannot be read without setting it.
mode_t newFolderMode(const fs::path& parent, const std::string& base) {
  std::string error;
  const std::string probe = makeExclusiveFolder(parent, base, "mode", error, 0777);
  struct stat st {};
  const mode_t mode = !probe.empty() && ::stat(probe.c_str(), &st) == 0 ? st.st_mode & 07777 : 0755;
  if (!probe.empty()) ::rmdir(probe.c_str());
  return mode;
}

/// DIR as an absolute path without "." or ".." parts or a trailing separator ("out/" is "out").
fs::path normalTarget(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  return p;
}

void syncFolder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);  // the rename is durable; a failure here changes nothing already done
  ::close(fd);
}

}  // namespace

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a 64 offset basis
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;  // FNV 64 prime
  }
  return h;
}

std::string studyManifestJson(const std::vector<StudyFile>& files) {
  Json j = Json::object();
  j["kind"] = "study-manifest";
  j["version"] = 1;
  Json list = Json::array();
  for (const auto& f : files) {
    Json o = Json::object();
    o["name"] = f.name;
    o["lines"] = countLines(f.content);
    o["bytes"] = static_cast<long long>(f.content.size());
    o["fnv1a64"] = hex64(fnv1a64(f.content));
    list.push_back(std::move(o));
  }
  j["files"] = std::move(list);
  return j.dump(2) + "\n";
}

std::optional<std::vector<StudyManifestEntry>> parseStudyManifest(const std::string& text,
                                                                  const std::string& file,
                                                                  Problems& problems) {
  const auto j = parseJson(text, file, problems);
  if (!j) return std::nullopt;
  const auto bad = [&](const std::string& where, const std::string& what) {
    problems.push_back({file, where, what});
    return std::nullopt;
  };
  if (!j->is_object() || j->value("kind", Json()) != "study-manifest")
    return bad("kind", "is not a study manifest (\"kind\": \"study-manifest\")");
  if (j->value("version", Json()) != 1) return bad("version", "must be 1");
  const auto files = j->find("files");
  if (files == j->end() || !files->is_array()) return bad("files", "must be a list");
  std::vector<StudyManifestEntry> out;
  for (std::size_t i = 0; i < files->size(); ++i) {
    const Json& e = (*files)[i];
    const std::string where = "files[" + std::to_string(i) + "]";
    StudyManifestEntry m;
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string() ||
        !isPlainStudyFileName(e["name"].get<std::string>()) || !e.contains("lines") ||
        !e["lines"].is_number_unsigned() || !e.contains("bytes") ||
        !e["bytes"].is_number_unsigned() || !e.contains("fnv1a64") || !e["fnv1a64"].is_string() ||
        e["fnv1a64"].get<std::string>().size() != 16)
      return bad(where, "must be {\"name\", \"lines\", \"bytes\", \"fnv1a64\"} of a study file");
    m.name = e["name"].get<std::string>();
    m.lines = e["lines"].get<long long>();
    m.bytes = e["bytes"].get<long long>();
    const std::string h = e["fnv1a64"].get<std::string>();
    if (h.find_first_not_of("0123456789abcdef") != std::string::npos)
      return bad(where + ".fnv1a64", "must be 16 lower-case hex digits");
    m.fnv1a64 = std::stoull(h, nullptr, 16);
    for (const auto& o : out) {
      if (o.name == m.name) return bad(where + ".name", m.name + " is listed twice");
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::string studyManifestMismatch(const StudyManifestEntry& entry, const std::string& content,
                                  const std::string& writer) {
  const long long lines = countLines(content), bytes = static_cast<long long>(content.size());
  if (lines != entry.lines)
    return "has " + std::to_string(lines) + " lines but " + writer + " wrote " +
           std::to_string(entry.lines) + " (cut or edited file)";
  if (bytes != entry.bytes)
    return "has " + std::to_string(bytes) + " bytes but " + writer + " wrote " +
           std::to_string(entry.bytes) + " (cut or edited file)";
  if (fnv1a64(content) != entry.fnv1a64)
    return "is not the file " + writer + " wrote: its checksum (FNV-1a 64) differs (edited file)";
  return "";
}

bool isStudyFileName(const std::string& name) {
  if (isPlainStudyFileName(name)) return true;
  // ".NAME.tmp-XXXXXX": what an interrupted writeFileAtomically of NAME leaves
  const auto tmp = name.rfind(".tmp-");
  return name.size() > 1 && name[0] == '.' && tmp != std::string::npos &&
         name.size() == tmp + 5 + 6 && isPlainStudyFileName(name.substr(1, tmp - 1));
}

std::string studyFolderRefusal(const std::string& dir) {
  std::error_code ec;
  const auto st = fs::symlink_status(dir, ec);
  if (ec || !fs::exists(st)) {
    // Found before a long study runs, not when its files are written at the end.
    const fs::path parent = normalTarget(dir).parent_path();
    return fs::is_directory(parent, ec)
               ? ""
               : "cannot be made: its folder " + parent.string() + " does not exist";
  }
  if (fs::is_symlink(st))
    return "is a symbolic link: give the folder itself (a study folder is replaced whole, "
           "never through a link)";
  if (!fs::is_directory(st)) return "is a file, not a folder";
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto s = it->symlink_status(ec);
    if (ec) break;
    if (!fs::is_regular_file(s) || !isStudyFileName(name))
      return "is not a kjosim study folder: it holds " + name + (fs::is_directory(s) ? "/" : "") +
             ", which a study does not write; give a new or empty folder, or an old study "
             "folder to replace (it is replaced whole)";
  }
  if (ec) return "cannot be read: " + ec.message();
  return "";
}

bool writeStudyFolder(const std::string& dir, const std::vector<StudyFile>& files,
                      Problems& problems, const StudyWriteFault* fault) {
  const auto fail = [&](const std::string& what) {
    problems.push_back({dir, "", what});
    return false;
  };
  if (dir.empty()) return fail("is not a folder name");
  std::error_code ec;
  const fs::path target = normalTarget(dir);
  if (!target.has_filename() || target == target.root_path())
    return fail("cannot be a study folder (the root)");
  if (const std::string why = studyFolderRefusal(target.string()); !why.empty()) return fail(why);
  const fs::path parent = target.parent_path();
  if (!fs::is_directory(parent, ec))
    return fail("cannot be made: its folder " + parent.string() + " does not exist");
  const std::string base = target.filename().string();

  std::string error;
  const std::string tmp = makeExclusiveFolder(parent, base, "tmp", error);
  if (tmp.empty())
    return fail("cannot be made: a temporary folder in " + parent.string() + ": " + error);
  const auto abandon = [&](const std::string& what) {
    fs::remove_all(tmp, ec);
    return fail(what + "; nothing was changed");
  };
  std::vector<StudyFile> all = files;
  all.push_back({kStudyManifestName, studyManifestJson(files)});  // last: it covers the rest
  for (const auto& f : all) {
    const long long fail_after = fault && fault->name == f.name ? fault->bytes : -1;
    if (!writeFileAtomically((fs::path(tmp) / f.name).string(), f.content, &error, fail_after)) {
      const std::string prefix = tmp + "/";
      if (error.compare(0, prefix.size(), prefix) == 0) error.erase(0, prefix.size());
      return abandon("cannot be written (" + error + ")");
    }
  }
  // The permissions a plain mkdir would have given it, or the old folder's.
  struct stat old_st {};
  const bool replacing = ::lstat(target.c_str(), &old_st) == 0;
  const mode_t mode = replacing ? (old_st.st_mode & 07777) : newFolderMode(parent, base);
  if (::chmod(tmp.c_str(), mode) != 0)
    return abandon(std::string("chmod: ") + std::strerror(errno));
  // Checked again just before the swap: the folder may have changed while the study ran.
  if (const std::string why = studyFolderRefusal(target.string()); !why.empty())
    return abandon(why);

  std::string old;  // where the replaced folder is now, removed at the end
  if (!replacing) {
    int rc = ::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_NOREPLACE);
    if (rc != 0 && (errno == EINVAL || errno == ENOSYS)) rc = ::rename(tmp.c_str(), target.c_str());
    if (rc != 0) return abandon(std::string("cannot be made: ") + std::strerror(errno));
  } else if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    old = tmp;  // one atomic swap: the old study or the new one, never neither
  } else if (errno != EINVAL && errno != ENOSYS) {
    return abandon(std::string("cannot be replaced: ") + std::strerror(errno));
  } else {
    // A file system without the atomic exchange (e.g. NFS): move the old one aside first.
    old = makeExclusiveFolder(parent, base, "old", error);
    if (old.empty()) return abandon("cannot be replaced: " + error);
    if (::rename(target.c_str(), old.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      ::rmdir(old.c_str());
      return abandon("cannot be replaced: " + why);
    }
    if (::rename(tmp.c_str(), target.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      ::rename(old.c_str(), target.c_str());  // put the old study back
      return abandon("cannot be replaced: " + why);
    }
  }
  syncFolder(parent);
  if (!old.empty()) fs::remove_all(old, ec);  // only files of a study (checked above)
  return true;
}

}  // namespace kjosim
