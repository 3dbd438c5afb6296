// The power and area model (models/power) on hand-made activity counts: area follows the
// architecture config, energy follows the counts, the parts add up, SRAM rows interpolate and
// anything outside the table is an error; the technology table loads like any config.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "models/config/json_writer.h"
#include "models/config/run_config.h"
#include "models/power/power_model.h"
#include "models/util/input_error.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;

const std::string kConfigs = SCALEMPA_CONFIGS;

TechTable shipped_tech() {
  TechTable t;
  YamlLoader::load(kConfigs + "/tech/28nm.yaml", t, kConfigs);
  return t;
}

const TechTable& tech() {
  static const TechTable t = shipped_tech();
  return t;
}

AreaResult area_of(const ArchitectureConfig& a, const PlannerConfig& p = {}) {
  return evaluate_area(build_design(a, p), tech());
}

double module_area(const ArchitectureConfig& a, const PlannerConfig& p, const std::string& module) {
  return area_of(a, p).module(module).area_um2;
}

// Activity of a run of `cycles` cycles with every compute action, FIFO and memory bank busy.
RunActivity busy_activity(const AreaResult& area, std::int64_t cycles, std::int64_t k) {
  RunActivity r;
  r.cycles = cycles;
  r.clock_mhz = 500;
  r.robot_dof = 7;
  r.node_grid_levels = 3;
  ActivityCounts& c = r.actions;
  c.sampling = {2 * k, k};
  c.neighbor_search = {50 * k, k, 5 * k, k, 3 * k, k};
  c.collision_check = {10 * k, 3360 * k, 70 * k, 70 * k, 200 * k, 30 * k, 20 * k};
  c.tree_refinement = {20 * k, 60 * k, k};
  for (const ModuleArea& m : area.modules) {
    for (const FifoPart& f : m.fifos)
      r.fifos.push_back({"scalempa." + m.name + "." + f.name, 7 * k, 7 * k});
    for (const BankArea& b : m.banks)
      r.banks.push_back({"scalempa." + b.bank.memory, b.bank.bank, 11 * k, 3 * k});
  }
  return r;
}

TEST(PowerModel, AreaGrowsWithLanesUnitsAndMemorySizes) {
  const ArchitectureConfig base;
  const PlannerConfig p;
  const AreaResult a0 = area_of(base, p);
  {
    ArchitectureConfig a = base;
    a.neighbor_search.lanes = 4;
    EXPECT_GT(module_area(a, p, "neighbor_search"), a0.module("neighbor_search").area_um2);
    EXPECT_GT(area_of(a, p).multipliers, a0.multipliers);
  }
  {
    ArchitectureConfig a = base;
    a.collision_check.units = 3;
    EXPECT_GT(module_area(a, p, "collision_check"), a0.module("collision_check").area_um2);
    a = base;
    a.collision_check.sat_multipliers = 117;
    EXPECT_GT(module_area(a, p, "collision_check"), a0.module("collision_check").area_um2);
    EXPECT_GT(area_of(a, p).adders, a0.adders);  // the SAT adders follow its multipliers
    a = base;
    a.fifos.cc_check_points = 64;
    EXPECT_GT(module_area(a, p, "collision_check"), a0.module("collision_check").area_um2);
  }
  {
    ArchitectureConfig a = base;
    a.memories.exploration_tree.nodes = 8192;
    EXPECT_GT(module_area(a, p, "tree_refinement"), a0.module("tree_refinement").area_um2);
    EXPECT_DOUBLE_EQ(area_of(a, p).sram_kb, a0.sram_kb + 4096.0 * (7 * 16 + 64) / 8 / 1024);
    a = base;
    a.memories.obstacle_obb.entries = 512;
    EXPECT_GT(module_area(a, p, "obstacle_obb_memory"), a0.module("obstacle_obb_memory").area_um2);
  }
  {
    PlannerConfig q = p;
    q.node_grid.entries = 2048;
    EXPECT_GT(module_area(base, q, "multires_hash_grid_memory"),
              a0.module("multires_hash_grid_memory").area_um2);
    q = p;
    q.node_grid.levels = 4;
    EXPECT_GT(module_area(base, q, "multires_hash_grid_memory"),
              a0.module("multires_hash_grid_memory").area_um2);
    q = p;
    q.obstacle_grid.entries = 8192;
    EXPECT_GT(module_area(base, q, "obstacle_hash_grid_memory"),
              a0.module("obstacle_hash_grid_memory").area_um2);
    q = p;
    q.samples_per_batch = 4;  // a larger batch buffer
    EXPECT_GT(module_area(base, q, "tree_refinement"), a0.module("tree_refinement").area_um2);
    EXPECT_EQ(module_area(base, q, "sampling"), a0.module("sampling").area_um2);
  }
  {
    ArchitectureConfig a = base;
    a.sampling.lfsr_lanes = 4;  // more LFSR lanes
    EXPECT_GT(evaluate_area(build_design(a, p), tech()).module("sampling").area_um2,
              a0.module("sampling").area_um2);
  }
  {
    // Wider configurations take wider datapaths and memory words.
    ArchitectureConfig a = base;
    a.max_dof = 3;
    const AreaResult small = area_of(a, p);
    EXPECT_LT(small.area_um2, a0.area_um2);
    EXPECT_LT(small.sram_kb, a0.sram_kb);
  }
}

