// Collision check with no obstacle grid (T3 off, the ablation baseline): every obstacle is a
// SAT candidate for every link OBB. It links no Obstacle Hash-grid Memory, so the design built
// with it has none.
#include <numeric>

#include "modules/collision_check/collision_check_module.h"

namespace scalempa {
namespace {

class BruteCollisionCheck : public CollisionCheckModule {
 public:
  using CollisionCheckModule::CollisionCheckModule;

 protected:
  void gather(Point& p, int) override {
    std::vector<int> all(task().task.obstacles.size());
    std::iota(all.begin(), all.end(), 0);
    p.candidates.assign(p.links.size(), all);
  }
};

}  // namespace

std::unique_ptr<CollisionCheckIf> make_brute_collision_check(const char* name, BuildContext& ctx) {
  return std::make_unique<BruteCollisionCheck>(name, ctx);
}

}  // namespace scalempa
