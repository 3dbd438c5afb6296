// A seeded, deterministic fuzz test of bad input (issue 8).
//
// In process (each batch of cases in a forked child, so a crash or a hang is one failing case,
// not the end of the suite):
//   Fuzz.ConfigsInProcess   the four run configs mutated through load_run_config(path, overrides)
//                           (--set overrides, the short config files' text, the resolved
//                           self-contained config as a tree and as text);
//   Fuzz.TaskSetsInProcess  a generated task-set file mutated, then load_task_set + validate_tasks.
// Every case must load, or throw InputError whose message is one non-empty line starting with a
// source (the file, "--set ...", or a config file it refers to) and ':'. Any other exception,
// a signal or a hang is a failure; the case's input is saved under
// $TMPDIR/scalempa-fuzz-failures/ and printed.
//
// Whole commands (Fuzz.WholeCommands): check-config, plan --planner grid, run and gen-tasks with
// random --set mutations of the keys check-config prints (and random gen-tasks options), each
// killed after kCommandTimeout seconds. Exit 0 or 2 only; on 2 exactly one line in the promised
// form and no output or temporary left; on 0 every output written and every number of a report
// finite (null counts as not finite); a config run or plan rejects, check-config rejects with
// the same line.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cinttypes>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <typeinfo>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "cli_harness.h"
#include "models/config/json_writer.h"
#include "models/config/run_config.h"
#include "models/robot/robot.h"
#include "models/robot/robot_loader.h"
#include "models/util/input_error.h"
#include "models/workload/task_generator.h"
#include "models/workload/task_set.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using namespace cli_harness;
using Json = nlohmann::ordered_json;

// Fixed, so the suite is deterministic; SCALEMPA_FUZZ_SEED=N explores other cases by hand.
const std::uint64_t kSeed = std::getenv("SCALEMPA_FUZZ_SEED")
                                ? std::strtoull(std::getenv("SCALEMPA_FUZZ_SEED"), nullptr, 0)
                                : 0x5CA1E3A8u;
constexpr int kConfigCases = 1800;
constexpr int kTaskCases = 700;
constexpr int kCommandCases = 300;      // each one or two processes (run/plan + check-config)
constexpr double kCaseTimeout = 10;     // in process, seconds per case
constexpr double kCommandTimeout = 20;  // per whole command

const char* const kRobots[] = {"drone", "viperx300", "rozum", "baxter"};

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

// ---- tallies --------------------------------------------------------------------------------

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

Tally& total() {
  static Tally t;
  return t;
}
double& total_seconds() {
  static double s = 0;
  return s;
}

fs::path failure_dir() {
  const fs::path d = fs::temp_directory_path() / "scalempa-fuzz-failures";
  fs::create_directories(d);
  return d;
}

std::string printable(const std::string& s, std::size_t limit = 300) {
  std::string o;
  for (unsigned char c : s) {
    if (o.size() >= limit) {
      o += "...";
      break;
    }
    if (c == '\n') {
      o += "\\n";
    } else if (c < 0x20 || c >= 0x7f) {
      char h[8];
      std::snprintf(h, sizeof h, "\\x%02x", c);
      o += h;
    } else {
      o += static_cast<char>(c);
    }
  }
  return o;
}

// ---- raw values ------------------------------------------------------------------------------

std::vector<std::string> yaml_raw_values() {
  std::vector<std::string> v = {"0",
                                "-0",
                                "-0.0",
                                "1",
                                "-1",
                                "0.5",
                                "2",
                                "3.5",
                                "7",
                                "64",
                                "1000",
                                "1e999",
                                "-1e999",
                                "1e308",
                                "-1e308",
                                "1.7976931348623157e308",
                                "1e-300",
                                "4.9e-324",
                                "-1e-300",
                                "1e18",
                                "9007199254740993",
                                "2147483648",
                                "-2147483649",
                                "18446744073709551616",
                                "123456789012345678901234567890",
                                "1e9",
                                ".nan",
                                ".NaN",
                                "nan",
                                "NaN",
                                ".inf",
                                "-.inf",
                                "inf",
                                "0x1F",
                                "0o17",
                                "1_000",
                                "+1",
                                "1.",
                                ".5",
                                "1e",
                                "--1",
                                "true",
                                "false",
                                "yes",
                                "~",
                                "null",
                                "''",
                                "\"\"",
                                "[]",
                                "{}",
                                "[1]",
                                "[1, 2, 3]",
                                "[[1, 2], [3]]",
                                "{a: 1}",
                                "[1e999]",
                                "[.nan, 1]",
                                "[-100, 100]",
                                "[1, -1]",
                                "[0, 0]",
                                "[1e-300, 1e300]",
                                "abc",
                                "drone",
                                "rozum",
                                "scalempa",
                                "28nm",
                                "../../etc/passwd",
                                "/dev/null",
                                "/tmp",
                                "/",
                                "configs/drone.yaml",
                                "\xff",
                                "\xff\xfe",
                                "\xc3",
                                "\"\\xff\"",
                                "\"a\\nb\"",
                                "\"\\0\"",
                                "\xc3\xa9",
                                "&a 1",
                                "*a",
                                "!!str 1",
                                "!!binary AAAA",
                                "!!float 1",
                                "!!int 1.5",
                                "!foo 1",
                                "|",
                                ">",
                                "@",
                                "`",
                                "%",
                                "{",
                                "[",
                                "]",
                                "}",
                                "a: b",
                                "\"unterminated",
                                "'unterminated",
                                "[1, [2, [3, [4]]]]",
                                "{robot: drone}",
                                "- 1",
                                "? a",
                                ",",
                                "\t1"};
  v.push_back(std::string(10000, 'x'));
  v.push_back("\"" + std::string(5000, '\\') + "\"");
  std::string many = "[";
  for (int i = 0; i < 2000; ++i) many += (i ? ", " : "") + std::to_string(i);
  v.push_back(many + "]");
  return v;
}

