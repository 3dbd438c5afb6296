// Collision check through the Obstacle Hash-grid Memory (the paper's design, T3 on, Sec. IV-C1).
// The gather of each unit is three pipeline stages with bounded buffers between them, so
// consecutive check points overlap:
//   cells      obstacle-cell generation: each link OBB's AABB and the cells it overlaps,
//              cell_latency cycles per cell of the AABB, cell_lanes cells at once; with the "obb"
//              cell test a cell is kept only if the link's own axes do not separate it (tested as
//              it is generated)
//   collect    obstacle-address collection: one dependent chain per cell (its probes in the Grid
//              Memory, then its overflow chunks in the Linked Memory), the cells' chains
//              independent of one another and issued together
//   collector  the Obstacle Collector: one ID per cycle, merging the IDs several cells of a link
//              returned, so each obstacle's OBB is loaded once per link
// With planner.obstacle_grid.aabb_test, each loaded obstacle's AABB (stored beside its OBB in the
// Obstacle OBB Memory, six more words an entry) is tested against the link's AABB before SAT, on
// the unit's box testers (architecture.collision_check.box_testers per cycle); only those that
// meet go to SAT, as GridChecker keeps them.
// The candidates are GridChecker's, in the same order (cells in order, first occurrence kept).
#define SC_INCLUDE_DYNAMIC_PROCESSES
#include <algorithm>

#include "models/grid/hash_grid.h"
#include "models/grid/obstacle_grid.h"
#include "models/planning/checker/grid_checker.h"
#include "models/power/datapath_widths.h"
#include "models/util/integer_math.h"
#include "modules/collision_check/collision_check_module.h"

namespace scalempa {
namespace {

class GridCollisionCheck : public CollisionCheckModule {
 public:
  GridCollisionCheck(sc_core::sc_module_name name, BuildContext& ctx)
      : CollisionCheckModule(name, ctx, GatherStages::kVariant),
        grid_memory("grid_memory", "obstacle_hash_grid_memory") {
    // Its own section (architecture.collision_check.grid), declared on its registration line.
    const VariantKeys& keys =
        ctx.arch.collision_check.variant_keys.of(ctx.arch.collision_check.variant);
    cell_latency_ = keys.integer_value("cell_latency");
    cell_lanes_ = keys.integer_value("cell_lanes");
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
    // The "obb" cell test of one cell against a link's three axes (models/grid/obstacle_grid.h):
    // the centre offset on each axis (3 multiplies, 2 additions), the reach (3 additions, the
    // axes' |u| sums once per link) and a compare, per axis.
    OperationCounts test;
    test.multiplies = 9;
    test.additions = 3 + 6 + 3;
    test.comparisons = 3;
    cell_test_ = actions_.declare("cell_tests", test);
    obb_cell_test_ = ctx.planner.obstacle_grid.cell_test == "obb";
    aabb_test_ = ctx.planner.obstacle_grid.aabb_test;
    OperationCounts box;
    box.comparisons = 6;
    box_test_ = actions_.declare("aabb_tests", box);
    link_aabb_ = actions_.declare("link_aabbs", aabb);
    cell_ = actions_.declare("obstacle_cells", cell);
    collected_ = actions_.declare("collected_ids", id);
    addresses_entry_ = path_entry("cc_addresses", PathKind::kService, "obstacle_hash_grid_memory");
    const FifoDepthsConfig& f = ctx.arch.fifos;
    for (int u = 0; u < ctx.arch.collision_check.units; ++u) {
      const std::string p = unit_name(u);
      // A point waits in the first for address collection (so the obstacle grid's ports), in
      // the second for the collector.
      stages_.push_back({ctx.fifo<GridPoint>(p + "_cells", f.cc_cells,
                                             {"cc_addresses", "obstacle_hash_grid_memory"}),
                         ctx.fifo<GridPoint>(p + "_collect", f.cc_collect, {"cc_collector"}),
                         ctx.unit(p + ".cells", "cc_cells"),
                         ctx.unit(p + ".collector", "cc_collector"),
                         {},
                         {},
                         0,
                         p + ".cells",
                         ctx.stage("collision_check", p + ".collect"),
                         p + ".collector",
                         {}});
    }
    for (int u = 0; u < ctx.arch.collision_check.units; ++u) {
      sc_core::sc_spawn([this, u] { cell_stage(u); }, sc_core::sc_gen_unique_name("cells"));
      sc_core::sc_spawn([this, u] { collect_stage(u); }, sc_core::sc_gen_unique_name("collect"));
      sc_core::sc_spawn([this, u] { collector_stage(u); },
                        sc_core::sc_gen_unique_name("collector"));
      if (aabb_test_) box_units_.push_back(ctx.unit(unit_name(u) + ".box_test", "cc_box_test"));
    }
  }

  MemoryLink grid_memory;

