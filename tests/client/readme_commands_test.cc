// Runs the ```sh blocks of README.md and of the pages it leads to (docs/*.md, in name order)
// as a new user would: from a copy of the repository root, with the built `foid` on PATH, one
// block after the other (a block may read what an earlier one wrote). A block fails the test
// when any of its commands fails. Blocks that need more than this process may start (root,
// Docker, a daemon, a fresh machine) are listed in kSkippedBlocks with the reason; a ```sh
// block that is neither runnable nor listed fails too, so a new block has to be classified.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/run_command.h"
#include "tests/support/temp_directory.h"

namespace {

namespace fs = std::filesystem;

struct ShellBlock {
  int line = 0;      // of the opening fence in its file
  std::string text;  // the commands, as written
};

// The ```sh blocks of a Markdown text (other languages and plain ``` blocks are not commands
// to run: usage synopses, JSON, Python, MATLAB).
std::vector<ShellBlock> ShellBlocks(const std::string& markdown) {
  std::vector<ShellBlock> blocks;
  std::istringstream lines(markdown);
  std::string line;
  int number = 0;
  bool in_block = false;
  bool in_shell_block = false;
  while (std::getline(lines, line)) {
    ++number;
    if (line.rfind("```", 0) != 0) {
      if (in_shell_block) blocks.back().text += line + "\n";
      continue;
    }
    if (in_block) {
      in_block = in_shell_block = false;
    } else {
      in_block = true;
      in_shell_block = line == "```sh";
      if (in_shell_block) blocks.push_back({number, ""});
    }
  }
  return blocks;
}

// The foid commands that run in this process and need no daemon.
constexpr const char* kInProcessCommands[] = {"run", "model", "advise", "export", "plot", "report", "realize"};

// Each command of the block (comments and blank lines left out) is `foid` with one of
// kInProcessCommands.
bool RunsInProcess(const std::string& block) {
  std::istringstream lines(block);
  std::string line;
  bool any = false;
  while (std::getline(lines, line)) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::string program, command;
    if (!(words >> program)) continue;
    words >> command;
    if (program != "foid" || std::find(std::begin(kInProcessCommands), std::end(kInProcessCommands),
                                       command) == std::end(kInProcessCommands))
      return false;
    any = true;
  }
  return any;
}

struct SkippedBlock {
  const char* starts_with;  // the block's first command
  const char* reason;
};

constexpr SkippedBlock kSkippedBlocks[] = {
    {"bash examples/paper_demo.sh",
     "installs the dependencies as root, builds build-release and starts foidd; its in-process "
     "steps are the identification blocks run here, its daemon steps daemon_jobs_test's"},
    {"bash tests/run_all.sh", "is CI itself (.ci/run calls it): it builds and runs this test"},
    {"export CYCLONEDDS_URI", "starts foidd (the README's tour); DaemonJobs.* in "
     "tests/server/daemon_jobs_test.cc submits the same examples to a real foidd"},
    {"docker compose", "needs Docker and starts foidd in a container"},
    {"ip netns add", "needs root (network namespaces) and foidd; RemoteHosts.* runs the same"},
    {"bash .ci/install_dependencies.sh && cmake", "installs packages as root and the Python package "
     "into dist-packages (docs/python.md); python_test_install installs it the same way into a "
     "DESTDIR and imports it from there, and python/fresh_install_check.sh runs the line as "
     "written in a fresh container"},
};

