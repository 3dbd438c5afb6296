// The power and area model (models/power) on hand-built designs and hand-made counts: energy is
// the given operations, accesses and pushes times the table's figures, the parts add up, SRAM rows
// interpolate and anything outside the table is an error; the technology table loads like any
// config. What the elaborated design is built of (and its area) is tested with the SystemC model,
// in tests/sim/power_test.cpp: the inventories are the modules' own.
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

// A datapath with one of every primitive and a FIFO, and a memory of one 8 KB x 64-bit bank (a
// row of the shipped table: one macro), so every figure below is a product of table entries.
Design small_design() {
  Design d;
  d.dof = 7;
  ModuleDesign datapath{"datapath", "one of everything", {}, {}, {}};
  datapath.parts = {{"multipliers", Primitive::kMultiplier, 10},
                    {"adders", Primitive::kAdder, 20},
                    {"comparators", Primitive::kComparator, 5},
                    {"registers", Primitive::kRegisterBit, 100},
                    {"lfsrs", Primitive::kLfsr, 3}};
  datapath.fifos = {{"queue", 4, 32}};
  add_to_design(d, datapath);
  ModuleDesign memory{"memory", "", {}, {}, {}};
  memory.banks = {{"memory", "words", 1024, 64, "memory.words"}};
  add_to_design(d, memory);
  return d;
}

TEST(PowerModel, AreaIsInstancesTimesTheTableAndPartsAddUp) {
  const TechTable& t = tech();
  const AreaResult a = evaluate_area(small_design(), t);
  ASSERT_EQ(a.modules.size(), 2u);
  const ModuleArea& dp = a.module("datapath");
  const double logic = 10 * t.multiplier16.area_um2 + 20 * t.adder16.area_um2 +
                       5 * t.comparator16.area_um2 + 100 * t.register_bit.area_um2 +
                       3 * t.lfsr16.area_um2;
  const double fifo = 4 * 32 * t.fifo_bit.area_um2;
  EXPECT_NEAR(dp.area_um2, logic + fifo, 1e-9 * dp.area_um2);
  EXPECT_NEAR(dp.fifo_um2, fifo, 1e-9 * fifo);
  EXPECT_EQ(dp.buffer_um2, 0);
  EXPECT_EQ(dp.multipliers, 10);
  EXPECT_EQ(dp.adders, 20);
  EXPECT_EQ(dp.comparators, 5);
  const ModuleArea& mem = a.module("memory");
  ASSERT_EQ(mem.banks.size(), 1u);
  const SramFigures row = sram_figures(t, 8, 64);
  EXPECT_EQ(mem.banks[0].columns * mem.banks[0].rows, 1);
  EXPECT_DOUBLE_EQ(mem.area_um2, row.area_um2);
  EXPECT_DOUBLE_EQ(mem.sram_kb, 8);
  EXPECT_EQ(mem.clock_pj_per_cycle, 0);  // SRAM has no clocked bits
  EXPECT_NEAR(a.area_um2, dp.area_um2 + mem.area_um2, 1e-9 * a.area_um2);
  EXPECT_NEAR(a.leakage_uw, dp.leakage_uw + mem.leakage_uw, 1e-9 * a.leakage_uw);
  // Parts reported under one name are one module: the datapath's second half joins the first.
  Design merged = small_design();
  add_to_design(merged, {"datapath", "more", {{"more adders", Primitive::kAdder, 7}}, {}, {}});
  const AreaResult m = evaluate_area(merged, t);
  ASSERT_EQ(m.modules.size(), 2u);
  EXPECT_EQ(m.module("datapath").adders, 27);
  EXPECT_EQ(m.module("datapath").note, "one of everything; more");
}