std::vector<std::string> json_raw_values() {
  std::vector<std::string> v = {"0",
                                "-0",
                                "-0.0",
                                "1",
                                "-1",
                                "0.5",
                                "1e999",
                                "-1e999",
                                "1e308",
                                "-1e308",
                                "1e-320",
                                "1e-300",
                                "NaN",
                                "Infinity",
                                "-Infinity",
                                "nan",
                                "2147483648",
                                "9223372036854775808",
                                "18446744073709551616",
                                "-9223372036854775809",
                                "1e18",
                                "123456789012345678901234567890",
                                "true",
                                "false",
                                "null",
                                "\"\"",
                                "\"x\"",
                                "\"1\"",
                                "[]",
                                "{}",
                                "[1]",
                                "[1, 2]",
                                "[1, 2, 3, 4]",
                                "[[1,2,3],[4,5,6]]",
                                "[[1,2,3],[4,5,6],[7,8,9]]",
                                "[[0,0,0],[0,0,0],[0,0,0]]",
                                "[[2,0,0],[0,2,0],[0,0,2]]",
                                "[1e999, 0, 0]",
                                "[0, 0, 0]",
                                "[-1, -1, -1]",
                                "[1e300, 1, 1]",
                                "\"\xff\"",
                                "\"\\ud800\"",
                                "\"\xc3\"",
                                "01",
                                "+1",
                                ".5",
                                "1.",
                                "1e",
                                "--1",
                                "0x10",
                                "\"scalempa-tasks\"",
                                "\"drone\"",
                                "\"rozum\"",
                                "{\"a\":1}",
                                "[null]",
                                "[true]"};
  v.push_back("\"" + std::string(10000, 'x') + "\"");
  std::string deep;
  for (int i = 0; i < 300; ++i) deep += "[";
  for (int i = 0; i < 300; ++i) deep += "]";
  v.push_back(deep);
  std::string many = "[";
  for (int i = 0; i < 3000; ++i) many += (i ? "," : "") + std::to_string(i % 7);
  v.push_back(many + "]");
  return v;
}

// A number scaled or shifted, as text.
std::string scaled(Rng& rng, double x) {
  static const double factors[] = {0, -1, 1e6, 1e-6, 1e300, 1e-300, 1000, 0.001, 2, 0.5};
  char b[64];
  const int k = static_cast<int>(rng.below(12));
  if (k < 10) {
    std::snprintf(b, sizeof b, "%.17g", x * factors[k]);
  } else {
    std::snprintf(b, sizeof b, "%.17g", x + (k == 10 ? 1 : -1));
  }
  return b;
}

// Picks a path with every group (its first two components) equally likely, so the 27 rows of
// the SRAM table do not crowd out the rest.
std::string pick_spread(Rng& rng, const std::vector<std::string>& paths, char sep) {
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string& p = paths[i];
    std::size_t cut = p.find(sep, p[0] == sep ? 1 : 0);
    if (cut != std::string::npos) {
      const std::size_t second = p.find(sep, cut + 1);
      cut = second;
    }
    groups[p.substr(0, cut == std::string::npos ? p.size() : cut)].push_back(i);
  }
  auto it = groups.begin();
  std::advance(it, static_cast<long>(rng.below(groups.size())));
  return paths[it->second[rng.below(it->second.size())]];
}

// ---- JSON tree mutations (placeholders replaced by raw text after emission) ------------------

void pointers(const Json& j, const std::string& at, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      std::string key = it.key();
      std::string esc;
      for (char c : key) esc += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
      const std::string p = at + "/" + esc;
      out.push_back(p);
      pointers(it.value(), p, out);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string p = at + "/" + std::to_string(i);
      out.push_back(p);
      pointers(j[i], p, out);
    }
  }
}

struct Mutated {
  std::string text;
  std::string desc;
};

