#include "memories/exploration_tree_memory.h"

#include "models/grid/hash_grid.h"
#include "models/power/datapath_widths.h"

namespace scalempa {

ExplorationTreeMemory::ExplorationTreeMemory(sc_core::sc_module_name name, BuildContext& ctx)
    : PortedMemory(name, ctx.arch.memories.exploration_tree, ctx.clock, {"nodes"}), ctx_(ctx) {}

void ExplorationTreeMemory::start_task(TaskContext& task) {
  HardwarePart::start_task(task);
  tree_ = &task.kernel.tree();
}

int ExplorationTreeMemory::node_bits(const ArchitectureConfig& arch) {
  // A node: its configuration, its cost-to-come and its IDs. A fixed datapath holds the cost in
  // two words (models/fixed/config_words.h: exact sums of edge words never saturate).
  const int cost_words = arch.datapath.fixed() ? 2 : 1;
  return (arch.max_dof + cost_words) * word_bits(arch) + 3 * kIdBits;
}

ModuleDesign ExplorationTreeMemory::inventory() const {
  ModuleDesign m{"tree_refinement", "Exploration Tree Memory", {}, {}, {}};
  m.banks.push_back({kName, "nodes", ctx_.arch.memories.exploration_tree.nodes,
                     node_bits(ctx_.arch), "architecture.memories.exploration_tree.nodes"});
  return m;
}

}  // namespace scalempa
