// scalempa check-config FILE [--set key.path=value ...] [--keys]: validates and prints the resolved
// config (after the files it was loaded from, config_sources), or (--keys) the reference of every
// key with its value and accepted range.
#include <iostream>

#include "models/config/json_writer.h"
#include "models/config/key_reference.h"
#include "models/config/run_config.h"
#include "models/util/input_error.h"
#include "top/cli/args.h"
#include "top/cli/checked_run.h"
#include "top/cli/commands.h"
#include "top/sim/design_description.h"

namespace scalempa {

int cmd_check_config(int argc, char** argv) {
  const Args args(argc, argv, 2, command_spec("check-config"));
  if (args.positional().size() != 1) throw InputError("check-config: expects one config file");
  Overrides overrides;
  for (const auto& s : args.sets()) add_override(overrides, s);
  // The checks of run and plan, workload included (generated, or read from
  // workload.tasks_file): what they reject, this rejects.
  const RunConfig config = load_checked_config(args.positional()[0], overrides);
  // Generated tasks are checked one at a time and not kept: a large setting within the bounds is
  // checked in the memory of one task.
  const Workload workload = load_checked_workload(config, "", false);
  // The design it builds: its memories must fit the technology table's macros.
  (void)describe_design(config, workload);
  if (args.has("--keys")) {
    std::cout << key_reference(config);
    return 0;
  }
  // The files loaded as comments: the output stays a config that loads to the same thing.
  std::cout << "# " << args.positional()[0] << ": valid. Resolved config:\n"
            << config_sources_comment(config) << to_yaml(resolved_config_json(config));
  return 0;
}

}  // namespace scalempa
