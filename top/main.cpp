// scalempa: the command-line program. Bad input of any kind ends in one error line on stderr and
// exit status 2.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <string>

#include "models/util/input_error.h"
#include "models/util/output_files.h"
#include "top/cli/commands.h"

namespace {

struct Command {
  int (*run)(int, char**);
  const char* usage;
};

const std::map<std::string, Command>& commands() {
  static const std::map<std::string, Command> table = {
      {"gen-tasks",
       {scalempa::cmd_gen_tasks,
        "gen-tasks --robot NAME [--workspace SIDE] --obstacles M --tasks N --seed S --out FILE "
        "[--axis-aligned] [--max-tries K] [--certify [--certify-planner rrtstar|rrtconnect] "
        "[--config CONFIG] [--set key.path=value ...] [--certify-iterations I] [--certify-time S] "
        "[--max-draws D]]"}},
      {"check-config",
       {scalempa::cmd_check_config, "check-config CONFIG [--set key.path=value ...] [--keys]"}},
      {"netlist",
       {scalempa::cmd_netlist, "netlist CONFIG [--dot FILE] [--set key.path=value ...]"}},
      {"run",
       {scalempa::cmd_run,
        "run CONFIG [--tasks FILE] --report FILE [--vcd FILE] [--trace FILE] "
        "[--trace-window TASK[:FIRST-LAST]] [--ompl-db FILE] [--no-wall-time] "
        "[--set key.path=value ...]"}},
      {"plan",
       {scalempa::cmd_plan,
        "plan CONFIG [--tasks FILE] --planner tree|tree-brute|grid|ompl --report FILE [--nn-check] "
        "[--csv FILE] [--ompl-db FILE] [--no-wall-time] [--set key.path=value ...]"}},
      {"bench-sim",
       {scalempa::cmd_bench_sim,
        "bench-sim [--tasks N] [--no-certify] [-j N] [--parallelism 1,2,4,8] [--out FILE.md] "
        "[--json FILE]"}},
      {"bench-resources",
       {scalempa::cmd_bench_resources,
        "bench-resources CONFIG [--tasks N] [--no-certify] [-j N] [--out FILE.md] [--json FILE] "
        "[--set key.path=value ...]"}},
      {"evaluate",
       {scalempa::cmd_evaluate,
        "evaluate [--tasks-per-setting K] [-j N] [--out DIR] [--parts P,...] [--robots R,...] "
        "[--ompl-db FILE] [--no-plots]"}},
      {"bench-planners",
       {scalempa::cmd_bench_planners,
        "bench-planners [--tasks N] [--seed S] [--planners tree,grid,ompl] "
        "[--settings all|drone|arms|ROBOT] [--out FILE.md] [--json FILE]"}},
      {"compare", {scalempa::cmd_compare, "compare A.json B.json [--json FILE]"}},
      {"sweep",
       {scalempa::cmd_sweep,
        "sweep SWEEP.yaml [-j N] [--out DIR] [--resume] [--emit slurm|parallel] "
        "[--max-array-size N] [--ompl-db FILE] | sweep collect DIR [--ompl-db FILE] [--baseline "
        "POINT]"}},
  };
  return table;
}

void usage(std::ostream& out) {
  out << "usage: scalempa COMMAND ...\n";
  for (const auto& [name, c] : commands()) out << "  scalempa " << c.usage << "\n";
}

}  // namespace

// libsystemc's main() would call sc_main; this program's own main() takes its place (so that the
// SystemC banner can be switched off before any design exists), and sc_main is never called.
extern "C" int sc_main(int, char**) {
  return 1;
}

int main(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  scalempa::remove_outputs_on_signals();
  if (argc < 2) {
    // Not the whole table: a bare `scalempa` is a slip, and one line says where the table is.
    std::cerr << "usage: scalempa COMMAND ... (`scalempa help` lists the commands and options)\n";
    return 2;
  }
  if (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "help") == 0) {
    usage(std::cout);
    return 0;
  }
  const auto it = commands().find(argv[1]);
  if (it == commands().end()) {
    std::cerr << "scalempa: error: unknown command "
              << scalempa::one_line(scalempa::quote_value(argv[1])) << "\n";
    return 2;
  }
  try {
    return it->second.run(argc, argv);
  } catch (const scalempa::InputError& e) {
    std::cerr << "scalempa: error: " << scalempa::one_line(e.what()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "scalempa: internal error: out of memory (a bound that should have rejected the "
                 "input is missing: please report it)\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "scalempa: internal error: " << scalempa::one_line(e.what()) << "\n";
    return 3;
  }
}
