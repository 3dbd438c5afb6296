#include "top/sim/accelerator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "memories/memory_factory.h"
#include "models/grid/hash_grid.h"
#include "models/power/datapath_widths.h"
#include "models/util/input_error.h"
#include "models/util/output_files.h"
#include "models/util/piped_file.h"
#include "top/sim/vcd_changes.h"

namespace scalempa {

Accelerator::Accelerator(sc_core::sc_module_name name, const RunConfig& config,
                         const Workload& workload, TraceRecorder& trace,
                         const VariantRegistry& variants)
    : sc_core::sc_module(name),
      ctx_(config.architecture, config.planner, workload.robot, trace),
      workload_(workload) {
  const ArchitectureConfig& a = config.architecture;
  // Look every variant up before building anything, so a bad name fails cleanly.
  const std::string engine = variants.grid_engine_for(a);
  const auto& sampling = variants.sampling.find(a.sampling.variant);
  const auto& search = variants.neighbor_search.find(a.neighbor_search.variant);
  const auto& grid = variants.grid_engine.find(engine);
  const auto& collision = variants.collision_check.find(a.collision_check.variant);
  const auto& refinement = variants.tree_refinement.find(a.tree_refinement.variant);
  // A part builds its units in its constructor; which part built each is the netlist's cluster.
  const auto built_by = [this](const char* part) {
    unit_owners_.resize(ctx_.units().size(), part);
  };
  sampling_ = sampling.make("sampling", ctx_);
  built_by("sampling");
  search_ = search.make("neighbor_search", ctx_);
  built_by("neighbor_search");
  engine_ = grid.make("grid_search_engine", ctx_);
  built_by("grid_search_engine");
  collision_ = collision.make("collision_check", ctx_);
  built_by("collision_check");
  refinement_ = refinement.make("tree_refinement", ctx_);
  built_by("tree_refinement");
  parts_info_ = {{"sampling",
                  "sampling",
                  sampling.name,
                  sampling_->inventory(),
                  {},
                  {},
                  sampling_->tunables()},
                 {"neighbor_search",
                  "neighbor_search",
                  search.name,
                  search_->inventory(),
                  {},
                  {},
                  search_->tunables()},
                 {"grid_search_engine",
                  "grid_engine",
                  grid.name,
                  engine_->inventory(),
                  {},
                  {},
                  engine_->tunables()},
                 {"collision_check",
                  "collision_check",
                  collision.name,
                  collision_->inventory(),
                  {},
                  {},
                  collision_->tunables()},
                 {"tree_refinement",
                  "tree_refinement",
                  refinement.name,
                  refinement_->inventory(),
                  {},
                  {},
                  refinement_->tunables()}};
  build_channels();
  build_memories();
  for (const PartInfo& p : parts_info_) add_to_design(design_, p.inventory);
  design_.dof = a.max_dof;
  design_.word_bits = a.datapath.bits;
  SC_THREAD(control);
}

Accelerator::~Accelerator() = default;

void Accelerator::build_channels() {
  const FifoDepthsConfig& f = ctx_.arch.fifos;
  const int config_bits = ctx_.arch.max_dof * word_bits(ctx_.arch);
  // A job waiting in a channel waits for its reader's first stage: the lanes for a search job,
  // the check-point queue (so the units) for a motion; a batch start waits for Sampling, which
  // is its dependence on the commit that sent it.
  auto* go = ctx_.fifo<BatchStart>("batch_go", 1, {"batch_go", "", PathKind::kDependence});
  auto* jobs = ctx_.fifo<SearchJob>("search_jobs", f.search_jobs, {"ns_lookup"});
  auto* extensions = ctx_.fifo<Extension>("extensions", f.extensions, {"cc_kinematics"});
  auto* refine = ctx_.fifo<RefineMessage>("refinement", f.refinement, {"tr_refine"});
  auto* requests = ctx_.fifo<MotionRequest>("cc_requests", f.cc_requests, {"cc_kinematics"});
  auto* responses = ctx_.fifo<MotionResponse>("cc_responses", f.cc_responses, {"tr_refine"});

  sampling_->go(*go);
  sampling_->batch_header(*refine);
  sampling_->search_jobs(*jobs);
  search_->search_jobs(*jobs);
  search_->extensions(*extensions);
  search_->refinement(*refine);
  search_->engine(*engine_);
  collision_->extensions(*extensions);
  collision_->requests(*requests);
  collision_->responses(*responses);
  collision_->search_jobs(*jobs);
  collision_->refinement(*refine);
  refinement_->refinement(*refine);
  refinement_->go(*go);
  refinement_->cc_requests(*requests);
  refinement_->cc_responses(*responses);
  refinement_->engine(*engine_);

  for (PartInfo& p : parts_info_) {
    if (p.name == "neighbor_search" || p.name == "tree_refinement")
      p.services.push_back("grid_search_engine");
  }

  // A channel's bits are its reader's input buffer. Widths: what the hardware passes (a job and
  // x_rand; an extension, message or response by its batch-buffer ID; a motion's two ends).
  channels_ = {
      {"batch_go", 1, kIdBits, {"tree_refinement"}, "sampling"},
      {"search_jobs",
       f.search_jobs,
       kIdBits + config_bits,
       {"sampling", "collision_check"},
       "neighbor_search"},
      {"extensions", f.extensions, kIdBits, {"neighbor_search"}, "collision_check"},
      {"refinement",
       f.refinement,
       2 + kIdBits,
       {"sampling", "neighbor_search", "collision_check"},
       "tree_refinement"},
      {"cc_requests",
       f.cc_requests,
       2 * config_bits + kIdBits,
       {"tree_refinement"},
       "collision_check"},
      {"cc_responses", f.cc_responses, kIdBits + 1, {"collision_check"}, "tree_refinement"}};
  for (const ChannelInfo& c : channels_) {
    for (PartInfo& p : parts_info_) {
      if (p.name == c.reader) p.inventory.fifos.push_back({c.name, c.depth, c.width_bits});
    }
  }
}

void Accelerator::build_memories() {
  // In parts_info_'s order, so that each module's info records the memories it links.
  const std::vector<HardwarePart*> modules{sampling_.get(), search_.get(), engine_.get(),
                                           collision_.get(), refinement_.get()};
  for (std::size_t i = 0; i < modules.size(); ++i) {
    std::vector<std::string>& linked = parts_info_[i].memories;
    for (MemoryLink* link : modules[i]->memory_links()) {
      auto& memory = memories_[link->memory()];
      if (!memory) memory = make_memory(link->memory(), ctx_);
      link->bind(*memory);
      if (std::find(linked.begin(), linked.end(), link->memory()) == linked.end())
        linked.push_back(link->memory());
    }
  }
  // In the memories' own order, whichever order the links named them.
  for (const std::string& name : memory_names()) {
    const auto it = memories_.find(name);
    if (it == memories_.end()) continue;
    built_memories_.push_back(it->second.get());
    parts_info_.push_back(
        {name, "memory", "", it->second->inventory(), {}, {}, it->second->tunables()});
  }
}

std::vector<std::pair<std::string, HardwarePart*>> Accelerator::all_parts() const {
  // Memories first: a module's start_task may read what its memory built.
  std::vector<std::pair<std::string, HardwarePart*>> out;
  for (PortedMemory* m : built_memories_) out.emplace_back(m->basename(), m);
  // Tree Refinement last: its start_task starts the task.
  out.emplace_back("sampling", sampling_.get());
  out.emplace_back("neighbor_search", search_.get());
  out.emplace_back("grid_search_engine", engine_.get());
  out.emplace_back("collision_check", collision_.get());
  out.emplace_back("tree_refinement", refinement_.get());
  return out;
}

void Accelerator::control() {
  const int batch = ctx_.planner.batch_size();
  RunActivity before = activity_so_far();
  for (const Task& task : workload_.tasks.tasks) {
    const auto wall0 = std::chrono::steady_clock::now();
    task_ = std::make_unique<TaskContext>(ctx_.planner, ctx_.robot, task, batch);
    const std::int64_t start = ctx_.clock.now();
    for (const auto& [name, p] : all_parts()) p->start_task(*task_);
    sc_core::wait(refinement_->task_done());
    tree_size_ = task_->kernel.tree().size();
    SimTaskResult r;
    r.cycles = ctx_.clock.now() - start;
    for (const auto& [name, p] : all_parts()) p->finish_task(task_->stats);
    r.plan = task_->kernel.result(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0)
            .count());
    if (!keep_trees) {
      r.plan.tree_q = {};
      r.plan.tree_parent = {};
    }
    r.batch_cycles = task_->batch_cycles;
    RunActivity after = activity_so_far();
    r.activity = activity_between(before, after);
    r.activity.cycles = r.cycles;
    before = std::move(after);
    results_.push_back(std::move(r));
    if (on_task_done) on_task_done(static_cast<int>(results_.size()));
  }
  trace_critical_chains();
  finished_ = true;
  sc_core::sc_stop();
}

