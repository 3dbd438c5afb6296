#include "modules/sampling/sampling_module.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace scalempa {

SamplingModule::SamplingModule(sc_core::sc_module_name name, BuildContext& ctx)
    : SamplingIf(name, ctx),
      unit_(ctx.unit("sampling", "sampling")),
      stage_(ctx.stage("sampling", "lfsr+filter")) {
  const double dof = ctx.robot.dof();
  OperationCounts sample, pair;
  // One register update per joint and one for the goal-bias decision (each register's 16-step
  // next-state network, models/sampling/lfsr_sample_stream.h).
  sample.lfsr_steps = dof + 1;
  pair.additions = dof;    // |a_i - b_i| per dimension
  pair.comparisons = dof;  // against the filter distance
  sample_ = actions_.declare("samples", sample);
  filter_pair_ = actions_.declare("filter_pairs", pair);
  jobs_full_ = path_entry("search_jobs", PathKind::kFifoFull);
  header_full_ = path_entry("refinement", PathKind::kFifoFull);
  SC_THREAD(run);
}

ModuleDesign SamplingModule::inventory() const {
  // lfsr_lanes lanes of D + 1 LFSRs (the joints and the goal bias; one sample per lane per
  // cycle) and the sample filter, which compares one dimension of one pair per
  // subtractor/comparator per cycle.
  const auto& s = ctx_.arch.sampling;
  ModuleDesign m{"sampling", "lanes x (D + 1) 16-bit LFSRs, sample filter", {}, {}, {}};
  m.parts = {{"LFSRs (lanes x (D + 1))", Primitive::kLfsr,
              static_cast<std::int64_t>(s.lfsr_lanes) * (ctx_.arch.max_dof + 1)},
             {"filter subtractors", Primitive::kAdder, s.filter_comparators},
             {"filter comparators", Primitive::kComparator, s.filter_comparators}};
  return m;
}

std::int64_t SamplingModule::batch_cycles(std::int64_t n) const {
  // One cycle per sample on each LFSR lane, then the filter: each pair needs a cell compare and
  // a D-dimensional distance, filter_comparators of them per cycle.
  const std::int64_t lanes = ctx_.arch.sampling.lfsr_lanes;
  const std::int64_t pairs = n * (n - 1) / 2;
  const int width = ctx_.arch.sampling.filter_comparators;
  return std::max<std::int64_t>(1, (n + lanes - 1) / lanes) +
         (pairs * ctx_.robot.dof() + width - 1) / width;
}

void SamplingModule::run() {
  for (;;) {
    BatchStart order = go->read();
    TaskContext& t = task();
    const std::int64_t start = ctx_.clock.now();
    // The batch's jobs continue the path of the commit that started it.
    PathScope scope(ctx_.paths, order.path, unit_->service_entry(), stage_.where());
    StageBusy busy(stage_);
    if (!order.replay.empty()) {
      // The samples come back from the batch buffer: one cycle, no draw, no filter.
      unit_->work(ctx_.clock, 1);
      ctx_.trace.record(order.batch, "sampling", stage_, "replay", start, ctx_.clock.now());
      busy.end();
      const int size = static_cast<int>(order.replay.size());
      for (Candidate& c : order.replay) {
        search_jobs->write({SearchJob::kNearest, std::move(c), size, order.path});
        order.path.charge(jobs_full_, ctx_.clock.now());  // the next job waited for this one
      }
      continue;
    }
    int drawn = 0;
    std::vector<Candidate> batch = t.kernel.draw_batch(&drawn);
    const std::int64_t n = drawn;
    actions_.count(sample_, n);
    actions_.count(filter_pair_, n * (n - 1) / 2);
    unit_->work(ctx_.clock, batch_cycles(n));
    ctx_.trace.record(order.batch, "sampling", stage_, "batch", start, ctx_.clock.now());
    busy.end();
    RefineMessage header;
    header.kind = RefineMessage::kBatch;
    header.count = static_cast<int>(batch.size());
    header.drawn = drawn;
    header.path = order.path;
    batch_header->write(header);
    order.path.charge(header_full_, ctx_.clock.now());
    for (Candidate& c : batch) {
      search_jobs->write(
          {SearchJob::kNearest, std::move(c), static_cast<int>(batch.size()), order.path});
      order.path.charge(jobs_full_, ctx_.clock.now());
    }
  }
}

std::unique_ptr<SamplingIf> SamplingModule::make(const char* name, BuildContext& ctx, bool lfsr) {
  // Checked before the SystemC module exists: a module that throws half-built would leave the
  // elaboration in disorder.
  if (ctx.planner.lfsr_sampler() != lfsr) {
    throw std::logic_error(std::string("sampling variant draws the ") + (lfsr ? "lfsr" : "rng") +
                           " stream but planner.sampler is " + ctx.planner.sampler);
  }
  return std::make_unique<SamplingModule>(name, ctx);
}

std::unique_ptr<SamplingIf> make_lfsr_sampling(const char* name, BuildContext& ctx) {
  return SamplingModule::make(name, ctx, /*lfsr=*/true);
}

}  // namespace scalempa
