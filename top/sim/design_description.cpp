#include "top/sim/design_description.h"

#include "models/util/input_error.h"

namespace scalempa {

DesignDescription describe_design(const RunConfig& config, const Workload& workload,
                                  const VariantRegistry* variants) {
  const VariantRegistry builtin = builtin_variants();
  TraceRecorder off(false, TraceWindow{});
  DesignDescription d;
  try {
    Accelerator top("scalempa", config, workload, off, variants ? *variants : builtin);
    d.parts = top.parts();
    d.channels = top.channels();
    d.design = top.design();
    const SimRunResult r = top.collect();
    d.fifos = r.fifos;
    d.memories = r.memories;
    const std::vector<std::string>& owners = top.unit_owners();
    for (std::size_t i = 0; i < r.units.size(); ++i)
      d.units.push_back({r.units[i].name, r.units[i].kind, i < owners.size() ? owners[i] : ""});
    d.area = evaluate_area(d.design, config.architecture.tech);
  } catch (const KeyError& e) {
    throw config.origins.error(e.key(), e.problem());
  }
  return d;
}

}  // namespace scalempa