void Accelerator::trace_critical_chains() const {
  // A hop names the unit or stage thread it was charged on (memories and FIFOs draw no slice):
  // the module that built it is the trace's process.
  std::map<const std::string*, std::string> module_of;
  for (const StageActivity* s : ctx_.stages()) module_of[&s->name()] = s->module();
  for (std::size_t i = 0; i < ctx_.units().size() && i < unit_owners_.size(); ++i)
    module_of[&ctx_.units()[i]->name()] = unit_owners_[i];
  for (const BatchPathRecord& r : ctx_.paths.batch_records()) {
    std::vector<TraceFlowPoint> chain;
    const std::string* last = nullptr;
    for (const CriticalPath::Hop& h : r.hops) {
      const auto m = h.where ? module_of.find(h.where) : module_of.end();
      if (m == module_of.end() || h.where == last) continue;
      chain.push_back({m->second, *h.where, h.start});
      last = h.where;
    }
    ctx_.trace.flow(r.task, r.batch, chain);
  }
}

RunActivity Accelerator::activity_so_far() const {
  RunActivity a;
  for (const auto& [name, p] : all_parts()) {
    const std::string module = p->inventory().name;
    a.operations[module].add(p->actions().operations());
    for (const BankStats& b : p->rom_reads())
      a.banks.push_back({module, b.name, b.reads, b.writes});
  }
  for (const PortedMemory* m : built_memories_)
    PortedMemory::add_activity(m->name(), m->port_groups(), m->cache_stats(), a.banks);
  for (const FifoProbe* f : ctx_.fifos()) {
    const FifoStats s = f->stats();
    a.fifos.push_back({s.name, s.writes, s.reads});
  }
  a.clock_mhz = ctx_.arch.clock_mhz;
  return a;
}

