#include "top/sweep/sweep_emit.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <regex>
#include <set>

#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "top/cli/child_runs.h"
#include "top/sweep/sweep_dir.h"
#include "top/sweep/sweep_points.h"
#include "top/sweep/sweep_results.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;

std::string point_line(const std::string& self, const std::string& dir, const std::string& key) {
  return shell_word(self) + " sweep point " + shell_word(point_dir(dir, key));
}

// A job list holds one command per line and a Slurm script names its paths in comments and
// #SBATCH lines: a path with a line break (or another control character) cannot be written in
// either. sbatch reads a backslash in --output as "no % patterns", which would send every task
// to one log file.
void check_nameable(const std::string& path, const std::string& source, bool slurm) {
  for (const unsigned char c : path) {
    if (c < 0x20 || c == 0x7f) {
      throw InputError(source +
                       ": the path holds a line break or another control character, which a "
                       "job list cannot name");
    }
    if (slurm && c == '\\') {
      throw InputError(source +
                       ": the path holds a backslash, which sbatch reads in #SBATCH --output as "
                       "'ignore the %A_%a patterns'; use another --out");
    }
  }
}

// `path` for an sbatch filename pattern: a literal % is %%.
std::string sbatch_literal(const std::string& path) {
  std::string s;
  for (const char c : path) s += c == '%' ? std::string("%%") : std::string(1, c);
  return s;
}

// The first emission number no manifest or script in `dir` uses.
int next_emission(const std::string& dir) {
  static const std::regex name(
      R"((manifest-([0-9]{1,9})\.tsv)|(sweep-([0-9]{1,9})(-[0-9]+)?\.slurm))");
  int last = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, name)) continue;
    last = std::max(last, std::stoi(m[2].matched ? m[2].str() : m[4].str()));
  }
  return last + 1;
}

// Creates `path` holding `content`; false (nothing written) if it already exists. No script
// names the file until this emission writes its scripts, after it: no reader sees it partial.
bool create_new_file(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw InputError(path + ": cannot create the file: " + std::strerror(errno));
  }
  std::size_t done = 0;
  int error = 0;
  while (error == 0 && done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno != EINTR) {
      error = errno;
    }
  }
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(path.c_str());
    throw InputError(path + ": cannot write the file: " + std::strerror(error));
  }
  return true;
}

struct SlurmArray {
  int chunk = 0, chunks = 1;  // this one (0-based) of how many
  int offset = 0, count = 0;  // manifest indices offset .. offset + count - 1
};

std::string slurm_script(const std::string& self, const std::string& dir,
                         const std::string& manifest, const std::string& submit,
                         const SlurmArray& a) {
  const std::string q_dir = shell_word(dir);
  std::string s;
  s += "#!/bin/bash\n";
  if (a.chunks == 1) {
    s += "# One Slurm array task per point of the sweep in " + q_dir + ",\n# listed in " +
         shell_word(manifest) + ". Submit:\n";
  } else {
    s += "# Slurm array " + std::to_string(a.chunk + 1) + " of " + std::to_string(a.chunks) +
         " of the sweep in " + q_dir + ",\n# points " + std::to_string(a.offset) + "-" +
         std::to_string(a.offset + a.count - 1) + " of " + shell_word(manifest) +
         ". Submit every array:\n";
  }
  s += "#   " + submit + "\n";
  s += "# then, once the tasks are done: scalempa sweep collect " + q_dir + "\n";
  s += "#SBATCH --job-name=scalempa-sweep\n";
  s += "#SBATCH --array=0-" + std::to_string(a.count - 1) + "\n";
  s += "#SBATCH --output=" + shell_word(sbatch_literal(dir) + "/slurm-%A_%a.out") + "\n";
  s += "set -euo pipefail\n";
  s += "T=\"${SLURM_ARRAY_TASK_ID:?submit with sbatch (or set SLURM_ARRAY_TASK_ID)}\"\n";
  s += "MANIFEST=" + shell_word(manifest) + "\n";
  s += "case \"$T\" in '' | *[!0-9]*) T=" + std::to_string(a.count) + " ;; esac\n";
  s += "if [ \"$T\" -ge " + std::to_string(a.count) +
       " ]; then echo \"no task $SLURM_ARRAY_TASK_ID in this array (0-" +
       std::to_string(a.count - 1) + ")\" >&2; exit 2; fi\n";
  s += "I=$((" + std::to_string(a.offset) + " + T))\n";
  s += "KEY=$(awk -F'\\t' -v i=\"$I\" '$1 == i { print $2 }' \"$MANIFEST\")\n";
  s += "if [ -z \"$KEY\" ]; then echo \"no point $I in $MANIFEST\" >&2; exit 2; fi\n";
  s += "exec " + shell_word(self) + " sweep point " +
       shell_word((fs::path(dir) / "points").string()) + "/\"$KEY\"\n";
  return s;
}

