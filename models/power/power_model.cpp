#include "models/power/power_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "models/geometry/sat.h"
#include "models/grid/hash_grid.h"
#include "models/util/input_error.h"

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kWord = 16;      // the datapath's fixed-point word (the paper: 16-bit, as MOPED)
constexpr int kObbWords = 15;  // centre 3, half extents 3, rotation 9
constexpr int kObbBits = kObbWords * kWord;
constexpr int kSatTemporaries = 21;  // per SAT pipeline stage: R (9), t (3), |R| + eps (9)

std::int64_t ceil_div(std::int64_t a, std::int64_t b) {
  return (a + b - 1) / b;
}

std::string last_component(const std::string& name) {
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

}  // namespace

const char* primitive_name(Primitive p) {
  switch (p) {
    case Primitive::kMultiplier:
      return "multiplier16";
    case Primitive::kAdder:
      return "adder16";
    case Primitive::kComparator:
      return "comparator16";
    case Primitive::kRegisterBit:
      return "register_bit";
    case Primitive::kFifoBit:
      return "fifo_bit";
    case Primitive::kLfsr:
      return "lfsr16";
  }
  return "?";
}

const std::vector<std::string>& power_module_names() {
  static const std::vector<std::string> names = {
      "sampling",           "neighbor_search",           "collision_check",
      "tree_refinement",    "multires_hash_grid_memory", "obstacle_hash_grid_memory",
      "obstacle_obb_memory"};
  return names;
}