void Accelerator::trace_signals(sc_core::sc_trace_file* file) {
  // One scheme (docs/user-guide/traces.md): <part>.<path>.<signal>, the part a module, a memory
  // or `accelerator` (the top level's channels and state).
  const std::string top = std::string(name()) + ".";
  for (FifoProbe* f : ctx_.fifos()) {
    // A FIFO's SystemC name is scalempa.<module>.<fifo>, or scalempa.<channel> at the top.
    std::string path = f->stats().name;
    if (path.compare(0, top.size(), top) == 0) path.erase(0, top.size());
    if (path.find('.') == std::string::npos) path = "accelerator." + path;
    sc_core::sc_trace(file, f->occupancy(), path + ".occupancy");
  }
  // Units under the names the report's units table gives them; stages that are no one unit's
  // work under their trace thread's name.
  for (std::size_t i = 0; i < ctx_.units().size(); ++i) {
    UnitActivity* u = ctx_.units()[i];
    const std::string module = i < unit_owners_.size() ? unit_owners_[i] : "accelerator";
    sc_core::sc_trace(file, u->busy_flag(), module + "." + u->name() + ".busy");
  }
  for (StageActivity* s : ctx_.stages()) {
    sc_core::sc_trace(file, s->in_service(), s->module() + "." + s->name() + ".busy",
                      vcd_bits(s->servers()));
  }
  for (PortedMemory* m : built_memories_) m->trace_ports(file);
  sc_core::sc_trace(file, tree_size_, "accelerator.tree_size");
}

