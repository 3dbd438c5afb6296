#pragma once
// A set of independent access chains, sent to a memory in one transaction (plumbing/
// ported_memory.h). A chain is a run of steps; each step is `count` accesses to one port group,
// each issued only when the previous access of the chain has its data back (the probes of a
// linear probe, then the chunks of an overflow chain). Chains do not wait for one another: they
// all issue as soon as their ports allow, which is how the lookups of independent cells
// pipeline. Kept flat and reusable, so a stage builds its chains without allocating.
#include <cstdint>
#include <vector>

#include "plumbing/slot_calendar.h"

namespace scalempa {

class AccessChains {
 public:
  struct Step {
    bool starts_chain = false;
    int not_before = 0;  // a chain's first step: cycles after arrival before it may issue
    int group = 0;
    int count = 1;
    bool write = false;
    // The first access's word address (later accesses of the step: the next words), for bank
    // conflicts; kNoAddress if the requester does not know it.
    std::int64_t address = SlotCalendar::kNoAddress;
  };

  void clear() {
    steps_.clear();
    pending_start_ = -1;
  }
  // The steps added from now on form a new chain, which may issue `not_before` cycles after the
  // transaction arrives (an address still being computed) at the earliest.
  void begin_chain(int not_before = 0) { pending_start_ = not_before; }
  // `count` dependent accesses of the current chain, after its previous step. A step of no
  // accesses adds nothing.
  void step(int group, int count, bool write = false,
            std::int64_t address = SlotCalendar::kNoAddress) {
    if (count <= 0) return;
    Step s;
    s.group = group;
    s.count = count;
    s.write = write;
    s.address = address;
    if (pending_start_ >= 0 || steps_.empty()) {
      s.starts_chain = true;
      s.not_before = pending_start_ > 0 ? pending_start_ : 0;
      pending_start_ = -1;
    }
    steps_.push_back(s);
  }
  // A chain of one access: one of a burst of independent accesses.
  void single(int group, bool write = false, std::int64_t address = SlotCalendar::kNoAddress) {
    begin_chain();
    step(group, 1, write, address);
  }

  bool empty() const { return steps_.empty(); }
  const std::vector<Step>& steps() const { return steps_; }

 private:
  std::vector<Step> steps_;
  int pending_start_ = -1;  // >= 0: the next step starts a chain with this offset
};

}  // namespace scalempa
