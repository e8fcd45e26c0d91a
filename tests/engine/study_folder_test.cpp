// engine/study/study_folder.h: FNV-1a 64 against its published values, the manifest read back and
// its mismatch messages, and a study folder written whole or not at all (an injected write failure
// leaves the old folder byte-identical and no temporary behind; a folder of other files, a
// file or a link is never replaced).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "engine/study/study_folder.h"

using namespace kjosim;
namespace fs = std::filesystem;

namespace {

fs::path workDir() {
  static const fs::path dir = [] {
    char tmpl[] = "/tmp/kjosim-study-folder-test-XXXXXX";
    REQUIRE(mkdtemp(tmpl) != nullptr);
    return fs::path(tmpl);
  }();
  return dir;
}

std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    out[e.path().filename().string()] = std::string(std::istreambuf_iterator<char>(in), {});
  }
  return out;
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

const std::vector<StudyFile> kFiles = {{"study.json", "{\"kind\": \"study\"}\n"},
                                       {"members.csv", "run,member\n0,0\n1,1\n"},
                                       {"summary.json", "{}\n"}};

}  // namespace

TEST_CASE("FNV-1a 64 gives its published values", "[study_folder]") {
  CHECK(fnv1a64("") == 0xcbf29ce484222325ULL);
  CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(fnv1a64("foobar") == 0x85944171f73967e8ULL);
}

TEST_CASE("the manifest reads back and names a cut, a longer and an edited file",
          "[study_folder]") {
  Problems problems;
  const auto m = parseStudyManifest(studyManifestJson(kFiles), "manifest.json", problems);
  REQUIRE(m);
  REQUIRE(m->size() == 3);
  CHECK((*m)[1].name == "members.csv");
  CHECK((*m)[1].lines == 3);
  CHECK((*m)[1].bytes == 19);
  CHECK(studyManifestMismatch((*m)[1], kFiles[1].content, "the shard").empty());
  CHECK(studyManifestMismatch((*m)[1], "run,member\n0,0\n", "the shard") ==
        "has 2 lines but the shard wrote 3 (cut or edited file)");
  CHECK(studyManifestMismatch((*m)[1], "run,member\n0,0\n1,10\n", "the shard") ==
        "has 20 bytes but the shard wrote 19 (cut or edited file)");
  CHECK(studyManifestMismatch((*m)[1], "run,member\n0,0\n1,2\n", "the shard") ==
        "is not the file the shard wrote: its checksum (FNV-1a 64) differs (edited file)");
  for (const std::string bad :
       {"{}", R"({"kind": "study-manifest", "version": 1, "files": [{"name": "x.txt",
          "lines": 1, "bytes": 1, "fnv1a64": "0123456789abcdef"}]})",
        R"({"kind": "study-manifest", "version": 1, "files": [{"name": "members.csv",
          "lines": -1, "bytes": 1, "fnv1a64": "0123456789abcdef"}]})"}) {
    Problems p;
    CHECK_FALSE(parseStudyManifest(bad, "manifest.json", p));
    CHECK_FALSE(p.empty());
  }
}

TEST_CASE("the names a study folder may hold", "[study_folder]") {
  for (const char* ok : {"members.csv", "summary.json", "manifest.json", "member-17.json",
                         ".members.csv.tmp-Ab12cD"})
    CHECK(isStudyFileName(ok));
  for (const char* no : {".bashrc", "member-.json", "member-1x.json", "notes.txt", "..tmp-abcdef",
                         ".notes.txt.tmp-Ab12cD"})
    CHECK_FALSE(isStudyFileName(no));
}

TEST_CASE("a study folder is written whole or not at all", "[study_folder]") {
  const fs::path dir = workDir() / "st";
  Problems problems;
  REQUIRE(writeStudyFolder(dir.string(), kFiles, problems));
  auto first = snapshot(dir);
  CHECK(first.size() == 4);
  CHECK(first.at("members.csv") == kFiles[1].content);
  CHECK(first.count("manifest.json"));
  std::ofstream(dir / "member-3.json") << "{}\n";  // a stale export
  first = snapshot(dir);

  std::vector<StudyFile> other = kFiles;
  other[1].content = "run,member\n0,0\n";
  for (const auto& fault : {StudyWriteFault{"members.csv", 5}, StudyWriteFault{"summary.json", 0},
                            StudyWriteFault{"manifest.json", 3}}) {
    INFO(fault.name);
    Problems p;
    CHECK_FALSE(writeStudyFolder(dir.string(), other, p, &fault));
    REQUIRE(p.size() == 1);
    CHECK_THAT(p[0].str(), Catch::Contains("cannot be written (" + fault.name));
    CHECK(snapshot(dir) == first);
    CHECK(entries(workDir()) == 1);  // no temporary folder left beside it
  }
  REQUIRE(writeStudyFolder(dir.string(), other, problems));
  const auto second = snapshot(dir);
  CHECK(second.at("members.csv") == other[1].content);
  CHECK_FALSE(second.count("member-3.json"));  // replaced whole
  CHECK(entries(workDir()) == 1);

  const fs::path fresh = workDir() / "fresh";
  const StudyWriteFault fault{"study.json", 2};
  CHECK_FALSE(writeStudyFolder(fresh.string(), kFiles, problems, &fault));
  CHECK_FALSE(fs::exists(fresh));
  CHECK(entries(workDir()) == 1);
}

TEST_CASE("a folder of other files, a file or a link is never replaced", "[study_folder]") {
  const fs::path home = workDir() / "home";
  fs::create_directories(home);
  std::ofstream(home / ".bashrc") << "x\n";
  Problems p;
  CHECK_FALSE(writeStudyFolder(home.string(), kFiles, p));
  REQUIRE(p.size() == 1);
  CHECK_THAT(p[0].str(), Catch::Contains("is not a kjosim study folder: it holds .bashrc"));
  CHECK(entries(home) == 1);
  std::ofstream(workDir() / "file") << "x\n";
  CHECK(studyFolderRefusal((workDir() / "file").string()) == "is a file, not a folder");
  fs::create_directory_symlink(home, workDir() / "link");
  CHECK_THAT(studyFolderRefusal((workDir() / "link").string()),
             Catch::StartsWith("is a symbolic link"));
  Problems q;
  CHECK_FALSE(writeStudyFolder((workDir() / "no" / "such").string(), kFiles, q));
  CHECK_THAT(q.at(0).str(), Catch::Contains("does not exist"));
  CHECK(studyFolderRefusal((workDir() / "empty-does-not-exist").string()).empty());
  CHECK(studyFolderRefusal((workDir() / "new" / "").string()).empty());
  CHECK_THAT(studyFolderRefusal((workDir() / "no" / "such").string()),
             Catch::StartsWith("cannot be made: its folder"));
}
