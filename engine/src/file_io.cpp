// File helpers: reading a whole text file with its checks (size, UTF-8, NUL), and writing one
// atomically (temporary file in the same folder, fsync, rename).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "kjosim/io.h"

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

std::optional<std::string> readTextFile(const std::string& path, Problems& problems) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    problems.push_back({path, "", "cannot be read: no such file"});
    return std::nullopt;
  }
  if (fs::is_directory(status)) {
    problems.push_back({path, "", "is a folder, not a file"});
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problems.push_back({path, "", std::string("cannot be read: ") + std::strerror(errno)});
    return std::nullopt;
  }
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputBytes) {
      problems.push_back({path, "", "is larger than 10 MiB; input files are limited to 10 MiB"});
      return std::nullopt;
    }
  }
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

bool writeFileAtomically(const std::string& path, const std::string& content, std::string* error,
                         long long fail_after_bytes) {
  auto fail = [&](const std::string& what) {
    if (error) *error = path + ": " + what;
    return false;
  };
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return fail(std::string("cannot create a temporary file: ") + std::strerror(errno));
  const bool simulate_failure =
      fail_after_bytes >= 0 && static_cast<std::size_t>(fail_after_bytes) < content.size();
  const char* p = content.data();
  std::size_t left = simulate_failure ? static_cast<std::size_t>(fail_after_bytes) : content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmpl.c_str());
      return fail("write failed: " + why);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (simulate_failure) {
    ::close(fd);
    ::unlink(tmpl.c_str());
    return fail("write failed (simulated: no space left on device)");
  }
  if (::fsync(fd) != 0 || ::fchmod(fd, 0644) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(tmpl.c_str());
    return fail("sync failed: " + why);
  }
  ::close(fd);
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmpl.c_str());
    return fail("rename failed: " + why);
  }
  return true;
}

}  // namespace kjosim
