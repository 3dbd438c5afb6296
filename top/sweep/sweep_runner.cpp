#include "top/sweep/sweep_runner.h"

#include <unistd.h>

#include <chrono>
#include <map>
#include <optional>
#include <set>

#include "models/util/atomic_file.h"
#include "top/cli/child_runs.h"
#include "top/sweep/subprocess.h"
#include "top/sweep/sweep_dir.h"
#include "top/sweep/sweep_points.h"
#include "top/sweep/sweep_progress.h"
#include "top/sweep/sweep_signals.h"

namespace scalempa {

SweepOutcome run_sweep(const SweepSpec& spec, const std::string& dir_arg,
                       const SweepOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string self = self_path("sweep");
  const std::vector<SweepPoint> points = expand(spec);
  SweepOutcome outcome;
  outcome.dir = lay_out_sweep(dir_arg, spec, points, options.resume);
  const std::string& dir = outcome.dir;
  const std::vector<SweepPoint> todo = incomplete_points(dir, points);

  SweepResults results(dir);
  results.write();
  std::set<std::string> keys;  // points sharing a key run once: progress counts keys
  for (const SweepPoint& p : points) keys.insert(p.key);
  const int distinct = static_cast<int>(keys.size());
  int done = distinct - static_cast<int>(todo.size()), failed = 0;
  SweepProgress progress(distinct, done);

  // Installed until the last line is written: a signal now only stops the starting of points.
  std::optional<SweepSignals> signals;
  signals.emplace();
  std::map<pid_t, std::string> running;  // pid -> key
  std::size_t next = 0;
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, options.jobs));
  while (true) {
    while (SweepSignals::received() == 0 && running.size() < jobs && next < todo.size()) {
      const std::string& key = todo[next++].key;
      running[spawn_child({self, "sweep", "point", point_dir(dir, key)})] = key;
    }
    if (running.empty()) break;
    ChildStatus status;
    auto it = running.begin();
    while (it != running.end() && !reap_child(it->first, &status)) ++it;
    if (it == running.end()) {
      if (options.progress) progress.update(done, failed);
      ::usleep(20000);  // a signal cuts this short
      continue;
    }
    const std::string key = it->second;
    running.erase(it);
    const std::string pd = point_dir(dir, key);
    if (point_complete(pd)) {
      ++done;
      ++outcome.ran;
    } else if (interrupted_status(status) == 0 || SweepSignals::received() == 0) {
      // Failed (the point wrote error.txt), unless the point process itself could not.
      if (status.exit_code != 1) {
        write_file_atomically(point_error(pd),
                              "scalempa sweep point " + pd + ": " + describe(status) + "\n");
      }
      ++failed;
      ++outcome.ran;
    }
    results.refresh(key);
    results.write();
    if (options.progress) progress.update(done, failed);
  }
  outcome.totals = results.write();
  if (options.progress) progress.finish(done, failed);
  // The signal is read once the handlers are uninstalled, so one that lands after the last
  // point (while the results are written) still makes this an interrupted sweep; from now on the
  // program's own handlers end it with the same status.
  signals.reset();
  outcome.signal = SweepSignals::received();
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace scalempa