// Applies 1-3 tree mutations to `j` and emits it with `emit`; `raws`: replacement texts.
Mutated mutate_tree(Rng& rng, Json j, const std::vector<std::string>& raws,
                    const std::function<std::string(const Json&)>& emit, bool yaml) {
  std::map<std::string, std::string> placeholders;  // placeholder -> raw
  std::string desc;
  const int ops = 1 + static_cast<int>(rng.below(3));
  for (int op = 0; op < ops; ++op) {
    std::vector<std::string> ptrs;
    pointers(j, "", ptrs);
    if (ptrs.empty()) break;
    const std::string p = pick_spread(rng, ptrs, '/');
    const Json::json_pointer ptr(p);
    const Json::json_pointer parent = ptr.parent_pointer();
    const std::string last = ptr.back();
    Json& node = j[ptr];
    Json& par = j[parent];
    const std::string ph = "ZZRAW" + std::to_string(op) + "ZZ";
    switch (rng.below(8)) {
      case 0: {  // delete
        if (par.is_object()) {
          par.erase(last);
        } else {
          par.erase(par.begin() + static_cast<long>(std::stoul(last)));
        }
        desc += "delete " + p + "; ";
        break;
      }
      case 1: {  // rename a key
        if (!par.is_object()) break;
        static const std::vector<std::string> forms = {
            "x", "UPPER", "", " ", ":", "\xff", "~", "<<", "1", "\"a\\nb\"", "other", "dup"};
        const std::string f = rng.pick(forms);
        std::string raw;
        if (f == "x") {
          raw = last + "x";
        } else if (f == "UPPER") {
          for (char c : last) raw += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        } else if (f == "") {
          raw = yaml ? "\"\"" : "";
        } else if (f == " ") {
          raw = yaml ? "\" " + last + "\"" : " " + last;
        } else if (f == ":") {
          raw = yaml ? "\"" + last + ":\"" : last + ":";
        } else if (f == "\xff") {
          raw = "\xff" + last;
        } else if (f == "other") {
          raw = "format_version";  // a key known elsewhere
        } else if (f == "dup") {
          // A duplicate key: a copy of this entry (or another value) right after it.
          const std::string k2 = "ZZKEY" + std::to_string(op) + "ZZ";
          Json rebuilt = Json::object();
          for (auto it = par.begin(); it != par.end(); ++it) {
            rebuilt[it.key()] = it.value();
            if (it.key() == last) rebuilt[k2] = rng.chance(0.5) ? it.value() : Json(1);
          }
          par = rebuilt;
          placeholders[k2] = last;
          desc += "duplicate key " + p + "; ";
          break;
        } else {
          raw = f;
        }
        const std::string k2 = "ZZKEY" + std::to_string(op) + "ZZ";
        Json rebuilt = Json::object();
        for (auto it = par.begin(); it != par.end(); ++it) {
          rebuilt[it.key() == last ? k2 : it.key()] = it.value();
        }
        par = rebuilt;
        placeholders[k2] = raw;
        desc += "rename " + p + " to '" + printable(raw, 40) + "'; ";
        break;
      }
      case 2:
      case 3:
      case 4: {  // a raw value
        std::string raw = rng.pick(raws);
        if (node.is_number() && rng.chance(0.4)) raw = scaled(rng, node.get<double>());
        node = ph;
        placeholders[ph] = raw;
        desc += "set " + p + " = " + printable(raw, 60) + "; ";
        break;
      }
      case 5: {  // empty container
        const std::string raw = node.is_array() || rng.chance(0.5) ? "[]" : "{}";
        node = ph;
        placeholders[ph] = raw;
        desc += "set " + p + " = " + raw + "; ";
        break;
      }
      case 6: {  // grow a list, or wrap a value in one
        if (node.is_array() && !node.empty()) {
          const int n = rng.chance(0.5) ? 1 : 200;
          const Json item = node[rng.below(node.size())];
          for (int k = 0; k < n; ++k) node.push_back(item);
          desc += "append " + std::to_string(n) + " copies in " + p + "; ";
        } else {
          node = Json::array({node});
          desc += "wrap " + p + " in a list; ";
        }
        break;
      }
      default: {  // a value of another node's type
        std::vector<std::string> ps;
        pointers(j, "", ps);
        const std::string q = rng.pick(ps);
        const Json other = j[Json::json_pointer(q)];
        j[ptr] = other;
        desc += "set " + p + " = value of " + q + "; ";
        break;
      }
    }
  }
  if (!yaml) {  // JSON keys are quoted
    for (auto& [ph, raw] : placeholders) {
      if (ph.rfind("ZZKEY", 0) == 0 && (raw.empty() || raw[0] != '"')) raw = "\"" + raw + "\"";
    }
  }
  std::string text = emit(j);
  for (const auto& [ph, raw] : placeholders) {
    // YAML plain or JSON-quoted placeholder.
    for (const std::string form : {"\"" + ph + "\"", ph}) {
      std::size_t at;
      while ((at = text.find(form)) != std::string::npos) text.replace(at, form.size(), raw);
    }
  }
  return {text, desc};
}

// ---- text mutations ----------------------------------------------------------------------------

std::vector<std::string> split_lines(const std::string& t) {
  std::vector<std::string> lines;
  std::size_t s = 0;
  while (s < t.size()) {
    const auto e = t.find('\n', s);
    if (e == std::string::npos) {
      lines.push_back(t.substr(s));
      break;
    }
    lines.push_back(t.substr(s, e - s + 1));
    s = e + 1;
  }
  return lines;
}

