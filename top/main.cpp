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
#include "top/cli/args.h"
#include "top/cli/command_options.h"
#include "top/cli/commands.h"

namespace {

// Each command's entry; its options are its table in top/cli/command_options.cpp.
const std::map<std::string, int (*)(int, char**)>& commands() {
  static const std::map<std::string, int (*)(int, char**)> table = {
      {"gen-tasks", scalempa::cmd_gen_tasks},
      {"check-config", scalempa::cmd_check_config},
      {"netlist", scalempa::cmd_netlist},
      {"run", scalempa::cmd_run},
      {"plan", scalempa::cmd_plan},
      {"bench-sim", scalempa::cmd_bench_sim},
      {"bench-resources", scalempa::cmd_bench_resources},
      {"evaluate", scalempa::cmd_evaluate},
      {"bench-planners", scalempa::cmd_bench_planners},
      {"compare", scalempa::cmd_compare},
      {"sweep", scalempa::cmd_sweep},
  };
  return table;
}

bool is_help(const char* a) {
  return std::strcmp(a, "--help") == 0 || std::strcmp(a, "-h") == 0 || std::strcmp(a, "help") == 0;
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
  if (is_help(argv[1])) {
    // `scalempa help CMD`: that command's help.
    if (argc >= 3 && commands().find(argv[2]) == commands().end()) {
      std::cerr << "scalempa: error: help: unknown command "
                << scalempa::one_line(scalempa::quote_value(argv[2]))
                << " (`scalempa help` lists the commands)\n";
      return 2;
    }
    int first_unused = 0;
    const scalempa::CommandSpec* spec =
        argc >= 3 ? scalempa::command_spec_of(argc - 1, argv + 1, &first_unused) : nullptr;
    std::cout << (spec ? scalempa::command_help(*spec) : scalempa::global_usage());
    return 0;
  }
  if (std::strcmp(argv[1], "--version") == 0) {
    std::cout << scalempa::version_text();
    return 0;
  }
  const auto it = commands().find(argv[1]);
  if (it == commands().end()) {
    std::cerr << "scalempa: error: unknown command "
              << scalempa::one_line(scalempa::quote_value(argv[1])) << "\n";
    return 2;
  }
  try {
    // The command's options are read once here, so that `CMD ... --help` prints its help (and
    // an unknown option is refused) before the command does anything.
    int first = 2;
    const scalempa::CommandSpec* spec = scalempa::command_spec_of(argc, argv, &first);
    if (spec && scalempa::Args(argc, argv, first, *spec).help()) {
      std::cout << scalempa::command_help(*spec);
      return 0;
    }
    return it->second(argc, argv);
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
