#pragma once
// Helpers for tests that run the scalempa program as a child process (through
// child_process.h): fresh temporary folders, leftover checks, the promised error-line form and a
// walk over a JSON report for numbers that are not finite.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/models/child_process.h"

namespace scalempa::cli_harness {
namespace fs = std::filesystem;

inline const std::string& binary() {
  static const std::string b = SCALEMPA_BINARY;
  return b;
}
inline const std::string& configs() {
  static const std::string c = SCALEMPA_CONFIGS;
  return c;
}
inline std::string config(const std::string& name) {
  return configs() + "/" + name + ".yaml";
}

// The lines of `text`, without their newlines.
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// `scalempa ARGS` with a time limit.
inline ProcResult scalempa(const std::vector<std::string>& args, double timeout_s = 20,
                           const std::string& cwd = "") {
  std::vector<std::string> argv{binary()};
  argv.insert(argv.end(), args.begin(), args.end());
  ProcOptions o;
  o.timeout_s = timeout_s;
  o.cwd = cwd;
  return run_process(argv, o);
}

// `scalempa ARGS` with the process options `o` (a file-size limit, a signal, ...).
inline ProcResult scalempa(const std::vector<std::string>& args, const ProcOptions& o) {
  std::vector<std::string> argv{binary()};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv, o);
}

inline std::string shell_quote(const std::string& s) {
  bool plain = !s.empty();
  for (unsigned char c : s) plain &= std::isalnum(c) || std::strchr("/._-=,:+[]", c) != nullptr;
  if (plain) return s;
  std::string q;
  bool ansi = false;
  for (unsigned char c : s) ansi |= c < 0x20 || c >= 0x7f || c == '\'' || c == '\\';
  if (!ansi) return "'" + s + "'";
  q = "$'";
  for (unsigned char c : s) {
    if (c == '\'' || c == '\\') {
      q += '\\';
      q += static_cast<char>(c);
    } else if (c == '\n') {
      q += "\\n";
    } else if (c < 0x20 || c >= 0x7f) {
      char h[8];
      std::snprintf(h, sizeof h, "\\x%02x", c);
      q += h;
    } else {
      q += static_cast<char>(c);
    }
  }
  return q + "'";
}

// The command line, for messages (paste into a shell from /work/main to reproduce).
inline std::string command_line(const std::vector<std::string>& args) {
  std::string s = "scalempa";
  for (const auto& a : args) {
    std::string shown = a;
    if (shown.rfind(configs() + "/", 0) == 0)
      shown = "configs/" + shown.substr(configs().size() + 1);
    s += " " + shell_quote(shown);
  }
  return s;
}

// A fresh folder /tmp/scalempa-bad-input-XXXXXX (mkdtemp), removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "scalempa-bad-input") {
    std::string tmpl = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (mkdtemp(buf.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = buf.data();
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string str(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

 private:
  fs::path path_;
};

// Every entry under `dir` (relative paths), recursively; special files included.
inline std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    names.insert(it->path().lexically_relative(dir).string());
  }
  return names;
}

inline bool is_temporary_name(const std::string& name) {
  return name.find(".tmp.") != std::string::npos ||
         name.find(".partial.vcd") != std::string::npos ||
         name.find(".partial") != std::string::npos;
}

// Entries under `dir` that are temporaries.
inline std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> t;
  for (const auto& e : entries(dir)) {
    if (is_temporary_name(fs::path(e).filename().string())) t.push_back(e);
  }
  return t;
}

inline std::string join(const std::set<std::string>& s) {
  std::string j;
  for (const auto& e : s) j += (j.empty() ? "" : ", ") + e;
  return j.empty() ? "(none)" : j;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A JSON file the program wrote, keys in their written order.
inline nlohmann::ordered_json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::ordered_json::parse(in);
}

inline bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

// The sources an error line of the command `args` (args[0] the command) may start with: the
// config file, each "--set k=v" (and a task file one names), each option and its value.
inline std::vector<std::string> command_sources(const std::vector<std::string>& args) {
  std::vector<std::string> s;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--set" && i + 1 < args.size()) {
      s.push_back("--set " + args[++i]);
      // The task file a --set names is a source of its own.
      const std::string tf = "workload.tasks_file=";
      if (starts_with(args[i], tf)) s.push_back(args[i].substr(tf.size()));
    } else if (starts_with(a, "--")) {
      s.push_back(a);
      if (i + 1 < args.size() && !starts_with(args[i + 1], "--")) {
        s.push_back(a + " " + args[i + 1]);
        s.push_back(args[i + 1]);
        ++i;
      }
    } else {
      s.push_back(a);
    }
  }
  std::sort(s.begin(), s.end(), [](const auto& x, const auto& y) { return x.size() > y.size(); });
  return s;
}

