// Fuzz.HostileCommands: whole commands fed what a hostile user would feed them (the inputs are
// in fuzz_hostile_inputs.cpp): YAML alias loops, alias bombs and deep nesting in configs and
// sweeps; task files and reports nested deep; settings that multiply a run's work or memory;
// output paths that name one file twice, name an input, or are symlinks; empty, non-UTF-8 and
// huge --set values; outputs written with the file size limited as on a full disk.
//
// Every command must end within kHostileTimeout with exit 0 or 2. On exit 2: one line in the
// promised form, of at most kMaxErrorLine bytes, and every file of its folder as it was. On exit
// 0: every input as it was, every symlink still a link to where it pointed, every output a whole
// file at the end of its links, and nothing else new.
#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "fuzz_harness.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using namespace cli_harness;
using namespace fuzz;

// A value is quoted to at most ~200 characters; the rest of a line is a source and a reason.
constexpr std::size_t kMaxErrorLine = 1000;

struct HostileCase {
  std::string kind;  // the class of input, for the tallies
  std::vector<std::string> args;
  std::vector<std::string> check_args;  // check-config on the same config and --set (or empty)
  std::vector<std::string> outputs;     // output paths as given
  std::string report;                   // the output that is a JSON report (or empty)
  bool must_fail = false;               // exit 0 would be a wrong answer
  std::string must_name;                // an exit-2 line must hold this
  std::string allowed_new;              // a folder the command may create (a sweep's)
  long long file_limit = -1;            // >= 0: RLIMIT_FSIZE of the command (a full disk)
  std::string desc;
};

// What a folder holds: each entry's kind and content (a link's target, a file's bytes).
using Snapshot = std::map<std::string, std::string>;

Snapshot snapshot(const fs::path& dir) {
  Snapshot s;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const std::string rel = it->path().lexically_relative(dir).string();
    const fs::file_status st = fs::symlink_status(it->path(), ec);
    if (fs::is_symlink(st)) {
      s[rel] = "link to " + fs::read_symlink(it->path(), ec).string();
    } else if (fs::is_regular_file(st)) {
      s[rel] = "file " + slurp(it->path());
    } else {
      s[rel] = "other";
    }
  }
  return s;
}

// Where writing `p` lands: its links followed (also a dangling one), then made absolute.
fs::path landing(fs::path p) {
  std::error_code ec;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path t = fs::read_symlink(p, ec);
    p = t.is_absolute() ? t : p.parent_path() / t;
  }
  return fs::weakly_canonical(p, ec);
}

std::string short_desc(const Snapshot& before, const Snapshot& after) {
  for (const auto& [k, v] : before) {
    const auto it = after.find(k);
    if (it == after.end()) return k + " was removed";
    if (it->second != v) return k + " was changed";
  }
  for (const auto& [k, v] : after)
    if (!before.count(k)) return k + " was created";
  return "";
}

// ---- the cases, pure functions of the case index and the folder ------------------------------

std::string robot_config(int robot) {
  return inputs()[static_cast<std::size_t>(robot)].config_path;
}

void add_quick_sets(std::vector<std::string>& args) {
  for (const char* s : {"workload.tasks=1", "planner.max_iterations=300"})
    args.insert(args.end(), {"--set", s});
}

