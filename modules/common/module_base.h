#pragma once
// The base of every module family's interface: a SystemC module that is a hardware part (its
// inventory, actions, memory links and task hooks) built from the BuildContext.
#include <functional>
#include <memory>

#include <systemc>

#include "modules/common/payloads.h"
#include "plumbing/build_context.h"
#include "plumbing/fifo_ports.h"
#include "plumbing/hardware_part.h"
#include "plumbing/ported_memory.h"

namespace scalempa {

class ModuleBase : public sc_core::sc_module, public HardwarePart {
 protected:
  ModuleBase(sc_core::sc_module_name name, BuildContext& ctx)
      : sc_core::sc_module(name), ctx_(ctx) {}
  // A memory link of this module; its accesses charge the job in hand's critical path.
  void uses(MemoryLink& link) {
    HardwarePart::uses(link);
    link.attach(ctx_.paths);
  }
  // An entry of the critical path (plumbing/critical_path_book.h).
  int path_entry(const std::string& resource, PathKind kind, const std::string& part = "") {
    return ctx_.paths.entry(resource, kind, part);
  }
  BuildContext& ctx_;
};

// How a variant is built: one function per variant, named in top/sim/variant_list.h.
template <class FamilyIf>
using VariantFactory = std::function<std::unique_ptr<FamilyIf>(const char* name, BuildContext&)>;

}  // namespace scalempa
