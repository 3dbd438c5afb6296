// The user docs (README.md and docs/**/*.md) as a newcomer reads them: a short README, no
// issue numbers or commit hashes, every relative link landing on a file (and heading) that
// exists, and the README's worked example printing what the README says it prints. The last is
// checked by scripts/update_docs.sh --check, the script that writes the example, so the test
// and the doc share one list of commands (the "$ " lines of the README's generated block) and
// one masking of host times.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using cli_harness::ProcOptions;
using cli_harness::ProcResult;
using cli_harness::run_process;
using cli_harness::TempDir;

// The source tree: the test binary knows its configs/ folder (SCALEMPA_CONFIGS).
fs::path source_dir() {
  return fs::path(SCALEMPA_CONFIGS).parent_path();
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// README.md and every .md under docs/, relative to the source tree, sorted.
std::vector<fs::path> doc_files() {
  const fs::path root = source_dir();
  std::vector<fs::path> out{"README.md"};
  for (const auto& e : fs::recursive_directory_iterator(root / "docs")) {
    if (e.is_regular_file() && e.path().extension() == ".md")
      out.push_back(fs::relative(e.path(), root));
  }
  std::sort(out.begin() + 1, out.end());
  return out;
}

// What a doc must not hold: "issue 12", "Issue #10", ... and words that look like commit hashes
// (7 to 40 lower-case hex digits, at least one digit and one letter). Words of exactly 16 hex
// digits are sweep point keys (FNV-1a 64, in the sweep tables under docs/results/), not commits.
std::vector<std::string> forbidden_words(const std::string& text) {
  std::vector<std::string> out;
  static const std::regex issue(R"(\bissue[ #]*[0-9]+)", std::regex::icase);
  for (std::sregex_iterator it(text.begin(), text.end(), issue), end; it != end; ++it)
    out.push_back(it->str());
  static const std::regex hex(R"(\b[0-9a-f]{7,40}\b)");
  for (std::sregex_iterator it(text.begin(), text.end(), hex), end; it != end; ++it) {
    const std::string w = it->str();
    const bool digit = std::any_of(w.begin(), w.end(), [](char c) { return std::isdigit(c); });
    const bool letter = std::any_of(w.begin(), w.end(), [](char c) { return std::isalpha(c); });
    if (digit && letter && w.size() != 16) out.push_back(w);
  }
  return out;
}

// GitHub's anchor for a heading: lower case, punctuation other than '-' and '_' dropped, spaces
// to '-'.
std::string anchor_of(const std::string& heading) {
  std::string out;
  for (unsigned char c : heading) {
    if (std::isalnum(c) || c == '-' || c == '_' || c >= 0x80)
      out += static_cast<char>(std::tolower(c));
    else if (c == ' ')
      out += '-';
  }
  return out;
}

std::set<std::string> anchors(const std::string& text) {
  std::set<std::string> out;
  std::istringstream in(text);
  bool fenced = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) fenced = !fenced;
    if (fenced || line.empty() || line[0] != '#') continue;
    const auto start = line.find_first_not_of('#');
    if (start == std::string::npos || line[start] != ' ') continue;
    out.insert(anchor_of(line.substr(start + 1)));
  }
  return out;
}

// The relative links of `text` ([label](target), outside code) that do not resolve from `dir`:
// a missing file, or a missing heading after '#'.
std::vector<std::string> broken_links(const fs::path& root, const fs::path& file,
                                      const std::string& text) {
  std::vector<std::string> out;
  static const std::regex link(R"(\]\(([^)\s]+)\))");
  std::istringstream in(text);
  bool fenced = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) fenced = !fenced;
    if (fenced) continue;
    for (std::sregex_iterator it(line.begin(), line.end(), link), end; it != end; ++it) {
      const std::string target = (*it)[1].str();
      if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0) continue;
      const auto hash = target.find('#');
      const std::string path = target.substr(0, hash);
      const std::string anchor = hash == std::string::npos ? "" : target.substr(hash + 1);
      const fs::path resolved = path.empty() ? root / file : root / file.parent_path() / path;
      if (!fs::exists(resolved)) {
        out.push_back(target + " (no such file)");
      } else if (!anchor.empty() && resolved.extension() == ".md" &&
                 anchors(read(resolved)).count(anchor) == 0) {
        out.push_back(target + " (no such heading)");
      }
    }
  }
  return out;
}

