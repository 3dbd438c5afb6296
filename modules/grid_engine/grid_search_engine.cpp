#include "modules/grid_engine/grid_search_engine.h"

#include <algorithm>

#include "models/grid/hash_grid.h"
#include "models/power/datapath_widths.h"
#include "models/util/integer_math.h"

namespace scalempa {
namespace {

// A ball queue entry: the cell's bound (32 bits) and its coordinates (kCoordBits per built joint).
int ball_entry_bits(const BuildContext& ctx) {
  return 32 + ctx.arch.max_dof * kCoordBits;
}

}  // namespace

GridSearchEngine::GridSearchEngine(sc_core::sc_module_name name, BuildContext& ctx)
    : GridEngineIf(name, ctx), memory("memory", "multires_hash_grid_memory") {
  uses(memory);
  // Work scales with the robot's DOF (the datapath's width, max_dof, sets only the inventory).
  const double dof = ctx.robot.dof();
  const double levels = ctx.planner.features.multi_resolution ? ctx.planner.node_grid.levels : 1;
  // A cell address: quantise (a subtraction and a multiply per DOF), clamp (two comparisons per
  // DOF), hash (a multiply per DOF, dof - 1 additions). An insert updates the AABB (two
  // comparisons per DOF) and the node counter of every level. A level's density: a product over
  // the dimensions and a comparison.
  OperationCounts address, insert, select, bound;
  address.multiplies = 2 * dof;
  address.additions = 2 * dof - 1;
  address.comparisons = 2 * dof;
  insert.comparisons = 2 * dof;
  insert.additions = levels;
  insert.register_bits_written = 32.0 * levels;
  select.multiplies = dof;
  select.comparisons = 1;
  // A ball cell's bound: per DOF the gap to the cell's slab (two subtractions, two comparisons)
  // squared and summed, one comparison with the best distance, and its insertion into the
  // walk's queue (a shift-register priority queue: every entry compares with it at once).
  const auto& grid_cfg = ctx.planner.node_grid;
  bound.multiplies = dof;
  bound.additions = 3 * dof - 1;
  bound.comparisons = 2 * dof + 1 + grid_cfg.nn_ball_queue;
  bound.register_bits_written = ball_entry_bits(ctx);
  cell_address_ = actions_.declare("cell_addresses", address);
  node_insert_ = actions_.declare("node_inserts", insert);
  level_select_ = actions_.declare("level_selects", select);
  // Only a design that has the ball walk has its action.
  if (grid_cfg.ball()) ball_bound_ = actions_.declare("ball_bounds", bound);
  // The address unit's time (one cell address per address_latency, a timing key, not a unit
  // count) is its own part; level selection and folding happen at a batch start, on the
  // tree-update logic's path.
  address_entry_ = path_entry("grid_engine_address", PathKind::kService);
  level_entry_ = path_entry("grid_engine_levels", PathKind::kService, "tr_update");
}

ModuleDesign GridSearchEngine::inventory() const {
  // The hardware is built for max_dof joints, whatever the robot has.
  const int built_dof = ctx_.arch.max_dof;
  const std::int64_t lanes = ctx_.arch.neighbor_search.lanes;
  const int levels = ctx_.planner.features.multi_resolution ? ctx_.planner.node_grid.levels : 1;
  ModuleDesign m{"neighbor_search", "Multi-resolution Grid Search Engine", {}, {}, {}};
  // A cell-address unit per lane, per built joint: quantise (a subtractor and a multiplier),
  // clamp to the explored AABB (two comparators), hash sum x_i p_i (a multiplier; one adder
  // less than joints). Ours.
  m.parts.push_back({"cell-address multipliers", Primitive::kMultiplier, lanes * 2 * built_dof});
  m.parts.push_back({"cell-address adders", Primitive::kAdder, lanes * (2 * built_dof - 1)});
  m.parts.push_back(
      {"cell-address clamp comparators", Primitive::kComparator, lanes * 2 * built_dof});
  // The explored region's AABB (two words per joint) with its comparators, one node counter per
  // level, the per-level density (an iterative product: 1 multiplier, 1 comparator).
  m.parts.push_back(
      {"AABB tracker registers", Primitive::kRegisterBit, 2 * built_dof * word_bits(ctx_.arch)});
  m.parts.push_back({"AABB tracker comparators", Primitive::kComparator, 2 * built_dof});
  m.parts.push_back({"node counters", Primitive::kRegisterBit, levels * 32});
  m.parts.push_back({"node counter adders", Primitive::kAdder, levels});
  m.parts.push_back({"level-select multiplier", Primitive::kMultiplier, 1});
  m.parts.push_back({"level-select comparator", Primitive::kComparator, 1});
  if (ctx_.planner.node_grid.ball()) {
    // Per lane, the ball walk: a bound unit (a subtractor pair, two comparators and a
    // multiplier per joint, an adder tree, the compare with the best distance) and its queue of
    // nn_ball_queue entries, each a bound and a cell, with a comparator per entry. Ours.
    const std::int64_t queue = ctx_.planner.node_grid.nn_ball_queue;
    m.parts.push_back({"ball bound multipliers", Primitive::kMultiplier, lanes * built_dof});
    m.parts.push_back({"ball bound adders", Primitive::kAdder, lanes * (3 * built_dof - 1)});
    m.parts.push_back(
        {"ball bound comparators", Primitive::kComparator, lanes * (2 * built_dof + 1)});
    m.parts.push_back({"ball queue registers", Primitive::kRegisterBit,
                       lanes * queue * static_cast<std::int64_t>(ball_entry_bits(ctx_))});
    m.parts.push_back({"ball queue comparators", Primitive::kComparator, lanes * queue});
  }
  return m;
}

namespace {

// The most of a lookup's unlisted probes booked one by one in the Grid Memory's calendar (a bound
// on host work); the rest stream through its ports at their full rate, waited for, not booked.
constexpr std::int64_t kBookedUnlisted = std::int64_t{1} << 18;

}  // namespace

void GridSearchEngine::timed_accesses(const std::vector<CellAccess>& accesses, bool write,
                                      const UnlistedCells& unlisted) {
  const std::int64_t extra_cells = unlisted.cells;
  const std::int64_t cells = static_cast<std::int64_t>(accesses.size()) + extra_cells;
  actions_.count(cell_address_, cells);
  // One chain per cell: its probes in the Grid Memory, each after the previous entry is back
  // (linear probing); for an insert the found entry's write (tag, count, local buffer); then its
  // overflow chunks in the Linked Memory, each after the pointer that leads to it. The address
  // unit computes one cell address every address_latency cycles, and each cell's chain issues
  // as soon as its address is ready, so independent cells' lookups overlap in the memory.
  // Built and sent with no wait in between, so one buffer serves every lane calling in.
  AccessChains& chains = chains_;
  chains.clear();
  const int address = ctx_.arch.neighbor_search.address_latency;
  for (std::size_t i = 0; i < accesses.size(); ++i) {
    const CellAccess& a = accesses[i];
    chains.begin_chain(static_cast<int>(i + 1) * address);
    chains.step(kGridGroup, a.cost.probes, false);
    if (write) chains.step(kGridGroup, 1, true);
    chains.step(kLinkedGroup, a.cost.hops, write);
  }
  const std::int64_t addresses_done = ctx_.clock.now() + cells * address;
  std::int64_t done = memory.reserve_chains(ctx_.clock, chains);
  MemoryLink::Booking booking = memory.last_booking();
  if (extra_cells > 0) {
    // The cells of the rings the host only counted: each a miss whose probe sequence (and any
    // overflow hops) the Grid and Linked Memory serve as independent accesses, issued as the
    // address unit produces their addresses (after the listed cells').
    const auto& grid = ctx_.arch.memories.multires_hash_grid;
    for (const auto& [group, count] : {std::pair<int, std::int64_t>{kGridGroup, unlisted.probes},
                                       {kLinkedGroup, unlisted.hops}}) {
      if (count <= 0) continue;
      const std::int64_t booked = std::min(count, kBookedUnlisted);
      std::int64_t group_done =
          memory.reserve(ctx_.clock, group, static_cast<int>(booked), false, false);
      const MemoryLink::Booking b = memory.last_booking();
      const std::int64_t rest = count - booked;
      group_done += ceil_div(rest, grid.ports);
      if (group_done > done) {
        done = group_done;
        booking = b;
      }
    }
  }
  ctx_.clock.wait(std::max(done, addresses_done) - ctx_.clock.now());
  // The chain back last waited for its address, then for the memory; a lookup whose last
  // address comes after every chain is back waits for the address unit.
  memory.charge(ctx_.clock, booking, address_entry_);
}

void GridSearchEngine::begin_batch() {
  TaskContext& t = task();
  index().begin_batch(t.stats);
  // Density per level: a product over the dimensions and a compare, per level.
  const int levels = index().grid().levels();
  const std::int64_t t0 = ctx_.clock.now();
  ctx_.clock.wait(levels);
  if (CriticalPath* path = ctx_.paths.current()) {
    path->charge_stage(t0);
    path->charge(level_entry_, ctx_.clock.now());
  }
  actions_.count(level_select_, levels);
  // Folding re-hashes the finest level into its enlarged table: every entry it reads and every
  // probe of the re-insertions in the Grid Memory, every chunk read or re-linked in the Linked
  // Memory, as the software grid counted them. The re-hash streams entry after entry, so each
  // group's traffic is an independent burst; it is charged as writes (a rewrite of the table).
  const MemoryCost& fold = index().last_fold();
  const std::int64_t grid_done = memory.reserve(ctx_.clock, kGridGroup, fold.probes, false, true);
  const MemoryLink::Booking grid_booking = memory.last_booking();
  const std::int64_t linked_done = memory.reserve(ctx_.clock, kLinkedGroup, fold.hops, false, true);
  const MemoryLink::Booking linked_booking = memory.last_booking();
  ctx_.clock.wait(std::max(grid_done, linked_done) - ctx_.clock.now());
  memory.charge(ctx_.clock, grid_done >= linked_done ? grid_booking : linked_booking, level_entry_);
}

int GridSearchEngine::nearest(const Config& q, std::int64_t batch, int* candidates,
                              BallLookup* ball) {
  const std::int64_t t0 = ctx_.clock.now();
  const int id = index().nearest(q, index().batch_view(batch), task().stats);
  // Copied: another lane's lookup may overwrite the index's record while this one waits.
  const GridLookup& lookup = index().last_lookup();
  const BallPhase& phase = lookup.ball;
  const std::size_t ring_cells = phase.ran ? phase.first_access : lookup.accesses.size();
  const std::size_t ring_nodes = phase.ran ? phase.first_candidate : lookup.candidates.size();
  *candidates = static_cast<int>(ring_nodes);
  ball->cells.assign(lookup.accesses.begin() + static_cast<std::ptrdiff_t>(ring_cells),
                     lookup.accesses.end());
  ball->candidates = static_cast<int>(lookup.candidates.size() - ring_nodes);
  ball->bounds = phase.bounds;
  const UnlistedCells unlisted = lookup.unlisted;
  const std::vector<CellAccess> accesses(
      lookup.accesses.begin(), lookup.accesses.begin() + static_cast<std::ptrdiff_t>(ring_cells));
  timed_accesses(accesses, false, unlisted);
  task().stats.nn_lookup_cycles.add(ctx_.clock.now() - t0);
  return id;
}

void GridSearchEngine::ball_lookup(const BallLookup& ball) {
  // The bounds are computed as the walk goes, one per cell considered, beside the address
  // unit's addresses; the cells read take their addresses and memory time.
  actions_.count(ball_bound_, ball.bounds);
  timed_accesses(ball.cells, false);
}

std::vector<int> GridSearchEngine::neighborhood(const Config& q, double r, std::int64_t batch,
                                                int* candidates) {
  std::vector<int> out;
  index().near(q, r, index().batch_view(batch), out, task().stats);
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