  // The cell generator's lanes, and the box testers with the AABB test only.
  std::vector<TunableResource> tunables() const override {
    std::vector<TunableResource> t = CollisionCheckModule::tunables();
    t.push_back({"collision_check.grid.cell_lanes", {"cc_cells"}, ""});
    if (aabb_test_) t.push_back({"collision_check.box_testers", {"cc_box_test"}, ""});
    return t;
  }

  ModuleDesign inventory() const override {
    ModuleDesign m = CollisionCheckModule::inventory();
    m.note += ", obstacle-cell generation, collector";
    const std::int64_t units = ctx_.arch.collision_check.units;
    // Obstacle-cell generation: a link OBB's AABB (9 multipliers, 12 adders), each cell's address
    // (6 multipliers, 5 adders), the cell range registers; the collector (1 comparator) and its
    // seen-bitmap (one bit per OBB memory entry).
    // With cell_lanes, the address datapath and the cell tester are replicated per lane.
    const std::int64_t lanes = cell_lanes_;
    m.parts.push_back(
        {"cell-generation multipliers", Primitive::kMultiplier, units * (9 + 6 * lanes)});
    m.parts.push_back({"cell-generation adders", Primitive::kAdder, units * (12 + 5 * lanes)});
    m.parts.push_back(
        {"cell-range registers", Primitive::kRegisterBit, units * 2 * 3 * kCoordBits});
    if (obb_cell_test_) {  // the cell tester: a cell per lane per cycle against three axes
      m.parts.push_back({"cell-test multipliers", Primitive::kMultiplier, units * 9 * lanes});
      m.parts.push_back({"cell-test adders", Primitive::kAdder, units * 12 * lanes});
      m.parts.push_back({"cell-test comparators", Primitive::kComparator, units * 3 * lanes});
    }
    if (aabb_test_) {  // the box testers after the OBB load
      m.parts.push_back({"AABB-test comparators", Primitive::kComparator,
                         units * 6 * ctx_.arch.collision_check.box_testers});
    }
    m.parts.push_back({"collector comparators", Primitive::kComparator, units});
    m.parts.push_back({"collector seen bits", Primitive::kRegisterBit,
                       units * ctx_.arch.memories.obstacle_obb.entries});
    // The stage buffers: a point and a link's cell range (two 3D corners) towards address
    // collection; a point and one Grid Memory entry's IDs towards the collector.
    const auto& f = ctx_.arch.fifos;
    for (int u = 0; u < ctx_.arch.collision_check.units; ++u) {
      const std::string unit = "cc_unit" + std::to_string(u);
      m.fifos.push_back({unit + "_cells", f.cc_cells, point_bits() + 2 * 3 * kCoordBits});
      m.fifos.push_back(
          {unit + "_collect", f.cc_collect,
           point_bits() + ctx_.arch.memories.obstacle_hash_grid.local_capacity * kIdBits});
    }
    return m;
  }

  void start_task(TaskContext& task) override {
    CollisionCheckModule::start_task(task);
    for (Stages& s : stages_) {
      s.seen.assign(task.task.obstacles.size(), 0);
      s.stamp = 0;
    }
    obstacle_boxes_.clear();
    if (aabb_test_)
      for (const Obb& o : task.task.obstacles) obstacle_boxes_.push_back(o.aabb());
  }

 private:
  // A check point between the grid's stages: per link, the cells it overlaps, then the IDs
  // their entries and chunks hold (repeats included, cell by cell).
  struct GridPoint {
    Point point;
    std::vector<std::vector<CellKey>> cells;
    std::vector<std::vector<std::uint32_t>> ids;
    // Its critical path is its point's (BoundedFifo charges it through this).
    friend CriticalPath* path_of(GridPoint& g) { return &g.point.path; }
  };
  struct Stages {
    BoundedFifo<GridPoint>* to_collect;
    BoundedFifo<GridPoint>* to_collector;
    UnitActivity* cells;
    UnitActivity* collector;
    AccessChains chains;  // the collect stage's lookups, rebuilt per point
    // The collector's state: per obstacle, the stamp of the link that last collected it. Each
    // unit has its own, as each has its own collector.
    std::vector<std::uint32_t> seen;
    std::uint32_t stamp;
    // Built once, not per point; the collect stage is no one unit's work: its own busy signal.
    std::string cells_trace;
    Stage collect_trace;
    std::string collector_trace;
    std::vector<GridPoint> spare;  // done with, kept for their lists' storage (host time only)
  };