std::string padded(int value, int width) {
  std::string s = std::to_string(value);
  return std::string(s.size() < static_cast<std::size_t>(width) ? width - s.size() : 0, '0') + s;
}

void write_slurm(const std::string& self, const std::vector<SweepPoint>& todo, int max_array,
                 EmitOutcome* outcome) {
  const std::string& dir = outcome->dir;
  std::string manifest;
  for (std::size_t i = 0; i < todo.size(); ++i)
    manifest +=
        std::to_string(i) + "\t" + todo[i].key + "\t" + point_line(self, dir, todo[i].key) + "\n";
  int n = next_emission(dir);
  while (!create_new_file((fs::path(dir) / ("manifest-" + std::to_string(n) + ".tsv")).string(),
                          manifest))
    ++n;  // another emission took it meanwhile
  outcome->emission = n;
  outcome->manifest = (fs::path(dir) / ("manifest-" + std::to_string(n) + ".tsv")).string();

  const int total = static_cast<int>(todo.size());
  const int chunks = (total + max_array - 1) / max_array;
  const int width = static_cast<int>(std::to_string(chunks).size());
  for (int c = 0; c < chunks; ++c) {
    const std::string name =
        "sweep-" + std::to_string(n) + (chunks == 1 ? "" : "-" + padded(c + 1, width)) + ".slurm";
    outcome->scripts.push_back((fs::path(dir) / name).string());
  }
  const std::string submit = submit_command(*outcome);
  for (int c = 0; c < chunks; ++c) {
    SlurmArray a;
    a.chunk = c;
    a.chunks = chunks;
    a.offset = c * max_array;
    a.count = std::min(max_array, total - a.offset);
    const std::string& script = outcome->scripts[static_cast<std::size_t>(c)];
    write_file_atomically(script, slurm_script(self, dir, outcome->manifest, submit, a));
    std::error_code ec;  // executable is a convenience; sbatch and bash do not need it
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add,
                    ec);
  }
}

}  // namespace

EmitOutcome emit_sweep(const SweepSpec& spec, const std::string& dir_arg,
                       const EmitOptions& options) {
  const std::string& kind = options.kind;
  if (kind != "slurm" && kind != "parallel")
    throw InputError("--emit " + kind + ": expected slurm or parallel");
  if (options.max_array_size < 1 || options.max_array_size > kSlurmMaxArraySizeLimit) {
    throw InputError("--max-array-size " + std::to_string(options.max_array_size) +
                     ": must be 1 to " + std::to_string(kSlurmMaxArraySizeLimit) +
                     " (Slurm's MaxArraySize)");
  }
  const std::string self = self_path("sweep");
  check_nameable(fs::absolute(dir_arg).lexically_normal().string(), "--out " + dir_arg,
                 kind == "slurm");
  check_nameable(self, self, kind == "slurm");
  const auto points = expand(spec);
  EmitOutcome outcome;
  outcome.dir = lay_out_sweep(dir_arg, spec, points, options.resume);
  const std::string& dir = outcome.dir;
  const auto todo = incomplete_points(dir, points);
  outcome.points = static_cast<int>(todo.size());
  std::set<std::string> keys;
  for (const auto& p : points) keys.insert(p.key);
  outcome.complete = static_cast<int>(keys.size() - todo.size());
  collect(dir);  // a table of what there is (all pending, or what a resume found complete)
  if (todo.empty()) return outcome;  // every point is complete: nothing to run

  if (kind == "parallel") {
    std::string jobs;
    for (const auto& p : todo) jobs += point_line(self, dir, p.key) + "\n";
    outcome.scripts.push_back((fs::path(dir) / "jobs.txt").string());
    write_file_atomically(outcome.scripts.back(), jobs);
  } else {
    write_slurm(self, todo, options.max_array_size, &outcome);
  }
  return outcome;
}

std::string submit_command(const EmitOutcome& outcome) {
  if (outcome.scripts.size() == 1) {
    const std::string& s = outcome.scripts.front();
    return fs::path(s).extension() == ".slurm" ? "sbatch " + shell_word(s)
                                               : "parallel < " + shell_word(s);
  }
  return "for s in " + shell_word(outcome.dir) + "/sweep-" + std::to_string(outcome.emission) +
         "-*.slurm; do sbatch \"$s\"; done";
}

}  // namespace scalempa
