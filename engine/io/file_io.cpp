// File helpers: reading a whole text file with its checks (regular file, size, UTF-8, NUL), and
// writing one by the project's rules (atomically through a temporary file, or in place to a
// device or FIFO; never through a planted link). docs/robustness.md has the hostile cases.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "engine/io/file_ops.h"
#include "engine/io/io.h"

namespace kjosim {

namespace fs = std::filesystem;

namespace {

bool validUtf8(const std::string& s, std::size_t* bad_offset) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    std::size_t len = c < 0x80           ? 1
                      : (c >> 5) == 0x6  ? 2
                      : (c >> 4) == 0xE  ? 3
                      : (c >> 3) == 0x1E ? 4
                                         : 0;
    if (len == 0 || i + len > n || (len == 2 && c < 0xC2)) {
      *bad_offset = i;
      return false;
    }
    for (std::size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) {
        *bad_offset = i;
        return false;
      }
    }
    i += len;
  }
  return true;
}

std::string lineOfOffset(const std::string& s, std::size_t offset) {
  return "line " +
         std::to_string(1 + std::count(s.begin(), s.begin() + static_cast<long>(offset), '\n'));
}

}  // namespace

namespace file_ops {

std::string kindWords(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a file";
}

int openStream(const std::string& path, std::string* why) {
  // No O_CREAT, no O_TRUNC: if the node vanished, nothing is created in its place.
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    *why = errno == ENXIO ? std::string("is a FIFO with no reader; kjosim does not wait for one")
                          : std::string("cannot be opened: ") + std::strerror(errno);
    return -1;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !(S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
    ::close(fd);
    *why = "changed while it was opened (no longer a device or FIFO); nothing written";
    return -1;
  }
  // Blocking from here on: a full pipe waits for its reader instead of failing with EAGAIN.
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    *why = std::string("cannot be opened: ") + std::strerror(errno);
    ::close(fd);
    return -1;
  }
  return fd;
}

int createExclusive(const std::string& path, std::string* why) {
  constexpr int kFlags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  int fd = ::open(path.c_str(), kFlags, 0644);
  if (fd < 0 && errno == EEXIST) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
      *why = "it is a folder";
      return -1;
    }
    if (::unlink(path.c_str()) != 0 && errno != ENOENT) {
      *why = std::string("it exists and cannot be removed: ") + std::strerror(errno);
      return -1;
    }
    fd = ::open(path.c_str(), kFlags, 0644);  // a name planted again meanwhile: EEXIST, refused
  }
  if (fd < 0) *why = std::strerror(errno);
  return fd;
}

bool writeAll(int fd, const char* data, std::size_t size, std::string* why) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      *why = std::string("write failed: ") + std::strerror(errno);
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool closeChecked(int fd, std::string* why) {
  if (::close(fd) == 0) return true;
  *why = std::string("close failed: ") + std::strerror(errno);
  return false;
}

bool renameOverRegular(const std::string& from, const std::string& to, std::string* why) {
  struct stat st {};
  if (::lstat(to.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    *why = "is " + kindWords(st.st_mode) + " now; kjosim replaces only regular files";
    return false;
  }
  if (::rename(from.c_str(), to.c_str()) != 0) {
    *why = std::string("rename failed: ") + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace file_ops

std::string reportPathBeside(const std::string& path) {
  const std::string ext = ".json";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
    return path.substr(0, path.size() - ext.size()) + ".report.json";
  return path + ".report.json";
}

std::string whyNotReadable(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return errno == ENOENT || errno == ENOTDIR
               ? std::string("cannot be read: no such file")
               : std::string("cannot be read: ") + std::strerror(errno);
  }
  if (S_ISDIR(st.st_mode)) return "is a folder, not a file";
  if (!S_ISREG(st.st_mode)) {
    return "is not a regular file (" + file_ops::kindWords(st.st_mode) +
           "); kjosim reads only regular files";
  }
  return "";
}

std::optional<std::string> readTextFile(const std::string& path, Problems& problems) {
  return readTextFile(path, problems, kMaxInputBytes);
}

std::optional<std::string> readTextFile(const std::string& path, Problems& problems,
                                        std::size_t max_bytes) {
  // Checked before opening: open() of a FIFO with no writer would wait for ever.
  if (const std::string why = whyNotReadable(path); !why.empty()) {
    problems.push_back({path, "", why});
    return std::nullopt;
  }
  // O_NONBLOCK in case the file was swapped for a FIFO since the check; fstat confirms.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    problems.push_back({path, "", std::string("cannot be read: ") + std::strerror(errno)});
    return std::nullopt;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    problems.push_back({path, "", "is not a regular file; kjosim reads only regular files"});
    return std::nullopt;
  }
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      problems.push_back({path, "", "cannot be read: " + why});
      return std::nullopt;
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {
      ::close(fd);
      const std::string mib = std::to_string(max_bytes >> 20) + " MiB";
      problems.push_back(
          {path, "", "is larger than " + mib + "; input files are limited to " + mib});
      return std::nullopt;
    }
  }
  ::close(fd);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    problems.push_back({path, "", "is empty"});
    return std::nullopt;
  }
  std::size_t bad = 0;
  if (!validUtf8(text, &bad)) {
    problems.push_back({path, lineOfOffset(text, bad),
                        "is not UTF-8 text (invalid byte at offset " + std::to_string(bad) + ")"});
    return std::nullopt;
  }
  if (text.find('\0') != std::string::npos) {
    problems.push_back({path, "", "is not a text file (contains a NUL byte)"});
    return std::nullopt;
  }
  return text;
}

