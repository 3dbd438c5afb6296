// `scalempa netlist`, run as a child process: the text names the built design's modules,
// variants, memories and channels (depths following --set), --dot writes a diagram Graphviz
// accepts with an edge per channel writer, and bad input is rejected as check-config rejects it.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {
using namespace cli_harness;

const char* const kChannels[] = {"batch_go",   "search_jobs", "extensions",
                                 "refinement", "cc_requests", "cc_responses"};
const char* const kMemories[] = {"exploration_tree_memory", "multires_hash_grid_memory",
                                 "obstacle_hash_grid_memory", "obstacle_obb_memory"};

// Line by line rather than with std::regex::multiline, whose support varies between libraries.
bool has_line(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  for (const std::string& line : lines(text))
    if (std::regex_match(line, re)) return true;
  return false;
}

// Graphviz's dot as CMake found it (tests/CMakeLists.txt); empty if it was not installed then.
std::string dot_program() {
  const std::string dot = SCALEMPA_DOT;
  return !dot.empty() && access(dot.c_str(), X_OK) == 0 ? dot : "";
}

TEST(NetlistCli, DefaultDroneDesign) {
  const ProcResult r = scalempa({"netlist", config("drone")});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(r.err, "");
  for (const auto& [module, variant] :
       std::vector<std::pair<std::string, std::string>>{{"sampling", "lfsr"},
                                                        {"neighbor_search", "grid"},
                                                        {"grid_search_engine", "multires"},
                                                        {"collision_check", "grid"},
                                                        {"tree_refinement", "speculative"}}) {
    EXPECT_TRUE(has_line(r.out, "  " + module + " +\\w+ +" + variant + "( +-> .+)?"))
        << module << " " << variant << " in:\n"
        << r.out;
  }
  for (const char* m : kMemories) {
    EXPECT_TRUE(has_line(r.out, std::string("  ") + m +
                                    " +\\d+ ports?, latency \\d+: \\w+ \\d+ x \\d+ b "
                                    "\\(\\d+\\.\\d KB\\).*"))
        << m << " in:\n"
        << r.out;
  }
  for (const char* c : kChannels) {
    EXPECT_TRUE(has_line(r.out, std::string("  ") + c + " +\\d+ x \\d+ b +.+ -> \\w+"))
        << c << " in:\n"
        << r.out;
  }
  EXPECT_TRUE(has_line(r.out, "  total +\\d+\\.\\d+ +\\d+ +\\d+ +\\d+ +\\d+\\.\\d")) << r.out;
}

TEST(NetlistCli, ChannelDepthsFollowTheConfig) {
  const ProcResult r =
      scalempa({"netlist", config("drone"), "--set", "architecture.fifos.search_jobs=7"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_TRUE(has_line(r.out, "  search_jobs +7 x .*")) << r.out;
  // The FIFO list holds the channel too, with the same depth.
  EXPECT_TRUE(has_line(r.out, "    (.*, )?search_jobs 7(,.*)?")) << r.out;
}

TEST(NetlistCli, BruteCollisionCheckBuildsNoObstacleHashGrid) {
  const ProcResult r =
      scalempa({"netlist", config("drone"), "--set", "architecture.collision_check.variant=brute"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_TRUE(has_line(r.out, "  collision_check +\\w+ +brute( +-> .+)?")) << r.out;
  EXPECT_EQ(r.out.find("obstacle_hash_grid_memory"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("obstacle_obb_memory"), std::string::npos) << r.out;
}

TEST(NetlistCli, DotHasEveryPartAndAnEdgePerChannelWriter) {
  TempDir dir("scalempa-netlist");
  const std::string dot = dir.str("design.dot");
  const ProcResult r = scalempa({"netlist", config("drone"), "--dot", dot});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{"design.dot"});
  const std::string text = slurp(dot);
  EXPECT_EQ(text.rfind("digraph ", 0), 0u) << text;
  // Every channel of the text, from each of its writers to its reader.
  const std::regex channel("  (\\w+) +(\\d+) x \\d+ b +(.+) -> (\\w+)");
  int channels = 0;
  for (const std::string& line : lines(r.out)) {
    std::smatch m;
    if (!std::regex_match(line, m, channel)) continue;
    ++channels;
    std::istringstream writers(m[3].str());
    for (std::string w; std::getline(writers >> std::ws, w, ',');) {
      const std::string edge = "  \"" + w + "\" -> \"" + m[4].str() + "\" [label=\"" + m[1].str() +
                               " (" + m[2].str() + ")\"];\n";
      EXPECT_NE(text.find(edge), std::string::npos) << edge << "in:\n" << text;
    }
  }
  EXPECT_EQ(channels, 6) << r.out;
  for (const char* m : kMemories) {
    EXPECT_TRUE(has_line(text, std::string("  \"") + m + "\" \\[shape=cylinder, .*")) << text;
    EXPECT_TRUE(has_line(text, std::string("  \"\\w+\" -> \"") + m + "\" \\[style=dashed\\];"))
        << m << " has no module linking it in:\n"
        << text;
  }
  // The text on stdout is the same with or without --dot.
  EXPECT_EQ(r.out, scalempa({"netlist", config("drone")}).out);
}

TEST(NetlistCli, GraphvizRendersTheDot) {
  const std::string program = dot_program();
  if (program.empty()) {
    GTEST_SKIP() << "Graphviz's dot was not found when CMake configured the build (Debian "
                    "package graphviz, in scripts/packages.txt)";
  }
  TempDir dir("scalempa-netlist");
  const std::string dot = dir.str("design.dot");
  ASSERT_EQ(scalempa({"netlist", config("drone"), "--dot", dot}).exit_code, 0);
  const ProcResult r = run_process({program, "-Tsvg", dot, "-o", dir.str("design.svg")});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(r.err, "");
  EXPECT_NE(slurp(dir.path() / "design.svg").find("<svg"), std::string::npos);
}

TEST(NetlistCli, BadKeyIsOneLineAndWritesNoDot) {
  TempDir dir("scalempa-netlist");
  const std::vector<std::string> args{"netlist", config("drone"),
                                      "--dot",   dir.str("design.dot"),
                                      "--set",   "architecture.fifos.serch_jobs=7"};
  const ProcResult r = scalempa(args);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(error_line_problem(r.err, command_sources(args)), "") << r.err;
  EXPECT_NE(r.err.find("architecture.fifos.serch_jobs: unknown key"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{});
  // The same line as check-config's.
  const ProcResult c =
      scalempa({"check-config", config("drone"), "--set", "architecture.fifos.serch_jobs=7"});
  EXPECT_EQ(r.err, c.err);
}

TEST(NetlistCli, BadConfigFileWritesNoDot) {
  TempDir dir("scalempa-netlist");
  const std::string cfg = dir.write("bad.yaml", "robot: drone\narchitecture:\n  parallelsm: 4\n");
  const std::vector<std::string> args{"netlist", cfg, "--dot", dir.str("design.dot")};
  const ProcResult r = scalempa(args);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(error_line_problem(r.err, command_sources(args)), "") << r.err;
  EXPECT_NE(r.err.find("bad.yaml:3: architecture.parallelsm: unknown key"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(entries(dir.path()), std::set<std::string>{"bad.yaml"});
}

TEST(NetlistCli, BadArguments) {
  ProcResult r = scalempa({"netlist"});
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(r.err, "scalempa: error: netlist: expects one config file\n");
  r = scalempa({"netlist", config("drone"), "--svg", "x.svg"});
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(error_line_problem(r.err, command_sources({"netlist", "--svg"})), "") << r.err;
}

}  // namespace
}  // namespace scalempa