// The promised failure form on stderr: exactly ONE line
//   scalempa: error: SOURCE[:LINE]: what is wrong
// where SOURCE is one of `sources` (config file, "--set k=v", task file, option, output path)
// or any existing regular file (a config the command's config refers to). Returns "" if the
// text has that form, else what is wrong with it.
inline std::string error_line_problem(const std::string& err,
                                      const std::vector<std::string>& sources) {
  const std::string prefix = "scalempa: error: ";
  if (err.empty()) return "stderr is empty";
  if (err.back() != '\n') return "stderr does not end with a newline";
  const auto lines = std::count(err.begin(), err.end(), '\n');
  if (lines != 1) return "stderr has " + std::to_string(lines) + " lines, not one";
  if (!starts_with(err, prefix)) return "stderr does not start with '" + prefix + "'";
  const std::string rest = err.substr(prefix.size(), err.size() - prefix.size() - 1);
  std::size_t after = std::string::npos;
  // A source holding control characters or bytes outside ASCII (a newline or a non-UTF-8 byte
  // in a --set) is shown made safe for one line; accept the usual spellings.
  std::vector<std::string> all = sources;
  for (const auto& s : sources) {
    if (std::none_of(s.begin(), s.end(), [](unsigned char c) { return c < 0x20 || c >= 0x7f; }))
      continue;
    for (const char* ctl : {"; ", "\\n", " ", "", "?", "\\x0a", "\\u000a"}) {
      for (int high = 0; high < 3; ++high) {
        std::string v;
        for (unsigned char c : s) {
          char h[8];
          if (c < 0x20 || c == 0x7f) {
            if (c == '\n' || high == 0) {
              v += ctl;
            } else {
              std::snprintf(h, sizeof h, high == 1 ? "\\x%02X" : "\\x%02x", c);
              v += h;
            }
          } else if (c >= 0x80 && high > 0) {
            std::snprintf(h, sizeof h, high == 1 ? "\\x%02X" : "\\x%02x", c);
            v += h;
          } else {
            v += static_cast<char>(c);
          }
        }
        all.push_back(v);
      }
    }
  }
  for (const auto& s : all) {
    if (!s.empty() && starts_with(rest, s) && rest.size() > s.size() && rest[s.size()] == ':') {
      after = s.size();
      break;
    }
  }
  if (after == std::string::npos && starts_with(rest, "--set ") &&
      std::any_of(sources.begin(), sources.end(),
                  [](const std::string& s) { return starts_with(s, "--set "); })) {
    // A --set shown shortened or escaped in some other way: up to the first ": ".
    const auto colon = rest.find(": ", 6);
    if (colon != std::string::npos) after = colon;
  }
  if (after == std::string::npos) {
    // A referenced file (e.g. configs/robots/drone.yaml).
    const auto colon = rest.find(':');
    if (colon != std::string::npos && colon > 0) {
      std::error_code ec;
      if (fs::is_regular_file(rest.substr(0, colon), ec)) after = colon;
    }
  }
  if (after == std::string::npos)
    return "the line does not start with a known SOURCE followed by ':'";
  std::size_t p = after + 1;
  while (p < rest.size() && std::isdigit(static_cast<unsigned char>(rest[p]))) ++p;  // [:LINE]
  if (p > after + 1) {
    if (p >= rest.size() || rest[p] != ':') return "SOURCE:LINE not followed by ':'";
    ++p;
  }
  if (p >= rest.size() || rest[p] != ' ') return "no ': ' after the SOURCE";
  const std::string what = rest.substr(p + 1);
  if (what.find_first_not_of(' ') == std::string::npos) return "nothing after the SOURCE";
  return "";
}

// "" if every number in `j` is finite and no null appears (a null is where nlohmann writes a
// NaN or infinity), else the JSON path of the first offender.
inline std::string non_finite_path(const nlohmann::json& j, const std::string& path = "") {
  if (j.is_null()) return (path.empty() ? "/" : path) + " is null";
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    return (path.empty() ? "/" : path) + " is not finite";
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string p = non_finite_path(it.value(), path + "/" + it.key());
      if (!p.empty()) return p;
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string p = non_finite_path(j[i], path + "/" + std::to_string(i));
      if (!p.empty()) return p;
    }
  }
  return "";
}

// "" if `file` is a JSON report with only finite numbers, else what is wrong.
inline std::string report_problem(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return file.string() + ": no report written";
  const std::string text = slurp(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    return file.string() + ": not valid JSON: " + e.what();
  }
  const std::string p = non_finite_path(j);
  return p.empty() ? "" : file.string() + ": " + p;
}

}  // namespace scalempa::cli_harness
