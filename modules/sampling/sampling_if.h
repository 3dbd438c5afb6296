#pragma once
// The Sampling family's ports. On each BatchStart it draws the batch from the shared sample
// stream, tells Tree Refinement how many samples it accepted, and sends each one to Neighbor
// Search as a nearest-neighbour job.
#include "modules/common/module_base.h"

namespace scalempa {

class SamplingIf : public ModuleBase {
 public:
  InPort<BatchStart> go;                // from Tree Refinement
  OutPort<RefineMessage> batch_header;  // to Tree Refinement: the batch's sample count
  OutPort<SearchJob> search_jobs;       // to Neighbor Search

 protected:
  SamplingIf(sc_core::sc_module_name name, BuildContext& ctx)
      : ModuleBase(name, ctx), go("go"), batch_header("batch_header"), search_jobs("search_jobs") {}
};

}  // namespace scalempa
