#pragma once
// Area, energy and power of the accelerator from a technology table (Accelergy style).
//
//   Design           what was built: every module and memory of the elaborated design declares
//                    its own inventory (units, multipliers, registers, FIFOs, SRAM banks), so a
//                    variant's area follows the variant.
//   evaluate_area    instances x area per instance, SRAM banks cut into macros of the table.
//   evaluate_energy  the operations of the parts' counted actions x energy per operation, plus the
//                    clock of every sequential bit each cycle and leakage over the simulated time.
//
// No module total comes from a table: a module's figures are the sum of its parts. Plain C++,
// no SystemC: the timed model hands over its inventories in a Design and its counts in a
// RunActivity.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/config/architecture_config.h"
#include "models/config/planner_config.h"
#include "models/power/action_counter.h"
#include "models/power/tech_table.h"

namespace scalempa {

enum class Primitive { kMultiplier, kAdder, kComparator, kRegisterBit, kFifoBit, kLfsr };
const char* primitive_name(Primitive p);
// What one instance of `p` at a `word_bits` datapath costs against the table's 16-bit figure.
double width_factor(Primitive p, int word_bits);
// Area classes, as the paper splits its 0.88 mm^2 (synthesised logic vs CACTI SRAM): "compute
// logic" is every primitive above, flip-flop FIFOs and buffers included (reported apart as
// well); "buffers" are the on-chip SRAM macros.

// `count` instances of a primitive (bits for register and FIFO bits).
struct Part {
  std::string name;
  Primitive primitive = Primitive::kAdder;
  std::int64_t count = 0;
};

// A FIFO channel of the timed model, by its name there (the last component of its SystemC name).
struct FifoPart {
  std::string name;
  int depth = 0;
  int width_bits = 0;
};

// An SRAM bank: `words` words of `word_bits` bits. Named as in the timed model (memory, bank):
// the bank a memory's port group serves. Its macros have `ports` ports, and with
// interleave_ways > 1 (the `banks` key) its words are spread over that many banks, each its own
// macros with their decoders and sense amplifiers.
struct SramBank {
  std::string memory;
  std::string bank;
  std::int64_t words = 0;
  int word_bits = 0;
  std::string key;  // the config key that sizes it, named when the table has no macro for it
  int ports = 1;
  int interleave_ways = 1;
  std::string ports_key = {};  // the config key of its ports, named when the table lacks the count
  double kb() const { return static_cast<double>(words) * word_bits / 8.0 / 1024.0; }
};

struct ModuleDesign {
  std::string name;
  std::string note;  // what it holds beyond its name
  std::vector<Part> parts;
  std::vector<FifoPart> fifos;
  std::vector<SramBank> banks;
};

struct Design {
  int dof = 0;  // the robot DOF the datapaths and memories are built for (architecture.max_dof)
  // The datapath word (architecture.datapath.bits). The table's 16-bit arithmetic primitives
  // scale to it: a multiplier's area, leakage and energy by (bits / 16)^2 (an array multiplier),
  // an adder's, a comparator's and an LFSR's by bits / 16; register, FIFO and SRAM bits are
  // counted in bits already, from inventories written in this word.
  int word_bits = 16;
  std::vector<ModuleDesign> modules;
};

// Adds a part's inventory to the design; parts reported under the same module name (the grid
// search engine under neighbor_search, the tree memory under tree_refinement) are merged.
void add_to_design(Design& design, ModuleDesign part);

// ---- Area ----

struct PartArea {
  std::string name;
  Primitive primitive = Primitive::kAdder;
  std::int64_t count = 0;
  double area_um2 = 0;
  double leakage_uw = 0;
};

// A bank cut into `columns` x `rows` macros of `macro_width` bits and `macro_kb` KB (`rows` over
// all its word banks, at least one per word bank); an access reads or writes one row of macros.
// With several rows each port selects its row's data through a multiplexer tree and a row
// decoder, and with word banks each port decodes its bank and each bank arbitrates among the
// ports: `select_gates` mux2_bit equivalents, `select_levels` of which an access passes.
struct BankArea {
  SramBank bank;
  int columns = 0, rows = 0;
  int macro_width = 0;
  double macro_kb = 0;
  SramFigures macro;  // one macro at the bank's port count
  SramPortFactors port_factors;
  std::int64_t select_gates = 0;
  int select_levels = 0;
  double area_um2 = 0;
  double leakage_uw = 0;
  double read_pj = 0;  // per access (one row of macros)
  double write_pj = 0;
};

struct ModuleArea {
  std::string name, note;
  std::vector<PartArea> parts;  // logic, registers and buffers, then one part per FIFO
  std::vector<FifoPart> fifos;
  std::vector<BankArea> banks;
  double area_um2 = 0;
  double compute_um2 = 0;  // logic, flip-flop FIFOs and buffers included
  double fifo_um2 = 0;     // of which flip-flop FIFOs and buffers
  double buffer_um2 = 0;   // SRAM macros
  double leakage_uw = 0;
  double clock_pj_per_cycle = 0;  // every sequential bit, every cycle
  double sram_kb = 0;
  std::int64_t multipliers = 0, adders = 0, comparators = 0;
};

struct AreaResult {
  std::string tech;
  int dof = 0;
  int word_bits = 16;
  std::vector<ModuleArea> modules;
  double area_um2 = 0, compute_um2 = 0, fifo_um2 = 0, buffer_um2 = 0, leakage_uw = 0,
         clock_pj_per_cycle = 0, sram_kb = 0;
  std::int64_t multipliers = 0, adders = 0, comparators = 0;