HostileCase yaml_case(Rng& rng, int robot, const TempDir& dir) {
  HostileCase c;
  c.kind = "YAML bombs";
  const RobotInputs& in = inputs()[static_cast<std::size_t>(robot)];
  const HostileText b = yaml_bomb(rng);
  const int where = static_cast<int>(rng.below(10));
  if (where >= 8) {  // in a sweep file
    const std::string sweep =
        "base: " + in.config_path + "\n" +
        (rng.chance(0.5) ? "set: " + b.text + "\n" : "axes:\n  planner.seed: " + b.text + "\n");
    dir.write("s.yaml", sweep);
    c.args = {"sweep", dir.str("s.yaml"), "--out", dir.str("out"), "--emit", "parallel"};
    c.allowed_new = "out";
    c.desc = "a sweep holding " + b.desc;
    return c;
  }
  std::string text;
  if (where < 4) {
    text = in.config_text + "\nzz_bomb: " + b.text + "\n";
    c.desc = "configs/" + in.name + ".yaml with an unknown key holding " + b.desc;
  } else {
    static const std::vector<std::string> keys = {"workload", "planner", "architecture", "robot"};
    const std::string key = rng.pick(keys);
    text = (key == "robot" ? "" : "robot: " + in.name + "\n") + key + ": " + b.text + "\n";
    c.desc = "a config whose " + key + " is " + b.desc;
  }
  dir.write("cfg.yaml", text);
  if (rng.chance(0.7)) {
    c.args = {"check-config", dir.str("cfg.yaml")};
  } else {
    c.args = {"plan", dir.str("cfg.yaml"), "--planner", "grid", "--report", dir.str("r.json")};
    add_quick_sets(c.args);
    c.outputs = {dir.str("r.json")};
    c.report = dir.str("r.json");
  }
  return c;
}

HostileCase json_case(Rng& rng, int robot, const TempDir& dir) {
  HostileCase c;
  c.kind = "JSON bombs";
  const HostileText b = json_bomb(rng);
  dir.write("t.json", b.text);
  const int how = static_cast<int>(rng.below(3));
  if (how == 0) {
    c.args = {"plan",    robot_config(robot), "--planner", "grid",
              "--tasks", dir.str("t.json"),   "--report",  dir.str("r.json")};
    c.desc = "a task file of " + b.desc;
  } else if (how == 1) {
    c.args = {"check-config", robot_config(robot), "--set",
              "workload.tasks_file=" + dir.str("t.json")};
    c.desc = "workload.tasks_file of " + b.desc;
  } else {
    dir.write("u.json", b.text);
    c.args = {"compare", dir.str("t.json"), dir.str("u.json")};
    c.desc = "two reports of " + b.desc;
  }
  c.must_fail = true;  // neither is a task file nor a report
  return c;
}

HostileCase growth_case(Rng& rng, int robot, const TempDir& dir) {
  HostileCase c;
  c.kind = "growth";
  const std::vector<std::string> sets = growth_sets(rng);
  const int how = static_cast<int>(rng.below(3));
  const std::string cmd = how == 0 ? "check-config" : how == 1 ? "plan" : "run";
  c.args = {cmd, robot_config(robot)};
  bool tasks_set = false;
  for (const auto& s : sets) {
    c.args.insert(c.args.end(), {"--set", s});
    tasks_set |= starts_with(s, "workload.tasks=");
  }
  if (!tasks_set) c.args.insert(c.args.end(), {"--set", "workload.tasks=1"});
  c.args.insert(c.args.end(),
                {"--set", rng.chance(0.5) ? "planner.time_limit_s=1" : "planner.time_limit_s=3"});
  if (cmd != "check-config") {
    c.check_args = {"check-config", robot_config(robot)};
    c.check_args.insert(c.check_args.end(), c.args.begin() + 2, c.args.end());
    if (cmd == "plan") c.args.insert(c.args.end(), {"--planner", "grid"});
    c.args.insert(c.args.end(), {"--report", dir.str("r.json"), "--no-wall-time"});
    c.outputs = {dir.str("r.json")};
    c.report = dir.str("r.json");
  }
  c.desc = cmd + " with settings that multiply its work";
  return c;
}

// One output path among the ways of naming a file: itself, through ./, // or sub/.., through a
// link to it or a linked folder, the command's own inputs, or a name of its own.
std::string output_name(Rng& rng, const std::string& own, const TempDir& dir) {
  const int v = static_cast<int>(rng.below(11));
  switch (v) {
    case 0:
      return dir.str("a.json");
    case 1:
      return dir.str("./a.json");
    case 2:
      return dir.path().string() + "//a.json";
    case 3:
      return dir.str("sub/../a.json");
    case 4:
      return dir.str("link-a.json");  // -> a.json
    case 5:
      return dir.str("lndir/a.json");  // lndir -> .
    case 6:
      return dir.str("tasks.json");  // the task file
    case 7:
      return dir.str("cfg.yaml");  // the config
    case 8:
      return dir.str("dangling.json");  // -> gone.json
    default:
      return dir.str(own);
  }
}