std::string mutate_text(Rng& rng, std::string t, std::string& desc) {
  static const std::vector<std::string> inserts = {"\xff",
                                                   std::string(1, '\0'),
                                                   "\t",
                                                   ":",
                                                   ": ",
                                                   "- ",
                                                   "[",
                                                   "{",
                                                   "&a ",
                                                   "*a",
                                                   "!!",
                                                   "%YAML 1.2\n",
                                                   "---\n",
                                                   "...\n",
                                                   "\n",
                                                   "  ",
                                                   "#",
                                                   "\"",
                                                   "'",
                                                   "\r",
                                                   "\xef\xbb\xbf",
                                                   "\xc3",
                                                   "? ",
                                                   "|\n",
                                                   "<<: *a\n"};
  const int ops = 1 + static_cast<int>(rng.below(2));
  for (int op = 0; op < ops; ++op) {
    auto lines = split_lines(t);
    const int which = static_cast<int>(rng.below(8));
    const bool line_op = which >= 3;
    switch (which) {
      case 0: {
        const std::size_t at = rng.below(t.size() + 1);
        t.resize(at);
        desc += "truncate at byte " + std::to_string(at) + "; ";
        break;
      }
      case 1: {
        if (t.empty()) break;
        const std::size_t at = rng.below(t.size());
        const int bit = static_cast<int>(rng.below(8));
        t[at] = static_cast<char>(t[at] ^ (1 << bit));
        desc += "flip bit " + std::to_string(bit) + " of byte " + std::to_string(at) + "; ";
        break;
      }
      case 2: {
        const std::size_t at = rng.below(t.size() + 1);
        const std::string s = rng.pick(inserts);
        t.insert(at, s);
        desc += "insert '" + printable(s) + "' at byte " + std::to_string(at) + "; ";
        break;
      }
      case 3: {
        if (lines.empty()) break;
        const std::size_t l = rng.below(lines.size());
        lines.erase(lines.begin() + static_cast<long>(l));
        desc += "delete line " + std::to_string(l + 1) + "; ";
        break;
      }
      case 4:
      case 5: {  // duplicate a line: for "key: value" lines, a duplicate key
        if (lines.empty()) break;
        const std::size_t l = rng.below(lines.size());
        const std::size_t to = rng.chance(0.6) ? l + 1 : rng.below(lines.size() + 1);
        std::string line = lines[l];
        if (!line.empty() && line.back() != '\n') line += '\n';
        lines.insert(lines.begin() + static_cast<long>(to), line);
        desc += "copy line " + std::to_string(l + 1) + " to line " + std::to_string(to + 1) + "; ";
        break;
      }
      case 6: {
        if (lines.size() < 2) break;
        const std::size_t a = rng.below(lines.size()), b = rng.below(lines.size());
        std::swap(lines[a], lines[b]);
        desc += "swap lines " + std::to_string(a + 1) + " and " + std::to_string(b + 1) + "; ";
        break;
      }
      default: {
        if (lines.empty()) break;
        const std::size_t l = rng.below(lines.size());
        const int by = static_cast<int>(rng.below(4)) - 2;
        if (by > 0) {
          lines[l] = std::string(static_cast<std::size_t>(by), ' ') + lines[l];
        } else if (by < 0 && lines[l].rfind("  ", 0) == 0) {
          lines[l] = lines[l].substr(static_cast<std::size_t>(-by));
        }
        desc += "indent line " + std::to_string(l + 1) + " by " + std::to_string(by) + "; ";
        break;
      }
    }
    if (line_op) {
      std::string joined;
      for (const auto& l : lines) joined += l;
      t = joined;
    }
  }
  return t;
}

// ---- the in-process check ------------------------------------------------------------------

struct Outcome {
  int kind = 2;  // 0 ok, 1 clean error, 2 failure
  std::string detail;
};

// An InputError message: one non-empty line starting with a source and ':'.
Outcome judge_input_error(const std::string& what, const std::vector<std::string>& sources) {
  if (what.empty()) return {2, "InputError with an empty message"};
  if (what.find('\n') != std::string::npos)
    return {2, "InputError message of several lines: " + printable(what)};
  const std::string problem = error_line_problem("scalempa: error: " + what + "\n", sources);
  if (!problem.empty()) return {2, "InputError message: " + problem + ": " + printable(what)};
  return {1, what};
}

