#include "top/sim/accelerator.h"

#include <chrono>
#include <sstream>

#include "modules/collision_check/collision_check_module.h"
#include "modules/grid_engine/grid_search_engine.h"
#include "modules/tree_refinement/tree_refinement_module.h"
#include "top/sim/variants.h"

namespace scalempa {

Accelerator::Accelerator(sc_core::sc_module_name name, const RunConfig& config,
                         const Workload& workload, TraceRecorder& trace)
    : sc_core::sc_module(name),
      net(config.architecture, config.planner, workload.robot, trace),
      workload_(workload) {
  const ArchitectureConfig& a = config.architecture;
  // Look every variant up before building anything, so a bad name fails cleanly.
  const ModuleFactory sampling = find_variant("sampling", a.sampling.variant);
  const ModuleFactory search = find_variant("neighbor_search", a.neighbor_search.variant);
  const ModuleFactory collision = find_variant("collision_check", a.collision_check.variant);
  const ModuleFactory refinement = find_variant("tree_refinement", a.tree_refinement.variant);
  net.grid_search = variant_has_technique("neighbor_search", a.neighbor_search.variant);

  const auto& m = a.memories;
  net.tree_memory = std::make_unique<TimedMemory>("exploration_tree_memory", m.exploration_tree,
                                                  net.clock, std::vector<std::string>{"nodes"});
  net.node_grid_memory =
      std::make_unique<TimedMemory>("multires_hash_grid_memory", m.node_grid, net.clock,
                                    std::vector<std::string>{"grid", "linked"});
  net.obstacle_grid_memory =
      std::make_unique<TimedMemory>("obstacle_hash_grid_memory", m.obstacle_grid, net.clock,
                                    std::vector<std::string>{"grid", "linked"});
  net.obstacle_obb_memory = std::make_unique<TimedMemory>(
      "obstacle_obb_memory", m.obstacle_obb, net.clock, std::vector<std::string>{"obbs"});
  const auto& f = a.fifos;
  net.go = net.make_fifo<int>("batch_go", 1);
  net.search_jobs = net.make_fifo<SearchJob>("search_jobs", f.search_jobs);
  net.extensions = net.make_fifo<int>("extensions", f.extensions);
  net.refinement = net.make_fifo<RefineMessage>("refinement", f.refinement);
  net.cc_requests = net.make_fifo<MotionRequest>("cc_requests", f.cc_requests);
  net.cc_responses = net.make_fifo<MotionResponse>("cc_responses", f.cc_responses);

  auto engine = std::make_unique<GridSearchEngine>("grid_search_engine", net);
  net.engine = engine.get();
  modules_.push_back(std::move(engine));
  modules_.push_back(sampling("sampling", net));
  modules_.push_back(search("neighbor_search", net));
  modules_.push_back(collision("collision_check", net));
  net.collision_check = modules_.back().get();
  modules_.push_back(refinement("tree_refinement", net));
  refinement_ = dynamic_cast<TreeRefinementModule*>(modules_.back().get());
  SC_THREAD(control);
}

Accelerator::~Accelerator() = default;

void Accelerator::control() {
  auto* cc = dynamic_cast<CollisionCheckModule*>(net.collision_check);
  const int batch = net.planner.batch_size();
  for (const Task& task : workload_.tasks.tasks) {
    const auto wall0 = std::chrono::steady_clock::now();
    task_ = std::make_unique<SimTask>(net.planner, net.robot, task, batch);
    net.task = task_.get();
    net.engine->start_task(*task_);
    cc->start_task(*task_);
    const std::int64_t start = net.clock.now();
    refinement_->task_start.notify(sc_core::SC_ZERO_TIME);
    sc_core::wait(refinement_->task_done);
    tree_size_ = task_->kernel.tree().size();
    SimTaskResult r;
    r.cycles = net.clock.now() - start;
    // Only the grid variants hold memory figures; a brute-force variant adds nothing.
    if (net.grid_search) net.engine->index()->finish(task_->stats);
    cc->finish(task_->stats);
    r.plan = task_->kernel.result(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0)
            .count());
    r.batch_cycles = task_->batch_cycles;
    results_.push_back(std::move(r));
    if (on_task_done) on_task_done(static_cast<int>(results_.size()));
  }
  finished_ = true;
  sc_core::sc_stop();
}

void Accelerator::trace_signals(sc_core::sc_trace_file* file) {
  for (FifoProbe* f : net.fifos)
    sc_core::sc_trace(file, f->occupancy(), f->stats().name + ".occupancy");
  for (UnitActivity* u : net.units) sc_core::sc_trace(file, u->busy_flag(), u->name() + ".busy");
  sc_core::sc_trace(file, tree_size_, "tree_size");
}

SimRunResult Accelerator::collect() const {
  SimRunResult r;
  r.tasks = results_;
  r.total_cycles = net.clock.now();
  r.activity = net.activity;
  for (const FifoProbe* f : net.fifos) r.fifos.push_back(f->stats());
  for (const UnitActivity* u : net.units)
    r.units.push_back({u->name(), u->kind(), u->busy_cycles()});
  for (const TimedMemory* m : {net.tree_memory.get(), net.node_grid_memory.get(),
                               net.obstacle_grid_memory.get(), net.obstacle_obb_memory.get()}) {
    r.memories.push_back({m->name(), m->ports(), m->latency(), m->banks(), m->queue_cycles()});
  }
  return r;
}

std::string Accelerator::blocked_channels() const {
  std::ostringstream o;
  for (const FifoProbe* f : net.fifos) {
    const FifoStats s = f->stats();
    if (f->waiting_writers() > 0)
      o << "  " << s.name << ": full (" << f->size() << "/" << s.depth << "), "
        << f->waiting_writers() << " writer(s) blocked\n";
    if (f->waiting_readers() > 0 && f->size() == 0) {
      o << "  " << s.name << ": empty, " << f->waiting_readers() << " reader(s) waiting\n";
    }
  }
  return o.str();
}

SimRunResult simulate(const RunConfig& config, const Workload& workload, TraceRecorder& trace,
                      const SimOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  // sc_stop() is how a finished run ends, and the VCD's timescale is ours: their notices are noise.
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  Accelerator top("scalempa", config, workload, trace);
  top.on_task_done = options.on_task_done;
  sc_core::sc_trace_file* vcd = nullptr;
  if (!options.vcd_path.empty()) {
    std::string base = options.vcd_path;
    if (base.size() > 4 && base.compare(base.size() - 4, 4, ".vcd") == 0)
      base.resize(base.size() - 4);
    vcd = sc_core::sc_create_vcd_trace_file(base.c_str());
    vcd->set_time_unit(1, sc_core::SC_NS);
    top.trace_signals(vcd);
  }
  sc_core::sc_start();
  if (vcd) sc_core::sc_close_vcd_trace_file(vcd);
  SimRunResult r = top.collect();
  if (!top.finished()) {
    r.deadlock = true;
    r.deadlock_report = "simulation stopped making progress at cycle " +
                        std::to_string(top.net.clock.now()) + " during task " +
                        std::to_string(r.tasks.size()) + "; blocked channels:\n" +
                        top.blocked_channels();
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace scalempa