TEST(PowerModel, EnergyFollowsTheCounts) {
  const TechTable& t = tech();
  const AreaResult a = evaluate_area(small_design(), t);
  RunActivity r;
  r.cycles = 100000;
  r.clock_mhz = 500;
  OperationCounts& o = r.operations["datapath"];
  o.multiplies = 3;
  o.additions = 4;
  o.comparisons = 5;
  o.register_bits_written = 6;
  o.buffer_bits_written = 7;
  o.buffer_bits_read = 8;
  o.lfsr_steps = 9;
  r.fifos = {{"scalempa.datapath.queue", 2, 1}};
  r.banks = {{"scalempa.memory", "words", 11, 3}};
  const EnergyResult e = evaluate_energy(a, t, r);
  const ModuleEnergy& dp = e.module("datapath");
  const double ops = 3 * t.multiplier16.energy_pj + 4 * t.adder16.energy_pj +
                     5 * t.comparator16.energy_pj + 6 * t.register_bit.write_pj +
                     7 * t.fifo_bit.write_pj + 8 * t.fifo_bit.read_pj + 9 * t.lfsr16.write_pj;
  const double pushes = 32 * (2 * t.fifo_bit.write_pj + 1 * t.fifo_bit.read_pj);
  EXPECT_NEAR(dp.dynamic_pj, ops + pushes, 1e-9 * dp.dynamic_pj);
  EXPECT_EQ(dp.operations.multiplies, 3);
  EXPECT_EQ(dp.operations.fifo_pushes, 2);
  EXPECT_EQ(dp.operations.fifo_pops, 1);
  const ModuleEnergy& mem = e.module("memory");
  const BankArea& bank = a.module("memory").banks[0];
  EXPECT_NEAR(mem.dynamic_pj, 11 * bank.read_pj + 3 * bank.write_pj, 1e-9 * mem.dynamic_pj);
  EXPECT_EQ(mem.operations.sram_reads, 11);
  EXPECT_EQ(mem.operations.sram_writes, 3);
  // Clock: every sequential bit every cycle; leakage over the simulated time (0.2 ms).
  EXPECT_DOUBLE_EQ(e.seconds, 100000 / 500e6);
  EXPECT_NEAR(e.clock_pj, a.clock_pj_per_cycle * 100000, 1e-9 * e.clock_pj);
  EXPECT_NEAR(e.leakage_pj, a.leakage_uw * 1e-6 * e.seconds * 1e12, 1e-9 * e.leakage_pj);
  EXPECT_EQ(mem.clock_pj, 0);
  // Linear: twice the counts, twice the dynamic energy; the clock and leakage do not move.
  RunActivity twice = r;
  twice.operations["datapath"].add(o);
  twice.fifos[0].pushes *= 2;
  twice.fifos[0].pops *= 2;
  twice.banks[0].reads *= 2;
  twice.banks[0].writes *= 2;
  const EnergyResult e2 = evaluate_energy(a, t, twice);
  EXPECT_NEAR(e2.dynamic_pj, 2 * e.dynamic_pj, 1e-9 * e2.dynamic_pj);
  EXPECT_EQ(e2.clock_pj, e.clock_pj);
  EXPECT_EQ(e2.leakage_pj, e.leakage_pj);
  // No counts: leakage and clock alone; no time: nothing.
  RunActivity idle;
  idle.cycles = 100000;
  idle.clock_mhz = 500;
  const EnergyResult e0 = evaluate_energy(a, t, idle);
  EXPECT_EQ(e0.dynamic_pj, 0);
  EXPECT_EQ(e0.clock_pj, e.clock_pj);
  EXPECT_EQ(e0.leakage_pj, e.leakage_pj);
  idle.cycles = 0;
  EXPECT_EQ(evaluate_energy(a, t, idle).total_pj(), 0);
}

TEST(PowerModel, ActivityOutsideTheDesignIsAnError) {
  // The timed model and the power model disagree about the hardware: a logic error, not a
  // silently dropped count.
  const AreaResult a = evaluate_area(small_design(), tech());
  RunActivity r;
  r.cycles = 1000;
  r.clock_mhz = 500;
  r.operations["nowhere"].multiplies = 1;
  EXPECT_THROW(evaluate_energy(a, tech(), r), std::logic_error);
  r.operations.clear();
  r.fifos = {{"scalempa.nowhere", 1, 1}};
  EXPECT_THROW(evaluate_energy(a, tech(), r), std::logic_error);
  r.fifos.clear();
  r.banks = {{"scalempa.memory", "spare", 1, 0}};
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
  // A bank whose macros fall outside the table says which memory it is and blames the key that
  // sizes it (the config's own error is checked in tests/sim/power_test.cpp).
  Design tiny;
  tiny.dof = 7;
  add_to_design(tiny, {"grid_memory", "", {}, {}, {{"grid_memory", "grid", 2, 80, "a.b.entries"}}});
  try {
    evaluate_area(tiny, tech());
    ADD_FAILURE() << "a 2-word bank is below the table's smallest macro";
  } catch (const KeyError& e) {
    EXPECT_EQ(e.key(), "a.b.entries");
    EXPECT_NE(e.problem().find("grid_memory (grid: 2 words of 80 bits)"), std::string::npos)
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
