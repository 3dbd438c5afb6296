#pragma once
// The ScaleMPA accelerator as one SystemC design: the netlist built from the config (memories,
// FIFOs, the module variants it names) and a controller that runs the tasks one after another.
// A task's latency is the simulated time from its start to its last commit.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "models/config/run_config.h"
#include "models/workload/workload.h"
#include "modules/common/netlist.h"

namespace scalempa {

class TreeRefinementModule;

struct SimTaskResult {
  PlanResult plan;
  std::int64_t cycles = 0;
  IntDistribution batch_cycles;
};

struct UnitStats {
  std::string name, kind;
  std::int64_t busy_cycles = 0;
};

struct MemoryStats {
  std::string name;
  int ports = 0;
  int latency = 0;
  std::vector<BankStats> banks;
  std::int64_t queue_cycles = 0;
};

struct SimRunResult {
  std::vector<SimTaskResult> tasks;
  std::int64_t total_cycles = 0;
  bool deadlock = false;
  std::string deadlock_report;
  std::vector<FifoStats> fifos;
  std::vector<UnitStats> units;
  std::vector<MemoryStats> memories;
  ActivityCounts activity;  // compute actions of the modules, for the power model
  double wall_seconds = 0;
};

class Accelerator : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Accelerator);
  Accelerator(sc_core::sc_module_name name, const RunConfig& config, const Workload& workload,
              TraceRecorder& trace);
  ~Accelerator() override;

  Netlist net;
  bool finished() const { return finished_; }
  std::function<void(int)> on_task_done;
  // Registers FIFO occupancies, unit busy flags and the tree size with a VCD file.
  void trace_signals(sc_core::sc_trace_file* file);
  // Statistics of everything, and the results of the tasks done so far.
  SimRunResult collect() const;
  // The channels that block: full FIFOs with waiting writers, empty ones with waiting readers.
  std::string blocked_channels() const;

 private:
  void control();

  const Workload& workload_;
  std::vector<std::unique_ptr<sc_core::sc_module>> modules_;
  TreeRefinementModule* refinement_ = nullptr;
  std::vector<SimTaskResult> results_;
  std::unique_ptr<SimTask> task_;
  int tree_size_ = 0;
  bool finished_ = false;
};

struct SimOptions {
  std::string vcd_path;  // empty: no VCD
  // Called after each task with the number of tasks done (progress reports).
  std::function<void(int)> on_task_done;
};

// Elaborates and runs the whole task set (once per process: SystemC elaborates once). A run that
// stops making progress before the tasks are done is reported as a deadlock, with the blocked
// channels.
SimRunResult simulate(const RunConfig& config, const Workload& workload, TraceRecorder& trace,
                      const SimOptions& options);

}  // namespace scalempa