WriteTarget inspectWriteTarget(const std::string& path, std::string* why) {
  auto refuse = [&](const std::string& what) {
    if (why) *why = what;
    return WriteTarget::Refused;
  };
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return WriteTarget::File;  // absent (or the write says)
  if (S_ISREG(st.st_mode)) return WriteTarget::File;
  const bool link = S_ISLNK(st.st_mode);
  if (link && ::stat(path.c_str(), &st) != 0)
    return refuse("is a symbolic link to nothing; kjosim does not write through links");
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return WriteTarget::Stream;
  if (link && S_ISREG(st.st_mode)) {
    return refuse(
        "is a symbolic link; kjosim neither replaces a link nor writes through it: name the "
        "file it points to");
  }
  if (S_ISDIR(st.st_mode)) return refuse("is a folder");
  return refuse("is " + file_ops::kindWords(st.st_mode) + (link ? " (through a link)" : "") +
                "; kjosim writes only regular files, character devices and FIFOs");
}

FileWriter::FileWriter(std::string path) : path_(std::move(path)) {
  std::string why;
  switch (inspectWriteTarget(path_, &why)) {
    case WriteTarget::Refused:
      fail(why);
      return;
    case WriteTarget::Stream:
      fd_ = file_ops::openStream(path_, &why);
      if (fd_ < 0) fail(why);
      return;
    case WriteTarget::File:
      break;
  }
  const fs::path target(path_);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  fd_ = ::mkstemp(tmpl.data());  // O_CREAT|O_EXCL under a random name: nothing planted is used
  if (fd_ < 0) {
    fail(std::string("cannot create a temporary file: ") + std::strerror(errno));
    return;
  }
  temp_ = tmpl;
}

FileWriter::~FileWriter() {
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void FileWriter::fail(const std::string& what) {
  if (error_.empty()) error_ = path_ + ": " + what;
}

bool FileWriter::write(const char* data, std::size_t size) {
  if (!ok()) return false;
  std::string why;
  if (!file_ops::writeAll(fd_, data, size, &why)) fail(why);
  return error_.empty();
}

bool FileWriter::commit() {
  if (fd_ < 0) return false;
  std::string why;
  const int fd = fd_;
  fd_ = -1;
  if (!temp_.empty() && error_.empty() && (::fsync(fd) != 0 || ::fchmod(fd, 0644) != 0))
    fail(std::string("sync failed: ") + std::strerror(errno));
  if (!file_ops::closeChecked(fd, &why)) fail(why);
  if (!error_.empty()) return false;
  if (temp_.empty()) return true;
  if (!file_ops::renameOverRegular(temp_, path_, &why)) {
    fail(why);
    return false;
  }
  temp_.clear();
  return true;
}

bool writeFileAtomically(const std::string& path, const std::string& content, std::string* error,
                         long long fail_after_bytes) {
  FileWriter out(path);
  const bool simulate_failure =
      fail_after_bytes >= 0 && static_cast<std::size_t>(fail_after_bytes) < content.size();
  const std::size_t size =
      simulate_failure ? static_cast<std::size_t>(fail_after_bytes) : content.size();
  bool ok = out.write(content.data(), size);
  if (ok && simulate_failure) {
    if (error) *error = path + ": write failed (simulated: no space left on device)";
    return false;  // the destructor removes the temporary file
  }
  ok = ok && out.commit();
  if (!ok && error) *error = out.error();
  return ok;
}

}  // namespace kjosim