// ---- What the hardware is built of ----
//
// D is architecture.max_dof: a configuration is D words, a node record an ID and D words. Counts
// marked "ours" are our reading of the paper's datapaths where it gives no number.
Design build_design(const ArchitectureConfig& a, const PlannerConfig& p) {
  const int D = a.max_dof;
  const int N = p.samples_per_batch;  // the batch buffer's candidates
  const int lfsr_lanes = a.sampling.lfsr_lanes;
  const int config_bits = D * kWord;
  const int levels = p.features.multi_resolution ? p.node_grid.levels : 1;
  const auto& ns = a.neighbor_search;
  const auto& cc = a.collision_check;
  const auto& f = a.fifos;
  const int id_bits = kIdBits;
  const SatOpCount sat = sat_full_op_count();
  Design d;
  d.dof = D;

  {  // Sampling: N lanes of D LFSRs (one sample per lane per cycle) and the sample filter, which
     // compares one dimension of one pair per subtractor/comparator per cycle.
    ModuleDesign m{"sampling", "N x D 16-bit LFSRs, sample filter", {}, {}, {}};
    m.parts = {{"LFSRs (lanes x D)", Primitive::kLfsr, static_cast<std::int64_t>(lfsr_lanes) * D},
               {"filter subtractors", Primitive::kAdder, a.sampling.filter_comparators},
               {"filter comparators", Primitive::kComparator, a.sampling.filter_comparators}};
    d.modules.push_back(std::move(m));
  }
  {  // Neighbor Search: the lanes, the Multi-resolution Grid Search Engine and deduplication.
    ModuleDesign m{"neighbor_search", "lanes, grid search engine, deduplication", {}, {}, {}};
    const std::int64_t L = ns.lanes;
    const int lc = p.node_grid.local_capacity;
    // Per lane: a distance unit (m multipliers, m subtractors, an m-input adder tree and an
    // accumulator, the nearest/radius comparators), a steering unit (D scaling multipliers, a
    // Newton reciprocal square root: 2 multipliers and 1 adder; the difference and the sum: 2D
    // adders) and a cell-address unit (quantise: D subtractors and D multipliers; clamp to the
    // explored AABB: 2D comparators; hash sum x_i p_i: D multipliers, D - 1 adders). Ours.
    const std::int64_t md = ns.distance_multipliers;
    m.parts.push_back({"distance multipliers", Primitive::kMultiplier, L * md});
    m.parts.push_back({"distance adders", Primitive::kAdder, L * 2 * md});
    m.parts.push_back({"nearest / radius comparators", Primitive::kComparator, L * 2});
    m.parts.push_back({"steering multipliers", Primitive::kMultiplier, L * (D + 2)});
    m.parts.push_back({"steering adders", Primitive::kAdder, L * (2 * D + 1)});
    m.parts.push_back({"cell-address multipliers", Primitive::kMultiplier, L * 2 * D});
    m.parts.push_back({"cell-address adders", Primitive::kAdder, L * (2 * D - 1)});
    m.parts.push_back({"cell-address clamp comparators", Primitive::kComparator, L * 2 * D});
    // Lane registers: accumulator and best distance (32 bits each), best ID, x_new.
    m.parts.push_back(
        {"lane registers", Primitive::kRegisterBit, L * (2 * 32 + id_bits + config_bits)});
    // The candidates of one Grid Memory entry, double-buffered between collection and distance:
    // 2 x local_capacity node records (ID + configuration).
    m.parts.push_back(
        {"candidate buffers", Primitive::kFifoBit, L * 2 * lc * (id_bits + config_bits)});
    // Grid search engine: the explored region's AABB (2D words) with 2D comparators, one node
    // counter per level, the per-level density (an iterative product: 1 multiplier, 1
    // comparator).
    m.parts.push_back({"AABB tracker registers", Primitive::kRegisterBit, 2 * config_bits});
    m.parts.push_back({"AABB tracker comparators", Primitive::kComparator, 2 * D});
    m.parts.push_back({"node counters", Primitive::kRegisterBit, levels * 32});
    m.parts.push_back({"node counter adders", Primitive::kAdder, levels});
    m.parts.push_back({"level-select multiplier", Primitive::kMultiplier, 1});
    m.parts.push_back({"level-select comparator", Primitive::kComparator, 1});
    // Deduplication: one D-word cell-tag compare per cycle.
    m.parts.push_back({"dedup tag comparators", Primitive::kComparator, D});
    // A stage FIFO entry: the job (kind, candidate), the query, the nearest ID and its distance.
    const int stage_bits = kWord + config_bits + id_bits + 32;
    for (int l = 0; l < ns.lanes; ++l) {
      const std::string lane = "ns_lane" + std::to_string(l);
      m.fifos.push_back({lane + "_collect", f.ns_collect, stage_bits});
      m.fifos.push_back({lane + "_distance", f.ns_distance, stage_bits});
      m.fifos.push_back({lane + "_finish", f.ns_finish, stage_bits});
    }
    m.fifos.push_back({"ns_dedup", f.ns_dedup, id_bits});
    m.fifos.push_back({"search_jobs", f.search_jobs, kWord + config_bits});  // job and x_rand
    m.fifos.push_back({"extensions", f.extensions, id_bits});
    d.modules.push_back(std::move(m));
  }
  {  // Collision Check.
    ModuleDesign m{"collision_check",
                   "kinematics, obstacle-cell generation, collector, SAT units",
                   {},
                   {},
                   {}};
    const std::int64_t U = cc.units;
    const std::int64_t S = cc.sat_units;
    // A SAT unit: sat_multipliers multipliers and the adders and comparators of the test in the
    // same proportion (models/geometry/sat.h: 117 multiplies, 96 additions, 15 comparisons).
    const std::int64_t sat_adders =
        ceil_div(static_cast<std::int64_t>(cc.sat_multipliers) * sat.additions, sat.multiplies);
    const std::int64_t sat_cmps =
        ceil_div(static_cast<std::int64_t>(cc.sat_multipliers) * sat.comparisons, sat.multiplies);
    m.parts.push_back({"SAT multipliers", Primitive::kMultiplier, U * S * cc.sat_multipliers});
    m.parts.push_back({"SAT adders", Primitive::kAdder, U * S * sat_adders});
    m.parts.push_back({"SAT comparators", Primitive::kComparator, U * S * sat_cmps});
    // SAT registers: the two OBBs and, per pipeline stage, the test's temporaries.
    m.parts.push_back({"SAT registers", Primitive::kRegisterBit,
                       U * S * (2 * kObbBits + cc.sat_pipeline * kSatTemporaries * kWord)});
    // Forward kinematics: fk_multipliers multipliers, adders in the 3/4 ratio of a 3x4
    // transform product (36 multiplies, 27 additions); the link OBBs it produces (at most D).
    m.parts.push_back({"kinematics multipliers", Primitive::kMultiplier, U * cc.fk_multipliers});
    m.parts.push_back(
        {"kinematics adders", Primitive::kAdder, U * ceil_div(3 * cc.fk_multipliers, 4)});
    m.parts.push_back({"link OBB registers", Primitive::kRegisterBit, U * D * kObbBits});
    // Obstacle-cell generation: a link OBB's AABB (|R| h: 9 multipliers, 12 adders), each cell's
    // address (quantise and hash: 6 multipliers, 5 adders), the cell range registers; the
    // collector (1 comparator) and its seen-bitmap (one bit per OBB memory entry).
    m.parts.push_back({"cell-generation multipliers", Primitive::kMultiplier, U * 15});
    m.parts.push_back({"cell-generation adders", Primitive::kAdder, U * 17});
    m.parts.push_back({"cell-range registers", Primitive::kRegisterBit, U * 2 * 3 * kWord});
    m.parts.push_back({"collector comparators", Primitive::kComparator, U});
    m.parts.push_back(
        {"collector seen bits", Primitive::kRegisterBit, U * a.memories.obstacle_obb.entries});
    // Motion table: one entry per motion in flight (remaining points, collided, origin, tag).
    m.parts.push_back(
        {"motion table", Primitive::kRegisterBit,
         static_cast<std::int64_t>(f.extensions + f.cc_requests + f.cc_check_points) * 48});
    const int point_bits = kWord + config_bits;  // motion ID and configuration
    m.fifos.push_back({"cc_check_points", f.cc_check_points, point_bits});
    for (int u = 0; u < cc.units; ++u) {
      const std::string unit = "cc_unit" + std::to_string(u);
      m.fifos.push_back({unit + "_gather", f.cc_gather, point_bits + kWord});
      // Candidate IDs of one obstacle-grid entry.
      m.fifos.push_back(
          {unit + "_load", f.cc_load, point_bits + p.obstacle_grid.local_capacity * id_bits});
      m.fifos.push_back({unit + "_sat", f.cc_sat, point_bits + kObbBits});
    }
    m.fifos.push_back({"cc_responses", f.cc_responses, kWord + 1});
    d.modules.push_back(std::move(m));
  }
  {  // Tree Refinement, with the Exploration Tree Memory it commits to.
    ModuleDesign m{"tree_refinement",
                   "cost units, batch buffer, tree-update logic, Exploration Tree Memory",
                   {},
                   {},
                   {}};
    const int lc = p.node_grid.local_capacity;
    m.parts.push_back({"cost adders", Primitive::kAdder, a.tree_refinement.cost_units});
    m.parts.push_back({"cost comparators", Primitive::kComparator, a.tree_refinement.cost_units});
    m.parts.push_back({"parent / cost registers", Primitive::kRegisterBit, 2 * 32 + id_bits});
    // The batch buffer: N candidates, each x_new, x_nearest, its cost and its neighbour list
    // (2 x local_capacity IDs with their costs).
    m.parts.push_back(
        {"batch buffer", Primitive::kFifoBit,
         static_cast<std::int64_t>(N) * (config_bits + id_bits + 32 + 2 * lc * (id_bits + 32))});
    m.fifos.push_back({"refinement", f.refinement, 2 + id_bits});
    m.fifos.push_back({"cc_requests", f.cc_requests, 2 * config_bits + kWord});
    m.fifos.push_back({"batch_go", 1, kWord});
    // A node: configuration, parent, cost, first child, next sibling.
    m.banks.push_back({"exploration_tree_memory", "nodes", a.memories.exploration_tree.nodes,
                       config_bits + 4 * kWord, "architecture.memories.exploration_tree.nodes"});
    d.modules.push_back(std::move(m));
  }
  {  // The Multi-resolution Hash-grid Memory: levels x entries Grid Memory words (tag, count,
     // local buffer, overflow pointer: HashGrid::entry_bits with D dimensions) and the Linked
     // Memory shared by the levels.
    const auto& g = p.node_grid;
    ModuleDesign m{
        "multires_hash_grid_memory", "Grid Memory (all levels) and Linked Memory", {}, {}, {}};
    m.banks.push_back({"multires_hash_grid_memory", "grid",
                       static_cast<std::int64_t>(levels) * g.entries,
                       D * kCoordBits + kCountBits + g.local_capacity * kIdBits + kPointerBits,
                       "planner.node_grid.entries"});
    m.banks.push_back({"multires_hash_grid_memory", "linked", g.linked_chunks,
                       g.chunk_capacity * kIdBits + kPointerBits,
                       "planner.node_grid.linked_chunks"});
    d.modules.push_back(std::move(m));
  }
  {  // The Obstacle Hash-grid Memory over the 3D workspace.
    const auto& g = p.obstacle_grid;
    ModuleDesign m{"obstacle_hash_grid_memory", "Grid Memory and Linked Memory", {}, {}, {}};
    m.banks.push_back({"obstacle_hash_grid_memory", "grid", g.entries,
                       3 * kCoordBits + kCountBits + g.local_capacity * kIdBits + kPointerBits,
                       "planner.obstacle_grid.entries"});
    m.banks.push_back({"obstacle_hash_grid_memory", "linked", g.linked_chunks,
                       g.chunk_capacity * kIdBits + kPointerBits,
                       "planner.obstacle_grid.linked_chunks"});
    d.modules.push_back(std::move(m));
  }
  {
    ModuleDesign m{"obstacle_obb_memory", "one OBB (15 words) per entry", {}, {}, {}};
    m.banks.push_back({"obstacle_obb_memory", "obbs", a.memories.obstacle_obb.entries, kObbBits,
                       "architecture.memories.obstacle_obb.entries"});
    d.modules.push_back(std::move(m));
  }
  return d;
}

