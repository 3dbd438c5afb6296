// Neighbor Search through the Multi-resolution Grid Search Engine (the paper's design, T2 on).
#include "modules/neighbor_search/neighbor_search_module.h"

namespace scalempa {
namespace {

class GridNeighborSearch : public NeighborSearchModule {
 public:
  using NeighborSearchModule::NeighborSearchModule;

 protected:
  Found find(const SearchJob& job) override {
    const Candidate& c = job.candidate;
    Found f;
    if (job.kind == SearchJob::kNearest) {
      f.nearest = engine->nearest(c.x_rand, c.batch, &f.candidates, &f.ball);
    } else {
      const double r = task().kernel.view(c.batch).radius;
      f.near = engine->neighborhood(c.x_new, r, c.batch, &f.candidates);
    }
    return f;
  }
};

}  // namespace

std::unique_ptr<NeighborSearchIf> make_grid_neighbor_search(const char* name, BuildContext& ctx) {
  return std::make_unique<GridNeighborSearch>(name, ctx);
}

}  // namespace scalempa