TEST(PowerModel, TheDefaultDesignCountsItsResources) {
  const AreaResult a = area_of(ArchitectureConfig{}, PlannerConfig{});
  // Per lane 8 distance, 9 steering and 14 cell-address multipliers, plus the level select; per
  // collision-check unit 2 x 78 SAT, 48 kinematics and 15 cell-generation multipliers.
  EXPECT_EQ(a.multipliers, 2 * (8 + 9 + 14) + 1 + 2 * (156 + 48 + 15));
  // The paper's 486 multipliers and 562 16-bit adders (we count comparators apart) within 10%.
  EXPECT_NEAR(static_cast<double>(a.multipliers), 486, 48.6);
  EXPECT_NEAR(static_cast<double>(a.adders + a.comparators), 562, 56.2);
  // SRAM: node grid 3 x 1024 x 400 bits + 1024 x 272, obstacle grid 4096 x 144 + 512 x 80, tree
  // 4096 x 176, OBBs 256 x 240.
  EXPECT_DOUBLE_EQ(a.sram_kb, 150 + 34 + 72 + 5 + 88 + 7.5);
}

TEST(PowerModel, ThePaperSizedDesignLandsOnThePaper) {
  // The calibration point (configs/tech/28nm.yaml): the default design with the memories cut to
  // the paper's 202 KB. Area is the paper's 0.88 mm^2 within 10%, SRAM 202 KB within 10%.
  PlannerConfig p;
  p.node_grid.entries = 512;
  p.node_grid.linked_chunks = 512;
  p.obstacle_grid.entries = 512;
  p.obstacle_grid.linked_chunks = 128;
  const AreaResult a = area_of(ArchitectureConfig{}, p);
  EXPECT_NEAR(a.area_um2 * 1e-6, 0.88, 0.088);
  EXPECT_NEAR(a.sram_kb, 202, 20.2);
  EXPECT_NEAR(a.compute_um2 / a.area_um2, 0.3309, 0.05);
}