// ---- Area ----

namespace {

struct PrimitiveFigures {
  double area_um2, leakage_uw, clock_pj;
};

PrimitiveFigures figures(const TechTable& t, Primitive p) {
  switch (p) {
    case Primitive::kMultiplier:
      return {t.multiplier16.area_um2, t.multiplier16.leakage_uw, 0};
    case Primitive::kAdder:
      return {t.adder16.area_um2, t.adder16.leakage_uw, 0};
    case Primitive::kComparator:
      return {t.comparator16.area_um2, t.comparator16.leakage_uw, 0};
    case Primitive::kRegisterBit:
      return {t.register_bit.area_um2, t.register_bit.leakage_uw, t.register_bit.clock_pj};
    case Primitive::kFifoBit:
      return {t.fifo_bit.area_um2, t.fifo_bit.leakage_uw, t.fifo_bit.clock_pj};
    case Primitive::kLfsr:
      return {t.lfsr16.area_um2, t.lfsr16.leakage_uw, t.lfsr16.clock_pj};
  }
  return {0, 0, 0};
}

void add_part(ModuleArea& m, const TechTable& t, const std::string& name, Primitive p,
              std::int64_t count) {
  const PrimitiveFigures fig = figures(t, p);
  PartArea part{name, p, count, fig.area_um2 * count, fig.leakage_uw * count};
  m.area_um2 += part.area_um2;
  m.compute_um2 += part.area_um2;
  if (p == Primitive::kFifoBit) m.fifo_um2 += part.area_um2;
  m.leakage_uw += part.leakage_uw;
  m.clock_pj_per_cycle += fig.clock_pj * count;
  if (p == Primitive::kMultiplier) m.multipliers += count;
  if (p == Primitive::kAdder) m.adders += count;
  if (p == Primitive::kComparator) m.comparators += count;
  m.parts.push_back(std::move(part));
}

BankArea cut_into_macros(const SramBank& bank, const TechTable& t) {
  BankArea b;
  b.bank = bank;
  if (bank.words <= 0 || bank.word_bits <= 0) return b;
  b.columns = static_cast<int>(
      ceil_div(bank.word_bits, static_cast<std::int64_t>(t.sram_macro.max_width_bits)));
  b.macro_width = static_cast<int>(ceil_div(bank.word_bits, b.columns));
  const double column_kb = static_cast<double>(bank.words) * b.macro_width / 8.0 / 1024.0;
  b.rows = std::max(1, static_cast<int>(std::ceil(column_kb / t.sram_macro.max_macro_kb - 1e-12)));
  const std::int64_t words_per_macro = ceil_div(bank.words, b.rows);
  b.macro_kb = static_cast<double>(words_per_macro) * b.macro_width / 8.0 / 1024.0;
  try {
    b.macro = sram_figures(t, b.macro_kb, b.macro_width);
  } catch (const InputError& e) {
    throw KeyError(bank.key, bank.memory + " (" + bank.bank + ": " + std::to_string(bank.words) +
                                 " words of " + std::to_string(bank.word_bits) +
                                 " bits) needs macros the table lacks: " + e.what());
  }
  const int macros = b.columns * b.rows;
  b.area_um2 = macros * b.macro.area_um2;
  b.leakage_uw = macros * b.macro.leakage_uw;
  b.read_pj = b.columns * b.macro.read_pj;
  b.write_pj = b.columns * b.macro.write_pj;
  return b;
}

}  // namespace

