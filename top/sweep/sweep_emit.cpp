#include "top/sweep/sweep_emit.h"

#include <filesystem>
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

std::string slurm_script(const std::string& self, const std::string& dir, int n) {
  const std::string manifest = shell_word((fs::path(dir) / "manifest.tsv").string());
  std::string s;
  s += "#!/bin/bash\n";
  s += "# One Slurm array task per point of the sweep in " + dir + ":\n";
  s += "#   sbatch " + (fs::path(dir) / "sweep.slurm").string() + "\n";
  s += "# then, once the tasks are done: scalempa sweep collect " + dir + "\n";
  s += "#SBATCH --job-name=scalempa-sweep\n";
  s += "#SBATCH --array=0-" + std::to_string(n - 1) + "\n";
  s += "#SBATCH --output=" + (fs::path(dir) / "slurm-%A_%a.out").string() + "\n";
  s += "set -euo pipefail\n";
  s += ": \"${SLURM_ARRAY_TASK_ID:?submit with sbatch (or set SLURM_ARRAY_TASK_ID)}\"\n";
  s += "KEY=$(awk -F'\\t' -v i=\"$SLURM_ARRAY_TASK_ID\" '$1 == i { print $2 }' " + manifest + ")\n";
  s += "if [ -z \"$KEY\" ]; then echo \"no point $SLURM_ARRAY_TASK_ID in \"" + manifest +
       " >&2; exit 2; fi\n";
  s += "exec " + shell_word(self) + " sweep point " +
       shell_word((fs::path(dir) / "points").string()) + "/\"$KEY\"\n";
  return s;
}

}  // namespace

EmitOutcome emit_sweep(const SweepSpec& spec, const std::string& dir_arg, const std::string& kind,
                       bool resume) {
  if (kind != "slurm" && kind != "parallel")
    throw InputError("--emit " + kind + ": expected slurm or parallel");
  const std::string self = self_path("sweep");
  const auto points = expand(spec);
  EmitOutcome outcome;
  outcome.dir = lay_out_sweep(dir_arg, spec, points, resume);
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
    outcome.script = (fs::path(dir) / "jobs.txt").string();
    write_file_atomically(outcome.script, jobs);
  } else {
    std::string manifest;
    for (std::size_t i = 0; i < todo.size(); ++i)
      manifest +=
          std::to_string(i) + "\t" + todo[i].key + "\t" + point_line(self, dir, todo[i].key) + "\n";
    write_file_atomically((fs::path(dir) / "manifest.tsv").string(), manifest);
    outcome.script = (fs::path(dir) / "sweep.slurm").string();
    write_file_atomically(outcome.script, slurm_script(self, dir, outcome.points));
    std::error_code ec;  // executable is a convenience; sbatch and bash do not need it
    fs::permissions(outcome.script, fs::perms::owner_exec | fs::perms::group_exec,
                    fs::perm_options::add, ec);
  }
  return outcome;
}

}  // namespace scalempa