// Runs `body` for every case in forked children; a case that kills its child or runs longer
// than kCaseTimeout is a failure of that case, and the next child goes on after it.
std::vector<Outcome> run_isolated(int n, const std::function<Outcome(int)>& body) {
  std::vector<Outcome> results(static_cast<std::size_t>(n));
  std::vector<bool> done(static_cast<std::size_t>(n), false);
  int next = 0;
  while (next < n) {
    int p[2];
    if (pipe2(p, O_CLOEXEC) != 0) {
      ADD_FAILURE() << "pipe failed";
      return results;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = fork();
    if (pid == 0) {
      close(p[0]);
#if !defined(__SANITIZE_ADDRESS__)  // ASan's shadow memory alone is far beyond any such limit
      rlimit lim{};
      lim.rlim_cur = lim.rlim_max = 6ull << 30;  // a runaway allocation throws bad_alloc
      setrlimit(RLIMIT_AS, &lim);
#endif
      const int devnull = open("/dev/null", O_WRONLY);
      if (devnull >= 0) {
        dup2(devnull, 1);
        dup2(devnull, 2);
      }
      auto send = [&](std::int32_t index, std::int32_t kind, const std::string& s) {
        std::string frame(12, '\0');
        const std::uint32_t len = static_cast<std::uint32_t>(s.size());
        std::memcpy(&frame[0], &index, 4);
        std::memcpy(&frame[4], &kind, 4);
        std::memcpy(&frame[8], &len, 4);
        frame += s;
        std::size_t off = 0;
        while (off < frame.size()) {
          const ssize_t w = write(p[1], frame.data() + off, frame.size() - off);
          if (w <= 0) _exit(3);
          off += static_cast<std::size_t>(w);
        }
      };
      for (int i = next; i < n; ++i) {
        send(i, -1, "");
        Outcome o;
        try {
          o = body(i);
        } catch (const std::exception& e) {
          o = {2, std::string("harness: ") + typeid(e).name() + ": " + e.what()};
        }
        send(i, o.kind, o.detail.substr(0, 4000));
      }
      _exit(0);
    }
    close(p[1]);
    int current = -1;
    double started = now_s();
    std::string buf;
    bool hung = false;
    char chunk[65536];
    for (;;) {
      pollfd fd{p[0], POLLIN, 0};
      const int pr = poll(&fd, 1, 100);
      if (pr > 0) {
        const ssize_t got = read(p[0], chunk, sizeof chunk);
        if (got <= 0) break;
        buf.append(chunk, static_cast<std::size_t>(got));
        while (buf.size() >= 12) {
          std::int32_t index, kind;
          std::uint32_t len;
          std::memcpy(&index, &buf[0], 4);
          std::memcpy(&kind, &buf[4], 4);
          std::memcpy(&len, &buf[8], 4);
          if (buf.size() < 12 + len) break;
          const std::string s = buf.substr(12, len);
          buf.erase(0, 12 + len);
          if (kind < 0) {
            current = index;
            started = now_s();
          } else {
            results[static_cast<std::size_t>(index)] = {kind, s};
            done[static_cast<std::size_t>(index)] = true;
            current = -1;
          }
        }
      }
      if (current >= 0 && now_s() - started > kCaseTimeout) {
        kill(pid, SIGKILL);
        hung = true;
        break;
      }
    }
    close(p[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (current >= 0 && !done[static_cast<std::size_t>(current)]) {
      std::string why;
      if (hung) {
        why = "still running after " + std::to_string(kCaseTimeout) + " s (killed)";
      } else if (WIFSIGNALED(status)) {
        why = std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
              strsignal(WTERMSIG(status)) + ")";
      } else {
        why = "the child exited with status " + std::to_string(WEXITSTATUS(status));
      }
      results[static_cast<std::size_t>(current)] = {2, why};
      done[static_cast<std::size_t>(current)] = true;
    }
    next = n;
    for (int i = 0; i < n; ++i) {
      if (!done[static_cast<std::size_t>(i)]) {
        next = i;
        break;
      }
    }
    if (next < n && current < 0 && !hung && !WIFSIGNALED(status) && WEXITSTATUS(status) != 0) {
      // The child died between cases: count the next case as the failure to make progress.
      results[static_cast<std::size_t>(next)] = {2, "the child died before the case"};
      done[static_cast<std::size_t>(next)] = true;
    }
  }
  return results;
}

// ---- the shared inputs (made once, before any fork) -------------------------------------------

struct RobotInputs {
  std::string name, config_path, config_text;
  Json resolved;                  // the resolved config, self-contained
  std::vector<std::string> keys;  // every key path (leaves and sections)
  Json tasks;                     // a generated task set
  std::unique_ptr<Robot> robot;   // for validate_tasks
};

void key_paths(const Json& j, const std::string& at, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string p = at.empty() ? it.key() : at + "." + it.key();
      out.push_back(p);
      key_paths(it.value(), p, out);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_object()) continue;  // lists of numbers are leaves
      const std::string p = at + "." + std::to_string(i);
      out.push_back(p);
      key_paths(j[i], p, out);
    }
  }
}

const std::vector<RobotInputs>& inputs() {
  static const std::vector<RobotInputs> all = [] {
    std::vector<RobotInputs> v;
    for (const char* name : kRobots) {
      RobotInputs r;
      r.name = name;
      r.config_path = config(name);
      r.config_text = slurp(r.config_path);
      const RunConfig c = load_run_config(r.config_path);
      r.resolved = resolved_config_json(c);
      key_paths(r.resolved, "", r.keys);
      r.robot = std::make_unique<Robot>(Robot::from_spec(c.robot, c.workload.workspace));
      GeneratorOptions o;
      o.obstacles = 3;
      o.tasks = 2;
      o.seed = 11;
      r.tasks = to_json(generate_tasks(*r.robot, o));
      v.push_back(std::move(r));
    }
    return v;
  }();
  return all;
}

// Keys whose large valid values would make a legitimately long run: only invalid or small
// values for these.
bool is_size_key(const std::string& k) {
  static const std::set<std::string> size = {"workload.tasks", "workload.obstacles",
                                             "workload.max_tries", "planner.max_iterations",
                                             "planner.refine_iterations"};
  return size.count(k) > 0;
}

std::string small_or_invalid(Rng& rng) {
  static const std::vector<std::string> v = {"0",    "-1",  "1",      "2",    "0.5",  "1e999",
                                             ".nan", "abc", "[]",     "{}",   "-0",   "~",
                                             "''",   "1.5", "-1e999", "true", "\xff", "3"};
  return rng.pick(v);
}

