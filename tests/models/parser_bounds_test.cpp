// YAML and JSON inputs are read within bounds: an alias inside its own anchor, an alias bomb
// ("billion laughs"), nesting far deeper than any config and bytes that are not UTF-8 each end in
// one exit-2 line naming the file and line, within seconds, where they crashed, hung or were read
// as something else. Inputs are generated here, never stored.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "models/config/yaml_bounds.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"

namespace scalempa {
namespace {
using namespace cli_harness;
using Args = std::vector<std::string>;

#if defined(__SANITIZE_ADDRESS__)
constexpr double kQuick = 30;
#else
constexpr double kQuick = 5;
#endif

// A nine-level, nine-alias "billion laughs" config: about 400 bytes, 9^9 nodes when expanded.
std::string laughs() {
  std::string y = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'i'; ++c) {
    const char p = static_cast<char>(c - 1);
    y += std::string(1, c) + ": &" + c + " [";
    for (int k = 0; k < 9; ++k) y += std::string(k ? ", " : "") + "*" + p;
    y += "]\n";
  }
  return y;
}

std::string nested(const std::string& open, const std::string& close, int depth) {
  std::string s;
  s.reserve(static_cast<std::size_t>(depth) * (open.size() + close.size()));
  for (int i = 0; i < depth; ++i) s += open;
  for (int i = 0; i < depth; ++i) s += close;
  return s;
}

class ParserBounds : public ::testing::Test {
 protected:
  // Runs `args`, expects exit 2 with one error line starting "scalempa: error: " + `start`
  // and holding `has`, within kQuick seconds.
  void expect_refused(const Args& args, const std::string& start, const std::string& has) {
    const ProcResult r = scalempa(args, 20);
    SCOPED_TRACE(command_line(args));
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_LT(r.seconds, kQuick);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err.substr(0, 500);
    EXPECT_EQ(r.err.rfind("scalempa: error: " + start, 0), 0u) << r.err.substr(0, 500);
    EXPECT_NE(r.err.find(has), std::string::npos) << r.err.substr(0, 500);
  }
  TempDir dir_{"scalempa-parser-bounds"};
};

TEST_F(ParserBounds, YamlAliasInsideItsOwnAnchorIsRefused) {
  // Was a segfault (exit 139): the node graph is a cycle and the duplicate-key walk never ends.
  const std::string f = dir_.write("self.yaml", "planner:\n  stride: 2\nworkload: &x [1, *x]\n");
  expect_refused({"check-config", f}, f + ":3: ", "alias *x is inside its own anchor");
  const std::string m = dir_.write("selfmap.yaml", "workload: &w\n  tasks: 1\n  again: *w\n");
  expect_refused({"check-config", m}, m + ":3: ", "alias *w is inside its own anchor");
}

TEST_F(ParserBounds, YamlBillionLaughsIsRefusedQuickly) {
  // Was past 20 s in check-config.
  const std::string text = laughs();
  ASSERT_LT(text.size(), 600u);
  const std::string f = dir_.write("laughs.yaml", text);
  expect_refused({"check-config", f}, f + ":", "more than 100000 nodes once aliases are expanded");
}

TEST_F(ParserBounds, YamlAliasBombInASetIsRefused) {
  std::string v = "{a: &a [x, x, x, x, x, x, x, x, x]";
  for (char c = 'b'; c <= 'i'; ++c) {
    v += std::string(", ") + c + ": &" + c + " [";
    for (int k = 0; k < 9; ++k) v += std::string(k ? ", " : "") + "*" + static_cast<char>(c - 1);
    v += "]";
  }
  v += "}";
  expect_refused({"check-config", config("drone"), "--set", "workload=" + v},
                 "--set workload=", "workload: YAML refused: more than 100000 nodes");
}

TEST_F(ParserBounds, YamlDeepNestingIsRefusedNamingTheLine) {
  // Was "malformed YAML: bad file" (yaml-cpp's own recursion guard, with no word of depth).
  for (const int depth : {65, 3000, 100000}) {
    const std::string f = dir_.write("deep" + std::to_string(depth) + ".yaml",
                                     "planner:\n  x: " + nested("[", "]", depth) + "\n");
    expect_refused({"check-config", f}, f + ":2: ", "nested more than 64 levels deep");
  }
  // Block style, one level per line: the line named is the one that goes too deep.
  std::string block;
  for (int i = 0; i < 70; ++i) block += std::string(static_cast<std::size_t>(i) * 2, ' ') + "k:\n";
  const std::string b = dir_.write("block.yaml", block);
  expect_refused({"check-config", b}, b + ":65: ", "nested more than 64 levels deep");
}

TEST_F(ParserBounds, YamlFileThatIsNotUtf8IsRefused) {
  // A leading FF FE made yaml-cpp read the file as UTF-16: the config became empty, all defaults.
  const std::string bom = dir_.write("utf16.yaml", "\xff\xfeplanner:\n  stride: 3\n");
  expect_refused({"check-config", bom}, bom + ":1: ", "not UTF-8 text (byte \\xFF at offset 0)");
  const std::string mid = dir_.write("mid.yaml", "planner:\n  stride: 3\xff\n");
  expect_refused({"check-config", mid}, mid + ":2: ", "not UTF-8 text (byte \\xFF");
}

TEST(YamlBounds, AliasesWithinBoundsLoadAsBefore) {
  const YAML::Node n = load_yaml_bounded("a: &a [1, 2]\nb: *a\nc: &c {x: 1}\nd: *c\n", "t", true);
  EXPECT_EQ(n["b"].size(), 2u);
  EXPECT_EQ(n["d"]["x"].as<int>(), 1);
  // 64 levels are fine; the 65th is not.
  EXPECT_NO_THROW(load_yaml_bounded("k: " + nested("[", "]", 63), "t", true));
  EXPECT_THROW(load_yaml_bounded("k: " + nested("[", "]", 64), "t", true), InputError);
  // An expansion just under the bound loads; just over it does not.
  EXPECT_NO_THROW(load_yaml_bounded("a: &a [" + std::string("1") + "]\nb: [*a, *a]\n", "t", true));
  std::string big = "a: &a [";
  for (int i = 0; i < 999; ++i) big += "1, ";
  big += "1]\nb: [";
  for (int i = 0; i < 100; ++i) big += std::string(i ? ", " : "") + "*a";
  big += "]\n";  // 1 + 1001 + 1 + 100 * 1001 nodes > 100000
  EXPECT_THROW(load_yaml_bounded(big, "t", true), InputError);
}

TEST(YamlBounds, ShippedConfigsLoad) {
  for (const char* name : {"drone", "viperx300", "rozum", "baxter"}) {
    const ProcResult r = scalempa({"check-config", config(name)}, 20);
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  }
}

TEST_F(ParserBounds, JsonTaskFileNestedDeeplyIsRefused) {
  // 300,000 deep was a segfault in plan; 100,000 deep was accepted as far as the parser went.
  for (const int depth : {65, 100000, 300000}) {
    const std::string f = dir_.write(
        "deep" + std::to_string(depth) + ".json",
        "{\"format\": \"scalempa-tasks\",\n\"tasks\": " + nested("[", "]", depth) + "}\n");
    expect_refused({"plan", config("drone"), "--tasks", f, "--planner", "grid", "--report",
                    dir_.str("r.json")},
                   f + ":2: ", "JSON nested more than 64 levels deep");
    EXPECT_FALSE(fs::exists(dir_.str("r.json")));
  }
}

TEST_F(ParserBounds, JsonReportsNestedDeeplyAreRefused) {
  const std::string a = dir_.write("a.json", nested("{\"x\":", "}", 200000));
  const std::string b = dir_.write("b.json", "{}");
  expect_refused({"compare", a, b}, a + ":1: ", "JSON nested more than 64 levels deep");
}

TEST(JsonBounds, BracketsInStringsDoNotCount) {
  EXPECT_NO_THROW(check_json_depth("{\"s\": \"" + std::string(1000, '[') + "\\\"[\"}", "t"));
  EXPECT_NO_THROW(check_json_depth(nested("[", "]", 64), "t"));
  try {
    check_json_depth("[\n[\n" + nested("[", "]", 63), "t.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "t.json:3: JSON nested more than 64 levels deep");
  }
}

}  // namespace
}  // namespace scalempa
