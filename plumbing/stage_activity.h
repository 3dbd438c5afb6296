#pragma once
// A pipeline stage as the views show it: its thread in the transaction trace (module, name) and
// its busy signal in the VCD, the number of its transactions in service (0 or 1, or up to
// `servers` where several SC_THREADs serve it, as Tree Refinement's refiners do). A stage that is
// exactly one unit's work (a UnitActivity of the same name) needs none: the unit's flag is it.
#include <string>
#include <string_view>

namespace scalempa {

class StageActivity {
 public:
  StageActivity(std::string module, std::string name, int servers)
      : module_(std::move(module)), name_(std::move(name)), servers_(servers) {}
  const std::string& module() const { return module_; }
  const std::string& name() const { return name_; }
  int servers() const { return servers_; }
  // Unsigned: SystemC's tracer shows a 1-bit int only as 0 or -1.
  unsigned& in_service() { return in_service_; }

 private:
  std::string module_, name_;
  int servers_;
  unsigned in_service_ = 0;
};

// A module's handle on its stage (BuildContext::stage). It reads as the stage's trace thread
// name, so a trace record call takes it where it took the name.
class Stage {
 public:
  Stage() = default;
  explicit Stage(StageActivity* a) : a_(a) {}
  operator std::string_view() const { return a_->name(); }
  StageActivity* activity() const { return a_; }
  // Its name, for the critical path's hops (null for no stage).
  const std::string* where() const { return a_ ? &a_->name() : nullptr; }

 private:
  StageActivity* a_ = nullptr;
};

// Marks one transaction of a stage in service from construction to end() (or destruction);
// ends at once if the stage is not built (a default Stage).
class StageBusy {
 public:
  explicit StageBusy(const Stage& s) : n_(s.activity() ? &s.activity()->in_service() : nullptr) {
    if (n_) ++*n_;
  }
  StageBusy(const StageBusy&) = delete;
  StageBusy& operator=(const StageBusy&) = delete;
  ~StageBusy() { end(); }
  void end() {
    if (n_) --*n_;
    n_ = nullptr;
  }

 private:
  unsigned* n_;
};

}  // namespace scalempa
