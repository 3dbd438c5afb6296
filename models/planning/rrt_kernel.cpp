#include "models/planning/rrt_kernel.h"

#include <algorithm>
#include <cmath>

#include "models/grid/cell_key.h"
#include "models/planning/rrt_star.h"
#include "models/util/rng.h"

namespace scalempa {
namespace {

// Cost improvements smaller than this are not worth a rewire (and keep round-off from causing
// rewiring back and forth).
constexpr double kCostEps = 1e-9;

}  // namespace

RrtKernel::RrtKernel(const PlannerConfig& config, const Robot& robot, const Task& task,
                     int batch_size, PlanStats& stats)
    : config_(config),
      robot_(robot),
      task_(task),
      batch_size_(batch_size),
      stats_(stats),
      stream_(robot, task.goal, config.goal_bias,
              derive_seed(static_cast<std::uint64_t>(config.seed),
                          static_cast<std::uint64_t>(task.id))),
      origin_(robot.lower()),
      filter_cell_(config.node_grid.cell(config.stride)) {
  tree_.add(task.start, -1, 0);
  if (config.time_limit_s > 0) {
    has_deadline_ = true;
    deadline_ = std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(config.time_limit_s));
  }
}

bool RrtKernel::finished() const {
  if (memory_full_ || stats_.iterations >= config_.max_iterations || timed_out_) return true;
  if (has_deadline_ && std::chrono::steady_clock::now() >= deadline_) {
    timed_out_ = true;
    return true;
  }
  return first_solution_ >= 0 && stats_.iterations - first_solution_ >= config_.refine_iterations;
}

void RrtKernel::begin_batch() {
  ++stats_.batches;
  rewired_.clear();
  radius_ = RrtStarPlanner::near_radius(config_, tree_.size(), robot_.dof());
}

bool RrtKernel::same_filter_cell(const Config& a, const Config& b) const {
  return cell_of(a, origin_, filter_cell_) == cell_of(b, origin_, filter_cell_);
}

std::vector<Candidate> RrtKernel::draw_batch(int* drawn) {
  std::vector<Candidate> batch;
  *drawn = 0;
  for (int i = 0; i < batch_size_ && stats_.iterations < config_.max_iterations; ++i) {
    Candidate c;
    c.x_rand = stream_.next();
    ++stats_.iterations;
    ++*drawn;
    bool rejected = false;
    if (batch_size_ > 1) {
      for (const Candidate& o : batch) {
        if (same_filter_cell(o.x_rand, c.x_rand) ||
            (o.x_rand - c.x_rand).norm() < config_.filter_distance()) {
          rejected = true;
          break;
        }
      }
    }
    if (rejected) {
      ++stats_.filtered_samples;
      continue;
    }
    c.index = static_cast<int>(batch.size());
    batch.push_back(std::move(c));
  }
  return batch;
}

void RrtKernel::steer(Candidate& c, int nearest) {
  c.nearest = nearest;
  c.x_new = RrtStarPlanner::steer(tree_.q(nearest), c.x_rand, config_.stride);
  if ((c.x_new - tree_.q(nearest)).norm() < 1e-12) c.alive = false;
}

void RrtKernel::deduplicate(std::vector<Candidate>& batch) {
  if (batch_size_ <= 1) return;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (!batch[i].alive) continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (batch[j].alive && same_filter_cell(batch[j].x_new, batch[i].x_new)) {
        batch[i].alive = false;
        ++stats_.deduplicated;
        break;
      }
    }
  }
}

void RrtKernel::set_near(Candidate& c, std::vector<int> near) {
  c.near = std::move(near);
  c.near_distance.clear();
  for (int k : c.near) c.near_distance.push_back((tree_.q(k) - c.x_new).norm());
}