HostileCase output_case(Rng& rng, int robot, const TempDir& dir) {
  HostileCase c;
  c.kind = "output paths";
  const RobotInputs& in = inputs()[static_cast<std::size_t>(robot)];
  dir.write("tasks.json", in.tasks.dump());
  dir.write("cfg.yaml", in.config_text);
  fs::create_directories(dir.path() / "sub");
  if (rng.chance(0.5)) dir.write("a.json", "OLD");
  fs::create_symlink("a.json", dir.path() / "link-a.json");
  fs::create_directory_symlink(".", dir.path() / "lndir");
  fs::create_symlink("gone.json", dir.path() / "dangling.json");
  const bool run = rng.chance(0.5);
  const std::string config = rng.chance(0.3) ? dir.str("cfg.yaml") : in.config_path;
  c.args = {run ? "run" : "plan", config, "--tasks", dir.str("tasks.json")};
  if (!run) c.args.insert(c.args.end(), {"--planner", "grid"});
  add_quick_sets(c.args);
  const std::vector<std::pair<std::string, std::string>> flags =
      run ? std::vector<std::pair<std::string, std::string>>{{"--report", "r.json"},
                                                             {"--vcd", "v.vcd"},
                                                             {"--trace", "t.json"}}
          : std::vector<std::pair<std::string, std::string>>{{"--report", "r.json"},
                                                             {"--csv", "c.csv"}};
  std::set<fs::path> landed;
  const std::set<fs::path> inputs_at = {landing(dir.str("tasks.json")), landing(config)};
  for (std::size_t f = 0; f < flags.size(); ++f) {
    if (f > 0 && rng.chance(0.4)) continue;  // --report is required, the rest optional
    const std::string path = output_name(rng, flags[f].second, dir);
    c.args.insert(c.args.end(), {flags[f].first, path});
    c.outputs.push_back(path);
    const fs::path at = landing(path);
    if (!landed.insert(at).second || inputs_at.count(at)) c.must_fail = true;
    if (flags[f].first == "--report") c.report = path;
  }
  c.desc = "outputs named through links, ./, // and inputs";
  return c;
}

HostileCase value_case(Rng& rng, int robot, const TempDir& dir) {
  HostileCase c;
  c.kind = "--set values";
  const RobotInputs& in = inputs()[static_cast<std::size_t>(robot)];
  std::string key;
  Json leaf;
  for (int tries = 0; tries < 50; ++tries) {  // a leaf key (a value, not a section)
    key = in.keys[rng.below(in.keys.size())];
    const Json* at = &in.resolved;
    for (std::size_t p = 0, q; at && p <= key.size(); p = q + 1) {
      q = key.find('.', p);
      if (q == std::string::npos) q = key.size();
      const std::string part = key.substr(p, q - p);
      if (at->is_object() && at->contains(part)) {
        at = &(*at)[part];
      } else if (at->is_array() && !part.empty() &&
                 part.find_first_not_of("0123456789") == std::string::npos &&
                 std::stoul(part) < at->size()) {
        at = &(*at)[std::stoul(part)];
      } else {
        at = nullptr;
      }
    }
    if (at && !at->is_object()) {
      leaf = *at;
      break;
    }
  }
  const HostileText v = hostile_value(rng);
  const bool utf8_broken =
      v.desc.find("UTF-8") != std::string::npos && v.desc.find("letters") == std::string::npos;
  c.must_fail =
      utf8_broken || (v.text.empty() && !(leaf.is_string() && leaf.get<std::string>().empty()));
  if (c.must_fail) c.must_name = "--set " + key;
  const bool plan = rng.chance(0.4);
  c.args = {plan ? "plan" : "check-config", in.config_path, "--set", key + "=" + v.text};
  if (plan) {
    add_quick_sets(c.args);
    c.args.insert(c.args.end(), {"--planner", "grid", "--report", dir.str("r.json")});
    c.outputs = {dir.str("r.json")};
    c.report = dir.str("r.json");
  }
  c.desc = key + " set to " + v.desc;
  return c;
}

