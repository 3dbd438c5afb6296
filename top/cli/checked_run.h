#pragma once
// The one validation path of `run`, `plan` and `check-config`: everything any of them rejects is
// found here, before any planning or simulation starts, with the same one-line message
// ("SOURCE[:LINE]: key.path: what is wrong", SOURCE the file or the --set that gave the key).
#include <string>

#include "models/config/run_config.h"
#include "models/util/output_files.h"
#include "models/workload/workload.h"

namespace scalempa {

struct VariantRegistry;

// Loads the config and checks what it selects: module variants, their own key sections
// (architecture.<family>.<variant>.*) and the planner features and software twins that follow
// them. (The built design's memories are checked against the technology table when it is
// elaborated: by simulate(), and by check-config through describe_design().) `variants`: the
// registry to check against; null: builtin_variants().
RunConfig load_checked_config(const std::string& path, const Overrides& overrides,
                              const VariantRegistry* variants = nullptr);

// The robot and the tasks (from `tasks_file`, the config's workload.tasks_file, or generated),
// with the planning bounds checked for that robot and each task's obstacle grid. With
// `keep_tasks` false, generated tasks are checked one at a time and not kept (check-config).
// A long generation or check prints progress lines ("scalempa: workload: 12/50 tasks generated").
Workload load_checked_workload(const RunConfig& config, const std::string& tasks_file,
                               bool keep_tasks = true);

// Names the files `config` was loaded from and the task file (`tasks_file`, given by --tasks, or
// the config's workload.tasks_file) as inputs of `outputs`, so that no output replaces one.
void name_config_inputs(OutputFiles& outputs, const RunConfig& config,
                        const std::string& tasks_file);

}  // namespace scalempa
