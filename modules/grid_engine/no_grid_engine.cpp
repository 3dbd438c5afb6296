// The Grid Search Engine of a design whose Neighbor Search keeps no grid (brute force, T2 off):
// no node grid and no Multi-resolution Hash-grid Memory is built, inserts and level selection
// take no time, and a full grid memory cannot end a task (the software planner's brute-force
// index has no such limit either). A lookup through it is a wiring error.
#include <stdexcept>

#include "modules/grid_engine/grid_engine_if.h"

namespace scalempa {
namespace {

class NoGridEngine : public GridEngineIf {
 public:
  NoGridEngine(sc_core::sc_module_name name, BuildContext& ctx) : GridEngineIf(name, ctx) {}

  ModuleDesign inventory() const override { return {"neighbor_search", "", {}, {}, {}}; }
  void begin_batch() override {}
  void replay_batch(std::int64_t) override {}
  int nearest(const Config&, std::int64_t, int*, BallLookup*) override {
    throw std::logic_error(lookup_error());
  }
  void ball_lookup(const BallLookup&) override { throw std::logic_error(lookup_error()); }
  std::vector<int> neighborhood(const Config&, double, std::int64_t, int*) override {
    throw std::logic_error(lookup_error());
  }
  bool insert(int) override { return true; }

 private:
  std::string lookup_error() const {
    return std::string(name()) +
           ": a grid lookup reached the engine of a design without a node grid (the Neighbor "
           "Search variant searches through the engine but has no grid technique)";
  }
};

}  // namespace

std::unique_ptr<GridEngineIf> make_no_grid_engine(const char* name, BuildContext& ctx) {
  return std::make_unique<NoGridEngine>(name, ctx);
}

}  // namespace scalempa