TEST(PowerModel, PartsAddUpToTheTotals) {
  const AreaResult a = area_of(ArchitectureConfig{});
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
  ASSERT_EQ(a.modules.size(), power_module_names().size());
  for (std::size_t i = 0; i < a.modules.size(); ++i)
    EXPECT_EQ(a.modules[i].name, power_module_names()[i]);
  // The Exploration Tree Memory is Tree Refinement's.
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

TEST(PowerModel, NoActivityLeavesOnlyLeakageAndTheClock) {
  const AreaResult a = area_of(ArchitectureConfig{});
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

TEST(PowerModel, TheSameCountsGiveTheSameEnergy) {
  const AreaResult a = area_of(ArchitectureConfig{});
  const RunActivity r = busy_activity(a, 200000, 500);
  const EnergyResult e1 = evaluate_energy(a, tech(), r);
  const EnergyResult e2 = evaluate_energy(area_of(ArchitectureConfig{}), shipped_tech(), r);
  EXPECT_EQ(e1.total_pj(), e2.total_pj());
  EXPECT_EQ(power_json(e1, 5).dump(), power_json(e2, 5).dump());
  // Dynamic energy is linear in the counts; leakage and clock follow the time alone.
  const EnergyResult e3 = evaluate_energy(a, tech(), busy_activity(a, 200000, 1000));
  EXPECT_NEAR(e3.dynamic_pj, 2 * e1.dynamic_pj, 1e-9 * e3.dynamic_pj);
  EXPECT_EQ(e3.leakage_pj, e1.leakage_pj);
  EXPECT_EQ(e3.clock_pj, e1.clock_pj);
  // A SAT test costs its 117 multiplies, 96 additions and 15 comparisons.
  RunActivity one = busy_activity(a, 0, 0);
  one.actions.collision_check.sat_tests = 1;
  const EnergyResult single = evaluate_energy(a, tech(), one);  // kept: `o` refers into it
  const OperationCounts& o = single.module("collision_check").operations;
  EXPECT_EQ(o.multiplies, 117);
  EXPECT_EQ(o.additions, 96);
  EXPECT_EQ(o.comparisons, 15);
}

TEST(PowerModel, ActivityOutsideTheDesignIsAnError) {
  const AreaResult a = area_of(ArchitectureConfig{});
  RunActivity r = busy_activity(a, 1000, 1);
  r.fifos.push_back({"scalempa.nowhere", 1, 1});
  EXPECT_THROW(evaluate_energy(a, tech(), r), std::logic_error);
  r = busy_activity(a, 1000, 1);
  r.banks.push_back({"scalempa.obstacle_obb_memory", "spare", 1, 0});
  EXPECT_THROW(evaluate_energy(a, tech(), r), std::logic_error);
}

TechTable two_by_two() {
  TechTable t = tech();
  t.sram = {{1, 32, 1, 2, 10, 1000, "a"},
            {4, 32, 4, 8, 40, 4000, "b"},
            {1, 64, 2, 4, 20, 2000, "c"},
            {4, 64, 8, 16, 80, 8000, "d"}};
  return t;
}

TEST(PowerModel, SramRowsInterpolateAndAnythingOutsideIsAnError) {
  const TechTable t = two_by_two();
  SramFigures f = sram_figures(t, 1, 32);  // on a row
  EXPECT_DOUBLE_EQ(f.read_pj, 1);
  EXPECT_DOUBLE_EQ(f.area_um2, 1000);
  f = sram_figures(t, 2.5, 32);  // halfway in capacity
  EXPECT_DOUBLE_EQ(f.read_pj, 2.5);
  EXPECT_DOUBLE_EQ(f.write_pj, 5);
  EXPECT_DOUBLE_EQ(f.leakage_uw, 25);
  EXPECT_DOUBLE_EQ(f.area_um2, 2500);
  f = sram_figures(t, 1, 48);  // halfway in width
  EXPECT_DOUBLE_EQ(f.read_pj, 1.5);
  f = sram_figures(t, 2.5, 48);  // both
  EXPECT_DOUBLE_EQ(f.read_pj, (2.5 + 5) / 2);
  EXPECT_DOUBLE_EQ(f.area_um2, (2500 + 5000) / 2);
  for (auto [kb, width] :
       {std::pair{0.5, 32.0}, std::pair{5.0, 32.0}, std::pair{2.0, 16.0}, std::pair{2.0, 128.0}}) {
    try {
      sram_figures(t, kb, width);
      ADD_FAILURE() << kb << " KB x " << width << " bits should be outside the table";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("no SRAM row"), std::string::npos) << e.what();
    }
  }
  // A width whose rows do not reach the capacity is missing there.
  TechTable gap = t;
  gap.sram.pop_back();  // 64 bits: only 1 KB left
  EXPECT_THROW(sram_figures(gap, 2, 48), InputError);
  EXPECT_NO_THROW(sram_figures(gap, 2, 32));
  // A memory whose macros fall outside the table says which memory it is.
  PlannerConfig tiny;
  tiny.obstacle_grid.entries = 2;
  try {
    area_of(ArchitectureConfig{}, tiny);
    ADD_FAILURE() << "a 2-entry obstacle grid is below the table's smallest macro";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("obstacle_hash_grid_memory"), std::string::npos)
        << e.what();
  }
}

class TechTableTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("scalempa-power-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  static std::string load_error(const std::string& path, const Overrides& o = {}) {
    try {
      load_run_config(path, o);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an InputError loading " << path;
    return "";
  }
  fs::path dir_;
};

// The shipped table without its first line starting with `prefix` (and, for a section, the
// indented lines under it).
std::string shipped_without(const std::string& prefix) {
  std::ifstream in(kConfigs + "/tech/28nm.yaml");
  std::string line, out;
  bool dropped = false, dropping = false;
  while (std::getline(in, line)) {
    if (dropping && line.rfind("  ", 0) == 0) continue;
    dropping = false;
    if (!dropped && line.rfind(prefix, 0) == 0) {
      dropped = true;
      dropping = prefix.back() == ':' && prefix[0] != ' ';
      continue;
    }
    out += line + "\n";
  }
  EXPECT_TRUE(dropped) << prefix;
  return out;
}

TEST_F(TechTableTest, LoadsByNameWithTheDefaultAndFailsLoudly) {
  // No tech anywhere: the default table. Named: the same table.
  const RunConfig d = load_run_config(write("min.yaml", "robot: drone\n"));
  EXPECT_EQ(d.architecture.tech.name, kDefaultTech);
  const RunConfig n =
      load_run_config(write("named.yaml", "robot: drone\narchitecture:\n  tech: 28nm\n"));
  TechTable named = n.architecture.tech, fallback = d.architecture.tech;
  EXPECT_EQ(JsonWriter::write(named), JsonWriter::write(fallback));
  // Every shipped run config gets it too.
  const RunConfig s = load_run_config(kConfigs + "/baxter.yaml");
  EXPECT_EQ(s.architecture.tech.name, "28nm");
  EXPECT_FALSE(s.architecture.tech.sram.empty());
  for (const SramRow& r : s.architecture.tech.sram) EXPECT_FALSE(r.source.empty());

  // An unknown table.
  EXPECT_NE(load_error(write("u.yaml", "robot: drone\narchitecture:\n  tech: 7nm\n"))
                .find("cannot find '7nm'"),
            std::string::npos);
  // A missing figure names the key; a missing primitive names the primitive.
  const std::string no_area = write("no_area.yaml", shipped_without("  area_um2:"));
  std::string m =
      load_error(write("r1.yaml", "robot: drone\narchitecture:\n  tech: " + no_area + "\n"));
  EXPECT_NE(m.find("architecture.tech.multiplier16.area_um2: missing"), std::string::npos) << m;
  const std::string no_lfsr = write("no_lfsr.yaml", shipped_without("lfsr16:"));
  m = load_error(write("r2.yaml", "robot: drone\narchitecture:\n  tech: " + no_lfsr + "\n"));
  EXPECT_NE(m.find("architecture.tech.lfsr16: missing"), std::string::npos) << m;
  // Overriding an entry of a table the config does not name: say to name it.
  Overrides o;
  add_override(o, "architecture.tech.adder16.energy_pj=0.5");
  m = load_error(write("min2.yaml", "robot: drone\n"), o);
  EXPECT_NE(m.find("name it"), std::string::npos) << m;
  // ... and with the table named, the override applies.
  const RunConfig v =
      load_run_config(write("named2.yaml", "robot: drone\narchitecture:\n  tech: 28nm\n"), o);
  EXPECT_DOUBLE_EQ(v.architecture.tech.adder16.energy_pj, 0.5);
  // A robot with more joints than the datapaths are built for.
  add_override(o, "architecture.max_dof=6");
  m = load_error(kConfigs + "/baxter.yaml", o);
  EXPECT_NE(m.find("architecture.max_dof"), std::string::npos) << m;
}

}  // namespace
}  // namespace scalempa