// A mutated key path: known, or a near miss.
std::string mutate_key(Rng& rng, const std::vector<std::string>& keys) {
  std::string k = pick_spread(rng, keys, '.');
  if (!rng.chance(0.12)) return k;
  switch (rng.below(7)) {
    case 0:
      return k + "x";
    case 1:
      return k + ".extra";
    case 2:
      return "planner.time_limit_s";
    case 3:
      return k.substr(0, k.size() / 2);
    case 4:
      return k + "\n";
    case 5:
      return "robot.joints.99.limits";
    default:
      return "." + k;
  }
}

// A value of the right kind near the shipped one (so that more mutated commands run).
std::string plausible_value(Rng& rng, const std::string& key, const Json& resolved,
                            const std::vector<std::string>& raws) {
  std::string ptr;
  for (char c : key) ptr += c == '.' ? '/' : c;
  const Json::json_pointer p("/" + ptr);
  if (!resolved.contains(p)) return rng.pick(raws);
  const Json& v = resolved[p];
  static const double factors[] = {0, 2, 0.5, 10, 0.1, -1, 3, 0.25, 1.5, 100};
  const double f = factors[rng.below(10)];
  char b[64];
  if (v.is_boolean()) return v.get<bool>() ? "false" : "true";
  if (v.is_number_integer()) {
    if (is_size_key(key)) return std::to_string(1 + rng.below(3));
    std::snprintf(b, sizeof b, "%lld", static_cast<long long>(std::llround(v.get<double>() * f)));
    return b;
  }
  if (v.is_number()) {
    std::snprintf(b, sizeof b, "%.6g", v.get<double>() * f);
    return b;
  }
  if (v.is_array() && !v.empty() && v[0].is_number()) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      std::snprintf(b, sizeof b, "%.6g", v[i].get<double>() * f);
      s += (i ? ", " : "") + std::string(b);
    }
    return s + "]";
  }
  return rng.pick(raws);
}

std::string mutate_value(Rng& rng, const std::string& key, const Json& resolved,
                         const std::vector<std::string>& raws) {
  if (is_size_key(key)) return small_or_invalid(rng);
  // The original value, scaled, sometimes.
  std::string ptr;
  for (char c : key) ptr += c == '.' ? '/' : c;
  const Json::json_pointer p("/" + ptr);
  if (rng.chance(0.35) && resolved.contains(p) && resolved[p].is_number()) {
    return scaled(rng, resolved[p].get<double>());
  }
  return rng.pick(raws);
}

// ---- case makers (pure functions of the case index) --------------------------------------------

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

struct TaskCase {
  int robot = 0;
  std::string text;
  std::string desc;
};

TaskCase make_task_case(int i) {
  static const std::vector<std::string> raws = json_raw_values();
  Rng rng(kSeed ^ 0x7A5C5ull, static_cast<std::uint64_t>(i));
  TaskCase c;
  c.robot = static_cast<int>(rng.below(4));
  const RobotInputs& in = inputs()[static_cast<std::size_t>(c.robot)];
  if (rng.chance(0.7)) {
    const Mutated m = mutate_tree(
        rng, in.tasks, raws, [](const Json& j) { return j.dump(1); }, false);
    c.text = m.text;
    c.desc = in.name + " task set, " + m.desc;
    if (rng.chance(0.2)) {
      std::string d;
      c.text = mutate_text(rng, c.text, d);
      c.desc += "then " + d;
    }
  } else {
    std::string d;
    c.text = mutate_text(rng, in.tasks.dump(1), d);
    c.desc = in.name + " task set text, " + d;
  }
  return c;
}

class Fuzz : public ::testing::Test {
 protected:
  static void TearDownTestSuite() {
    std::printf("%s (%.1f s)\n", total().line("fuzz").c_str(), total_seconds());
  }

  // Tallies `results`, prints every failure with how to reproduce it, and fails the test.
  static void report(const std::string& what, const std::vector<Outcome>& results,
                     const std::function<std::string(int)>& reproduce, double seconds) {
    Tally t;
    for (std::size_t i = 0; i < results.size(); ++i) {
      ++t.cases;
      const Outcome& o = results[i];
      if (std::getenv("SCALEMPA_FUZZ_VERBOSE") && o.kind != 2) {
        std::printf("%s case %zu: %s: %s\n", what.c_str(), i, o.kind ? "error" : "ok",
                    printable(o.detail, 200).c_str());
      }
      if (o.kind == 0) {
        ++t.ok;
      } else if (o.kind == 1) {
        ++t.clean;
      } else {
        ++t.failures;
        ADD_FAILURE() << what << " case " << i << ": " << o.detail
                      << "\n  reproduce: " << reproduce(static_cast<int>(i));
      }
    }
    total().add(t);
    total_seconds() += seconds;
    std::printf("%s (%.1f s)\n", t.line("fuzz " + what).c_str(), seconds);
  }
};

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

