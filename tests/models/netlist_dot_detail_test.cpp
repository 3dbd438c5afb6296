// `scalempa netlist --dot --dot-detail`, run as a child process: the units diagram draws as many
// lanes and units as the design built (the netlist text's resources say how many) and every stage
// buffer with its depth (the netlist text's FIFO list), a variant's own stages when it is built;
// the modules diagram stays the block diagram; a bad value is one line, exit 2, nothing written.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/models/cli_harness.h"
#include "tests/models/dot_graph.h"

namespace scalempa {
namespace {
using namespace cli_harness;

struct Netlist {
  std::string text, dot;
};

Netlist netlist(const std::vector<std::string>& options) {
  TempDir dir("scalempa-dot-detail");
  std::vector<std::string> args{"netlist", config("drone"), "--dot", dir.str("design.dot")};
  args.insert(args.end(), options.begin(), options.end());
  const ProcResult r = scalempa(args);
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  return {r.out, slurp(dir.path() / "design.dot")};
}

// The netlist text's resources section: "  neighbor_search.lanes   2".
std::map<std::string, int> resources(const std::string& text) {
  const std::regex row(R"(  ([a-z_.]+) +(\d+)( .*)?)");
  std::map<std::string, int> out;
  bool in = false;
  for (const std::string& line : lines(text)) {
    if (line.rfind("resources (", 0) == 0) in = true;
    std::smatch m;
    if (in && std::regex_match(line, m, row)) out[m[1]] = std::stoi(m[2]);
  }
  return out;
}

// The netlist text's stage buffers, "owner.name" -> depth, its index runs
// ("ns_lane{0..1}_collect 2") spelled out; the top-level channels are left out.
std::map<std::string, int> stage_buffers(const std::string& text) {
  const std::regex owner(R"(  (\w+):)");
  const std::regex entry(R"(([\w{}.]+) (\d+))");
  const std::regex run(R"((\w*)\{(\d+)\.\.(\d+)\}(\w*))");
  std::map<std::string, int> out;
  std::string current;
  bool in = false;
  for (const std::string& line : lines(text)) {
    if (line.rfind("fifos (", 0) == 0) {
      in = true;
      continue;
    }
    if (!in) continue;
    if (line.empty()) break;
    std::smatch m;
    if (std::regex_match(line, m, owner)) {
      current = m[1];
      continue;
    }
    if (current == "channels") continue;
    for (std::sregex_iterator i(line.begin(), line.end(), entry), end; i != end; ++i) {
      const std::string name = (*i)[1];
      const int depth = std::stoi((*i)[2]);
      std::smatch r;
      if (!std::regex_match(name, r, run)) {
        out[current + "." + name] = depth;
        continue;
      }
      for (int k = std::stoi(r[2]); k <= std::stoi(r[3]); ++k)
        out[current + "." + r[1].str() + std::to_string(k) + r[4].str()] = depth;
    }
  }
  return out;
}

// The number of FIFOs the text's header counts ("fifos (25, ...") and its channels.
int fifo_count(const std::string& text) {
  std::smatch m;
  const std::regex header(R"(fifos \((\d+),)");
  return std::regex_search(text, m, header) ? std::stoi(m[1]) : -1;
}
int channel_count(const std::string& text) {
  int n = 0;
  bool in = false;
  for (const std::string& line : lines(text)) {
    if (line.rfind("channels (", 0) == 0) {
      in = true;
    } else if (in && line.empty()) {
      break;
    } else if (in) {
      ++n;
    }
  }
  return n;
}

bool is_fifo(const DotGraph::Node& n) {
  return n.attributes.find("shape=cds") != std::string::npos;
}

// Graphviz's dot as CMake found it (tests/CMakeLists.txt); empty if it was not installed then.
std::string dot_program() {
  const std::string dot = SCALEMPA_DOT;
  return !dot.empty() && access(dot.c_str(), X_OK) == 0 ? dot : "";
}

class DotDetailPresets : public ::testing::TestWithParam<std::string> {};

TEST_P(DotDetailPresets, DrawsTheBuiltLanesAndUnits) {
  const Netlist n = netlist({"--set", "architecture=" + GetParam()});
  const std::map<std::string, int> built = resources(n.text);
  ASSERT_TRUE(built.count("neighbor_search.lanes") && built.count("collision_check.units"))
      << n.text;
  const DotGraph g = parse_dot(n.dot);
  EXPECT_TRUE(g.balanced) << n.dot;
  const auto lanes = g.clusters_matching(R"(cluster_neighbor_search\.ns_lane\d+)");
  EXPECT_EQ(static_cast<int>(lanes.size()), built.at("neighbor_search.lanes")) << n.dot;
  for (const std::string& lane : lanes) {
    // lookup > collect > distance > finish, with a stage buffer before each but the first.
    int stages = 0, buffers = 0;
    for (const std::string& id : g.nodes_in(lane)) (is_fifo(g.nodes.at(id)) ? buffers : stages)++;
    EXPECT_EQ(stages, 4) << lane << " in\n" << n.dot;
    EXPECT_EQ(buffers, 3) << lane << " in\n" << n.dot;
    EXPECT_EQ(g.parent.at(lane), "cluster_neighbor_search");
  }
  EXPECT_EQ(static_cast<int>(g.nodes_in("cluster_neighbor_search.distance_units").size()),
            built.at("neighbor_search.distance_units"))
      << n.dot;
  const auto units = g.clusters_matching(R"(cluster_collision_check\.cc_unit\d+)");
  EXPECT_EQ(static_cast<int>(units.size()), built.at("collision_check.units")) << n.dot;
  for (const std::string& unit : units) {
    // The default drone's grid variant: kinematics > cells > collect > collector > load > sat.
    int stages = 0;
    for (const std::string& id : g.nodes_in(unit)) stages += !is_fifo(g.nodes.at(id));
    EXPECT_EQ(stages, 6) << unit << " in\n" << n.dot;
  }
}

INSTANTIATE_TEST_SUITE_P(Parallelism, DotDetailPresets,
                         ::testing::Values("scalempa-p1", "scalempa-p2", "scalempa-p8"));

TEST(NetlistDotDetail, P8AndP2Differ) {
  const Netlist p2 = netlist({"--set", "architecture=scalempa-p2"});
  const Netlist p8 = netlist({"--set", "architecture=scalempa-p8"});
  EXPECT_NE(p2.dot, p8.dot);
  EXPECT_LT(parse_dot(p2.dot).nodes.size(), parse_dot(p8.dot).nodes.size());
  // The default is the units diagram.
  EXPECT_EQ(p8.dot, netlist({"--set", "architecture=scalempa-p8", "--dot-detail", "units"}).dot);
}

TEST(NetlistDotDetail, EveryStageBufferIsANodeWithItsDepth) {
  // A changed depth and a variant with FIFOs of its own: the diagram follows the built design.
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"--set", "architecture.fifos.ns_collect=3"},
        std::vector<std::string>{"--set", "architecture.collision_check.variant=brute"},
        std::vector<std::string>{"--set", "architecture=scalempa-p8", "--set",
                                 "architecture.neighbor_search.variant=mbr_tree"}}) {
    const Netlist n = netlist(sets);
    const std::map<std::string, int> buffers = stage_buffers(n.text);
    EXPECT_EQ(static_cast<int>(buffers.size()), fifo_count(n.text) - channel_count(n.text))
        << n.text;
    const DotGraph g = parse_dot(n.dot);
    int fifo_nodes = 0;
    for (const auto& [id, node] : g.nodes) fifo_nodes += is_fifo(node);
    EXPECT_EQ(fifo_nodes, static_cast<int>(buffers.size())) << n.dot;
    for (const auto& [name, depth] : buffers) {
      ASSERT_TRUE(g.nodes.count(name)) << name << " missing in\n" << n.dot;
      const DotGraph::Node& node = g.nodes.at(name);
      EXPECT_TRUE(is_fifo(node)) << name;
      EXPECT_EQ(node.label, name.substr(name.find('.') + 1) + "\\ndepth " + std::to_string(depth));
      // In its module's cluster, or one of its lanes or units.
      EXPECT_EQ(node.cluster.rfind("cluster_" + name.substr(0, name.find('.')), 0), 0u)
          << name << " in " << node.cluster;
    }
  }
  EXPECT_NE(
      netlist({"--set", "architecture.fifos.ns_collect=3"}).dot.find("ns_lane0_collect\\ndepth 3"),
      std::string::npos);
}