HostileCase full_disk_case(Rng& rng, int robot, const TempDir& dir) {
  HostileCase c;
  c.kind = "full disk";
  const RobotInputs& in = inputs()[static_cast<std::size_t>(robot)];
  static const std::vector<long long> limits = {0, 1000, 20000, 100000, 400000, 4000000};
  c.file_limit = rng.pick(limits);
  if (rng.chance(0.5)) dir.write("r.json", "OLD");
  c.args = {"run", in.config_path, "--report", dir.str("r.json")};
  c.outputs = {dir.str("r.json")};
  c.report = dir.str("r.json");
  add_quick_sets(c.args);
  if (rng.chance(0.7)) {
    if (rng.chance(0.5)) dir.write("v.vcd", "OLD");
    c.args.insert(c.args.end(), {"--vcd", dir.str("v.vcd")});
    c.outputs.push_back(dir.str("v.vcd"));
  }
  if (rng.chance(0.4)) {
    c.args.insert(c.args.end(), {"--trace", dir.str("t.json")});
    c.outputs.push_back(dir.str("t.json"));
  }
  c.desc = "run with files limited to " + std::to_string(c.file_limit) + " bytes";
  return c;
}

HostileCase make_hostile_case(int i, const TempDir& dir) {
  Rng rng(kSeed ^ 0xB0B0ull, static_cast<std::uint64_t>(i));
  const int robot = static_cast<int>(rng.below(4));
  const int kind = static_cast<int>(rng.below(100));
  if (kind < 22) return yaml_case(rng, robot, dir);
  if (kind < 34) return json_case(rng, robot, dir);
  if (kind < 50) return growth_case(rng, robot, dir);
  if (kind < 72) return output_case(rng, robot, dir);
  if (kind < 88) return value_case(rng, robot, dir);
  return full_disk_case(rng, robot, dir);
}

// ---- the judge -------------------------------------------------------------------------------

ProcResult run_case(const std::vector<std::string>& args, long long file_limit) {
  ProcOptions o;
  o.timeout_s = kHostileTimeout;
  o.file_size_limit = file_limit;
  return scalempa(args, o);
}

// The problems with one command's result ("" if none).
std::string judge(const HostileCase& c, const ProcResult& r, const fs::path& dir,
                  const Snapshot& before) {
  const std::string cl = printable(command_line(c.args), 600);
  if (r.timed_out || r.term_signal || (r.exit_code != 0 && r.exit_code != 2))
    return cl + ": " + r.describe();
  if (!temporaries(dir).empty()) return cl + ": temporaries left: " + r.describe();
  const Snapshot after = snapshot(dir);
  if (r.exit_code == 2) {
    if (r.err.size() > kMaxErrorLine)
      return cl + ": an error line of " + std::to_string(r.err.size()) + " bytes";
    std::vector<std::string> sources = command_sources(c.args);
    const std::string p = error_line_problem(r.err, sources);
    if (!p.empty()) return cl + ": " + p + ": " + r.describe();
    if (!c.must_name.empty() && r.err.find(c.must_name) == std::string::npos)
      return cl + ": the error line does not name " + c.must_name + ": " + r.describe();
    const std::string changed = short_desc(before, after);
    if (!changed.empty()) return cl + ": exit 2, but " + changed;
    return "";
  }
  if (c.must_fail) return cl + ": exit 0, expected exit 2 (" + c.desc + ")";
  // Exit 0: links and inputs as they were, outputs whole at the end of their links.
  std::set<std::string> written;
  for (const auto& o : c.outputs) {
    const fs::path at = landing(o);
    std::error_code ec;
    if (!fs::is_regular_file(at, ec) || fs::file_size(at, ec) == 0)
      return cl + ": exit 0 but " + o + " is not a whole file";
    // A file that reached the size limit had a write refused: it is cut short.
    if (c.file_limit >= 0 && fs::file_size(at, ec) >= static_cast<std::uintmax_t>(c.file_limit))
      return cl + ": exit 0 but " + o + " is cut at the file size limit";
    written.insert(at.lexically_relative(fs::weakly_canonical(dir, ec)).string());
  }
  for (const auto& [k, v] : before) {
    const auto it = after.find(k);
    if (it == after.end()) return cl + ": exit 0, but " + k + " was removed";
    if (it->second != v && !written.count(k)) return cl + ": exit 0, but " + k + " was changed";
  }
  for (const auto& [k, v] : after) {
    if (before.count(k) || written.count(k)) continue;
    if (!c.allowed_new.empty() && starts_with(k, c.allowed_new)) continue;
    return cl + ": exit 0, but " + k + " was created";
  }
  if (!c.report.empty()) {
    const std::string p = report_problem(landing(c.report));
    if (!p.empty()) return cl + ": report: " + p;
  }
  return "";
}