const ModuleArea& AreaResult::module(const std::string& name) const {
  for (const ModuleArea& m : modules) {
    if (m.name == name) return m;
  }
  throw std::logic_error("power model: no module " + name);
}

const ModuleEnergy& EnergyResult::module(const std::string& name) const {
  for (const ModuleEnergy& m : modules) {
    if (m.name == name) return m;
  }
  throw std::logic_error("power model: no module " + name);
}

AreaResult evaluate_area(const Design& design, const TechTable& t) {
  if (!t.loaded()) throw InputError("no technology table loaded (architecture.tech)");
  AreaResult r;
  r.tech = t.name;
  r.dof = design.dof;
  for (const ModuleDesign& md : design.modules) {
    ModuleArea m;
    m.name = md.name;
    m.note = md.note;
    for (const Part& p : md.parts) add_part(m, t, p.name, p.primitive, p.count);
    for (const FifoPart& f : md.fifos) {
      add_part(m, t, "FIFO " + f.name, Primitive::kFifoBit,
               static_cast<std::int64_t>(f.depth) * f.width_bits);
      m.fifos.push_back(f);
    }
    for (const SramBank& bank : md.banks) {
      BankArea b = cut_into_macros(bank, t);
      m.area_um2 += b.area_um2;
      m.buffer_um2 += b.area_um2;
      m.leakage_uw += b.leakage_uw;
      m.sram_kb += bank.kb();
      m.banks.push_back(std::move(b));
    }
    r.area_um2 += m.area_um2;
    r.compute_um2 += m.compute_um2;
    r.fifo_um2 += m.fifo_um2;
    r.buffer_um2 += m.buffer_um2;
    r.leakage_uw += m.leakage_uw;
    r.clock_pj_per_cycle += m.clock_pj_per_cycle;
    r.sram_kb += m.sram_kb;
    r.multipliers += m.multipliers;
    r.adders += m.adders;
    r.comparators += m.comparators;
    r.modules.push_back(std::move(m));
  }
  return r;
}