TEST_F(Fuzz, TaskSetsInProcess) {
  (void)inputs();
  const TempDir dir("scalempa-fuzz-tasks");
  const double start = now_s();
  const auto results = run_isolated(kTaskCases, [&](int i) -> Outcome {
    const TaskCase c = make_task_case(i);
    const RobotInputs& in = inputs()[static_cast<std::size_t>(c.robot)];
    const std::string path = dir.write("tasks-" + std::to_string(i) + ".json", c.text);
    Outcome out;
    try {
      const TaskSet set = load_task_set(path);
      validate_tasks(set, *in.robot, path);
      out = {0, ""};
    } catch (const InputError& e) {
      out = judge_input_error(e.what(), {path});
    } catch (const std::exception& e) {
      out = {2, std::string("not an InputError: ") + typeid(e).name() + ": " + printable(e.what())};
    } catch (...) {
      out = {2, "an exception that is not a std::exception"};
    }
    std::error_code ec;
    fs::remove(path, ec);
    return out;
  });
  report(
      "task sets in process", results,
      [&](int i) {
        const TaskCase c = make_task_case(i);
        const fs::path saved = failure_dir() / ("tasks-" + std::to_string(i) + ".json");
        std::ofstream(saved, std::ios::binary) << c.text;
        return c.desc + "\n  input saved: " + saved.string() + " (scalempa plan configs/" +
               inputs()[static_cast<std::size_t>(c.robot)].name + ".yaml --tasks " +
               saved.string() + " --planner grid --report /tmp/r.json)";
      },
      now_s() - start);
}

// ---- whole commands --------------------------------------------------------------------------

// The key paths check-config prints for each shipped config.
std::vector<std::vector<std::string>> printed_keys() {
  std::vector<std::vector<std::string>> all;
  for (const char* name : kRobots) {
    const ProcResult r = scalempa({"check-config", config(name)}, 60);
    std::vector<std::string> keys;
    if (r.exit_code == 0) {
      const YAML::Node root = YAML::Load(r.out);
      std::function<void(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& n,
                                                                            const std::string& at) {
        if (n.IsMap()) {
          for (auto it = n.begin(); it != n.end(); ++it) {
            const std::string p = at.empty() ? it->first.Scalar() : at + "." + it->first.Scalar();
            keys.push_back(p);
            walk(it->second, p);
          }
        } else if (n.IsSequence()) {
          for (std::size_t i = 0; i < n.size(); ++i) {
            if (!n[i].IsMap()) continue;
            const std::string p = at + "." + std::to_string(i);
            keys.push_back(p);
            walk(n[i], p);
          }
        }
      };
      walk(root, "");
    }
    keys.push_back("planner.time_limit_s");
    all.push_back(keys);
  }
  return all;
}

struct CommandCase {
  std::vector<std::string> args;        // the command under test
  std::vector<std::string> check_args;  // check-config with the same config and --set (or empty)
  std::set<std::string> outputs;        // names in the folder it writes on success
  std::string report;                   // the report's name (or empty)
  bool task_file = false;               // gen-tasks: the output is a task file
};

CommandCase make_command_case(int i, const std::vector<std::vector<std::string>>& keys,
                              const fs::path& dir) {
  static const std::vector<std::string> raws = yaml_raw_values();
  Rng rng(kSeed ^ 0xC0FFEEull, static_cast<std::uint64_t>(i));
  CommandCase c;
  const std::size_t robot = rng.below(4);
  const RobotInputs& in = inputs()[robot];
  const auto out = [&](const std::string& name) { return (dir / name).string(); };
  const int kind = static_cast<int>(rng.below(100));
  if (kind >= 85) {  // gen-tasks
    static const std::vector<std::string> robots = {
        "drone", "rozum",           "viperx300", "baxter",     "",
        "nobot", "../robots/drone", "\xff",      "drone.yaml", "/dev/null"};
    static const std::vector<std::string> nums = {"0",     "1",    "2",          "-1",     "1.5",
                                                  "1e999", "nan",  "abc",        "",       "1e308",
                                                  "-0",    "0x10", "2147483648", "1e-300", "40"};
    c.args = {"gen-tasks", "--robot",
              rng.chance(0.8) ? std::string(kRobots[robot]) : rng.pick(robots)};
    if (c.args[2] == "drone" || rng.chance(0.1)) {
      c.args.insert(c.args.end(),
                    {"--workspace", rng.chance(0.5) ? rng.pick(nums) : scaled(rng, 160)});
    }
    c.args.insert(c.args.end(), {"--obstacles",
                                 rng.chance(0.6) ? std::to_string(rng.below(20)) : rng.pick(nums)});
    c.args.insert(c.args.end(),
                  {"--tasks", rng.chance(0.7) ? std::to_string(1 + rng.below(2)) : rng.pick(nums)});
    c.args.insert(c.args.end(), {"--seed", rng.chance(0.6) ? std::to_string(rng.next() % 100000)
                                                           : rng.pick(nums)});
    if (rng.chance(0.3))
      c.args.insert(c.args.end(), {"--max-tries", rng.chance(0.5) ? "5" : rng.pick(nums)});
    if (rng.chance(0.3)) c.args.push_back("--axis-aligned");
    const int o = static_cast<int>(rng.below(10));
    const std::string target = o == 0 ? out("nodir/t.json") : o == 1 ? dir.string() : out("t.json");
    c.args.insert(c.args.end(), {"--out", target});
    if (o >= 2) c.outputs = {"t.json"};
    c.task_file = true;
    return c;
  }
  const std::string cmd = kind < 40 ? "run" : kind < 75 ? "plan" : "check-config";
  std::vector<std::string> sets = {"workload.tasks=1", "planner.max_iterations=300"};
  const bool plausible = rng.chance(0.5);
  const int n = plausible ? 1 : 1 + static_cast<int>(rng.below(3));
  for (int k = 0; k < n; ++k) {
    const std::string key =
        plausible ? pick_spread(rng, keys[robot], '.') : mutate_key(rng, keys[robot]);
    if (key == "workload.tasks" || key == "planner.max_iterations") continue;
    sets.push_back(key + "=" +
                   (plausible ? plausible_value(rng, key, in.resolved, raws)
                              : mutate_value(rng, key, in.resolved, raws)));
  }
  c.args = {cmd, in.config_path};
  for (const auto& s : sets) c.args.insert(c.args.end(), {"--set", s});
  if (cmd == "run") {
    c.args.insert(c.args.end(), {"--report", out("r.json")});
    c.outputs.insert("r.json");
    c.report = "r.json";
    if (rng.chance(0.3)) {
      c.args.insert(c.args.end(), {"--vcd", out("v.vcd")});
      c.outputs.insert("v.vcd");
    }
    if (rng.chance(0.3)) {
      c.args.insert(c.args.end(), {"--trace", out("t.json")});
      c.outputs.insert("t.json");
      if (rng.chance(0.5)) c.args.insert(c.args.end(), {"--trace-window", "0:0-20"});
    }
  } else if (cmd == "plan") {
    c.args.insert(c.args.end(), {"--planner", "grid", "--report", out("r.json")});
    c.outputs.insert("r.json");
    c.report = "r.json";
    if (rng.chance(0.3)) {
      c.args.insert(c.args.end(), {"--csv", out("c.csv")});
      c.outputs.insert("c.csv");
    }
    if (rng.chance(0.2)) c.args.push_back("--nn-check");
  }
  if (cmd != "check-config") {
    if (rng.chance(0.3)) c.args.push_back("--no-wall-time");
    c.check_args = {"check-config", in.config_path};
    for (const auto& s : sets) c.check_args.insert(c.check_args.end(), {"--set", s});
  }
  return c;
}

