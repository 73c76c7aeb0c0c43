// Every relative link of README.md, docs/*.md and bench/results.md leads somewhere: the path,
// taken from the linking file's folder, names a file or folder of the repository, and a
// #anchor names a heading of the Markdown file it points into, by GitHub's rule for heading
// anchors. Links inside code (``` blocks and `spans`) are text, not links; links with a scheme
// (https:, mailto:) leave the repository and are not followed.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The lines of a Markdown text outside ``` blocks, with their numbers.
std::vector<std::pair<int, std::string>> ProseLines(const std::string& markdown) {
  std::vector<std::pair<int, std::string>> prose;
  std::istringstream lines(markdown);
  std::string line;
  int number = 0;
  bool in_block = false;
  while (std::getline(lines, line)) {
    ++number;
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block;
      continue;
    }
    if (!in_block) prose.emplace_back(number, line);
  }
  return prose;
}

// Code points that GitHub's anchor rule drops besides ASCII punctuation: the non-letter
// symbols these pages use in headings (Latin-1 signs such as § and ×, dashes and quotes,
// arrows, mathematical operators, box drawing and dingbats). Letters such as α are kept.
bool IsDroppedSymbol(char32_t c) {
  if (c >= 0xA1 && c <= 0xBF) return c != 0xAA && c != 0xB2 && c != 0xB3 && c != 0xB9 && c != 0xBA;
  return c == 0xD7 || c == 0xF7 || (c >= 0x2000 && c <= 0x206F) || (c >= 0x2190 && c <= 0x23FF) ||
         (c >= 0x2500 && c <= 0x27BF);
}

// GitHub's anchor of a heading's text: lowercase, spaces to '-', punctuation dropped except
// '-' and '_' (so `--what`, "§1" and "(JSON)" lose their marks, not their words).
std::string HeadingAnchor(const std::string& heading) {
  std::string anchor;
  for (std::size_t i = 0; i < heading.size();) {
    const unsigned char c = static_cast<unsigned char>(heading[i]);
    if (c < 0x80) {
      if (std::isalnum(c) || c == '-' || c == '_') anchor += static_cast<char>(std::tolower(c));
      else if (c == ' ') anchor += '-';
      ++i;
      continue;
    }
    const std::size_t length = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
    char32_t code = length == 1 ? c : c & (0x7F >> length);
    for (std::size_t k = 1; k < length && i + k < heading.size(); ++k)
      code = (code << 6) | (static_cast<unsigned char>(heading[i + k]) & 0x3F);
    if (!IsDroppedSymbol(code)) anchor += heading.substr(i, length);
    i += length;
  }
  return anchor;
}

// The anchors of a Markdown text's headings; a repeated one gets -1, -2, … as on GitHub.
std::set<std::string> HeadingAnchors(const std::string& markdown) {
  std::set<std::string> anchors;
  std::map<std::string, int> seen;
  for (const auto& [number, line] : ProseLines(markdown)) {
    const std::size_t hashes = line.find_first_not_of('#');
    if (hashes == 0 || hashes > 6 || hashes == std::string::npos || line[hashes] != ' ') continue;
    std::string text = line.substr(hashes + 1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '#')) text.pop_back();
    const std::string anchor = HeadingAnchor(text);
    const int repeat = seen[anchor]++;
    anchors.insert(repeat == 0 ? anchor : anchor + "-" + std::to_string(repeat));
  }
  return anchors;
}

struct Link {
  int line = 0;
  std::string target;  // as written: path, path#anchor or #anchor
};

// The targets of the inline links and images ([text](target), ![alt](target)) of a Markdown
// text, outside code.
std::vector<Link> Links(const std::string& markdown) {
  std::vector<Link> links;
  for (const auto& [number, line] : ProseLines(markdown)) {
    std::string prose;
    bool in_code = false;
    for (const char c : line) {
      if (c == '`') in_code = !in_code;
      else if (!in_code) prose += c;
    }
    for (std::size_t at = prose.find("]("); at != std::string::npos; at = prose.find("](", at + 2)) {
      const std::size_t end = prose.find_first_of(") ", at + 2);
      if (end == std::string::npos) continue;
      links.push_back({number, prose.substr(at + 2, end - at - 2)});
    }
  }
  return links;
}

