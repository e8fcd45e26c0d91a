// The fuzz target of the emitted scripts' quoting (`kjosim-cli study --emit`, app/
// study_scripts.h): any study name, output folder, binary path, host list and --sbatch value
// in; every script that is emitted must pass `bash -n`, and, run with stub commands in place of
// kjosim-cli, sbatch, parallel and seq (PATH holds nothing else), must run exactly the commands
// it was written to run, with the folder and the binary as the very words given: no other
// command, no argument split or joined. A refused input is fine; a violated property aborts.
//
// The input: up to five fields separated by NUL bytes (name, folder suffix, binary name,
// hosts, --sbatch comment value).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "fuzz_targets.h"
#include "study_scripts.h"

extern char** environ;

namespace kjosim::fuzz {
namespace {

namespace fs = std::filesystem;

void require(bool condition, const std::string& what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz property violated: %s\n", what.c_str());
    std::abort();
  }
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

void put(const fs::path& p, const std::string& text, bool executable) {
  std::ofstream(p, std::ios::binary) << text;
  if (executable) fs::permissions(p, fs::perms::owner_all);
}

const fs::path& workDir() {
  static const fs::path dir = [] {
    std::string tmpl = (fs::temp_directory_path() / "kjosim-fuzz-emit-XXXXXX").string();
    require(::mkdtemp(tmpl.data()) != nullptr, "mkdtemp");
    return fs::path(tmpl);
  }();
  return dir;
}

/// Runs /bin/bash with `args` and exactly `env`, in `cwd`; its exit code (-1 if killed after
/// 10 s: no script of ours waits on anything).
int runBash(const std::vector<std::string>& args, const std::vector<std::string>& env,
            const fs::path& cwd) {
  std::vector<char*> argv{const_cast<char*>("/bin/bash")}, envp;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const std::string old_cwd = fs::current_path().string();
  fs::current_path(cwd);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, "/bin/bash", &actions, nullptr, argv.data(), envp.data());
  fs::current_path(old_cwd);
  posix_spawn_file_actions_destroy(&actions);
  require(spawned == 0, "posix_spawn /bin/bash");
  int status = 0;
  for (int waited_ms = 0;; waited_ms += 5) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (waited_ms > 10000) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// A stub command: appends its name and arguments to $KJOSIM_FUZZ_LOG, one record a call
/// (fields ended by NUL, the record by a newline after a NUL), and prints `output`.
std::string stub(const std::string& name, const std::string& output) {
  return "#!/bin/bash\n{ printf '%s\\0' " + name +
         " \"$@\"; printf '\\n'; } >>\"$KJOSIM_FUZZ_LOG\"\n" + output;
}

std::vector<std::string> record(std::initializer_list<std::string> words) {
  return words;
}

/// The calls logged, each as its words.
std::vector<std::vector<std::string>> calls(const fs::path& log) {
  std::vector<std::vector<std::string>> out;
  const std::string text = slurp(log);
  std::vector<std::string> current;
  std::string word;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\0') {
      current.push_back(word);
      word.clear();
    } else if (text[i] == '\n' && word.empty() && i > 0 && text[i - 1] == '\0') {
      out.push_back(current);
      current.clear();
    } else {
      word += text[i];
    }
  }
  return out;
}

std::string describe(const std::vector<std::vector<std::string>>& got) {
  std::string s;
  for (const auto& c : got) {
    s += "\n  call:";
    for (const auto& w : c) s += " [" + w + "]";
  }
  return s;
}

/// Lines before "set -euo pipefail" are all comments, and `sbatch_lines` of them #SBATCH lines.
void requireHeader(const std::string& text, int sbatch_lines, const std::string& name) {
  const auto body = text.find("\nset -euo pipefail\n");
  require(body != std::string::npos, name + ": no 'set -euo pipefail' line");
  int count = 0;
  std::size_t start = 0;
  while (start < body) {
    const auto end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    require(!line.empty() && line[0] == '#', name + ": a header line that is not a comment");
    if (line.rfind("#SBATCH ", 0) == 0) ++count;
    start = end + 1;
  }
  require(count == sbatch_lines, name + ": " + std::to_string(count) + " #SBATCH lines, not " +
                                     std::to_string(sbatch_lines));
}