// The problems with one command's result ("" if none).
std::string judge_command(const CommandCase& c, const ProcResult& r, const fs::path& dir) {
  const std::string cl = command_line(c.args);
  if (r.timed_out || r.term_signal || (r.exit_code != 0 && r.exit_code != 2)) {
    return cl + ": " + r.describe();
  }
  if (!temporaries(dir).empty()) return cl + ": temporaries left: " + r.describe();
  if (r.exit_code == 2) {
    const std::string p = error_line_problem(r.err, command_sources(c.args));
    if (!p.empty()) return cl + ": " + p + ": " + r.describe();
    const auto left = entries(dir);
    if (!left.empty()) return cl + ": left after exit 2: " + join(left) + "; " + r.describe();
    return "";
  }
  for (const auto& o : c.outputs) {
    std::error_code ec;
    if (!fs::is_regular_file(dir / o, ec)) return cl + ": exit 0 but no " + o;
  }
  if (!c.report.empty()) {
    const std::string p = report_problem(dir / c.report);
    if (!p.empty()) return cl + ": report: " + p;
  }
  if (c.task_file && !c.outputs.empty()) {
    const std::string p = report_problem(dir / *c.outputs.begin());
    if (!p.empty()) return cl + ": task file: " + p;
  }
  return "";
}

TEST_F(Fuzz, WholeCommands) {
  (void)inputs();
  const double start = now_s();
  const auto keys = printed_keys();
  for (std::size_t r = 0; r < keys.size(); ++r) {
    ASSERT_GT(keys[r].size(), 20u) << "check-config " << kRobots[r] << " printed no keys";
  }
  const TempDir root("scalempa-fuzz-commands");
  std::vector<std::vector<Outcome>> results(static_cast<std::size_t>(kCommandCases));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i; (i = next++) < kCommandCases;) {
      const fs::path dir = root.path() / ("case-" + std::to_string(i));
      fs::create_directories(dir);
      const CommandCase c = make_command_case(i, keys, dir);
      auto& out = results[static_cast<std::size_t>(i)];
      const ProcResult r = scalempa(c.args, kCommandTimeout);
      std::string problem = judge_command(c, r, dir);
      out.push_back({problem.empty() ? (r.exit_code == 0 ? 0 : 1) : 2, problem});
      if (!c.check_args.empty()) {
        CommandCase check;
        check.args = c.check_args;
        const ProcResult k = scalempa(c.check_args, kCommandTimeout);
        std::string kp = judge_command(check, k, dir / "none");
        if (kp.empty() && r.exit_code == 2 && !r.timed_out &&
            (k.exit_code != 2 || k.err != r.err)) {
          kp = command_line(c.check_args) + ": check-config does not reject what " + c.args[0] +
               " rejects with the same line: " + c.args[0] + " said <<" + r.err +
               ">>, check-config: " + k.describe();
        }
        out.push_back({kp.empty() ? (k.exit_code == 0 ? 0 : 1) : 2, kp});
      }
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  std::vector<Outcome> flat;
  for (const auto& v : results) flat.insert(flat.end(), v.begin(), v.end());
  report(
      "whole commands", flat, [](int) { return std::string("the command line above"); },
      now_s() - start);
}

}  // namespace
}  // namespace scalempa
