#include "models/planning/rrt_star.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "models/planning/index/brute_force_index.h"
#include "models/planning/rrt_kernel.h"

namespace scalempa {

RrtStarPlanner::RrtStarPlanner(const PlannerConfig& config, const Robot& robot, int batch_size,
                               IndexFactory make_index, CheckerFactory make_checker)
    : config_(config),
      robot_(robot),
      batch_size_(batch_size),
      make_index_(std::move(make_index)),
      make_checker_(std::move(make_checker)) {}

double RrtStarPlanner::near_radius(const PlannerConfig& config, int n, int d) {
  const double nn = std::max(2, n);
  return std::min(config.gamma() * std::pow(std::log(nn) / nn, 1.0 / d), config.radius_max());
}

Config RrtStarPlanner::steer(const Config& from, const Config& to, double stride) {
  const Config delta = to - from;
  const double d = delta.norm();
  if (d <= stride) return to;
  return from + (stride / d) * delta;
}

PlanResult RrtStarPlanner::plan(const Task& task, const PlanOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanStats st;
  RrtKernel k(config_, robot_, task, batch_size_, st);
  std::unique_ptr<CollisionChecker> checker = make_checker_(task.obstacles, k.deadline());
  std::unique_ptr<NeighborIndex> index = make_index_(k.tree());
  if (checker->timed_out())
    k.report_time_limit();
  else if (!checker->ready() || !index->insert(0, st))
    k.report_memory_full();
  const MotionCheck free = [&](const Config& a, const Config& b) {
    return checker->motion_free(a, b, st);
  };
  const ExplorationTree& tree = k.tree();
  const int depth = k.speculation_depth();

  // A batch between its front and its back (see rrt_kernel.h for the order).
  struct InFlight {
    std::vector<Candidate> batch;
    int drawn = 0;
    std::int64_t sat_before = 0, dist_before = 0;
  };
  std::deque<InFlight> in_flight;
  std::vector<int> near;
  // Steps 2-4 and set_near for a batch's samples, against its view (the whole tree now: a
  // front runs before the backs of the D - 1 batches before it; a replay once they ran).
  const auto look_up = [&](std::vector<Candidate>& batch, double radius) {
    for (Candidate& c : batch) {
      const int nearest = index->nearest(c.x_rand, st);
      if (options.nn_check) {
        PlanStats unseen;  // the check is not the planner's work
        const double exact =
            (tree.q(BruteForceIndex(tree).nearest(c.x_rand, unseen)) - c.x_rand).norm();
        const double found = (tree.q(nearest) - c.x_rand).norm();
        ++st.nn_checked;
        const double increase = exact > 0 ? (found - exact) / exact : 0.0;
        if (found <= exact + 1e-12)
          ++st.nn_exact;
        else
          st.nn_mismatch_increase.add(increase);
        st.nn_distance_increase.add(increase);
      }
      k.steer(c, nearest);
    }
    k.deduplicate(batch);
    for (Candidate& c : batch) {
      if (c.alive && !free(tree.q(c.nearest), c.x_new)) c.alive = false;
    }
    for (Candidate& c : batch) {
      if (!c.alive) continue;
      index->near(c.x_new, radius, near, st);
      k.set_near(c, near);
    }
  };
  for (;;) {
    const bool more = !k.finished();
    if (more) {
      InFlight f;
      f.sat_before = st.sat_tests;
      f.dist_before = st.distance_evals;
      index->begin_batch(st);
      const BatchView& view = k.begin_batch();
      f.batch = k.draw_batch(&f.drawn);
      look_up(f.batch, view.radius);
      in_flight.push_back(std::move(f));
    }
    if (in_flight.empty()) break;
    if (more && static_cast<int>(in_flight.size()) < depth) continue;
    // A full memory discards the batches still in flight (their samples stay counted).
    if (k.memory_full()) break;
    // Back of the oldest batch: on the tree as committed through the batch before it.
    InFlight& b = in_flight.front();
    if (k.reexecutes() && k.revalidate(b.batch)) {
      const std::int64_t batch = b.batch.front().batch;
      index->replay_batch(batch);
      look_up(b.batch, k.view(batch).radius);
    }
    for (Candidate& c : b.batch) {
      if (!c.alive) continue;
      k.choose_parent(c, free);
      k.propose_rewires(c, free);
    }
    for (Candidate& c : b.batch) {
      if (!c.alive) continue;
      const int id = k.add_node(c);
      if (id < 0 || !index->insert(id, st)) {
        k.report_memory_full();
        break;
      }
      k.apply_rewires(c);
      if (k.near_goal(c)) k.connect_goal(c, free(c.x_new, k.task().goal));
    }
    k.end_batch(b.drawn, b.sat_before, b.dist_before, options.record_batches);
    in_flight.pop_front();
  }
  index->finish(st);
  checker->finish(st);
  return k.result(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace scalempa
