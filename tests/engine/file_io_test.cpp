// The writer and reader rules of engine/io/io.h against hostile paths (issue 22, items 3, 4, 10): a
// link planted at a temporary name is not followed, a link as the target is refused, a device is
// written in place and never replaced, /dev/full fails, a FIFO with no reader or writer is refused
// at once (never a hang), a folder or socket is refused. Calls that could hang run in a child
// process with a deadline, so a regression fails instead of blocking the suite.
#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <thread>

#include "engine/io/io.h"
#include "engine/io/recorder.h"

using namespace kjosim;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  static const fs::path dir = [] {
    char tmpl[] = "/tmp/kjosim-file-io-test-XXXXXX";
    REQUIRE(mkdtemp(tmpl) != nullptr);
    return fs::path(tmpl);
  }();
  return dir;
}

std::string path(const std::string& name) {
  return (tempDir() / name).string();
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

void writeText(const std::string& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

mode_t lmode(const std::string& p) {
  struct stat st {};
  REQUIRE(::lstat(p.c_str(), &st) == 0);
  return st.st_mode;
}

/// Runs f in a child process; its exit code, or -1 if it was still running after timeout_s
/// (then killed): a hang fails the test instead of blocking it.
int inChild(const std::function<int()>& f, double timeout_s = 2.0) {
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) ::_exit(f());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
}

/// A character device like /dev/null (1,3) or /dev/full (1,7): a private node when root can make
/// one (so a regression cannot replace the machine's /dev/null), else the system's own.
std::string charDevice(const std::string& name, unsigned minor, const std::string& system) {
  const std::string p = path(name);
  if (::geteuid() == 0 && ::mknod(p.c_str(), S_IFCHR | 0666, makedev(1, minor)) == 0) return p;
  return system;
}

Sample sampleAt(double t_s) {
  Sample s{};
  s.t_s = t_s;
  return s;
}

}  // namespace

TEST_CASE("Recorder: a link planted at <path>.partial is not followed", "[file_io]") {
  const std::string victim = path("victim-partial.txt"), out = path("run.csv");
  writeText(victim, "precious");
  fs::create_symlink(victim, out + ".partial");
  {
    CsvRecorder rec(out, 4);
    INFO(rec.error());
    REQUIRE(rec.ok());
    rec.write(sampleAt(0.0));
    REQUIRE(rec.commit());
  }
  CHECK(slurp(victim) == "precious");
  CHECK(S_ISREG(lmode(out)));
  CHECK_THAT(slurp(out), Catch::StartsWith("t_s,theta_d_rad"));
  CHECK_FALSE(fs::exists(fs::symlink_status(out + ".partial")));
}

TEST_CASE("Recorder: a link planted at <path>.aborted is left alone, rows stay in .partial",
          "[file_io]") {
  const std::string victim = path("victim-aborted.txt"), out = path("abort.csv");
  writeText(victim, "precious");
  fs::create_symlink(victim, out + ".aborted");
  CsvRecorder rec(out, 4);
  REQUIRE(rec.ok());
  rec.write(sampleAt(0.0));
  CHECK(rec.keepAs(".aborted") == out + ".partial");
  CHECK(slurp(victim) == "precious");
  CHECK(S_ISLNK(lmode(out + ".aborted")));
  CHECK_THAT(slurp(out + ".partial"), Catch::StartsWith("t_s,"));
}

TEST_CASE("Writer: a target that is a link to a file is refused, the file untouched", "[file_io]") {
  const std::string victim = path("victim-target.txt"), link = path("linked.json");
  writeText(victim, "precious");
  fs::create_symlink(victim, link);
  std::string err;
  CHECK_FALSE(writeFileAtomically(link, "new", &err));
  CHECK_THAT(err, Catch::Contains("linked.json: is a symbolic link"));
  CHECK(slurp(victim) == "precious");
  CHECK(S_ISLNK(lmode(link)));  // refused: neither replaced nor written through
  CsvRecorder rec(link, 4);
  CHECK_FALSE(rec.ok());
  CHECK_THAT(rec.error(), Catch::Contains("is a symbolic link"));
  CHECK(slurp(victim) == "precious");
  // A dangling link would be created by a write through it: refused as well.
  const std::string dangling = path("dangling.json");
  fs::create_symlink(path("nowhere.json"), dangling);
  CHECK_FALSE(writeFileAtomically(dangling, "new", &err));
  CHECK_FALSE(fs::exists(path("nowhere.json")));
  CHECK(inspectWriteTarget(victim) == WriteTarget::File);
  CHECK(inspectWriteTarget(path("absent.json")) == WriteTarget::File);
}

TEST_CASE("Writer: a character device is written in place and stays a device", "[file_io]") {
  const std::string null = charDevice("null", 3, "/dev/null");
  CAPTURE(null);
  REQUIRE(S_ISCHR(lmode(null)));
  CHECK(inspectWriteTarget(null) == WriteTarget::Stream);
  std::string err;
  CHECK(writeFileAtomically(null, "discarded\n", &err));
  CHECK(err.empty());
  CHECK(S_ISCHR(lmode(null)));
  {
    CsvRecorder rec(null, 4);
    INFO(rec.error());
    REQUIRE(rec.ok());
    rec.write(sampleAt(0.0));
    CHECK(rec.commit());
  }
  CHECK(S_ISCHR(lmode(null)));
  CHECK_FALSE(fs::exists(fs::symlink_status(null + ".partial")));
  // A link the user named to a device is followed to the device (like /dev/stdout).
  const std::string to_null = path("to-null");
  fs::create_symlink(null, to_null);
  CHECK(writeFileAtomically(to_null, "discarded\n", &err));
  CHECK(S_ISLNK(lmode(to_null)));
  CHECK(S_ISCHR(lmode(null)));
}