TEST_F(Fuzz, HostileCommands) {
  (void)inputs();
  const double start = now_s();
  const TempDir root("scalempa-fuzz-hostile");
  std::vector<std::vector<Outcome>> results(static_cast<std::size_t>(kHostileCases));
  std::map<std::string, Tally> by_kind;
  std::mutex kinds;
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i; (i = next++) < kHostileCases;) {
      const TempDir dir("scalempa-fuzz-hostile-case");
      const HostileCase c = make_hostile_case(i, dir);
      const Snapshot before = snapshot(dir.path());
      const ProcResult r = run_case(c.args, c.file_limit);
      std::string problem = judge(c, r, dir.path(), before);
      if (!problem.empty()) {  // keep the case's folder: its inputs are generated
        const fs::path saved = failure_dir() / ("hostile-" + std::to_string(i));
        std::error_code ec;
        fs::remove_all(saved, ec);
        fs::copy(dir.path(), saved, fs::copy_options::recursive | fs::copy_options::copy_symlinks,
                 ec);
        problem += " [" + c.desc + "; its folder, as it was after the command: " + saved.string() +
                   " (rerun there with the paths changed)]";
      }
      auto& out = results[static_cast<std::size_t>(i)];
      out.push_back({problem.empty() ? (r.exit_code == 0 ? 0 : 1) : 2, problem});
      if (!c.check_args.empty()) {
        // What run or plan rejects, check-config rejects with the same line.
        const ProcResult k = run_case(c.check_args, -1);
        std::string kp;
        if (k.timed_out || k.term_signal || (k.exit_code != 0 && k.exit_code != 2)) {
          kp = command_line(c.check_args) + ": " + k.describe();
        } else if (problem.empty() && r.exit_code == 2 && (k.exit_code != 2 || k.err != r.err)) {
          kp = command_line(c.check_args) + ": check-config does not reject what " + c.args[0] +
               " rejects with the same line: " + c.args[0] + " said <<" + r.err +
               ">>, check-config: " + k.describe();
        }
        out.push_back({kp.empty() ? (k.exit_code == 0 ? 0 : 1) : 2, kp});
      }
      const std::lock_guard<std::mutex> lock(kinds);
      Tally& t = by_kind[c.kind];
      for (const Outcome& o : out) {
        ++t.cases;
        t.ok += o.kind == 0;
        t.clean += o.kind == 1;
        t.failures += o.kind == 2;
      }
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  for (const auto& [kind, t] : by_kind) std::printf("  %s\n", t.line(kind).c_str());
  std::vector<Outcome> flat;
  for (const auto& v : results) flat.insert(flat.end(), v.begin(), v.end());
  report(
      "hostile commands", flat, [](int) { return std::string("the command line above"); },
      now_s() - start);
  EXPECT_EQ(by_kind.size(), 6u) << "a class of input was never drawn";
}

}  // namespace
}  // namespace scalempa
