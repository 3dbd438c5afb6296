// scalempa netlist CONFIG [--dot FILE [--dot-detail D]] [--set key.path=value ...]: prints the
// design the config builds, without simulating it; --dot also writes it as a Graphviz diagram of
// the modules, and (--dot-detail units, the default) of their lanes, units and stage buffers.
#include <iostream>
#include <optional>

#include "models/util/input_error.h"
#include "models/util/number_text.h"
#include "models/util/output_files.h"
#include "top/cli/args.h"
#include "top/cli/checked_run.h"
#include "top/cli/commands.h"
#include "top/report/netlist_dot.h"
#include "top/report/netlist_text.h"
#include "top/sim/design_description.h"

namespace scalempa {

int cmd_netlist(int argc, char** argv) {
  const Args args(argc, argv, 2, command_spec("netlist"));
  if (args.positional().size() != 1) throw InputError("netlist: expects one config file");
  // Checked before the config is read: a mistake in the options writes nothing.
  const std::optional<DotDetail> detail = dot_detail(args.get("--dot-detail", "units"));
  if (!detail) {
    throw InputError("--dot-detail " + cut_value(args.get("--dot-detail")) + ": expected " +
                     "modules or units");
  }
  if (args.has("--dot-detail") && !args.has("--dot"))
    throw InputError("--dot-detail: only with --dot");
  Overrides overrides;
  for (const auto& s : args.sets()) add_override(overrides, s);
  // check-config's path: what it rejects, this rejects, with the same line.
  const RunConfig config = load_checked_config(args.positional()[0], overrides);
  OutputFiles outputs;
  name_config_inputs(outputs, config, "");
  if (args.has("--dot")) outputs.reserve("--dot", args.get("--dot"));
  const Workload workload = load_checked_workload(config, "");
  const DesignDescription d = describe_design(config, workload);
  const ArchitectureConfig& a = config.architecture;
  const std::string title = args.positional()[0] + ": architecture " + a.name + " for robot " +
                            config.robot.name + ", " + number_text(a.clock_mhz) +
                            " MHz, parallelism " + std::to_string(a.parallelism);
  const nlohmann::ordered_json resolved = resolved_config_json(config);
  const BuiltParts built = built_parts(d);
  const std::string text = netlist_text(title, d, d.area) + "\n" +
                           resources_text(resources(resolved, built), resolved["architecture"]);
  if (args.has("--dot")) outputs.write(args.get("--dot"), netlist_dot(d, *detail));
  // The file first: a failed rename then leaves stdout empty, as for any other bad input.
  outputs.commit();
  std::cout << text;
  return 0;
}

}  // namespace scalempa