// ---- Energy ----

namespace {

// Operations of the compute actions, per module. d: the robot's DOF (the work is D-dimensional
// whatever the datapath width).
void action_operations(const ActivityCounts& c, int d, int levels,
                       std::map<std::string, OperationCounts>& out) {
  const SatOpCount sat = sat_full_op_count();
  const double D = d;
  {
    OperationCounts& o = out["sampling"];
    const auto& s = c.sampling;
    o.lfsr_steps += D * s.samples;
    o.additions += D * s.filter_pairs;    // |a_i - b_i| per dimension
    o.comparisons += D * s.filter_pairs;  // against the filter distance
  }
  {
    OperationCounts& o = out["neighbor_search"];
    const auto& n = c.neighbor_search;
    const double node_bits = kIdBits + D * kWord;
    // A distance: D differences squared and summed, one comparison with the best (or r_near);
    // the candidate passes through the candidate buffer and updates the lane registers.
    o.multiplies += D * n.distance_evals;
    o.additions += (2 * D - 1) * n.distance_evals;
    o.comparisons += 1.0 * n.distance_evals;
    o.buffer_bits_written += node_bits * n.distance_evals;
    o.buffer_bits_read += node_bits * n.distance_evals;
    o.register_bits_written += (32.0 + kIdBits) * n.distance_evals;
    // Steering: the difference, the reciprocal norm (Newton), the scaled step and the sum.
    o.multiplies += (D + 2) * n.steers;
    o.additions += (2 * D + 1) * n.steers;
    o.register_bits_written += D * kWord * n.steers;
    // A cell address: quantise (D subtractions, D multiplies), clamp (2D comparisons), hash (D
    // multiplies, D - 1 additions).
    o.multiplies += 2 * D * n.cell_addresses;
    o.additions += (2 * D - 1) * n.cell_addresses;
    o.comparisons += 2 * D * n.cell_addresses;
    // An insert updates the AABB (2D comparisons) and the node counter of every level.
    o.comparisons += 2 * D * n.node_inserts;
    o.additions += 1.0 * levels * n.node_inserts;
    o.register_bits_written += 32.0 * levels * n.node_inserts;
    // A level's density: a product over the dimensions and a comparison.
    o.multiplies += D * n.level_selects;
    o.comparisons += 1.0 * n.level_selects;
    o.comparisons += D * n.dedup_pairs;  // cell tags, word by word
  }
  {
    OperationCounts& o = out["collision_check"];
    const auto& k = c.collision_check;
    o.multiplies += static_cast<double>(k.fk_multiplies);
    o.additions += 0.75 * static_cast<double>(k.fk_multiplies);
    o.register_bits_written += static_cast<double>(kObbBits) * k.link_boxes;
    o.multiplies += 9.0 * k.link_aabbs;
    o.additions += 12.0 * k.link_aabbs;
    o.multiplies += 6.0 * k.obstacle_cells;
    o.additions += 5.0 * k.obstacle_cells;
    o.comparisons += 1.0 * k.collected_ids;
    o.register_bits_written += 1.0 * k.collected_ids;
    o.multiplies += static_cast<double>(sat.multiplies) * k.sat_tests;
    o.additions += static_cast<double>(sat.additions) * k.sat_tests;
    o.comparisons += static_cast<double>(sat.comparisons) * k.sat_tests;
    o.register_bits_written += static_cast<double>(kObbBits) * k.sat_tests;  // the obstacle OBB
  }
  {
    OperationCounts& o = out["tree_refinement"];
    const auto& t = c.tree_refinement;
    o.additions += static_cast<double>(t.cost_adds + t.cost_updates);
    o.comparisons += static_cast<double>(t.cost_compares);
    o.buffer_bits_read +=
        (kIdBits + 32.0) * t.cost_adds;  // neighbour IDs and costs from the batch buffer
  }
}

}  // namespace

