#include "models/planning/rrt_kernel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "models/grid/cell_key.h"
#include "models/planning/rrt_star.h"
#include "models/util/rng.h"

namespace scalempa {
namespace {

// Cost improvements smaller than this are not worth a rewire (and keep round-off from causing
// rewiring back and forth).
constexpr double kCostEps = 1e-9;

std::optional<ConfigWords> words_of(const PlannerConfig& config, const Robot& robot) {
  if (!config.datapath.fixed()) return std::nullopt;
  return ConfigWords(robot, config.datapath.bits);
}

Task task_on_words(Task task, const std::optional<ConfigWords>& words) {
  if (words) {
    task.start = words->round(task.start);
    task.goal = words->round(task.goal);
  }
  return task;
}

}  // namespace

RrtKernel::RrtKernel(const PlannerConfig& config, const Robot& robot, const Task& task,
                     int batch_size, PlanStats& stats)
    : config_(config),
      robot_(robot),
      words_(words_of(config, robot)),
      task_(task_on_words(task, words_)),
      batch_size_(batch_size),
      stats_(stats),
      stream_(
          robot, task_.goal, config.goal_bias,
          derive_seed(static_cast<std::uint64_t>(config.seed), static_cast<std::uint64_t>(task.id)),
          config.lfsr_sampler(), batch_size),
      origin_(robot.lower()),
      filter_cell_(config.node_grid.cell(config.stride)),
      depth_(std::max(1, config.speculation_depth)),
      reexecute_(config.reexecute_stale),
      capacity_(config.tree_capacity),
      deadline_(config.time_limit_s) {
  tree_.add(task_.start, -1, 0);
}

// The samples of every batch begun: with speculation a begun batch may not have drawn yet, but
// how many it draws is fixed (N, or what max_iterations leaves), so this is the count the
// software order sees. (A caller that draws without beginning batches counts its draws.)
std::int64_t RrtKernel::samples_begun() const {
  return std::max(planned_, stats_.iterations);
}

bool RrtKernel::finished() const {
  const std::int64_t samples = samples_begun();
  if (memory_full_ || samples >= config_.max_iterations || timed_out_) return true;
  if (deadline_.passed()) {
    timed_out_ = true;
    return true;
  }
  // A budget run ends at max_iterations only: it refines whatever it has found.
  if (config_.budget()) return false;
  return first_solution_ >= 0 && samples - first_solution_ >= config_.refine_iterations;
}

const BatchView& RrtKernel::begin_batch() {
  ++stats_.batches;
  BatchView v;
  v.batch = next_batch_++;
  v.visible = tree_.size();
  v.radius = RrtStarPlanner::near_radius(config_, v.visible, robot_.dof());
  planned_ += std::max<std::int64_t>(
      0, std::min<std::int64_t>(batch_size_, config_.max_iterations - planned_));
  views_.push_back(v);
  return views_.back();
}

const BatchView& RrtKernel::view(std::int64_t batch) const {
  const std::int64_t k = views_.empty() ? -1 : batch - views_.front().batch;
  if (k < 0 || k >= static_cast<std::int64_t>(views_.size()))
    throw std::logic_error("RrtKernel: batch " + std::to_string(batch) + " is not in flight");
  return views_[static_cast<std::size_t>(k)];
}

bool RrtKernel::same_filter_cell(const Config& a, const Config& b) const {
  return cell_of(a, origin_, filter_cell_) == cell_of(b, origin_, filter_cell_);
}

std::vector<Candidate> RrtKernel::draw_batch(int* drawn) {
  std::vector<Candidate> batch;
  *drawn = 0;
  for (int i = 0; i < batch_size_ && stats_.iterations < config_.max_iterations; ++i) {
    Candidate c;
    c.x_rand = on_words(stream_.next());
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
    c.batch = next_draw_;
    c.index = static_cast<int>(batch.size());
    batch.push_back(std::move(c));
  }
  ++next_draw_;
  return batch;
}

void RrtKernel::steer(Candidate& c, int nearest) {
  c.nearest = nearest;
  c.x_new = on_words(RrtStarPlanner::steer(tree_.q(nearest), c.x_rand, config_.stride));
  if ((c.x_new - tree_.q(nearest)).norm() < 1e-12) c.alive = false;
}

void RrtKernel::deduplicate(std::vector<Candidate>& batch) {
  for (std::size_t i = 0; i < batch.size(); ++i) deduplicate_one(batch, i, batch[i]);
}

int RrtKernel::deduplicate_one(const std::vector<Candidate>& earlier, std::size_t n, Candidate& c) {
  if (batch_size_ <= 1 || !c.alive) return 0;
  for (std::size_t j = 0; j < n; ++j) {
    if (earlier[j].alive && same_filter_cell(earlier[j].x_new, c.x_new)) {
      c.alive = false;
      ++stats_.deduplicated;
      return static_cast<int>(j + 1);
    }
  }
  return static_cast<int>(n);
}

void RrtKernel::set_near(Candidate& c, std::vector<int> near) {
  c.near = std::move(near);
  c.near_distance.clear();
  for (int k : c.near) c.near_distance.push_back(edge(tree_.q(k), c.x_new));
}

bool RrtKernel::revalidate(std::vector<Candidate>& batch) {
  if (batch.empty()) return false;
  BatchView& v = views_[static_cast<std::size_t>(batch.front().batch - views_.front().batch)];
  const int size = tree_.size();
  const double r = RrtStarPlanner::near_radius(config_, size, robot_.dof());
  bool stale = false;
  for (const Candidate& c : batch) {
    // Every pair is compared (the hardware streams the new nodes past every candidate).
    const double nearest_d2 = (tree_.q(c.nearest) - c.x_rand).squaredNorm();
    for (int id = v.visible; id < size; ++id) {
      ++stats_.stale_checks;
      stale |= (tree_.q(id) - c.x_rand).squaredNorm() < nearest_d2;
      if (!c.alive) continue;
      ++stats_.stale_checks;
      stale |= (tree_.q(id) - c.x_new).squaredNorm() <= r * r;
    }
  }
  v.visible = size;
  v.radius = r;
  if (!stale) {
    // The index's own test (squared distances against r^2), so cutting equals searching anew.
    for (Candidate& c : batch) {
      std::vector<int> kept;
      for (int id : c.near) {
        if ((tree_.q(id) - c.x_new).squaredNorm() <= r * r) kept.push_back(id);
      }
      if (kept.size() != c.near.size()) set_near(c, std::move(kept));
    }
    return false;
  }
  ++stats_.replayed_batches;
  stats_.replayed_samples += static_cast<std::int64_t>(batch.size());
  for (Candidate& c : batch) {
    Candidate sample;
    sample.batch = c.batch;
    sample.index = c.index;
    sample.x_rand = c.x_rand;
    c = std::move(sample);
  }
  return true;
}

std::vector<ParentOption> RrtKernel::parent_options(const Candidate& c) const {
  std::vector<std::pair<double, int>> order;
  bool has_nearest = false;
  for (std::size_t k = 0; k < c.near.size(); ++k) {
    order.emplace_back(tree_.cost(c.near[k]) + c.near_distance[k], c.near[k]);
    has_nearest |= c.near[k] == c.nearest;
  }
  if (!has_nearest)
    order.emplace_back(tree_.cost(c.nearest) + edge(tree_.q(c.nearest), c.x_new), c.nearest);
  std::sort(order.begin(), order.end());
  std::vector<ParentOption> options;
  for (const auto& [cost, id] : order) {
    // x_nearest's motion was checked in step 4: the search never goes past it.
    options.push_back({cost, id, id == c.nearest});
    if (id == c.nearest) break;
  }
  return options;
}

void RrtKernel::take_parent(Candidate& c, const ParentOption& parent) const {
  c.parent = parent.id;
  c.cost = parent.cost;
}

void RrtKernel::choose_parent(Candidate& c, const MotionCheck& free) {
  for (const ParentOption& o : parent_options(c)) {
    if (o.known_free || free(tree_.q(o.id), c.x_new)) {
      take_parent(c, o);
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
  if (capacity_ > 0 && tree_.size() >= capacity_) {
    memory_full_ = true;  // the Exploration Tree Memory holds no more nodes
    return -1;
  }
  // An earlier commit of this batch may have rewired the parent's branch since choose_parent:
  // the cost is the parent's as it is now. (Bit-identical to c.cost when nothing changed: the
  // edge is computed as parent_options computed it.)
  c.cost = tree_.cost(c.parent) + edge(tree_.q(c.parent), c.x_new);
  c.node = tree_.add(c.x_new, c.parent, c.cost);
  return c.node;
}

int RrtKernel::apply_rewires(Candidate& c) {
  // The commit protocol's conflict set is per batch: among one batch's rewires of a node only
  // the earliest valid one commits (the others are discarded, not re-run).
  if (c.batch != rewired_batch_) {
    rewired_.clear();
    rewired_batch_ = c.batch;
  }
  int updated = 0;
  for (int k : c.rewires) {
    const double d = edge(tree_.q(k), c.x_new);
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
  if (first_solution_ < 0) first_solution_ = samples_begun();
}

void RrtKernel::end_batch(int drawn, std::int64_t sat_before, std::int64_t dist_before,
                          bool record) {
  const std::int64_t batch = views_.empty() ? stats_.batches - 1 : views_.front().batch;
  if (!views_.empty()) views_.pop_front();
  if (record) {
    stats_.per_batch.push_back(
        {batch, drawn, stats_.sat_tests - sat_before, stats_.distance_evals - dist_before});
  }
}

PlanResult RrtKernel::result(double wall_ms) const {
  PlanResult r;
  r.task_id = task_.id;
  int best = -1;
  double best_cost = 0;
  for (int g : goal_nodes_) {
    const double cost = tree_.cost(g) + edge(tree_.q(g), task_.goal);
    if (best < 0 || cost < best_cost) {
      best = g;
      best_cost = cost;
    }
  }
  r.success = best >= 0;
  // A budget run that drew its whole budget ends `budget`, solved or not (r.success says).
  r.termination = memory_full_       ? "memory_full"
                  : timed_out_       ? "time_limit"
                  : config_.budget() ? "budget"
                  : r.success        ? "solved"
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