TEST(NetlistDotDetail, AVariantsOwnStagesAppearWhenBuilt) {
  const DotGraph grid = parse_dot(netlist({}).dot);
  const DotGraph brute =
      parse_dot(netlist({"--set", "architecture.collision_check.variant=brute"}).dot);
  // The grid variant's gather is its own three stages; the built-in gather is one.
  EXPECT_TRUE(grid.nodes.count("collision_check.cc_unit0.cells"));
  EXPECT_FALSE(grid.nodes.count("collision_check.cc_unit0.gather"));
  EXPECT_TRUE(brute.nodes.count("collision_check.cc_unit0.gather"));
  EXPECT_FALSE(brute.nodes.count("collision_check.cc_unit0.cells"));
  // Validation is a stage only with re-execution.
  EXPECT_FALSE(grid.nodes.count("tree_refinement.tr.validate"));
  const DotGraph reexecute =
      parse_dot(netlist({"--set", "architecture.tree_refinement.reexecute=true"}).dot);
  EXPECT_TRUE(reexecute.nodes.count("tree_refinement.tr.validate"));
  EXPECT_EQ(reexecute.nodes.at("tree_refinement.tr.validate").cluster, "cluster_tree_refinement");
}

// The block diagram as it was before the units detail: the modules' boxes, the memories, an edge
// per channel writer and per link, all from the netlist text, and nothing else.
TEST(NetlistDotDetail, ModulesModeIsTheBlockDiagram) {
  const Netlist p2 = netlist({"--set", "architecture=scalempa-p2", "--dot-detail", "modules"});
  const Netlist p8 = netlist({"--set", "architecture=scalempa-p8", "--dot-detail", "modules"});
  EXPECT_EQ(p2.dot, p8.dot);  // it shows no parallelism
  EXPECT_EQ(p2.dot.find("subgraph"), std::string::npos) << p2.dot;
  const std::vector<std::string> dot = lines(p2.dot);
  ASSERT_GE(dot.size(), 5u);
  EXPECT_EQ(std::vector<std::string>(dot.begin(), dot.begin() + 4),
            (std::vector<std::string>{"digraph scalempa {", "  rankdir=LR;",
                                      "  node [fontname=\"Helvetica\", fontsize=10];",
                                      "  edge [fontname=\"Helvetica\", fontsize=9];"}));
  EXPECT_EQ(dot.back(), "}");
  // Every module of the text, as a box with its variant; then the memories; then the edges.
  const std::regex module(R"(  (\w+) +(\w+) +(\w+)( +-> .+)?)");
  std::vector<std::string> boxes;
  bool in = false;
  for (const std::string& line : lines(p2.text)) {
    if (line.rfind("modules (", 0) == 0) {
      in = true;
      continue;
    }
    if (in && line.empty()) break;
    std::smatch m;
    if (in && std::regex_match(line, m, module)) {
      boxes.push_back("  \"" + m[1].str() + "\" [shape=box, label=\"" + m[1].str() + "\\n" +
                      m[3].str() + "\"];");
    }
  }
  ASSERT_FALSE(boxes.empty()) << p2.text;
  EXPECT_EQ(std::vector<std::string>(dot.begin() + 4, dot.begin() + 4 + boxes.size()), boxes);
  for (std::size_t i = 4 + boxes.size(); i + 1 < dot.size(); ++i) {
    EXPECT_TRUE(
        std::regex_match(dot[i], std::regex(R"re(  "\w+" \[shape=cylinder, label=".*"\];)re")) ||
        std::regex_match(dot[i], std::regex(R"re(  "\w+" -> "\w+" \[.*\];)re")))
        << dot[i];
  }
  // The units diagram keeps those edges, between the same boxes.
  const std::string units = netlist({"--set", "architecture=scalempa-p2"}).dot;
  for (const std::string& line : dot) {
    if (line.find(" -> ") != std::string::npos) {
      EXPECT_NE(units.find(line + "\n"), std::string::npos) << line;
    }
  }
}