EnergyResult evaluate_energy(const AreaResult& area, const TechTable& t, const RunActivity& a) {
  EnergyResult r;
  r.seconds = a.clock_mhz > 0 ? static_cast<double>(a.cycles) / (a.clock_mhz * 1e6) : 0.0;
  std::map<std::string, OperationCounts> ops;
  for (const ModuleArea& m : area.modules) ops[m.name];
  action_operations(a.actions, a.robot_dof, a.node_grid_levels, ops);

  // Which module owns each FIFO and bank.
  std::map<std::string, std::pair<const ModuleArea*, int>> fifo_owner;  // name -> module, width
  std::map<std::pair<std::string, std::string>, std::pair<const ModuleArea*, const BankArea*>>
      bank_owner;
  for (const ModuleArea& m : area.modules) {
    for (const FifoPart& f : m.fifos) fifo_owner[f.name] = {&m, f.width_bits};
    for (const BankArea& b : m.banks) bank_owner[{b.bank.memory, b.bank.bank}] = {&m, &b};
  }
  std::map<std::string, double> memory_pj;
  for (const FifoActivity& f : a.fifos) {
    const auto it = fifo_owner.find(last_component(f.name));
    if (it == fifo_owner.end()) {
      throw std::logic_error("power model: the FIFO '" + f.name +
                             "' of the timed model is in no module's design");
    }
    OperationCounts& o = ops[it->second.first->name];
    o.fifo_pushes += static_cast<double>(f.pushes);
    o.fifo_pops += static_cast<double>(f.pops);
    memory_pj[it->second.first->name] +=
        it->second.second * (f.pushes * t.fifo_bit.write_pj + f.pops * t.fifo_bit.read_pj);
  }
  for (const BankActivity& b : a.banks) {
    const auto it = bank_owner.find({last_component(b.memory), b.bank});
    if (it == bank_owner.end()) {
      throw std::logic_error("power model: the memory bank '" + b.memory + "." + b.bank +
                             "' of the timed model is in no module's design");
    }
    const BankArea& bank = *it->second.second;
    if (bank.columns == 0 && b.reads + b.writes > 0) {
      throw std::logic_error("power model: accesses to the empty memory bank '" + b.memory + "." +
                             b.bank + "'");
    }
    OperationCounts& o = ops[it->second.first->name];
    o.sram_reads += static_cast<double>(b.reads);
    o.sram_writes += static_cast<double>(b.writes);
    memory_pj[it->second.first->name] += b.reads * bank.read_pj + b.writes * bank.write_pj;
  }

  for (const ModuleArea& m : area.modules) {
    ModuleEnergy e;
    e.name = m.name;
    e.operations = ops[m.name];
    const OperationCounts& o = e.operations;
    e.dynamic_pj = o.multiplies * t.multiplier16.energy_pj + o.additions * t.adder16.energy_pj +
                   o.comparisons * t.comparator16.energy_pj +
                   o.register_bits_written * t.register_bit.write_pj +
                   o.buffer_bits_written * t.fifo_bit.write_pj +
                   o.buffer_bits_read * t.fifo_bit.read_pj + o.lfsr_steps * t.lfsr16.write_pj +
                   memory_pj[m.name];
    e.clock_pj = m.clock_pj_per_cycle * static_cast<double>(a.cycles);
    e.leakage_pj = m.leakage_uw * 1e-6 * r.seconds * 1e12;
    r.dynamic_pj += e.dynamic_pj;
    r.clock_pj += e.clock_pj;
    r.leakage_pj += e.leakage_pj;
    r.modules.push_back(std::move(e));
  }
  return r;
}