void RrtKernel::choose_parent(Candidate& c, const MotionCheck& free) {
  std::vector<std::pair<double, int>> order;
  bool has_nearest = false;
  for (std::size_t k = 0; k < c.near.size(); ++k) {
    order.emplace_back(tree_.cost(c.near[k]) + c.near_distance[k], c.near[k]);
    has_nearest |= c.near[k] == c.nearest;
  }
  if (!has_nearest)
    order.emplace_back(tree_.cost(c.nearest) + (tree_.q(c.nearest) - c.x_new).norm(), c.nearest);
  std::sort(order.begin(), order.end());
  for (const auto& [cost, id] : order) {
    // x_nearest's motion was checked in step 4.
    if (id == c.nearest || free(tree_.q(id), c.x_new)) {
      c.parent = id;
      c.cost = cost;
      return;
    }
  }
}

std::vector<int> RrtKernel::rewire_gains(const Candidate& c) const {
  std::vector<int> gains;
  for (std::size_t k = 0; k < c.near.size(); ++k) {
    const int id = c.near[k];
    if (id != c.parent && c.cost + c.near_distance[k] < tree_.cost(id) - kCostEps)
      gains.push_back(id);
  }
  return gains;
}

void RrtKernel::propose_rewires(Candidate& c, const MotionCheck& free) {
  c.rewires.clear();
  for (int id : rewire_gains(c)) {
    if (free(c.x_new, tree_.q(id))) c.rewires.push_back(id);
  }
}

int RrtKernel::add_node(Candidate& c) {
  c.node = tree_.add(c.x_new, c.parent, c.cost);
  return c.node;
}

int RrtKernel::apply_rewires(Candidate& c) {
  int updated = 0;
  for (int k : c.rewires) {
    const double d = (tree_.q(k) - c.x_new).norm();
    if (rewired_.count(k) || tree_.is_ancestor(k, c.node) ||
        !(tree_.cost(c.node) + d < tree_.cost(k) - kCostEps)) {
      ++stats_.rewire_conflicts;
      continue;
    }
    updated += tree_.reparent(k, c.node, d);
    rewired_.insert(k);
    ++stats_.rewires;
  }
  return updated;
}

bool RrtKernel::near_goal(const Candidate& c) const {
  return (c.x_new - task_.goal).norm() <= config_.tolerance();
}

void RrtKernel::connect_goal(Candidate& c, bool motion_free) {
  if (!motion_free) return;
  goal_nodes_.push_back(c.node);
  if (first_solution_ < 0) first_solution_ = stats_.iterations;
}

void RrtKernel::end_batch(int drawn, std::int64_t sat_before, std::int64_t dist_before,
                          bool record) {
  if (record) {
    stats_.per_batch.push_back({stats_.batches - 1, drawn, stats_.sat_tests - sat_before,
                                stats_.distance_evals - dist_before});
  }
}

PlanResult RrtKernel::result(double wall_ms) const {
  PlanResult r;
  r.task_id = task_.id;
  int best = -1;
  double best_cost = 0;
  for (int g : goal_nodes_) {
    const double cost = tree_.cost(g) + (tree_.q(g) - task_.goal).norm();
    if (best < 0 || cost < best_cost) {
      best = g;
      best_cost = cost;
    }
  }
  r.success = best >= 0;
  r.termination = memory_full_ ? "memory_full"
                  : timed_out_ ? "time_limit"
                  : r.success  ? "solved"
                               : "iteration_cap";
  if (r.success) {
    for (int id : tree_.path_to(best)) r.path.push_back(tree_.q(id));
    if ((tree_.q(best) - task_.goal).norm() > 0) r.path.push_back(task_.goal);
    r.path_cost = best_cost;
  }
  r.iterations = stats_.iterations;
  r.first_solution_iteration = first_solution_;
  r.nodes = tree_.size();
  r.wall_ms = wall_ms;
  r.stats = stats_;
  r.tree_q.reserve(static_cast<std::size_t>(tree_.size()));
  for (int i = 0; i < tree_.size(); ++i) {
    r.tree_q.push_back(tree_.q(i));
    r.tree_parent.push_back(tree_.parent(i));
  }
  return r;
}

}  // namespace scalempa