void checkKind(const std::string& kind, const std::vector<std::string>& field) {
  const fs::path case_dir = workDir() / "case";
  fs::remove_all(case_dir);
  const fs::path bin = case_dir / "bin", scripts = case_dir / "scripts", run = case_dir / "run";
  for (const auto& p : {bin, scripts, run}) fs::create_directories(p);
  std::string cli_name = "k" + field[2].substr(0, 200);
  for (char& c : cli_name)
    if (c == '/') c = '_';
  const std::string cli = (bin / cli_name).string();
  const std::string dir =
      fs::path((case_dir / ("d" + field[1])).string()).lexically_normal().string();

  Study study;
  study.name = field[0];
  study.members = 4;
  cli::EmitOptions o;
  o.kind = kind;
  o.shards = 2;
  if (!field[4].empty()) o.sbatch.push_back("comment=" + field[4]);
  if (kind == "parallel") o.hosts = field[3];
  Problems problems;
  const auto emitted = cli::studyScripts(o, study, cli, dir, 1, problems);
  if (!emitted) {
    require(!problems.empty(), kind + ": refused without a reason");
    return;
  }
  const fs::path log = case_dir / "calls.log";
  put(bin / cli_name, stub("kjosim-cli", ""), true);
  put(bin / "sbatch", stub("sbatch", "echo 4242\n"), true);
  put(bin / "parallel", stub("parallel", ""), true);
  put(bin / "seq", "#!/bin/bash\nfor ((i = $1; i <= $2; i++)); do echo $i; done\n", true);
  put(case_dir / "bash_env",
      "command_not_found_handle() { printf 'UNEXPECTED %s\\n' \"$1\" >>\"" +
          (case_dir / "unexpected").string() + "\"; return 127; }\n",
      false);
  const std::vector<std::string> env = {"PATH=" + bin.string(), "KJOSIM_FUZZ_LOG=" + log.string(),
                                        "BASH_ENV=" + (case_dir / "bash_env").string(),
                                        "SLURM_ARRAY_TASK_ID=1"};
  for (const auto& f : emitted->files) {
    const fs::path path = scripts / f.name;
    put(path, f.text, f.executable);
    require(runBash({"-n", path.string()}, env, run) == 0, kind + ": bash -n fails on " + f.name);
  }
  using Calls = std::vector<std::vector<std::string>>;
  auto expectRun = [&](const std::string& script, const Calls& expected) {
    fs::remove(log);
    const int code = runBash({(scripts / script).string()}, env, run);
    const Calls got = calls(log);
    require(code == 0, kind + ": " + script + " exits " + std::to_string(code) + describe(got));
    require(got == expected, kind + ": " + script + " ran other commands:" + describe(got));
  };
  const std::string merge_words = "study-merge";
  const Calls merge = {record(
      {"kjosim-cli", merge_words, dir + "/shards/1", dir + "/shards/2", "--out", dir + "/merged"})};
  if (kind == "slurm") {
    requireHeader(slurp(scripts / "study.sbatch"), field[4].empty() ? 6 : 7, "study.sbatch");
    requireHeader(slurp(scripts / "merge.sbatch"), field[4].empty() ? 5 : 6, "merge.sbatch");
    expectRun("study.sbatch", {record({"kjosim-cli", "study", dir + "/study.json", "--shard", "1/2",
                                       "--jobs", "1", "--out", dir + "/shards/1"})});
    expectRun("merge.sbatch", merge);
    expectRun(
        "submit.sh",
        {record({"sbatch", "--parsable", dir + "/study.sbatch"}),
         record({"sbatch", "--parsable", "--dependency=afterok:4242", dir + "/merge.sbatch"})});
  } else {
    std::vector<std::string> words = {
        "parallel", "--joblog", dir + "/parallel.joblog", "--halt", "now,fail=1", "--jobs", "100%"};
    if (!o.hosts.empty()) words.insert(words.end(), {"--sshlogin", o.hosts});
    words.insert(words.end(), {"-q", cli, "study", dir + "/study.json", "--shard", "{}/2", "--jobs",
                               "1", "--out", dir + "/shards/{}", ":::", "1", "2"});
    Calls expected = {words};
    expected.insert(expected.end(), merge.begin(), merge.end());
    expectRun("parallel.sh", expected);
  }
  require(!fs::exists(case_dir / "unexpected"),
          kind + ": a command not ours was looked up: " + slurp(case_dir / "unexpected"));
  require(fs::is_empty(run), kind + ": a script made a file in its working folder");
}

}  // namespace

int emitTarget(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> field(5);
  std::size_t k = 0;
  for (std::size_t i = 0; i < size && k < field.size(); ++i) {
    if (data[i] == 0)
      ++k;
    else
      field[k] += static_cast<char>(data[i]);
  }
  checkKind("slurm", field);
  checkKind("parallel", field);
  return 0;
}

}  // namespace kjosim::fuzz
