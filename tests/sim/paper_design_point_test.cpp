// The paper's design point, configs/arch/scalempa-paper.yaml: it loads as an architecture by
// name, it is the default design with the paper's memory sizes at one port per port group, and
// its area and SRAM follow from each part's inventory (a memory made larger adds exactly its
// bank's bits). Built, not simulated (describe_design).
#include <string>

#include "tests/sim/sim_fixture.h"
#include "top/sim/design_description.h"

namespace scalempa::simtest {
namespace {

class PaperDesignPoint : public SimTest {};

const Overrides kPaper = {{"architecture", "scalempa-paper"}};

DesignDescription describe(const RunConfig& config) {
  const Workload workload = make_workload(config);
  fresh_context();
  return describe_design(config, workload);
}

DesignDescription paper_design(Overrides more = {}) {
  Overrides o = kPaper;
  for (const auto& [k, v] : more) o[k] = v;
  return describe(load_config("drone", o, 1));
}

double bank_kb(const AreaResult& a, const std::string& memory, const std::string& bank) {
  for (const ModuleArea& m : a.modules)
    for (const BankArea& b : m.banks)
      if (b.bank.memory == memory && b.bank.bank == bank) return b.bank.kb();
  ADD_FAILURE() << "no bank " << memory << "." << bank;
  return 0;
}

TEST_F(PaperDesignPoint, LoadsByNameWithThePapersMemorySizesAndOnePort) {
  const RunConfig c = load_config("drone", kPaper, 1);
  EXPECT_EQ(c.architecture.name, "scalempa-paper");
  EXPECT_EQ(c.architecture.parallelism, 2);
  const MemoriesConfig& m = c.architecture.memories;
  EXPECT_EQ(m.multires_hash_grid.entries, 512);
  EXPECT_EQ(m.multires_hash_grid.linked_chunks, 512);
  EXPECT_EQ(m.obstacle_hash_grid.entries, 512);
  EXPECT_EQ(m.obstacle_hash_grid.linked_chunks, 128);
  for (const MemoryPortsConfig* p : {static_cast<const MemoryPortsConfig*>(&m.exploration_tree),
                                     static_cast<const MemoryPortsConfig*>(&m.multires_hash_grid),
                                     static_cast<const MemoryPortsConfig*>(&m.obstacle_hash_grid),
                                     static_cast<const MemoryPortsConfig*>(&m.obstacle_obb)})
    EXPECT_EQ(p->ports, 1);
  // Every built SRAM bank has the one port.
  const AreaResult a = paper_design().area;
  for (const ModuleArea& mod : a.modules)
    for (const BankArea& b : mod.banks) EXPECT_EQ(b.bank.ports, 1) << b.bank.memory;
}

TEST_F(PaperDesignPoint, IsTheDefaultDesignWithSmallerSinglePortMemories) {
  // Same units, FIFOs and registers as the default design: the compute logic is the same, only
  // the SRAM differs, and there is less of it.
  const AreaResult paper = paper_design().area;
  const AreaResult standard = describe(load_config("drone", {}, 1)).area;
  EXPECT_DOUBLE_EQ(paper.compute_um2, standard.compute_um2);
  EXPECT_EQ(paper.multipliers, standard.multipliers);
  EXPECT_EQ(paper.adders, standard.adders);
  EXPECT_LT(paper.sram_kb, standard.sram_kb);
  EXPECT_LT(paper.buffer_um2, standard.buffer_um2);
}

TEST_F(PaperDesignPoint, SramFollowsEachMemorysInventory) {
  const AreaResult base = paper_design().area;
  double kb = 0;
  for (const ModuleArea& m : base.modules)
    for (const BankArea& b : m.banks)
      kb += static_cast<double>(b.bank.words) * b.bank.word_bits / 8192.0;
  EXPECT_DOUBLE_EQ(base.sram_kb, kb);
  // Doubling a memory's entries doubles its grid bank and adds exactly that bank's KB; doubling
  // its linked chunks adds its linked bank's.
  const double grid = bank_kb(base, "multires_hash_grid_memory", "grid");
  const double linked = bank_kb(base, "obstacle_hash_grid_memory", "linked");
  const AreaResult more_entries =
      paper_design({{"architecture.memories.multires_hash_grid.entries", "1024"}}).area;
  EXPECT_DOUBLE_EQ(more_entries.sram_kb - base.sram_kb, grid);
  EXPECT_GT(more_entries.buffer_um2, base.buffer_um2);
  const AreaResult more_chunks =
      paper_design({{"architecture.memories.obstacle_hash_grid.linked_chunks", "256"}}).area;
  EXPECT_DOUBLE_EQ(more_chunks.sram_kb - base.sram_kb, linked);
  // A second port costs area and no bits.
  const AreaResult two_ports =
      paper_design({{"architecture.memories.exploration_tree.ports", "2"}}).area;
  EXPECT_DOUBLE_EQ(two_ports.sram_kb, base.sram_kb);
  EXPECT_GT(two_ports.buffer_um2, base.buffer_um2);
  EXPECT_DOUBLE_EQ(two_ports.compute_um2, base.compute_um2);
}

TEST_F(PaperDesignPoint, AreaAndSramAreThePapersWithinTenPercent) {
  // The table is calibrated at this point (configs/tech/28nm.yaml's header): a change to a
  // primitive or an inventory that moves it off the paper shows here.
  const AreaResult a = paper_design().area;
  EXPECT_NEAR(a.area_um2 * 1e-6, 0.88, 0.088);
  EXPECT_NEAR(a.sram_kb, 202, 20.2);
  EXPECT_NEAR(a.compute_um2 / a.area_um2, 0.3309, 0.05);
}

}  // namespace
}  // namespace scalempa::simtest
