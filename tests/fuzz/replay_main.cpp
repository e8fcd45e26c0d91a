// Replays every file of a corpus folder through a fuzz target: the corpus (seeds and every
// crash ever found) as regression tests in the ordinary build. Usage: replay TARGET DIR...
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_targets.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: %s profile|trajectory|session|protocol|csv|motion|recording|emit DIR...\n",
                 argv[0]);
    return 2;
  }
  using Target = int (*)(const std::uint8_t*, std::size_t);
  const std::string name = argv[1];
  const Target target = name == "profile"      ? kjosim::fuzz::profileTarget
                        : name == "trajectory" ? kjosim::fuzz::trajectoryTarget
                        : name == "session"    ? kjosim::fuzz::sessionTarget
                        : name == "protocol"   ? kjosim::fuzz::protocolTarget
                        : name == "motion"     ? kjosim::fuzz::motionTarget
                        : name == "csv"        ? kjosim::fuzz::csvTarget
                        : name == "recording"  ? kjosim::fuzz::recordingTarget
                        : name == "emit"       ? kjosim::fuzz::emitTarget
                                               : nullptr;
  if (!target) {
    std::fprintf(stderr, "unknown target %s\n", argv[1]);
    return 2;
  }
  std::size_t files = 0;
  for (int a = 2; a < argc; ++a) {
    if (!std::filesystem::is_directory(argv[a])) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(argv[a])) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path(), std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
      target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++files;
    }
  }
  std::printf("%s: %zu corpus files replayed, no property violated\n", argv[1], files);
  return files > 0 ? 0 : 1;
}
