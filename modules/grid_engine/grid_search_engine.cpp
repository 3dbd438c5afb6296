#include "modules/grid_engine/grid_search_engine.h"

#include "models/grid/hash_grid.h"
#include "models/power/datapath_widths.h"

namespace scalempa {

GridSearchEngine::GridSearchEngine(sc_core::sc_module_name name, BuildContext& ctx)
    : GridEngineIf(name, ctx), memory("memory", "multires_hash_grid_memory") {
  uses(memory);
  const double D = ctx.robot.dof();
  const double levels = ctx.planner.features.multi_resolution ? ctx.planner.node_grid.levels : 1;
  // A cell address: quantise (D subtractions, D multiplies), clamp (2D comparisons), hash (D
  // multiplies, D - 1 additions). An insert updates the AABB (2D comparisons) and the node
  // counter of every level. A level's density: a product over the dimensions and a comparison.
  OperationCounts address, insert, select;
  address.multiplies = 2 * D;
  address.additions = 2 * D - 1;
  address.comparisons = 2 * D;
  insert.comparisons = 2 * D;
  insert.additions = levels;
  insert.register_bits_written = 32.0 * levels;
  select.multiplies = D;
  select.comparisons = 1;
  cell_address_ = actions_.declare("cell_addresses", address);
  node_insert_ = actions_.declare("node_inserts", insert);
  level_select_ = actions_.declare("level_selects", select);
}

ModuleDesign GridSearchEngine::inventory() const {
  const int D = ctx_.arch.max_dof;
  const std::int64_t L = ctx_.arch.neighbor_search.lanes;
  const int levels = ctx_.planner.features.multi_resolution ? ctx_.planner.node_grid.levels : 1;
  ModuleDesign m{"neighbor_search", "Multi-resolution Grid Search Engine", {}, {}, {}};
  // A cell-address unit per lane (quantise: D subtractors and D multipliers; clamp to the
  // explored AABB: 2D comparators; hash sum x_i p_i: D multipliers, D - 1 adders). Ours.
  m.parts.push_back({"cell-address multipliers", Primitive::kMultiplier, L * 2 * D});
  m.parts.push_back({"cell-address adders", Primitive::kAdder, L * (2 * D - 1)});
  m.parts.push_back({"cell-address clamp comparators", Primitive::kComparator, L * 2 * D});
  // The explored region's AABB (2D words) with 2D comparators, one node counter per level, the
  // per-level density (an iterative product: 1 multiplier, 1 comparator).
  m.parts.push_back({"AABB tracker registers", Primitive::kRegisterBit, 2 * D * kWord});
  m.parts.push_back({"AABB tracker comparators", Primitive::kComparator, 2 * D});
  m.parts.push_back({"node counters", Primitive::kRegisterBit, levels * 32});
  m.parts.push_back({"node counter adders", Primitive::kAdder, levels});
  m.parts.push_back({"level-select multiplier", Primitive::kMultiplier, 1});
  m.parts.push_back({"level-select comparator", Primitive::kComparator, 1});
  return m;
}

void GridSearchEngine::timed_accesses(const std::vector<CellAccess>& accesses, bool write) {
  actions_.count(cell_address_, static_cast<std::int64_t>(accesses.size()));
  // One wait for the cell addresses and one chain per bank: the lookups are sequential anyway,
  // and at one-cycle memory latency this is the same time as access by access.
  int probes = 0, hops = 0;
  for (const CellAccess& a : accesses) {
    probes += a.cost.probes;
    hops += a.cost.hops;
  }
  ctx_.clock.wait(static_cast<std::int64_t>(accesses.size()) *
                  ctx_.arch.neighbor_search.address_latency);
  memory.access(ctx_.clock, kGridBank, probes, true, false);
  // An insert writes each entry it found (tag, count, local buffer).
  if (write) memory.access(ctx_.clock, kGridBank, static_cast<int>(accesses.size()), true, true);
  memory.access(ctx_.clock, kLinkedBank, hops, true, write);
}

void GridSearchEngine::begin_batch() {
  TaskContext& t = task();
  const std::int64_t before = t.stats.folds;
  index().begin_batch(t.stats);
  // Density per level: a product over the dimensions and a compare, per level.
  const int levels = index().grid().levels();
  ctx_.clock.wait(levels);
  actions_.count(level_select_, levels);
  if (t.stats.folds > before) {
    // Folding re-inserts every stored ID of the finest level into its enlarged table.
    const int n = t.kernel.tree().size();
    memory.access(ctx_.clock, kGridBank, 2 * n, false, true);
  }
}

int GridSearchEngine::nearest(const Config& q, int* candidates) {
  const int id = index().nearest(q, task().stats);
  *candidates = static_cast<int>(index().last_lookup().candidates.size());
  // Copied: another lane's lookup may overwrite the index's record while this one waits.
  const std::vector<CellAccess> accesses = index().last_lookup().accesses;
  timed_accesses(accesses, false);
  return id;
}

std::vector<int> GridSearchEngine::neighborhood(const Config& q, double r, int* candidates) {
  std::vector<int> out;
  index().near(q, r, out, task().stats);
  *candidates = static_cast<int>(index().last_lookup().candidates.size());
  const std::vector<CellAccess> accesses = index().last_lookup().accesses;
  timed_accesses(accesses, false);
  return out;
}

bool GridSearchEngine::insert(int id) {
  const bool ok = index().insert(id, task().stats);
  actions_.count(node_insert_);
  const std::vector<CellAccess> accesses = index().last_insert();
  timed_accesses(accesses, true);
  return ok;
}

std::unique_ptr<GridEngineIf> make_multires_grid_engine(const char* name, BuildContext& ctx) {
  return std::make_unique<GridSearchEngine>(name, ctx);
}

}  // namespace scalempa
