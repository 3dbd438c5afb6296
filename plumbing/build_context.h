#pragma once
// What every module and memory is built from: the configs, the robot, the clock, the trace
// recorder, and the registries that give the reports, the VCD and the deadlock diagnosis every
// FIFO and unit. The top level owns it; it holds no module and no channel of the top level, so a
// part can reach another only through the ports the top level binds.
#include <memory>
#include <string>
#include <vector>

#include "models/config/architecture_config.h"
#include "models/config/planner_config.h"
#include "models/robot/robot.h"
#include "models/util/rng.h"
#include "plumbing/bounded_fifo.h"
#include "plumbing/clock.h"
#include "plumbing/critical_path_book.h"
#include "plumbing/stage_activity.h"
#include "plumbing/trace_recorder.h"
#include "plumbing/unit_activity.h"

namespace scalempa {

class BuildContext {
 public:
  BuildContext(const ArchitectureConfig& a, const PlannerConfig& p, const Robot& r,
               TraceRecorder& t)
      : arch(a), planner(p), robot(r), clock(a.clock_mhz), trace(t) {}
  BuildContext(const BuildContext&) = delete;
  BuildContext& operator=(const BuildContext&) = delete;

  const ArchitectureConfig arch;
  const PlannerConfig planner;
  const Robot& robot;
  const Clock clock;
  TraceRecorder& trace;
  CriticalPathBook paths;  // the schedule's critical path (plumbing/critical_path.h)

  // Where a job's time waiting in a FIFO goes on the critical path: the queue of the stage that
  // reads it (`resource`, counted towards `part`, the unit kind whose count would shorten it),
  // or as `kind` (a batch start's wait is a dependence). Empty: the FIFO itself.
  struct QueueCharge {
    std::string resource, part;
    PathKind kind = PathKind::kQueue;
  };
  // A FIFO with the given depth, registered for statistics and owned here (a module's internal
  // stage buffers and the top level's channels alike). The FIFO's bits are its owner's inventory.
  template <class T>
  BoundedFifo<T>* fifo(const std::string& name, int depth, const QueueCharge& queue = {}) {
    auto f = std::make_unique<BoundedFifo<T>>(name.c_str(), depth, clock, backpressure());
    BoundedFifo<T>* raw = f.get();
    const std::string key = CriticalPathBook::fifo_key(name);
    const std::string reader = queue.resource.empty() ? key : queue.resource;
    // Time a job could not get in, and time it waited, both count towards its reader's part.
    const std::string part = queue.part.empty() ? reader : queue.part;
    raw->attach_paths(paths, paths.entry(key, PathKind::kFifoFull, part),
                      paths.entry(reader, queue.kind, part));
    fifos_.push_back(raw);
    owned_fifos_.push_back(std::move(f));
    return raw;
  }
  // A unit whose work is charged to the job in hand as `service` (the tree-update logic's as
  // commit).
  UnitActivity* unit(const std::string& name, const std::string& kind,
                     PathKind service = PathKind::kService) {
    owned_units_.push_back(std::make_unique<UnitActivity>(name, kind));
    UnitActivity* u = owned_units_.back().get();
    u->attach(&paths, paths.entry(kind, service), paths.entry(kind, PathKind::kQueue));
    units_.push_back(u);
    return u;
  }

  // A pipeline stage that records trace slices on thread `name` of `module` and is not one
  // unit's work: its busy signal for the VCD.
  Stage stage(const std::string& module, const std::string& name, int servers = 1) {
    owned_stages_.push_back(std::make_unique<StageActivity>(module, name, servers));
    stages_.push_back(owned_stages_.back().get());
    return Stage(stages_.back());
  }

  const std::vector<FifoProbe*>& fifos() const { return fifos_; }
  const std::vector<UnitActivity*>& units() const { return units_; }
  const std::vector<StageActivity*>& stages() const { return stages_; }

 private:
  // MatchLib-Pacer-style backpressure, seeded per FIFO by its creation index.
  BackpressureSettings backpressure() const {
    BackpressureSettings b;
    b.probability = arch.backpressure.probability;
    b.max_cycles = arch.backpressure.max_cycles;
    b.seed = derive_seed(static_cast<std::uint64_t>(arch.backpressure.seed), fifos_.size());
    return b;
  }

  std::vector<FifoProbe*> fifos_;
  std::vector<UnitActivity*> units_;
  std::vector<StageActivity*> stages_;
  std::vector<std::unique_ptr<FifoProbe>> owned_fifos_;
  std::vector<std::unique_ptr<UnitActivity>> owned_units_;
  std::vector<std::unique_ptr<StageActivity>> owned_stages_;
};

}  // namespace scalempa
