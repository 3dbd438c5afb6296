// Neighbor Search with no index (T2 off, the ablation baseline): every query compares every
// node of the tree, read from the Exploration Tree Memory.
#include "models/planning/index/brute_force_index.h"
#include "modules/neighbor_search/neighbor_search_module.h"

namespace scalempa {
namespace {

class BruteNeighborSearch : public NeighborSearchModule {
 public:
  using NeighborSearchModule::NeighborSearchModule;

 protected:
  Found find(const SearchJob& job) override {
    TaskContext& t = task();
    const Candidate& c = job.candidate;
    BruteForceIndex index(t.kernel.tree());
    // The batch sees the nodes committed before it began (later ones may be in the memory).
    const BatchView& view = t.kernel.view(c.batch);
    Found f;
    f.candidates = view.visible;
    if (job.kind == SearchJob::kNearest) {
      f.nearest = index.nearest(c.x_rand, view.visible, t.stats);
    } else {
      index.near(c.x_new, view.radius, view.visible, f.near, t.stats);
    }
    return f;
  }
};

}  // namespace

std::unique_ptr<NeighborSearchIf> make_brute_neighbor_search(const char* name, BuildContext& ctx) {
  return std::make_unique<BruteNeighborSearch>(name, ctx);
}

}  // namespace scalempa
