#pragma once
// The ScaleMPA accelerator as one SystemC design: the five module variants the config names, the
// channels between their ports, the memory subsystems their links name (and only those), and a
// controller that runs the tasks one after another. A task's latency is the simulated time from
// its start to its last commit.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "models/config/run_config.h"
#include "models/power/power_model.h"
#include "models/workload/workload.h"
#include "top/sim/variants.h"
#include "top/sim/vcd_changes.h"

namespace scalempa {

struct SimTaskResult {
  PlanResult plan;
  std::int64_t cycles = 0;
  IntDistribution batch_cycles;
  // What this task's work counted (actions, bank accesses, FIFO pushes and pops), from the
  // parts' counters before and after it: the run report's energy per task. Its cycles are the
  // task's own.
  RunActivity activity;
};

// One part of the built design, for `scalempa netlist` and the reports.
struct PartInfo {
  std::string name;     // its SystemC name
  std::string family;   // sampling, ..., or "memory"
  std::string variant;  // the variant built (memories: empty)
  ModuleDesign inventory;
  std::vector<std::string> memories;      // the memories its links are bound to, in link order
  std::vector<std::string> services;      // the modules whose service ports it calls (the engine)
  std::vector<TunableResource> tunables;  // what bench-resources halves and doubles
};

// A channel of the top level: who writes it, who reads it.
struct ChannelInfo {
  std::string name;
  int depth = 0;
  int width_bits = 0;
  std::vector<std::string> writers;
  std::string reader;
};

struct SimRunResult {
  std::vector<SimTaskResult> tasks;
  std::int64_t total_cycles = 0;
  bool deadlock = false;
  std::string deadlock_report;
  std::vector<FifoStats> fifos;
  std::vector<UnitStats> units;
  std::vector<MemoryStats> memories;
  std::vector<MemoryStats> rom_banks;  // modules' read-only tables (HardwarePart::rom_reads)
  Design design;                       // what was built
  AreaResult area;                     // its area under the config's table
  CriticalPathResult critical_path;    // where the cycles went
  std::map<std::string, OperationCounts> operations;  // of every part's actions, per module
  nlohmann::ordered_json actions;                     // every part's action counts
  double wall_seconds = 0;
};

class Accelerator : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Accelerator);
  // Throws KeyError for an unknown variant.
  Accelerator(sc_core::sc_module_name name, const RunConfig& config, const Workload& workload,
              TraceRecorder& trace, const VariantRegistry& variants);
  ~Accelerator() override;

  const BuildContext& context() const { return ctx_; }
  bool finished() const { return finished_; }
  std::function<void(int)> on_task_done;
  bool keep_trees = true;  // SimOptions::keep_trees
  // The built design: every module and memory with its inventory, and the top-level channels.
  const std::vector<PartInfo>& parts() const { return parts_info_; }
  const std::vector<ChannelInfo>& channels() const { return channels_; }
  const Design& design() const { return design_; }
  // The part (module name) that built each of context().units(), in the same order.
  const std::vector<std::string>& unit_owners() const { return unit_owners_; }
  // Registers FIFO occupancies, unit busy flags and the tree size with a VCD file.
  void trace_signals(sc_core::sc_trace_file* file);
  // The memory port groups' busy signals, to be added to the VCD after the run (trace_signals
  // declared them), at times in `unit`s.
  std::vector<VcdSignalChanges> port_signals(const sc_core::sc_time& unit) const;
  // Statistics of everything, and the results of the tasks done so far.
  SimRunResult collect() const;
  // The channels that block: full FIFOs with waiting writers, empty ones with waiting readers.
  std::string blocked_channels() const;

 private:
  void build_channels();
  void build_memories();
  void control();
  // Gives the trace each windowed batch's critical chain, as flow arrows between the slices of
  // the stages and units it went through.
  void trace_critical_chains() const;
  // Every module and memory with its name, in task-start order.
  std::vector<std::pair<std::string, HardwarePart*>> all_parts() const;
  // Everything counted so far, over all tasks.
  RunActivity activity_so_far() const;

  BuildContext ctx_;
  const Workload& workload_;
  std::unique_ptr<SamplingIf> sampling_;
  std::unique_ptr<NeighborSearchIf> search_;
  std::unique_ptr<GridEngineIf> engine_;
  std::unique_ptr<CollisionCheckIf> collision_;
  std::unique_ptr<TreeRefinementIf> refinement_;
  std::map<std::string, std::unique_ptr<PortedMemory>> memories_;
  std::vector<PortedMemory*> built_memories_;  // memories_ in memory_names() order
  std::vector<PartInfo> parts_info_;
  std::vector<ChannelInfo> channels_;
  std::vector<std::string> unit_owners_;
  Design design_;
  std::vector<SimTaskResult> results_;
  std::unique_ptr<TaskContext> task_;
  int tree_size_ = 0;
  bool finished_ = false;
};

struct SimOptions {
  std::string vcd_path;      // the VCD file, every write checked (empty: no VCD)
  std::string vcd_shown_as;  // how an error line names it (empty: vcd_path)
  // Called after each task with the number of tasks done (progress reports).
  std::function<void(int)> on_task_done;
  // False: a task's tree (PlanResult::tree_q, tree_parent) is dropped once it is done, so a run
  // holds one task's tree, not every task's (the report shows none of them).
  bool keep_trees = true;
  // The variants to build from; null: builtin_variants().
  const VariantRegistry* variants = nullptr;
};

// Elaborates and runs the whole task set (once per process: SystemC elaborates once). A run that
// stops making progress before the tasks are done is reported as a deadlock, with the blocked
// channels. The design's area is evaluated before the simulation starts, so a memory the
// technology table cannot build fails at once (KeyError blamed on its config line).
SimRunResult simulate(const RunConfig& config, const Workload& workload, TraceRecorder& trace,
                      const SimOptions& options);

}  // namespace scalempa