// ---- Report ----

namespace {

double share(double part, double whole) {
  return whole > 0 ? part / whole : 0.0;
}

}  // namespace

Json area_json(const AreaResult& area, const EnergyResult& energy, std::int64_t plans) {
  Json modules = Json::array();
  for (const ModuleArea& m : area.modules) {
    Json parts = Json::array();
    for (const PartArea& p : m.parts) {
      parts.push_back({{"name", p.name},
                       {"primitive", primitive_name(p.primitive)},
                       {"count", p.count},
                       {"area_um2", p.area_um2}});
    }
    Json banks = Json::array();
    for (const BankArea& b : m.banks) {
      banks.push_back({{"memory", b.bank.memory},
                       {"bank", b.bank.bank},
                       {"words", b.bank.words},
                       {"word_bits", b.bank.word_bits},
                       {"kb", b.bank.kb()},
                       {"macros",
                        {{"columns", b.columns},
                         {"rows", b.rows},
                         {"width_bits", b.macro_width},
                         {"kb", b.macro_kb}}},
                       {"area_um2", b.area_um2},
                       {"read_pj", b.read_pj},
                       {"write_pj", b.write_pj},
                       {"leakage_uw", b.leakage_uw}});
    }
    modules.push_back({{"name", m.name},
                       {"holds", m.note},
                       {"mm2", m.area_um2 * 1e-6},
                       {"share", share(m.area_um2, area.area_um2)},
                       {"compute_mm2", m.compute_um2 * 1e-6},
                       {"flipflop_buffers_mm2", m.fifo_um2 * 1e-6},
                       {"buffers_mm2", m.buffer_um2 * 1e-6},
                       {"sram_kb", m.sram_kb},
                       {"multipliers", m.multipliers},
                       {"adders", m.adders},
                       {"comparators", m.comparators},
                       {"parts", parts},
                       {"banks", banks}});
  }
  const double mm2 = area.area_um2 * 1e-6;
  const double plans_per_second =
      energy.seconds > 0 ? static_cast<double>(plans) / energy.seconds : 0.0;
  return {{"tech", area.tech},
          {"built_for_dof", area.dof},
          {"total_mm2", mm2},
          // Compute logic (flip-flop FIFOs and buffers included) vs on-chip SRAM buffers.
          {"compute_mm2", area.compute_um2 * 1e-6},
          {"flipflop_buffers_mm2", area.fifo_um2 * 1e-6},
          {"buffers_mm2", area.buffer_um2 * 1e-6},
          {"compute_share", share(area.compute_um2, area.area_um2)},
          {"buffers_share", share(area.buffer_um2, area.area_um2)},
          {"sram_kb", area.sram_kb},
          {"multipliers", area.multipliers},
          {"adders", area.adders},
          {"comparators", area.comparators},
          {"adders_and_comparators", area.adders + area.comparators},
          {"plans_per_second_per_mm2", mm2 > 0 ? plans_per_second / mm2 : 0.0},
          {"modules", modules}};
}