const SkippedBlock* FindSkipped(const std::string& block) {
  for (const SkippedBlock& skipped : kSkippedBlocks)
    if (block.rfind(skipped.starts_with, 0) == 0) return &skipped;
  return nullptr;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The repository as a fresh checkout has it: no build trees, no git metadata, and none of the
// CSV files the README's commands write into examples/ (.gitignore), which a block must make
// before it reads them.
void CopyRepository(const fs::path& from, const fs::path& to) {
  for (const fs::directory_entry& entry : fs::directory_iterator(from)) {
    const std::string name = entry.path().filename().string();
    if (name == ".git" || name == ".cache" || name.rfind("build", 0) == 0) continue;
    fs::copy(entry.path(), to / name, fs::copy_options::recursive);
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(to / "examples"))
    if (entry.path().extension() == ".csv") fs::remove(entry.path());
}

// The Markdown files whose blocks run, as paths from the repository root: README.md first (a
// reader starts there), then docs/*.md by name.
std::vector<std::string> DocumentedFiles(const fs::path& root) {
  std::vector<std::string> docs;
  for (const fs::directory_entry& entry : fs::directory_iterator(root / "docs"))
    if (entry.path().extension() == ".md") docs.push_back("docs/" + entry.path().filename().string());
  std::sort(docs.begin(), docs.end());
  docs.insert(docs.begin(), "README.md");
  return docs;
}

std::string Quoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

TEST(ReadmeCommands, EveryInProcessShellBlockRunsAsWritten) {
  const std::vector<std::string> files = DocumentedFiles(FOID_SOURCE_DIR);
  ASSERT_TRUE(fs::is_regular_file(fs::path(FOID_SOURCE_DIR) / "README.md"));
  ASSERT_GE(files.size(), 2u) << "docs/*.md went missing";
  const foid::test_support::TempDirectory folder("foid-readme");
  const fs::path root = folder.path() / "repository";
  const fs::path bin = folder.path() / "bin";
  fs::create_directories(root);
  fs::create_directories(bin);
  CopyRepository(FOID_SOURCE_DIR, root);
  fs::create_symlink(FOID_CLI, bin / "foid");
  const std::string environment = "cd " + Quoted(root.string()) + " && PATH=" +
                                  Quoted(bin.string()) + ":\"$PATH\" OPENBLAS_NUM_THREADS=1 ";
  int ran = 0;
  for (const std::string& file : files) {
    for (const ShellBlock& block : ShellBlocks(ReadFile(fs::path(FOID_SOURCE_DIR) / file))) {
      const std::string where = file + ":" + std::to_string(block.line);
      if (const SkippedBlock* skipped = FindSkipped(block.text)) {
        std::cout << where << ": skipped, " << skipped->reason << "\n";
        continue;
      }
      EXPECT_TRUE(RunsInProcess(block.text))
          << where << ": this ```sh block is neither in-process foid commands nor in "
          << "kSkippedBlocks; run it here or list it with the reason\n" << block.text;
      if (!RunsInProcess(block.text)) continue;
      const foid::test_support::CommandOutcome outcome = foid::test_support::RunCommand(
          environment + "bash -e -o pipefail -c " + Quoted(block.text) + " 2>&1");
      EXPECT_EQ(outcome.exit_code, 0) << where << " failed:\n" << block.text << "---\n" << outcome.output;
      ++ran;
    }
  }
  EXPECT_GE(ran, 5) << "the in-process examples of the README and docs/ went missing";
}

// The classification itself: a foid command that needs a daemon is not in-process, and a
// comment or a blank line does not make a block runnable.
TEST(ReadmeCommands, TellsInProcessBlocksFromTheOthers) {
  EXPECT_TRUE(RunsInProcess("foid run examples/x.json --json > r.json   # a comment\n\nfoid export r.json\n"));
  EXPECT_FALSE(RunsInProcess("foid run x.json\nfoid submit x.json --wait\n"));
  EXPECT_FALSE(RunsInProcess("build/client/foid run x.json\n"));
  EXPECT_FALSE(RunsInProcess("# only a comment\n"));
  const std::vector<ShellBlock> blocks = ShellBlocks("text\n```sh\nfoid run a\n```\n```\nfoid submit b\n```\n"
                                                     "```json\n{}\n```\n```sh\nbash x.sh\n```\n");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].line, 2);
  EXPECT_EQ(blocks[0].text, "foid run a\n");
  EXPECT_EQ(blocks[1].text, "bash x.sh\n");
}

}  // namespace