  void cell_stage(int unit) {
    Stages& st = stages_[static_cast<std::size_t>(unit)];
    for (;;) {
      GridPoint g;
      if (!st.spare.empty()) {
        g = std::move(st.spare.back());
        st.spare.pop_back();
      }
      g.point = gather_input(unit)->read();
      const std::int64_t t0 = ctx_.clock.now();
      const ObstacleGrid& grid = grid_memory.contents<const ObstacleGrid>();
      g.cells.resize(g.point.links.size());
      std::int64_t cells = 0, examined = 0;
      for (std::size_t l = 0; l < g.point.links.size(); ++l) {
        g.cells[l].clear();
        examined += grid.cells_of(g.point.links[l], g.cells[l]);
        cells += static_cast<std::int64_t>(g.cells[l].size());
      }
      actions_.count(link_aabb_, static_cast<std::int64_t>(g.point.links.size()));
      actions_.count(cell_, cells);
      if (obb_cell_test_) actions_.count(cell_test_, examined);
      {
        PathScope scope(ctx_.paths, g.point.path, st.cells->service_entry(), &st.cells->name());
        st.cells->work(ctx_.clock, ceil_div(examined * cell_latency_, cell_lanes_));
      }
      ctx_.trace.record(g.point.batch, "collision_check", st.cells_trace, "obstacle cells", t0,
                        ctx_.clock.now());
      st.to_collect->write(std::move(g));
    }
  }

  void collect_stage(int unit) {
    Stages& st = stages_[static_cast<std::size_t>(unit)];
    for (;;) {
      GridPoint g = st.to_collect->read();
      const std::int64_t t0 = ctx_.clock.now();
      StageBusy busy(st.collect_trace);
      const ObstacleGrid& grid = grid_memory.contents<const ObstacleGrid>();
      TaskContext& t = task();
      g.ids.resize(g.cells.size());
      for (auto& ids : g.ids) ids.clear();
      st.chains.clear();
      for (std::size_t l = 0; l < g.cells.size(); ++l) {
        for (const CellKey& c : g.cells[l]) {
          // read() appends this cell's IDs after the earlier cells' ones.
          const CellAccess a = grid.read(c, g.ids[l]);
          t.stats.obstacle_probe_depth.add(a.cost.probes);
          t.stats.linked_hops += a.cost.hops;
          st.chains.begin_chain();
          st.chains.step(kGridGroup, a.cost.probes);
          st.chains.step(kLinkedGroup, a.cost.hops);
        }
      }
      {
        PathScope scope(ctx_.paths, g.point.path, addresses_entry_, st.collect_trace.where());
        grid_memory.access_chains(ctx_.clock, st.chains);
      }
      ctx_.trace.record(g.point.batch, "collision_check", st.collect_trace, "obstacle addresses",
                        t0, ctx_.clock.now());
      busy.end();
      st.to_collector->write(std::move(g));
    }
  }

  void collector_stage(int unit) {
    Stages& st = stages_[static_cast<std::size_t>(unit)];
    for (;;) {
      GridPoint g = st.to_collector->read();
      const std::int64_t t0 = ctx_.clock.now();
      Point& p = g.point;
      reset_candidates(p);
      std::int64_t collected = 0;
      for (std::size_t l = 0; l < g.ids.size(); ++l) {
        ++st.stamp;
        for (std::uint32_t id : g.ids[l]) {
          if (st.seen[id] == st.stamp) continue;
          st.seen[id] = st.stamp;
          p.candidates[l].push_back(static_cast<int>(id));
        }
        collected += static_cast<std::int64_t>(g.ids[l].size());
      }
      actions_.count(collected_, collected);
      {
        PathScope scope(ctx_.paths, p.path, st.collector->service_entry(), &st.collector->name());
        st.collector->work(ctx_.clock, collected);  // one ID compared per cycle
      }
      ctx_.trace.record(p.batch, "collision_check", st.collector_trace, "obstacle collector", t0,
                        ctx_.clock.now());
      gather_output(unit)->write(std::move(p));
      st.spare.push_back(std::move(g));  // its cell and ID lists serve a later point
    }
  }

  // The AABB test (aabb_test): the candidates whose stored AABB meets the link's, in order.
  void after_load(Point& p, int unit) override {
    if (!aabb_test_) return;
    std::int64_t tested = 0;
    for (std::size_t l = 0; l < p.links.size(); ++l)
      tested += keep_aabb_meeting(obstacle_boxes_, p.links[l].aabb(), p.candidates[l]);
    task().stats.obstacle_box_tests += tested;
    actions_.count(box_test_, tested);
    box_units_[static_cast<std::size_t>(unit)]->work(
        ctx_.clock, ceil_div(tested, ctx_.arch.collision_check.box_testers));
  }

  std::vector<Stages> stages_;
  std::vector<UnitActivity*> box_units_;
  std::vector<Aabb> obstacle_boxes_;  // the AABBs stored beside the OBBs (aabb_test), per task
  std::int64_t cell_latency_ = 1;     // cycles per obstacle cell
  std::int64_t cell_lanes_ = 1;       // cells generated (and tested) at once
  ActionCounter::Id link_aabb_, cell_, cell_test_, collected_, box_test_;
  int addresses_entry_ = 0;  // the critical path's address-collection entry
  bool obb_cell_test_ = true;
  bool aabb_test_ = false;
};

}  // namespace

std::unique_ptr<CollisionCheckIf> make_grid_collision_check(const char* name, BuildContext& ctx) {
  return std::make_unique<GridCollisionCheck>(name, ctx);
}

}  // namespace scalempa
