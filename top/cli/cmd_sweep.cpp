// scalempa sweep SWEEP.yaml [-j N] [--out DIR] [--resume] [--ompl-db FILE]
// scalempa sweep SWEEP.yaml --emit slurm|parallel [--out DIR] [--resume] [--max-array-size N]
// scalempa sweep collect DIR [--ompl-db FILE] [--baseline POINT]
// scalempa sweep point DIR/points/KEY
//
// A parameter sweep over a run config (top/sweep/): the points of a sweep file, each run as its
// own child process, their reports merged into DIR/results.csv and DIR/results.md. --ompl-db
// also writes every complete point's report as one experiment of an OMPL benchmark database
// (top/sweep/sweep_ompl_db.h), reserved before any point runs and written whole at the end (not
// after an interrupt). Exit status 0 if every point is ok, 1 if any failed (or, for collect, is
// not complete), 2 for bad input, 128 + the signal if interrupted. collect --baseline also writes
// every point against the POINT, paired per task (DIR/baseline.csv, baseline.md;
// top/sweep/sweep_baseline.h).
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "models/util/input_error.h"
#include "models/util/output_files.h"
#include "top/cli/args.h"
#include "top/cli/commands.h"
#include "top/sweep/sweep_baseline.h"
#include "top/sweep/sweep_emit.h"
#include "top/sweep/sweep_ompl_db.h"
#include "top/sweep/sweep_point.h"
#include "top/sweep/sweep_points.h"
#include "top/sweep/sweep_results.h"
#include "top/sweep/sweep_runner.h"
#include "top/sweep/sweep_spec.h"

namespace scalempa {
namespace {

std::string totals_text(const SweepTotals& t) {
  std::string s = std::to_string(t.points) + " points: " + std::to_string(t.ok) + " ok, " +
                  std::to_string(t.failed) + " failed";
  if (t.pending > 0) s += ", " + std::to_string(t.pending) + " not run";
  return s;
}

// The files of the sweep folder `dir` (sweep_dir.h) as inputs of `outputs`: an output named
// among them (an --ompl-db of DIR/results.csv) would be overwritten by the sweep, or overwrite it.
void name_sweep_files(OutputFiles& outputs, const std::string& dir) {
  namespace fs = std::filesystem;
  for (const char* name :
       {"sweep.json", "results.csv", "results.md", "baseline.csv", "baseline.md", "jobs.txt"}) {
    outputs.input("the sweep folder's", (fs::path(dir) / name).string());
  }
  // The manifests and Slurm scripts of earlier emissions (numbered), which queued jobs read.
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto is = [&name](const std::string& head, const std::string& tail) {
      return name.size() >= head.size() + tail.size() && name.compare(0, head.size(), head) == 0 &&
             name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
    };
    if (is("manifest", ".tsv") || is("sweep", ".slurm"))
      outputs.input("the sweep folder's", it->path().string());
  }
  outputs.input_folder("the sweep folder's", (fs::path(dir) / "points").string());
}

// The database of the sweep folder `dir` into the reserved output `file`, and its line.
void write_db(OutputFiles& outputs, const std::string& temporary, const std::string& dir,
              const std::string& file) {
  const int experiments = write_sweep_ompl_db(dir, temporary, outputs.shown_as(file));
  outputs.commit();
  std::cout << "  OMPL benchmark database: " << file << " (" << experiments << " experiment"
            << (experiments == 1 ? "" : "s") << ")\n";
}

int cmd_collect(int argc, char** argv) {
  const Args args(argc, argv, 3, command_spec("sweep collect"));
  if (args.positional().size() != 1) throw InputError("sweep collect: expects one sweep folder");
  const std::string dir = args.positional()[0];
  OutputFiles outputs;
  name_sweep_files(outputs, dir);
  const std::string ompl_db = args.get("--ompl-db");
  const std::string ompl_db_temporary =
      args.has("--ompl-db") ? outputs.reserve("--ompl-db", ompl_db) : "";
  const SweepTotals t = collect(dir);
  if (args.has("--baseline")) write_baseline_comparison(dir, args.get("--baseline"));
  std::cout << "sweep collect: " << totals_text(t) << "\n  results: " << dir << "/results.csv, "
            << dir << "/results.md\n";
  if (args.has("--baseline")) {
    std::cout << "  against " << args.get("--baseline") << ": " << dir << "/baseline.csv, " << dir
              << "/baseline.md\n";
  }
  if (args.has("--ompl-db")) write_db(outputs, ompl_db_temporary, dir, ompl_db);
  if (t.failed > 0 || t.pending > 0) {
    std::cerr << "scalempa: sweep collect: " << t.failed << " failed and " << t.pending
              << " incomplete of " << t.points << " points\n";
    return 1;
  }
  return 0;
}

int cmd_point(int argc, char** argv) {
  const Args args(argc, argv, 3, command_spec("sweep point"));
  if (args.positional().size() != 1)
    throw InputError("sweep point: expects one point folder (DIR/points/KEY)");
  const std::string dir = args.positional()[0];
  const int status = run_point(dir);
  if (status == 1) {
    // For the logs of a scheduler; the local driver discards it (the row has error.txt).
    std::cerr << "scalempa: sweep point " << dir << ": failed; see " << dir << "/error.txt\n";
  }
  return status;
}

}  // namespace

