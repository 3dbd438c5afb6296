#pragma once
// The shared part of the seeded, deterministic fuzz test of bad input (issue 8): the suite's
// sizes and seed, the generator, the raw values and mutations the cases are made of, the forked
// runner that turns a crash or a hang into one failing case, the robots' inputs and the tallies.
// The tests themselves are fuzz_config_test.cpp, fuzz_task_set_test.cpp and
// fuzz_whole_command_test.cpp.
//
// Every in-process case must load, or throw InputError whose message is one non-empty line
// starting with a source (the file, "--set ...", or a config file it refers to) and ':'. Any
// other exception, a signal or a hang is a failure; the case's input is saved under
// $TMPDIR/scalempa-fuzz-failures/ and printed.
//
// Everything here is in a named namespace, not an anonymous one: the three test files share one
// Fuzz fixture class (GoogleTest requires one class per suite) and one tally, and the generators
// are defined once in the fuzz_*.cpp files beside this header.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "models/robot/robot.h"

namespace scalempa::fuzz {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// Fixed, so the suite is deterministic; SCALEMPA_FUZZ_SEED=N explores other cases by hand.
inline const std::uint64_t kSeed =
    std::getenv("SCALEMPA_FUZZ_SEED") ? std::strtoull(std::getenv("SCALEMPA_FUZZ_SEED"), nullptr, 0)
                                      : 0x5CA1E3A8u;
// SCALEMPA_FUZZ_SCALE=K runs K times as many cases of every kind (a campaign by hand: K = 10 is
// about 30,000 cases and 20 minutes on 2 cores); the suite runs K = 1.
inline const int kScale = std::getenv("SCALEMPA_FUZZ_SCALE")
                              ? std::max(1, std::atoi(std::getenv("SCALEMPA_FUZZ_SCALE")))
                              : 1;
inline const int kConfigCases = 1800 * kScale;
inline const int kTaskCases = 700 * kScale;
inline const int kCommandCases =
    300 * kScale;  // each one or two processes (run/plan + check-config)
inline const int kHostileCases = 300 * kScale;  // fuzz_hostile_test.cpp, one or two processes each
constexpr double kCaseTimeout = 10;             // in process, seconds per case
constexpr double kCommandTimeout = 20;          // per whole command
// A whole command must end within this, whatever its input (a hang is a failure, not a slow case).
constexpr double kHostileTimeout = 30;

inline const char* const kRobots[] = {"drone", "viperx300", "rozum", "baxter"};

// ---- a deterministic generator (splitmix64) -------------------------------------------------

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream) : s_(seed ^ (stream * 0x9E3779B97F4A7C15ull)) {
    next();
    next();
  }
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
  bool chance(double p) { return static_cast<double>(next() >> 11) / 9007199254740992.0 < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[below(v.size())];
  }

 private:
  std::uint64_t s_;
};

// ---- raw values (fuzz_raw_values.cpp) -------------------------------------------------------

std::vector<std::string> yaml_raw_values();
std::vector<std::string> json_raw_values();

// ---- tree and text mutations (fuzz_tree_mutation.cpp, fuzz_text_mutation.cpp) ---------------

// A number scaled or shifted, as text.
std::string scaled(Rng& rng, double x);

// Picks a path with every group (its first two components) equally likely, so the 27 rows of
// the SRAM table do not crowd out the rest.
std::string pick_spread(Rng& rng, const std::vector<std::string>& paths, char sep);

struct Mutated {
  std::string text;
  std::string desc;
};

// Applies 1-3 tree mutations to `j` and emits it with `emit`; `raws`: replacement texts.
Mutated mutate_tree(Rng& rng, Json j, const std::vector<std::string>& raws,
                    const std::function<std::string(const Json&)>& emit, bool yaml);

// Applies 1-2 byte or line mutations to `t`; appends what it did to `desc`.
std::string mutate_text(Rng& rng, std::string t, std::string& desc);

// ---- --set keys and values (fuzz_key_value_mutation.cpp) ------------------------------------

// A mutated key path: known, or a near miss.
std::string mutate_key(Rng& rng, const std::vector<std::string>& keys);

// A value of the right kind near the shipped one (so that more mutated commands run).
std::string plausible_value(Rng& rng, const std::string& key, const Json& resolved,
                            const std::vector<std::string>& raws);

std::string mutate_value(Rng& rng, const std::string& key, const Json& resolved,
                         const std::vector<std::string>& raws);

// ---- hostile inputs (fuzz_hostile_inputs.cpp) -----------------------------------------------

struct HostileText {
  std::string text, desc;
};

// A YAML value (flow, or block lines starting with a newline, to follow `key:`) that loops,
// explodes when expanded or nests deep.
HostileText yaml_bomb(Rng& rng);
// A JSON document nested deep.
HostileText json_bomb(Rng& rng);
// --set KEY=VALUE settings that multiply the work or memory of a run.
std::vector<std::string> growth_sets(Rng& rng);
// A --set value no key can mean: empty, not UTF-8, huge, several lines.
HostileText hostile_value(Rng& rng);

// ---- the in-process check (fuzz_isolation.cpp) ----------------------------------------------

struct Outcome {
  int kind = 2;  // 0 ok, 1 clean error, 2 failure
  std::string detail;
};

// An InputError message: one non-empty line starting with a source and ':'.
Outcome judge_input_error(const std::string& what, const std::vector<std::string>& sources);

// Runs `body` for every case in forked children; a case that kills its child or runs longer
// than kCaseTimeout is a failure of that case, and the next child goes on after it.
std::vector<Outcome> run_isolated(int n, const std::function<Outcome(int)>& body);

// ---- the shared inputs, made once before any fork (fuzz_inputs.cpp) -------------------------

struct RobotInputs {
  std::string name, config_path, config_text;
  Json resolved;                  // the resolved config, self-contained
  std::vector<std::string> keys;  // every key path (leaves and sections)
  Json tasks;                     // a generated task set
  std::unique_ptr<Robot> robot;   // for validate_tasks
};

// One per kRobots entry, in that order.
const std::vector<RobotInputs>& inputs();

// ---- tallies and failure reports (fuzz_report.cpp) ------------------------------------------

struct Tally {
  int cases = 0, ok = 0, clean = 0, failures = 0;
  void add(const Tally& t) {
    cases += t.cases;
    ok += t.ok;
    clean += t.clean;
    failures += t.failures;
  }
  std::string line(const std::string& what) const {
    return what + ": " + std::to_string(cases) + " cases, " + std::to_string(ok) + " ok, " +
           std::to_string(clean) + " clean errors, " + std::to_string(failures) + " failures";
  }
};

// The whole suite's tally and time, over all three tests.
Tally& total();
double& total_seconds();

// Where a failing case's input is saved.
fs::path failure_dir();

// `s` with newlines and non-ASCII bytes escaped, cut after `limit` characters.
std::string printable(const std::string& s, std::size_t limit = 300);

class Fuzz : public ::testing::Test {
 protected:
  static void TearDownTestSuite() {
    std::printf("%s (%.1f s)\n", total().line("fuzz").c_str(), total_seconds());
  }

  // Tallies `results`, prints every failure with how to reproduce it, and fails the test.
  static void report(const std::string& what, const std::vector<Outcome>& results,
                     const std::function<std::string(int)>& reproduce, double seconds);
};

}  // namespace scalempa::fuzz