std::vector<VcdSignalChanges> Accelerator::port_signals(const sc_core::sc_time& unit) const {
  std::vector<VcdSignalChanges> out;
  for (const PortedMemory* m : built_memories_) {
    for (PortedMemory::PortSignal& s : m->port_changes()) {
      VcdSignalChanges v{std::move(s.name), s.width, {}};
      for (const auto& [cycle, value] : s.changes)
        v.changes.emplace_back(std::llround(ctx_.clock.cycles(cycle) / unit), value);
      out.push_back(std::move(v));
    }
  }
  return out;
}

SimRunResult Accelerator::collect() const {
  SimRunResult r;
  r.tasks = results_;
  r.total_cycles = ctx_.clock.now();
  r.design = design_;
  r.critical_path = ctx_.paths.result();
  for (const FifoProbe* f : ctx_.fifos()) r.fifos.push_back(f->stats());
  for (const UnitActivity* u : ctx_.units())
    r.units.push_back({u->name(), u->kind(), u->busy_cycles(), 1, r.total_cycles});
  r.actions = nlohmann::ordered_json::object();
  for (const auto& [name, p] : all_parts()) {
    const std::string module = p->inventory().name;
    r.operations[module].add(p->actions().operations());
    const nlohmann::ordered_json actions = p->actions().to_json();
    if (!actions.empty()) r.actions[name] = actions;
    const std::vector<BankStats> roms = p->rom_reads();
    if (!roms.empty()) r.rom_banks.push_back({module, 0, 0, roms, 0});
  }
  for (const PortedMemory* m : built_memories_)
    r.memories.push_back({m->name(), m->ports(), m->latency(), m->port_groups(), m->queue_cycles(),
                          r.total_cycles, m->cache_stats()});
  return r;
}

std::string Accelerator::blocked_channels() const {
  std::ostringstream o;
  for (const FifoProbe* f : ctx_.fifos()) {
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
  const VariantRegistry builtin = builtin_variants();
  const VariantRegistry& variants = options.variants ? *options.variants : builtin;
  std::unique_ptr<Accelerator> top;
  AreaResult area;
  try {
    top = std::make_unique<Accelerator>("scalempa", config, workload, trace, variants);
    // The memories must be buildable from the table's macros before anything runs.
    area = evaluate_area(top->design(), config.architecture.tech);
  } catch (const KeyError& e) {
    throw config.origins.error(e.key(), e.problem());
  }
  top->on_task_done = options.on_task_done;
  top->keep_trees = options.keep_trees;
  // What SystemC's tracer writes, before the memory ports' changes are added (vcd_changes.h):
  // removed when the run ends, however it ends (a signal removes it as it does the outputs).
  struct RemovedAtEnd {
    std::string name;
    ~RemovedAtEnd() {
      if (!name.empty()) std::remove(name.c_str());
    }
  } traced;
  std::optional<TrackedName> traced_name;
  sc_core::sc_trace_file* vcd = nullptr;
  std::optional<PipedFile> vcd_file;
  const std::string shown_as =
      options.vcd_shown_as.empty() ? options.vcd_path : options.vcd_shown_as;
  const sc_core::sc_time vcd_unit(1, sc_core::SC_NS);
  if (!options.vcd_path.empty()) {
    // SystemC's tracer never checks its writes: it writes into a pipe (through a link named as
    // it wants, with ".vcd" appended), and the pipe is copied into the file with checked writes.
    const std::string link = options.vcd_path + ".pipe";
    traced.name = options.vcd_path + ".systemc";
    traced_name.emplace(traced.name);
    vcd_file.emplace(traced.name, link + ".vcd", shown_as);
    vcd = sc_core::sc_create_vcd_trace_file(link.c_str());
    vcd->set_time_unit(1, sc_core::SC_NS);
    top->trace_signals(vcd);
  }
  sc_core::sc_start();
  if (vcd) {
    sc_core::sc_close_vcd_trace_file(vcd);
    vcd_file->finish();
    write_vcd_with_changes(traced.name, options.vcd_path, top->port_signals(vcd_unit), shown_as);
  }
  SimRunResult r = top->collect();
  r.area = std::move(area);
  if (!top->finished()) {
    r.deadlock = true;
    r.deadlock_report = "simulation stopped making progress at cycle " +
                        std::to_string(top->context().clock.now()) + " during task " +
                        std::to_string(r.tasks.size()) + "; blocked channels:\n" +
                        top->blocked_channels();
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace scalempa