int cmd_sweep(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[2]) == "collect") return cmd_collect(argc, argv);
  if (argc >= 3 && std::string(argv[2]) == "point") return cmd_point(argc, argv);
  const Args args(argc, argv, 2, command_spec("sweep"));
  if (args.positional().size() != 1) throw InputError("sweep: expects one sweep file");
  const long long jobs = args.integer("-j", 1);
  if (jobs < 1 || jobs > 256) throw InputError("-j " + args.get("-j") + ": must be 1 to 256");
  const std::string out = args.get("--out", "sweep-out");
  const SweepSpec spec = parse_sweep_file(args.positional()[0]);

  if (args.has("--emit") && args.has("--ompl-db")) {
    throw InputError(
        "sweep: --ompl-db: not with --emit (nothing runs here); after the run: scalempa sweep "
        "collect DIR --ompl-db FILE");
  }

  if (args.has("--max-array-size") && args.get("--emit") != "slurm")
    throw InputError("--max-array-size: only with --emit slurm");
  if (args.has("--emit")) {
    EmitOptions options;
    options.kind = args.get("--emit");
    options.resume = args.has("--resume");
    const long long max_array = args.integer("--max-array-size", kSlurmMaxArraySize);
    if (max_array < 1 || max_array > kSlurmMaxArraySizeLimit) {
      throw InputError("--max-array-size " + args.get("--max-array-size") + ": must be 1 to " +
                       std::to_string(kSlurmMaxArraySizeLimit) + " (Slurm's MaxArraySize)");
    }
    options.max_array_size = static_cast<int>(max_array);
    const EmitOutcome e = emit_sweep(spec, out, options);
    if (e.points == 0) {
      std::cout << "sweep: every point in " << e.dir << " is complete; nothing to run\n";
      return 0;
    }
    const std::string also =
        e.complete > 0 ? " (" + std::to_string(e.complete) + " already complete)" : "";
    if (options.kind == "parallel") {
      std::cout << "sweep: wrote " << e.scripts.front() << " for " << e.points << " points" << also
                << "\n  run: " << submit_command(e) << "\n";
    } else if (e.scripts.size() == 1) {
      std::cout << "sweep: wrote " << e.scripts.front() << " for " << e.points << " points" << also
                << ", manifest " << e.manifest << "\n  submit: " << submit_command(e) << "\n";
    } else {
      std::cout << "sweep: wrote " << e.scripts.size() << " Slurm scripts for " << e.points
                << " points" << also << ", arrays of at most " << options.max_array_size
                << " tasks (Slurm's MaxArraySize; --max-array-size to change): "
                << e.scripts.front() << " to " << e.scripts.back() << ", manifest " << e.manifest
                << "\n  submit them all: " << submit_command(e) << "\n";
    }
    std::cout << "  then: scalempa sweep collect " << shell_word(e.dir) << "\n";
    return 0;
  }

  // Reserved before any point runs: a bad path is exit 2 with nothing run.
  OutputFiles outputs;
  outputs.input("SWEEP", args.positional()[0]);
  outputs.input("the sweep's base config", spec.base);
  outputs.input("the sweep's task file", spec.tasks);
  name_sweep_files(outputs, out);
  const std::string ompl_db = args.get("--ompl-db");
  const std::string ompl_db_temporary =
      args.has("--ompl-db") ? outputs.reserve("--ompl-db", ompl_db) : "";
  SweepOptions options;
  options.jobs = static_cast<int>(jobs);
  options.resume = args.has("--resume");
  const SweepOutcome o = run_sweep(spec, out, options);
  std::cout << "sweep: " << totals_text(o.totals) << " (" << o.ran << " run now, " << o.seconds
            << " s)\n  results: " << o.dir << "/results.csv, " << o.dir << "/results.md\n";
  if (o.signal != 0) {
    // Not written: an interrupted command leaves no output (its temporary goes with `outputs`).
    std::cerr << "scalempa: sweep: interrupted (" << strsignal(o.signal) << "): " << o.totals.ok
              << " of " << o.totals.points << " points complete"
              << (args.has("--ompl-db") ? ", no OMPL database written" : "")
              << "; rerun with --resume to go on\n";
    return 128 + o.signal;
  }
  if (args.has("--ompl-db")) write_db(outputs, ompl_db_temporary, o.dir, ompl_db);
  if (o.totals.failed > 0) {
    std::cerr << "scalempa: sweep: " << o.totals.failed << " of " << o.totals.points
              << " points failed (their error is in the error column of " << o.dir
              << "/results.csv)\n";
    return 1;
  }
  return 0;
}

}  // namespace scalempa