Json power_json(const EnergyResult& energy, std::int64_t plans) {
  const double total = energy.total_pj();
  auto to_mw = [&](double pj) { return energy.seconds > 0 ? pj * 1e-9 / energy.seconds : 0.0; };
  Json modules = Json::array();
  for (const ModuleEnergy& m : energy.modules) {
    const OperationCounts& o = m.operations;
    modules.push_back({{"name", m.name},
                       {"mw", to_mw(m.total_pj())},
                       {"share", share(m.total_pj(), total)},
                       {"dynamic_mw", to_mw(m.dynamic_pj)},
                       {"clock_mw", to_mw(m.clock_pj)},
                       {"leakage_mw", to_mw(m.leakage_pj)},
                       {"energy_uj", m.total_pj() * 1e-6},
                       {"operations",
                        {{"multiplies", o.multiplies},
                         {"additions", o.additions},
                         {"comparisons", o.comparisons},
                         {"register_bits_written", o.register_bits_written},
                         {"buffer_bits_written", o.buffer_bits_written},
                         {"buffer_bits_read", o.buffer_bits_read},
                         {"lfsr_steps", o.lfsr_steps},
                         {"sram_reads", o.sram_reads},
                         {"sram_writes", o.sram_writes},
                         {"fifo_pushes", o.fifo_pushes},
                         {"fifo_pops", o.fifo_pops}}}});
  }
  const double joules = total * 1e-12;
  return {{"total_mw", to_mw(total)},
          {"dynamic_mw", to_mw(energy.dynamic_pj)},
          {"clock_mw", to_mw(energy.clock_pj)},
          {"leakage_mw", to_mw(energy.leakage_pj)},
          {"simulated_ms", energy.seconds * 1e3},
          {"energy_uj", total * 1e-6},
          {"energy_uj_per_plan", plans > 0 ? total * 1e-6 / static_cast<double>(plans) : 0.0},
          {"plans_per_joule", joules > 0 ? static_cast<double>(plans) / joules : 0.0},
          {"modules", modules}};
}

}  // namespace scalempa