  const ModuleArea& module(const std::string& name) const;
};

AreaResult evaluate_area(const Design& design, const TechTable& tech);

// ---- Energy ----

struct BankActivity {
  std::string memory, bank;
  std::int64_t reads = 0, writes = 0;
  std::int64_t offchip_bytes = 0;  // moved to or from a cached memory's backing store
};

struct FifoActivity {
  std::string name;
  std::int64_t pushes = 0, pops = 0;
};

struct RunActivity {
  std::map<std::string, OperationCounts> operations;  // of the counted actions, per module
  std::vector<BankActivity> banks;
  std::vector<FifoActivity> fifos;
  std::int64_t cycles = 0;  // simulated cycles (clocked time)
  double clock_mhz = 0;
};

// The activity counted from `before` to `after`, two snapshots of the same run's counters (the
// same banks and FIFOs in the same order): one task's share of a run. Cycles and clock are
// `after`'s clock and no cycles; the caller sets the span's cycles.
RunActivity activity_between(const RunActivity& before, const RunActivity& after);

struct ModuleEnergy {
  std::string name;
  OperationCounts operations;
  double dynamic_pj = 0;  // actions: operations, SRAM accesses, FIFO pushes and pops
  double clock_pj = 0;    // sequential bits x cycles
  double leakage_pj = 0;  // leakage x simulated time
  double total_pj() const { return dynamic_pj + clock_pj + leakage_pj; }
};

struct EnergyResult {
  std::vector<ModuleEnergy> modules;
  double seconds = 0;
  double dynamic_pj = 0, clock_pj = 0, leakage_pj = 0;
  double total_pj() const { return dynamic_pj + clock_pj + leakage_pj; }
  double power_mw() const { return seconds > 0 ? total_pj() * 1e-12 / seconds * 1e3 : 0.0; }
  const ModuleEnergy& module(const std::string& name) const;
};

// Throws std::logic_error if a FIFO or memory bank of the activity has no place in the design
// (the timed model and the power model disagree about the hardware).
EnergyResult evaluate_energy(const AreaResult& area, const TechTable& tech,
                             const RunActivity& activity);

// ---- Report ----

// The run report's `area` and `power` sections. `plans` is the number of tasks planned in the
// simulated time (for plans per second per mm^2 and plans per joule).
nlohmann::ordered_json area_json(const AreaResult& area, const EnergyResult& energy,
                                 std::int64_t plans);
nlohmann::ordered_json power_json(const EnergyResult& energy, std::int64_t plans);

}  // namespace scalempa
