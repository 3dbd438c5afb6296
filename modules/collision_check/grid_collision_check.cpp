// Collision check through the Obstacle Hash-grid Memory (the paper's design, T3 on): each link
// OBB's AABB selects cells, their obstacle IDs are read, and the obstacle collector merges IDs
// that several cells return before the OBBs are loaded.
#include <algorithm>

#include "models/grid/hash_grid.h"
#include "models/grid/obstacle_grid.h"
#include "models/power/datapath_widths.h"
#include "modules/collision_check/collision_check_module.h"

namespace scalempa {
namespace {

class GridCollisionCheck : public CollisionCheckModule {
 public:
  GridCollisionCheck(sc_core::sc_module_name name, BuildContext& ctx)
      : CollisionCheckModule(name, ctx), grid_memory("grid_memory", "obstacle_hash_grid_memory") {
    uses(grid_memory);
    // A link OBB's AABB (|R| h: 9 multiplies, 12 additions); a cell's address (quantise and
    // hash: 6 multiplies, 5 additions); an ID through the collector (a compare, a seen bit).
    OperationCounts aabb, cell, id;
    aabb.multiplies = 9;
    aabb.additions = 12;
    cell.multiplies = 6;
    cell.additions = 5;
    id.comparisons = 1;
    id.register_bits_written = 1;
    link_aabb_ = actions_.declare("link_aabbs", aabb);
    cell_ = actions_.declare("obstacle_cells", cell);
    collected_ = actions_.declare("collected_ids", id);
  }

  MemoryLink grid_memory;

  ModuleDesign inventory() const override {
    ModuleDesign m = CollisionCheckModule::inventory();
    m.note += ", obstacle-cell generation, collector";
    const std::int64_t U = ctx_.arch.collision_check.units;
    // Obstacle-cell generation: a link OBB's AABB (9 multipliers, 12 adders), each cell's address
    // (6 multipliers, 5 adders), the cell range registers; the collector (1 comparator) and its
    // seen-bitmap (one bit per OBB memory entry).
    m.parts.push_back({"cell-generation multipliers", Primitive::kMultiplier, U * 15});
    m.parts.push_back({"cell-generation adders", Primitive::kAdder, U * 17});
    m.parts.push_back({"cell-range registers", Primitive::kRegisterBit, U * 2 * 3 * kWord});
    m.parts.push_back({"collector comparators", Primitive::kComparator, U});
    m.parts.push_back({"collector seen bits", Primitive::kRegisterBit,
                       U * ctx_.arch.memories.obstacle_obb.entries});
    return m;
  }

  void start_task(TaskContext& task) override {
    CollisionCheckModule::start_task(task);
    seen_.assign(static_cast<std::size_t>(ctx_.arch.collision_check.units),
                 std::vector<std::uint32_t>(task.task.obstacles.size(), 0));
    stamp_.assign(seen_.size(), 0);
  }

 protected:
  void gather(Point& p, int unit) override {
    const ObstacleGrid& grid = grid_memory.contents<const ObstacleGrid>();
    // Each unit has its own collector state: units interleave while they wait for memory.
    auto& seen = seen_[static_cast<std::size_t>(unit)];
    std::uint32_t& stamp = stamp_[static_cast<std::size_t>(unit)];
    TaskContext& t = task();
    std::vector<CellKey> cells;
    std::vector<std::uint32_t> ids;
    p.candidates.assign(p.links.size(), {});
    // The stage's work is summed and waited for once per point: cell generation, then the probe
    // sequences (Grid Memory) and overflow chains (Linked Memory) one after another, then the
    // collector's compares. Issuing them as separate waits gives the same time at one-cycle
    // memory latency and costs the simulation far more.
    std::int64_t cell_cycles = 0, probes = 0, hops = 0, compares = 0;
    for (std::size_t l = 0; l < p.links.size(); ++l) {
      cells.clear();
      grid.cells_of(p.links[l].aabb(), cells);
      cell_cycles +=
          static_cast<std::int64_t>(cells.size()) * ctx_.arch.collision_check.cell_latency;
      ++stamp;
      int collected = 0;
      for (const CellKey& c : cells) {
        ids.clear();
        const CellAccess a = grid.read(c, ids);
        t.stats.obstacle_probe_depth.add(a.cost.probes);
        t.stats.linked_hops += a.cost.hops;
        probes += a.cost.probes;
        hops += a.cost.hops;
        for (std::uint32_t id : ids) {
          ++collected;
          if (seen[id] == stamp) continue;
          seen[id] = stamp;
          p.candidates[l].push_back(static_cast<int>(id));
        }
      }
      compares += collected;  // the collector compares one ID per cycle
      actions_.count(link_aabb_);
      actions_.count(cell_, static_cast<std::int64_t>(cells.size()));
      actions_.count(collected_, collected);
    }
    ctx_.clock.wait(cell_cycles);
    grid_memory.access(ctx_.clock, kGridBank, static_cast<int>(probes), true, false);
    grid_memory.access(ctx_.clock, kLinkedBank, static_cast<int>(hops), true, false);
    ctx_.clock.wait(compares);
  }

 private:
  std::vector<std::vector<std::uint32_t>> seen_;  // per unit: the stamp that last collected an ID
  std::vector<std::uint32_t> stamp_;
  ActionCounter::Id link_aabb_, cell_, collected_;
};

}  // namespace

std::unique_ptr<CollisionCheckIf> make_grid_collision_check(const char* name, BuildContext& ctx) {
  return std::make_unique<GridCollisionCheck>(name, ctx);
}

}  // namespace scalempa