TEST(Docs, ReadmeIsAtMost300Lines) {
  const std::string readme = read(source_dir() / "README.md");
  ASSERT_FALSE(readme.empty());
  EXPECT_LE(std::count(readme.begin(), readme.end(), '\n'), 300)
      << "README.md is for what it is, set-up, the worked example and where to go next; the "
         "rest belongs in docs/";
}

TEST(Docs, TheScannerFindsIssueNumbersAndCommitHashes) {
  EXPECT_EQ(forbidden_words("as issue 12 says, and Issue #10"),
            (std::vector<std::string>{"issue 12", "Issue #10"}));
  EXPECT_EQ(forbidden_words("before commit e1910c6 and 184db1f0a2"),
            (std::vector<std::string>{"e1910c6", "184db1f0a2"}));
  // Numbers, words and sweep point keys pass.
  EXPECT_TRUE(forbidden_words("19349663 decade facade 929a7db09e7552a2 tissues 3").empty());
}

TEST(Docs, NoIssueNumbersOrCommitHashes) {
  for (const fs::path& f : doc_files()) {
    const auto words = forbidden_words(read(source_dir() / f));
    EXPECT_TRUE(words.empty()) << f.string() << " holds \"" << words.front()
                               << "\": user docs say what holds, not where it came from";
  }
}

TEST(Docs, TheLinkCheckerFindsMissingFilesAndHeadings) {
  TempDir dir("scalempa-docs");
  dir.write("a.md", "# A page\n\n## Two words\n");
  const std::string text =
      "[ok](a.md) [ok](a.md#two-words) [ok](#here) [ok](https://example.org/x)\n"
      "[bad](b.md) [bad](a.md#three)\n```\n[in code](c.md)\n```\n# Here\n";
  dir.write("index.md", text);
  EXPECT_EQ(broken_links(dir.path(), "index.md", text),
            (std::vector<std::string>{"b.md (no such file)", "a.md#three (no such heading)"}));
}

TEST(Docs, EveryRelativeLinkResolves) {
  for (const fs::path& f : doc_files()) {
    const auto broken = broken_links(source_dir(), f, read(source_dir() / f));
    for (const std::string& b : broken) ADD_FAILURE() << f.string() << ": link " << b;
  }
}

// scripts/update_docs.sh --check NAME: re-runs the block's commands, masks host times, compares.
ProcResult check_block(const std::string& name, const std::string& docs = "") {
  std::vector<std::string> argv{"/bin/bash", (source_dir() / "scripts/update_docs.sh").string(),
                                "--check", name};
  if (!docs.empty()) argv.insert(argv.end(), {"--docs", docs});
  argv.push_back(fs::path(cli_harness::binary()).parent_path().string());
  ProcOptions o;
  o.timeout_s = 300;
  return run_process(argv, o);
}

TEST(Docs, TheWorkedExamplePrintsWhatTheReadmeShows) {
  const auto r = check_block("worked-example");
  EXPECT_EQ(r.exit_code, 0) << r.describe() << "\n"
                            << r.out << r.err
                            << "run scripts/update_docs.sh to rewrite the README's worked example";
}

TEST(Docs, AWorkedExampleNumberThatChangedIsTheFirstDifferingLine) {
  // The README with one printed number changed: the check names that line, as doc and as now.
  TempDir dir("scalempa-docs");
  std::string readme = read(source_dir() / "README.md");
  const auto at = readme.find("  cycles: ");
  ASSERT_NE(at, std::string::npos) << "the worked example prints no cycles line";
  const auto digit = readme.find_first_of("0123456789", at);
  readme[digit] = readme[digit] == '9' ? '1' : static_cast<char>(readme[digit] + 1);
  const auto line_end = readme.find('\n', at);
  const std::string changed = readme.substr(at, line_end - at);
  dir.write("README.md", readme);

  const auto r = check_block("worked-example", dir.path().string());
  EXPECT_EQ(r.exit_code, 1) << r.describe() << r.out << r.err;
  EXPECT_NE(r.out.find("doc:    " + changed), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("now:    "), std::string::npos) << r.out;
  EXPECT_EQ(cli_harness::entries(dir.path()), (std::set<std::string>{"README.md"}))
      << "the check writes nothing";
}

}  // namespace
}  // namespace scalempa