TEST_CASE("Writer: /dev/full fails with no space left on device", "[file_io]") {
  const std::string full = charDevice("full", 7, "/dev/full");
  CAPTURE(full);
  REQUIRE(S_ISCHR(lmode(full)));
  std::string err;
  CHECK_FALSE(writeFileAtomically(full, "lost\n", &err));
  CHECK_THAT(err, Catch::Contains("No space left on device"));
  CHECK(S_ISCHR(lmode(full)));
  CsvRecorder rec(full, 4);
  REQUIRE(rec.ok());  // opening succeeds; the buffered rows fail at the write
  rec.write(sampleAt(0.0));
  CHECK_FALSE(rec.commit());
  CHECK_THAT(rec.error(), Catch::Contains("No space left on device"));
  CHECK(S_ISCHR(lmode(full)));
}

TEST_CASE("Writer: a FIFO with no reader is refused at once; with a reader it is written",
          "[file_io]") {
  const std::string fifo = path("out.fifo");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const int code = inChild([&] {
    std::string err;
    const bool wrote = writeFileAtomically(fifo, "x\n", &err);
    return !wrote && err.find("no reader") != std::string::npos ? 0 : 1;
  });
  CHECK(code == 0);  // -1: it hung
  CHECK(S_ISFIFO(lmode(fifo)));
  CHECK(inChild([&] { return CsvRecorder(fifo, 4).ok() ? 1 : 0; }) == 0);

  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  REQUIRE(reader >= 0);
  std::string err;
  CHECK(writeFileAtomically(fifo, "through the pipe\n", &err));
  char buf[64] = {};
  const ssize_t n = ::read(reader, buf, sizeof buf);
  ::close(reader);
  CHECK(std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0) == "through the pipe\n");
  CHECK(S_ISFIFO(lmode(fifo)));
}

TEST_CASE("Writer: a folder or a socket is refused", "[file_io]") {
  const std::string dir = path("a-folder");
  fs::create_directories(dir);
  std::string err;
  CHECK_FALSE(writeFileAtomically(dir, "x", &err));
  CHECK_THAT(err, Catch::Contains("a-folder: is a folder"));
  CHECK(fs::is_directory(dir));
  CsvRecorder rec(dir, 4);
  CHECK_FALSE(rec.ok());
  CHECK_THAT(rec.error(), Catch::Contains("is a folder"));

  const std::string sock = path("s.sock");
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  REQUIRE(fd >= 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, sock.c_str(), sizeof addr.sun_path - 1);
  REQUIRE(::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0);
  CHECK_FALSE(writeFileAtomically(sock, "x", &err));
  CHECK_THAT(err, Catch::Contains("is a socket"));
  CHECK(S_ISSOCK(lmode(sock)));
  ::close(fd);
}

TEST_CASE("Reader: a FIFO is refused without waiting for a writer; a link to a file is read",
          "[file_io]") {
  const std::string fifo = path("in.fifo");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const int code = inChild([&] {
    Problems problems;
    const auto text = readTextFile(fifo, problems);
    return !text && problems.size() == 1 &&
                   problems[0].what ==
                       "is not a regular file (a FIFO); kjosim reads only regular files"
               ? 0
               : 1;
  });
  CHECK(code == 0);  // -1: it hung
  const std::string link = path("in-link.fifo");
  fs::create_symlink(fifo, link);
  CHECK(inChild([&] {
          Problems problems;
          return readTextFile(link, problems) ? 1 : 0;
        }) == 0);
  CHECK_THAT(whyNotReadable(fifo), Catch::Contains("a FIFO"));
  CHECK_THAT(whyNotReadable(charDevice("null-in", 3, "/dev/null")),
             Catch::Contains("a character device"));

  const std::string file = path("real.json"), to_file = path("to-real.json");
  writeText(file, "{}\n");
  fs::create_symlink(file, to_file);
  Problems problems;
  CHECK(readTextFile(to_file, problems) == std::optional<std::string>("{}\n"));
  CHECK(problems.empty());
  CHECK(whyNotReadable(to_file).empty());
}

TEST_CASE("FileWriter: nothing under the name before commit, no temporary file after",
          "[file_io]") {
  const std::string out = path("pieces.txt");
  {
    FileWriter w(out);
    REQUIRE(w.ok());
    CHECK(w.write("a"));
    CHECK(w.write(std::string("b")));
    CHECK_FALSE(fs::exists(out));
  }  // abandoned: the temporary file is removed
  CHECK_FALSE(fs::exists(out));
  FileWriter w(out);
  CHECK(w.write("ab"));
  CHECK(w.commit());
  CHECK(slurp(out) == "ab");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(tempDir()))
    entries += e.path().filename().string().rfind(".pieces.txt.tmp", 0) == 0 ? 1 : 0;
  CHECK(entries == 0);
}
