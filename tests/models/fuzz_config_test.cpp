// Fuzz.ConfigsInProcess: the four run configs mutated through load_run_config(path, overrides)
// (--set overrides, the short config files' text, the resolved self-contained config as a tree
// and as text), each batch of cases in a forked child (fuzz_harness.h has the rules a case must
// keep).
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "fuzz_harness.h"
#include "models/config/json_writer.h"
#include "models/config/run_config.h"
#include "models/util/input_error.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using namespace cli_harness;
using namespace fuzz;

// The config cases, pure functions of the case index.

struct ConfigCase {
  int robot = 0;
  std::string text;  // empty: load the shipped config with `overrides`
  Overrides overrides;
  std::vector<std::string> set_args;
  std::string desc;
};

ConfigCase make_config_case(int i) {
  static const std::vector<std::string> raws = yaml_raw_values();
  Rng rng(kSeed, static_cast<std::uint64_t>(i));
  ConfigCase c;
  c.robot = static_cast<int>(rng.below(4));
  const RobotInputs& in = inputs()[static_cast<std::size_t>(c.robot)];
  const int mode = static_cast<int>(rng.below(10));
  if (mode < 3) {
    const int n = 1 + static_cast<int>(rng.below(3));
    for (int k = 0; k < n; ++k) {
      const std::string key = mutate_key(rng, in.keys);
      const std::string value = mutate_value(rng, key, in.resolved, raws);
      c.set_args.push_back(key + "=" + value);
      try {
        add_override(c.overrides, key + "=" + value);
      } catch (const InputError&) {
      }
    }
    c.desc = "load_run_config(configs/" + in.name + ".yaml) with";
    for (const auto& s : c.set_args) c.desc += " --set " + shell_quote(s);
  } else if (mode < 6) {
    const Mutated m = mutate_tree(
        rng, in.resolved, raws, [](const Json& j) { return to_yaml(j); }, true);
    c.text = m.text;
    c.desc = "resolved " + in.name + " config, " + m.desc;
    if (rng.chance(0.3)) {
      std::string d;
      c.text = mutate_text(rng, c.text, d);
      c.desc += "then " + d;
    }
  } else if (mode < 8) {
    std::string d;
    c.text = mutate_text(rng, in.config_text, d);
    c.desc = "configs/" + in.name + ".yaml text, " + d;
  } else {
    std::string d;
    c.text = mutate_text(rng, to_yaml(in.resolved), d);
    c.desc = "resolved " + in.name + " config text, " + d;
  }
  return c;
}

TEST_F(Fuzz, ConfigsInProcess) {
  (void)inputs();
  const TempDir dir("scalempa-fuzz-configs");
  const double start = now_s();
  const auto results = run_isolated(kConfigCases, [&](int i) -> Outcome {
    const ConfigCase c = make_config_case(i);
    const RobotInputs& in = inputs()[static_cast<std::size_t>(c.robot)];
    std::string path = in.config_path;
    if (!c.text.empty() || c.set_args.empty()) {
      path = dir.write("case-" + std::to_string(i) + ".yaml", c.text);
    }
    std::vector<std::string> sources = {path};
    for (const auto& s : c.set_args) sources.push_back("--set " + s);
    for (const auto& [k, v] : c.overrides) sources.push_back("--set " + k + "=" + v);
    try {
      // The overrides as the program passes them (a malformed one is the program's error too).
      Overrides o;
      for (const auto& s : c.set_args) add_override(o, s);
      load_run_config(path, o);
      std::error_code ec;
      if (path != in.config_path) fs::remove(path, ec);
      return {0, ""};
    } catch (const InputError& e) {
      std::error_code ec;
      if (path != in.config_path) fs::remove(path, ec);
      return judge_input_error(e.what(), sources);
    } catch (const std::exception& e) {
      return {2,
              std::string("not an InputError: ") + typeid(e).name() + ": " + printable(e.what())};
    } catch (...) {
      return {2, "an exception that is not a std::exception"};
    }
  });
  report(
      "configs in process", results,
      [&](int i) {
        const ConfigCase c = make_config_case(i);
        if (c.text.empty() && !c.set_args.empty()) return c.desc;
        const fs::path saved = failure_dir() / ("config-" + std::to_string(i) + ".yaml");
        std::ofstream(saved, std::ios::binary) << c.text;
        return c.desc + "\n  input saved: " + saved.string() + " (scalempa check-config " +
               saved.string() + ")";
      },
      now_s() - start);
}

}  // namespace
}  // namespace scalempa