TEST(NetlistDotDetail, GraphvizRendersTheUnitsDiagram) {
  const std::string program = dot_program();
  if (program.empty()) {
    GTEST_SKIP() << "Graphviz's dot was not found when CMake configured the build (Debian "
                    "package graphviz, in scripts/packages.txt)";
  }
  for (const char* set :
       {"architecture=scalempa-p8", "architecture.collision_check.variant=mbr_tree"}) {
    TempDir dir("scalempa-dot-detail");
    const ProcResult r =
        scalempa({"netlist", config("drone"), "--set", set, "--dot", dir.str("design.dot")});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    const ProcResult svg =
        run_process({program, "-Tsvg", dir.str("design.dot"), "-o", dir.str("design.svg")});
    ASSERT_EQ(svg.exit_code, 0) << set << ": " << svg.describe();
    EXPECT_EQ(svg.err, "") << set;
    EXPECT_NE(slurp(dir.path() / "design.svg").find("<svg"), std::string::npos);
  }
}

TEST(NetlistDotDetail, BadValueIsOneLineAndWritesNothing) {
  TempDir dir("scalempa-dot-detail");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"netlist", config("drone"), "--dot", dir.str("design.dot"),
                                 "--dot-detail", "foo"},
        std::vector<std::string>{"netlist", config("drone"), "--dot-detail", "units"},
        std::vector<std::string>{"netlist", config("drone"), "--dot", dir.str("design.dot"),
                                 "--dot-detail"}}) {
    const ProcResult r = scalempa(args);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_EQ(error_line_problem(r.err, command_sources(args)), "") << r.err;
    EXPECT_NE(r.err.find("--dot-detail"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(entries(dir.path()), std::set<std::string>{});
  }
  const ProcResult r =
      scalempa({"netlist", config("drone"), "--dot", dir.str("design.dot"), "--dot-detail", "foo"});
  EXPECT_NE(r.err.find("modules or units"), std::string::npos) << r.err;
  // The help names the option, its values and its default.
  EXPECT_NE(scalempa({"netlist", "--help"}).out.find("--dot-detail modules|units"),
            std::string::npos);
}

}  // namespace
}  // namespace scalempa
