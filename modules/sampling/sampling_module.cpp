#include "modules/sampling/sampling_module.h"

#include <algorithm>

namespace scalempa {

SamplingModule::SamplingModule(sc_core::sc_module_name name, Netlist& net)
    : sc_core::sc_module(name), net_(net), unit_(net.unit("sampling", "sampling")) {
  SC_THREAD(run);
}

void SamplingModule::run() {
  for (;;) {
    net_.go->read();
    SimTask& t = *net_.task;
    const std::int64_t start = net_.clock.now();
    t.batch = t.kernel.draw_batch(&t.drawn);
    // One cycle per sample on each LFSR lane, then the filter: each pair needs a cell compare and
    // a D-dimensional distance, filter_comparators of them per cycle.
    const std::int64_t n = t.drawn;
    const std::int64_t lanes = net_.arch.sampling.lfsr_lanes;
    const std::int64_t pairs = n * (n - 1) / 2;
    const int width = net_.arch.sampling.filter_comparators;
    net_.activity.sampling.samples += n;
    net_.activity.sampling.filter_pairs += pairs;
    unit_->work(net_.clock, std::max<std::int64_t>(1, (n + lanes - 1) / lanes) +
                                (pairs * net_.robot.dof() + width - 1) / width);
    net_.trace.record("sampling", "lfsr+filter", "batch", start, net_.clock.now());
    net_.refinement->write({RefineMessage::kBatch, static_cast<int>(t.batch.size())});
    for (const Candidate& c : t.batch) net_.search_jobs->write({SearchJob::kNearest, c.index});
  }
}

}  // namespace scalempa

#include "modules/common/module_factory.h"

namespace scalempa {

std::unique_ptr<sc_core::sc_module> make_lfsr_sampling(const char* name, Netlist& net) {
  return std::make_unique<SamplingModule>(name, net);
}

}  // namespace scalempa
