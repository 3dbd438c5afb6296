#include "memories/exploration_tree_memory.h"

#include "models/grid/hash_grid.h"
#include "models/power/datapath_widths.h"

namespace scalempa {

ExplorationTreeMemory::ExplorationTreeMemory(sc_core::sc_module_name name, BuildContext& ctx)
    : PortedMemory(name, ctx.arch.memories.exploration_tree, ctx.clock, {"nodes"}), ctx_(ctx) {}

void ExplorationTreeMemory::start_task(TaskContext& task) {
  PortedMemory::start_task(task);
  tree_ = &task.kernel.tree();
}

int ExplorationTreeMemory::node_bits(const ArchitectureConfig& arch) {
  // A node: its configuration, its cost-to-come and its IDs. A fixed datapath holds the cost in
  // two words (models/fixed/config_words.h: exact sums of edge words never saturate).
  const int cost_words = arch.datapath.fixed() ? 2 : 1;
  return (arch.max_dof + cost_words) * word_bits(arch) + 3 * kIdBits;
}

ModuleDesign ExplorationTreeMemory::inventory() const {
  const char* key = "architecture.memories.exploration_tree.nodes";
  const int nodes = ctx_.arch.memories.exploration_tree.nodes;
  // Parent, first child and next sibling are node IDs; the root (ID 0) is nobody's child, so 0
  // also stands for "none" and all 2^kIdBits IDs name nodes.
  check_id_width(nodes, kIdBits, key, "nodes");
  ModuleDesign m{"tree_refinement", "Exploration Tree Memory", {}, {}, {}};
  m.banks.push_back({kName, "nodes", nodes, node_bits(ctx_.arch), key});
  return ported(std::move(m), "architecture.memories.exploration_tree");
}

}  // namespace scalempa
