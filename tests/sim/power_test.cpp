// Area and power of the design a config elaborates: every module and memory declares its own
// inventory, so these tests build the real design (describe_design, no simulation) and evaluate
// it. Area follows lanes, units and memory sizes; the default design counts the paper's
// resources; the paper-sized design lands on the paper's area; the parts add up; energy follows
// the counts; a variant without a grid builds no grid memory and costs exactly that much less.
// Baxter (7 DOF) is the robot: the datapaths are built for architecture.max_dof = 7 anyway, and
// its config keeps the architecture and planner defaults the figures below are computed from.
#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/geometry/sat.h"
#include "models/util/input_error.h"
#include "tests/sim/sim_fixture.h"
#include "top/sim/design_description.h"

namespace scalempa::simtest {
namespace {

class PowerDesign : public SimTest {};

TechTable shipped_tech() {
  TechTable t;
  YamlLoader::load(std::string(SCALEMPA_CONFIGS) + "/tech/28nm.yaml", t, SCALEMPA_CONFIGS);
  return t;
}

const TechTable& tech() {
  static const TechTable t = shipped_tech();
  return t;
}

RunConfig baxter(const Overrides& overrides = {}) {
  return load_config("baxter", overrides, 1);
}

// Elaborates in a context of its own: SystemC elaborates one design per context.
DesignDescription describe(const RunConfig& config) {
  const Workload workload = make_workload(config);
  fresh_context();
  return describe_design(config, workload);
}

AreaResult area_of(const RunConfig& config) {
  return evaluate_area(describe(config).design, tech());
}

double module_area(const Overrides& overrides, const std::string& module) {
  return area_of(baxter(overrides)).module(module).area_um2;
}

const PartInfo* part(const DesignDescription& d, const std::string& name) {
  for (const PartInfo& p : d.parts) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

bool has_module(const Design& d, const std::string& name) {
  for (const ModuleDesign& m : d.modules) {
    if (m.name == name) return true;
  }
  return false;
}

// Activity of a run of `cycles` cycles with every compute module, FIFO and memory bank busy.
RunActivity busy_activity(const AreaResult& area, std::int64_t cycles, std::int64_t k) {
  RunActivity r;
  r.cycles = cycles;
  r.clock_mhz = 500;
  const double n = static_cast<double>(k);
  for (const char* m : {"sampling", "neighbor_search", "collision_check", "tree_refinement"}) {
    OperationCounts& o = r.operations[m];
    o.multiplies = 50 * n;
    o.additions = 60 * n;
    o.comparisons = 20 * n;
    o.register_bits_written = 300 * n;
    o.buffer_bits_written = o.buffer_bits_read = 100 * n;
    o.lfsr_steps = 7 * n;
  }
  for (const ModuleArea& m : area.modules) {
    for (const FifoPart& f : m.fifos)
      r.fifos.push_back({"scalempa." + m.name + "." + f.name, 7 * k, 7 * k});
    for (const BankArea& b : m.banks)
      r.banks.push_back({"scalempa." + b.bank.memory, b.bank.bank, 11 * k, 3 * k});
  }
  return r;
}

// The ball nearest search's bound unit and queue are hardware only when it is on, and its queue
// costs area entry by entry.
TEST_F(PowerDesign, TheBallSearchCostsAreaOnlyWhenOnAndGrowsWithItsQueue) {
  const double ring = module_area({}, "neighbor_search");
  EXPECT_EQ(module_area({{"planner.node_grid.nn_ball_queue", "64"}}, "neighbor_search"), ring);
  const double ball = module_area({{"planner.node_grid.nn_search", "ball"}}, "neighbor_search");
  EXPECT_GT(ball, ring);
  EXPECT_GT(module_area({{"planner.node_grid.nn_search", "ball"},
                         {"planner.node_grid.nn_ball_queue", "64"}},
                        "neighbor_search"),
            ball);
}

TEST_F(PowerDesign, AreaGrowsWithLanesUnitsAndMemorySizes) {
  const AreaResult a0 = area_of(baxter());
  const auto base = [&](const char* m) { return a0.module(m).area_um2; };
  {
    const AreaResult a = area_of(baxter({{"architecture.neighbor_search.lanes", "4"}}));
    EXPECT_GT(a.module("neighbor_search").area_um2, base("neighbor_search"));
    EXPECT_GT(a.multipliers, a0.multipliers);
  }
  EXPECT_GT(module_area({{"architecture.collision_check.units", "3"}}, "collision_check"),
            base("collision_check"));
  {
    const AreaResult a = area_of(baxter({{"architecture.collision_check.sat_multipliers", "117"}}));
    EXPECT_GT(a.module("collision_check").area_um2, base("collision_check"));
    EXPECT_GT(a.adders, a0.adders);  // the SAT adders follow its multipliers
  }
  EXPECT_GT(module_area({{"architecture.fifos.cc_check_points", "64"}}, "collision_check"),
            base("collision_check"));
  {
    const AreaResult a =
        area_of(baxter({{"architecture.memories.exploration_tree.nodes", "8192"}}));
    EXPECT_GT(a.module("tree_refinement").area_um2, base("tree_refinement"));
    EXPECT_DOUBLE_EQ(a.sram_kb, a0.sram_kb + 4096.0 * (7 * 16 + 64) / 8 / 1024);
  }
  EXPECT_GT(
      module_area({{"architecture.memories.obstacle_obb.entries", "512"}}, "obstacle_obb_memory"),
      base("obstacle_obb_memory"));
  EXPECT_GT(module_area({{"architecture.memories.multires_hash_grid.entries", "2048"}},
                        "multires_hash_grid_memory"),
            base("multires_hash_grid_memory"));
  EXPECT_GT(module_area({{"planner.node_grid.levels", "4"}}, "multires_hash_grid_memory"),
            base("multires_hash_grid_memory"));
  EXPECT_GT(module_area({{"architecture.memories.obstacle_hash_grid.entries", "8192"}},
                        "obstacle_hash_grid_memory"),
            base("obstacle_hash_grid_memory"));
  {
    // A larger batch buffer; the LFSR lanes stay at architecture.parallelism.
    const AreaResult a = area_of(baxter({{"planner.samples_per_batch", "4"}}));
    EXPECT_GT(a.module("tree_refinement").area_um2, base("tree_refinement"));
    EXPECT_EQ(a.module("sampling").area_um2, base("sampling"));
  }
  EXPECT_GT(module_area({{"architecture.sampling.lfsr_lanes", "4"}}, "sampling"), base("sampling"));
  {
    // Narrower configurations take narrower datapaths and memory words. Baxter needs 7 DOF, so
    // the drone (3 DOF) is built both ways.
    const AreaResult wide = area_of(load_config("drone", {}, 1));
    const AreaResult small = area_of(load_config("drone", {{"architecture.max_dof", "3"}}, 1));
    EXPECT_EQ(wide.area_um2, a0.area_um2);  // the robot does not change the chip
    EXPECT_LT(small.area_um2, wide.area_um2);
    EXPECT_LT(small.sram_kb, wide.sram_kb);
  }
}

TEST_F(PowerDesign, TheDefaultDesignCountsItsResources) {
  const AreaResult a = area_of(baxter());
  // Per lane 8 distance, 9 steering and 14 cell-address multipliers, plus the level select; per
  // collision-check unit 2 x 78 SAT, 48 kinematics, 15 cell-generation and 9 cell-test
  // multipliers.
  EXPECT_EQ(a.multipliers, 2 * (8 + 9 + 14) + 1 + 2 * (156 + 48 + 15 + 9));
  // The paper's 486 multipliers and 562 16-bit adders (we count comparators apart) within 10%.
  EXPECT_NEAR(static_cast<double>(a.multipliers), 486, 48.6);
  EXPECT_NEAR(static_cast<double>(a.adders + a.comparators), 562, 56.2);
  // SRAM: node grid 3 x 1024 x 400 bits + 1024 x 272, obstacle grid 4096 x 144 + 512 x 80, tree
  // 4096 x 176, OBBs with their AABBs 256 x 336.
  EXPECT_DOUBLE_EQ(a.sram_kb, 150 + 34 + 72 + 5 + 88 + 10.5);
}

Overrides paper_sized(const std::string& depth) {
  return {{"architecture.memories.multires_hash_grid.entries", "512"},
          {"architecture.memories.multires_hash_grid.linked_chunks", "512"},
          {"architecture.memories.obstacle_hash_grid.entries", "512"},
          {"architecture.memories.obstacle_hash_grid.linked_chunks", "128"},
          {"architecture.tree_refinement.speculation_depth", depth}};
}

TEST_F(PowerDesign, ThePaperSizedDesignLandsOnThePaper) {
  // The calibration point (configs/tech/28nm.yaml): the default design with the memories cut to
  // the paper's 202 KB, as it was calibrated, with one batch in flight and, as the calibration
  // costed them, single-port memories. Area is the paper's 0.88 mm^2 within 10%, SRAM 202 KB
  // within 10%, the compute share 33% within 5 points.
  const auto one_port = [](Overrides o) {
    for (const char* m :
         {"exploration_tree", "multires_hash_grid", "obstacle_hash_grid", "obstacle_obb"})
      o[std::string("architecture.memories.") + m + ".ports"] = "1";
    return o;
  };
  const AreaResult a = area_of(baxter(one_port(paper_sized("1"))));
  EXPECT_NEAR(a.area_um2 * 1e-6, 0.88, 0.088);
  EXPECT_NEAR(a.sram_kb, 202, 20.2);
  EXPECT_NEAR(a.compute_um2 / a.area_um2, 0.3309, 0.05);
  // Two batches in flight (the default) double Tree Refinement's flip-flop batch buffer: more
  // area, all of it compute-side; the total stays within the paper's 10%.
  const AreaResult d2 = area_of(baxter(one_port(paper_sized("2"))));
  EXPECT_GT(d2.area_um2, a.area_um2);
  EXPECT_DOUBLE_EQ(d2.area_um2 - a.area_um2, d2.compute_um2 - a.compute_um2);
  EXPECT_NEAR(d2.area_um2 * 1e-6, 0.88, 0.088);
  // The default 2 ports per port group cost SRAM area only, and much of it (the drift the
  // table's header reports).
  const AreaResult p2 = area_of(baxter(paper_sized("2")));
  EXPECT_GT(p2.area_um2, 1.3 * d2.area_um2);
  EXPECT_NEAR(p2.area_um2 - d2.area_um2, p2.buffer_um2 - d2.buffer_um2, 1e-6 * p2.area_um2);
}

TEST_F(PowerDesign, PartsAddUpToTheTotals) {
  const DesignDescription d = describe(baxter());
  const AreaResult a = evaluate_area(d.design, tech());
  double area = 0, shares = 0, leakage = 0;
  for (const ModuleArea& m : a.modules) {
    double parts = 0;
    for (const PartArea& p : m.parts) parts += p.area_um2;
    for (const BankArea& b : m.banks) parts += b.area_um2;
    EXPECT_NEAR(parts, m.area_um2, 1e-6 * m.area_um2) << m.name;
    EXPECT_NEAR(m.compute_um2 + m.buffer_um2, m.area_um2, 1e-6 * m.area_um2) << m.name;
    area += m.area_um2;
    leakage += m.leakage_uw;
    shares += m.area_um2 / a.area_um2;
  }
  EXPECT_NEAR(area, a.area_um2, 1e-6 * a.area_um2);
  EXPECT_NEAR(leakage, a.leakage_uw, 1e-6 * a.leakage_uw);
  EXPECT_NEAR(shares, 1.0, 1e-12);
  // The modules in build order, one per name the parts report under: the grid search engine is
  // Neighbor Search's and the Exploration Tree Memory is Tree Refinement's (the paper's area and
  // power breakdowns list only these seven).
  const std::vector<std::string> names = {
      "sampling",           "neighbor_search",           "collision_check",
      "tree_refinement",    "multires_hash_grid_memory", "obstacle_hash_grid_memory",
      "obstacle_obb_memory"};
  std::vector<std::string> reported;
  for (const PartInfo& p : d.parts) {
    if (std::find(reported.begin(), reported.end(), p.inventory.name) == reported.end())
      reported.push_back(p.inventory.name);
  }
  EXPECT_EQ(reported, names);
  ASSERT_EQ(a.modules.size(), names.size());
  for (std::size_t i = 0; i < a.modules.size(); ++i) EXPECT_EQ(a.modules[i].name, names[i]);
  ASSERT_EQ(a.module("tree_refinement").banks.size(), 1u);
  EXPECT_EQ(a.module("tree_refinement").banks[0].bank.memory, "exploration_tree_memory");

  const EnergyResult e = evaluate_energy(a, tech(), busy_activity(a, 100000, 1000));
  double dynamic = 0, clock = 0, leak = 0;
  for (const ModuleEnergy& m : e.modules) {
    dynamic += m.dynamic_pj;
    clock += m.clock_pj;
    leak += m.leakage_pj;
    EXPECT_GT(m.total_pj(), 0) << m.name;
  }
  EXPECT_NEAR(dynamic, e.dynamic_pj, 1e-9 * e.dynamic_pj);
  EXPECT_NEAR(clock, e.clock_pj, 1e-9 * e.clock_pj);
  EXPECT_NEAR(leak, e.leakage_pj, 1e-9 * e.leakage_pj);
  EXPECT_NEAR(e.total_pj(), e.dynamic_pj + e.clock_pj + e.leakage_pj, 1e-9 * e.total_pj());
  EXPECT_GT(e.dynamic_pj, 0);
  // Power is energy over the simulated time.
  EXPECT_DOUBLE_EQ(e.seconds, 100000 / 500e6);
  EXPECT_NEAR(e.power_mw(), e.total_pj() * 1e-12 / e.seconds * 1e3, 1e-9);
}

TEST_F(PowerDesign, NoActivityLeavesOnlyLeakageAndTheClock) {
  const AreaResult a = area_of(baxter());
  RunActivity idle = busy_activity(a, 500000, 0);  // every count zero, 1 ms of simulated time
  const EnergyResult e = evaluate_energy(a, tech(), idle);
  EXPECT_EQ(e.dynamic_pj, 0);
  EXPECT_NEAR(e.leakage_pj, a.leakage_uw * 1e-6 * 1e-3 * 1e12, 1e-9 * e.leakage_pj);
  EXPECT_NEAR(e.clock_pj, a.clock_pj_per_cycle * 500000, 1e-9 * e.clock_pj);
  for (const ModuleEnergy& m : e.modules) EXPECT_EQ(m.dynamic_pj, 0) << m.name;
  // The SRAM memories have no clocked bits: only their leakage.
  EXPECT_EQ(e.module("multires_hash_grid_memory").clock_pj, 0);
  EXPECT_GT(e.module("multires_hash_grid_memory").leakage_pj, 0);
  // And no time, no energy.
  idle.cycles = 0;
  EXPECT_EQ(evaluate_energy(a, tech(), idle).total_pj(), 0);
}

TEST_F(PowerDesign, TheSameCountsGiveTheSameEnergy) {
  const AreaResult a = area_of(baxter());
  const RunActivity r = busy_activity(a, 200000, 500);
  const EnergyResult e1 = evaluate_energy(a, tech(), r);
  // A second elaboration of the same config and a second load of the table: the same energy.
  const EnergyResult e2 = evaluate_energy(area_of(baxter()), shipped_tech(), r);
  EXPECT_EQ(e1.total_pj(), e2.total_pj());
  EXPECT_EQ(power_json(e1, 5).dump(), power_json(e2, 5).dump());
  // Dynamic energy is linear in the counts; leakage and clock follow the time alone.
  const EnergyResult e3 = evaluate_energy(a, tech(), busy_activity(a, 200000, 1000));
  EXPECT_NEAR(e3.dynamic_pj, 2 * e1.dynamic_pj, 1e-9 * e3.dynamic_pj);
  EXPECT_EQ(e3.leakage_pj, e1.leakage_pj);
  EXPECT_EQ(e3.clock_pj, e1.clock_pj);
}

TEST_F(PowerDesign, ASatTestCostsItsMultipliesAdditionsAndComparisons) {
  // The module declares what its actions cost; a short run shows the SAT test's 459 multiplies,
  // 315 additions and 15 comparisons (the paper's formulation, the default) reach the energy. The
  // drone with brute-force collision check: its kinematics cost no arithmetic and there is no cell
  // generation, so the SAT tests are all of Collision Check's arithmetic.
  const RunConfig config =
      load_config("drone", {{"architecture.collision_check.variant", "brute"}}, 1);
  const SimRunResult sim = run_sim(config, make_workload(config));
  ASSERT_FALSE(sim.deadlock) << sim.deadlock_report;
  const double tests = sim.actions.at("collision_check").at("sat_tests").get<double>();
  ASSERT_GT(tests, 0);
  const SatOpCount sat =
      sat_formulation_op_count(config.architecture.collision_check.sat_formulation);
  EXPECT_EQ(sat.multiplies, 459);
  EXPECT_EQ(sat.additions, 315);
  EXPECT_EQ(sat.comparisons, 15);
  RunActivity act;
  act.operations = sim.operations;
  act.cycles = sim.total_cycles;
  act.clock_mhz = config.architecture.clock_mhz;
  const EnergyResult e = evaluate_energy(evaluate_area(sim.design, tech()), tech(), act);
  const OperationCounts& o = e.module("collision_check").operations;
  EXPECT_EQ(o.multiplies, 459 * tests);
  EXPECT_EQ(o.additions, 315 * tests);
  EXPECT_EQ(o.comparisons, 15 * tests);
}

TEST_F(PowerDesign, ActivityOutsideTheDesignIsAnError) {
  const AreaResult a = area_of(baxter());
  RunActivity r = busy_activity(a, 1000, 1);
  r.fifos.push_back({"scalempa.nowhere", 1, 1});
  EXPECT_THROW(evaluate_energy(a, tech(), r), std::logic_error);
  r = busy_activity(a, 1000, 1);
  r.banks.push_back({"scalempa.obstacle_obb_memory", "spare", 1, 0});
  EXPECT_THROW(evaluate_energy(a, tech(), r), std::logic_error);
  r = busy_activity(a, 1000, 1);
  r.operations["grid_search_engine"].multiplies = 1;  // reported under neighbor_search
  EXPECT_THROW(evaluate_energy(a, tech(), r), std::logic_error);
}

TEST_F(PowerDesign, AMemoryOutsideTheTableNamesItselfAndItsKey) {
  // A 2-entry obstacle grid is below the table's smallest macro: the config's error says which
  // memory it is and blames the key that sizes it, where it was set.
  try {
    describe(baxter({{"architecture.memories.obstacle_hash_grid.entries", "2"}}));
    ADD_FAILURE() << "a 2-entry obstacle grid is below the table's smallest macro";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("obstacle_hash_grid_memory"), std::string::npos) << m;
    EXPECT_NE(m.find("architecture.memories.obstacle_hash_grid.entries"), std::string::npos) << m;
  }
}

TEST_F(PowerDesign, BruteCollisionCheckBuildsNoObstacleGridMemory) {
  // T3 off: no Obstacle Hash-grid Memory, no obstacle-cell generation, no collector. The area
  // saved is exactly theirs: everything else of the design is the same.
  const DesignDescription grid = describe(baxter());
  const DesignDescription brute =
      describe(baxter({{"architecture.collision_check.variant", "brute"}}));
  ASSERT_NE(part(grid, "obstacle_hash_grid_memory"), nullptr);
  EXPECT_EQ(part(brute, "obstacle_hash_grid_memory"), nullptr);
  EXPECT_FALSE(has_module(brute.design, "obstacle_hash_grid_memory"));
  for (const MemoryStats& m : brute.memories)
    EXPECT_EQ(m.name.find("obstacle_hash_grid"), std::string::npos) << m.name;
  ASSERT_NE(part(brute, "collision_check"), nullptr);
  EXPECT_EQ(part(brute, "collision_check")->variant, "brute");
  EXPECT_EQ(part(grid, "collision_check")->variant, "grid");

  const AreaResult g = evaluate_area(grid.design, tech());
  const AreaResult b = evaluate_area(brute.design, tech());
  // The grid variant's own parts: those of its Collision Check the brute one lacks.
  std::set<std::string> brute_parts;
  for (const PartArea& p : b.module("collision_check").parts) brute_parts.insert(p.name);
  std::set<std::string> extra;
  double extra_um2 = 0;
  for (const PartArea& p : g.module("collision_check").parts) {
    if (brute_parts.count(p.name)) continue;
    extra.insert(p.name);
    extra_um2 += p.area_um2;
  }
  // Baxter's default design has two collision-check units, each with the grid's two stage
  // buffers (cell generation -> address collection -> collector) and its AABB testers.
  EXPECT_EQ(extra, (std::set<std::string>{
                       "cell-generation multipliers", "cell-generation adders",
                       "cell-range registers", "cell-test multipliers", "cell-test adders",
                       "cell-test comparators", "collector comparators", "collector seen bits",
                       "AABB-test comparators", "FIFO cc_unit0_cells", "FIFO cc_unit0_collect",
                       "FIFO cc_unit1_cells", "FIFO cc_unit1_collect"}));
  const double memory_um2 = g.module("obstacle_hash_grid_memory").area_um2;
  EXPECT_GT(memory_um2, 0);
  EXPECT_LT(b.area_um2, g.area_um2);
  EXPECT_NEAR(g.area_um2 - b.area_um2, memory_um2 + extra_um2, 1e-9 * g.area_um2);
  EXPECT_NEAR(g.module("collision_check").area_um2 - b.module("collision_check").area_um2,
              extra_um2, 1e-9 * g.area_um2);
}

TEST_F(PowerDesign, BruteNeighborSearchBuildsNoNodeGridMemory) {
  // T2 off: the grid engine follows Neighbor Search to `none`, which builds nothing and links no
  // Multi-resolution Hash-grid Memory.
  const DesignDescription d = describe(baxter({{"architecture.neighbor_search.variant", "brute"}}));
  const PartInfo* search = part(d, "neighbor_search");
  const PartInfo* engine = part(d, "grid_search_engine");
  ASSERT_NE(search, nullptr);
  ASSERT_NE(engine, nullptr);
  EXPECT_EQ(search->family, "neighbor_search");
  EXPECT_EQ(search->variant, "brute");
  EXPECT_EQ(engine->family, "grid_engine");
  EXPECT_EQ(engine->variant, "none");
  EXPECT_TRUE(engine->inventory.parts.empty());
  EXPECT_EQ(part(d, "multires_hash_grid_memory"), nullptr);
  EXPECT_FALSE(has_module(d.design, "multires_hash_grid_memory"));
  for (const MemoryStats& m : d.memories)
    EXPECT_EQ(m.name.find("multires_hash_grid"), std::string::npos) << m.name;
  // The grid design, for contrast, builds the multi-resolution engine and its memory.
  const DesignDescription grid = describe(baxter());
  EXPECT_EQ(part(grid, "grid_search_engine")->variant, "multires");
  EXPECT_NE(part(grid, "multires_hash_grid_memory"), nullptr);
  EXPECT_LT(evaluate_area(d.design, tech()).area_um2, evaluate_area(grid.design, tech()).area_um2);
}

// The datapath word (architecture.datapath.bits) sets the arithmetic's cost from the 16-bit
// primitives, (bits / 16)^2 per multiplier and bits / 16 per adder and comparator, and the bits of
// every datapath value in memories (the tree's configurations and costs, the OBBs), but not the
// memories' addresses, IDs and cell tags: the node grid is the same at any width, a tree node's
// links too. Counts do not change.
TEST_F(PowerDesign, TheDatapathWordScalesArithmeticAndValueWordsNotAddresses) {
  auto fixed = [](int bits) {
    return baxter({{"architecture.datapath.format", "fixed"},
                   {"architecture.datapath.bits", std::to_string(bits)}});
  };
  const AreaResult w16 = area_of(fixed(16)), w32 = area_of(fixed(32)), w12 = area_of(fixed(12));
  // float is charged as 16 bits; fixed adds its SAT margin unit's adders and comparators
  // (CollisionCheckModule::sat_cost), the kinematics' sine ROM and a second cost word per tree
  // node (models/fixed/config_words.h), nothing else.
  const AreaResult float16 = area_of(baxter());
  EXPECT_GT(w16.area_um2, float16.area_um2);
  auto rom_words = [](const AreaResult& a) {
    std::int64_t words = 0;
    for (const ModuleArea& m : a.modules)
      for (const BankArea& b : m.banks)
        words += b.bank.bank.find("sine_rom") != std::string::npos ? b.bank.words : 0;
    return words;
  };
  EXPECT_GT(rom_words(w16), 0);
  EXPECT_EQ(rom_words(float16), 0);
  EXPECT_GT(rom_words(w32), rom_words(w16));  // a finer table for a wider word
  EXPECT_EQ(w16.multipliers, float16.multipliers);
  EXPECT_EQ(w32.word_bits, 32);
  EXPECT_EQ(w32.multipliers, w16.multipliers);
  EXPECT_EQ(w32.adders, w16.adders);
  auto primitive_um2 = [](const AreaResult& a, Primitive p) {
    double s = 0;
    for (const ModuleArea& m : a.modules)
      for (const PartArea& part : m.parts) s += part.primitive == p ? part.area_um2 : 0;
    return s;
  };
  EXPECT_NEAR(primitive_um2(w32, Primitive::kMultiplier),
              4 * primitive_um2(w16, Primitive::kMultiplier), 1e-6);
  EXPECT_NEAR(primitive_um2(w32, Primitive::kAdder), 2 * primitive_um2(w16, Primitive::kAdder),
              1e-6);
  EXPECT_NEAR(primitive_um2(w12, Primitive::kComparator),
              0.75 * primitive_um2(w16, Primitive::kComparator), 1e-6);
  auto bank_bits = [](const AreaResult& a, const std::string& memory) {
    for (const ModuleArea& m : a.modules)
      for (const BankArea& b : m.banks)
        if (b.bank.memory == memory) return b.bank.word_bits;
    return 0;
  };
  EXPECT_EQ(bank_bits(w32, "obstacle_obb_memory"), 2 * bank_bits(w16, "obstacle_obb_memory"));
  // A tree node's configuration (7 words) and cost (two words in fixed point) grow by 16 bits
  // each; its three IDs do not.
  EXPECT_EQ(bank_bits(w32, "exploration_tree_memory") - bank_bits(w16, "exploration_tree_memory"),
            (7 + 2) * 16);
  EXPECT_EQ(bank_bits(w16, "exploration_tree_memory"),
            bank_bits(float16, "exploration_tree_memory") + 16);
  EXPECT_EQ(bank_bits(w32, "multires_hash_grid_memory"),
            bank_bits(w16, "multires_hash_grid_memory"));
  EXPECT_LT(w12.area_um2, w16.area_um2);
  EXPECT_LT(w16.area_um2, w32.area_um2);
}

// Tree Refinement's batch buffer in bits, from the built inventory.
std::int64_t batch_buffer_bits(const Overrides& overrides) {
  const DesignDescription d = describe(baxter(overrides));
  for (const ModuleDesign& m : d.design.modules) {
    if (m.name != "tree_refinement") continue;
    for (const Part& p : m.parts) {
      if (p.name == "batch buffer") return p.count;
    }
  }
  ADD_FAILURE() << "no batch buffer in tree_refinement";
  return 0;
}

TEST_F(PowerDesign, TheBatchBufferHoldsTheCandidatesInFlight) {
  // The serial variant's planner draws one sample per batch, so its buffer holds one candidate
  // per batch in flight whatever samples_per_batch says; the speculative one holds a batch's.
  const auto serial = [](const char* samples) {
    return batch_buffer_bits({{"architecture.tree_refinement.variant", "serial"},
                              {"planner.samples_per_batch", samples}});
  };
  const std::int64_t one = batch_buffer_bits({{"planner.samples_per_batch", "1"}});
  ASSERT_GT(one, 0);
  EXPECT_EQ(serial("2"), one);
  EXPECT_EQ(serial("8"), one);
  EXPECT_EQ(batch_buffer_bits({{"planner.samples_per_batch", "8"}}), 8 * one);
  // Depth batches in flight: twice the depth, twice the buffer.
  EXPECT_EQ(batch_buffer_bits({{"planner.samples_per_batch", "1"},
                               {"architecture.tree_refinement.speculation_depth", "4"}}),
            2 * one);
}

}  // namespace
}  // namespace scalempa::simtest