bool HasScheme(const std::string& target) {
  const std::size_t colon = target.find(':');
  return colon != std::string::npos &&
         std::all_of(target.begin(), target.begin() + static_cast<std::ptrdiff_t>(colon),
                     [](char c) { return std::isalpha(static_cast<unsigned char>(c)); });
}

// The pages whose links are checked, as paths from the repository root.
std::vector<std::string> CheckedFiles(const fs::path& root) {
  std::vector<std::string> files = {"README.md", "bench/results.md"};
  for (const fs::directory_entry& entry : fs::directory_iterator(root / "docs"))
    if (entry.path().extension() == ".md") files.push_back("docs/" + entry.path().filename().string());
  std::sort(files.begin() + 2, files.end());
  return files;
}

TEST(DocLinks, EveryRelativeLinkNamesAFileAndAHeading) {
  const fs::path root = FOID_SOURCE_DIR;
  const std::vector<std::string> files = CheckedFiles(root);
  ASSERT_GE(files.size(), 3u) << "docs/*.md went missing";
  int checked = 0;
  for (const std::string& file : files) {
    ASSERT_TRUE(fs::is_regular_file(root / file)) << file;
    for (const Link& link : Links(ReadFile(root / file))) {
      const std::string where = file + ":" + std::to_string(link.line) + ": (" + link.target + ")";
      if (HasScheme(link.target)) continue;
      const std::size_t hash = link.target.find('#');
      const std::string path = link.target.substr(0, hash);
      const fs::path resolved =
          path.empty() ? root / file : (root / file).parent_path() / path;
      ++checked;
      if (!fs::exists(resolved)) {
        ADD_FAILURE() << where << ": no file " << fs::relative(resolved.lexically_normal(), root).string();
        continue;
      }
      if (hash == std::string::npos) continue;
      const std::string anchor = link.target.substr(hash + 1);
      if (resolved.extension() != ".md") {
        ADD_FAILURE() << where << ": an anchor into a file that is not Markdown";
        continue;
      }
      const std::set<std::string> anchors = HeadingAnchors(ReadFile(resolved));
      EXPECT_TRUE(anchors.count(anchor) == 1)
          << where << ": no heading with the anchor #" << anchor << " in "
          << fs::relative(resolved.lexically_normal(), root).string();
    }
  }
  EXPECT_GE(checked, 50) << "the pages' links went missing";
}

// The anchor rule and the link reader themselves, on the cases these pages have.
TEST(DocLinks, ReadsLinksAndAnchorsAsGitHubDoes) {
  EXPECT_EQ(HeadingAnchor("Job spec (JSON)"), "job-spec-json");
  EXPECT_EQ(HeadingAnchor("1. The numerical pipeline"), "1-the-numerical-pipeline");
  EXPECT_EQ(HeadingAnchor("The store (SQLite schema, version 5)"), "the-store-sqlite-schema-version-5");
  EXPECT_EQ(HeadingAnchor("bench/compare: the last run"), "benchcompare-the-last-run");
  EXPECT_EQ(HeadingAnchor("The workers' memory limit"), "the-workers-memory-limit");
  EXPECT_EQ(HeadingAnchor("`foid_wait` — exit codes"), "foid_wait--exit-codes");
  EXPECT_EQ(HeadingAnchor("α = 0.9 × 2"), "α--09--2");
  EXPECT_EQ(HeadingAnchors("# A\n## A\n```\n# B\n```\n### C #\n"),
            (std::set<std::string>{"a", "a-1", "c"}));
  const std::vector<Link> links =
      Links("see [a](docs/a.md#x) and ![f](figures/f.svg)\n`[not](code.md)` [b](#y \"title\")\n"
            "```\n[c](in_block.md)\n```\n[w](https://example.org)\n");
  ASSERT_EQ(links.size(), 4u);
  EXPECT_EQ(links[0].target, "docs/a.md#x");
  EXPECT_EQ(links[1].target, "figures/f.svg");
  EXPECT_EQ(links[2].target, "#y");
  EXPECT_EQ(links[2].line, 2);
  EXPECT_TRUE(HasScheme(links[3].target));
  EXPECT_FALSE(HasScheme("docs/a.md#x:y"));
}

}  // namespace
