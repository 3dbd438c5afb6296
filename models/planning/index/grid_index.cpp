#include "models/planning/index/grid_index.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace scalempa {

int nearest_of(const ExplorationTree& tree, const std::vector<std::uint32_t>& candidates,
               const Config& q) {
  int best = -1;
  double best_d = 0;
  for (std::uint32_t c : candidates) {
    const int id = static_cast<int>(c);
    const double d = (tree.q(id) - q).squaredNorm();
    if (best < 0 || d < best_d || (d == best_d && id < best)) {
      best = id;
      best_d = d;
    }
  }
  return best;
}

GridIndex::GridIndex(const ExplorationTree& tree, const Robot& robot, const PlannerConfig& config)
    : tree_(tree),
      grid_(robot.lower(), robot.upper(), config.node_grid, config.stride,
            config.features.multi_resolution, config.features.hashing),
      depth_(std::max(1, config.speculation_depth)) {}

void GridIndex::record(const GridLookup& lookup, PlanStats& stats) const {
  for (const CellAccess& a : lookup.accesses) {
    stats.probe_depth.add(a.cost.probes);
    stats.linked_hops += a.cost.hops;
  }
  // The counted cells' hops (their probes are in no hash access's depth: they were not listed).
  stats.linked_hops += lookup.unlisted.hops;
  stats.distance_evals += static_cast<std::int64_t>(lookup.candidates.size());
}

bool GridIndex::insert(int id, PlanStats& stats) {
  accesses_.clear();
  const bool ok = grid_.insert(static_cast<std::uint32_t>(id), tree_.q(id), &accesses_);
  for (const CellAccess& a : accesses_) {
    stats.probe_depth.add(a.cost.probes);
    stats.linked_hops += a.cost.hops;
  }
  return ok;
}

void GridIndex::begin_batch(PlanStats& stats) {
  fold_ = MemoryCost{};
  // Batch k begins once batch k - D is committed: the D - 1 batches before it may still look up.
  if (static_cast<int>(views_.size()) == depth_) {
    views_.pop_front();
    ++first_view_;
  }
  int in_use = -1;
  for (const GridView& v : views_) in_use = std::max(in_use, v.level);
  stats.folds += grid_.select_level(&fold_, in_use);
  views_.push_back(grid_.view());
}

const GridView& GridIndex::batch_view(std::int64_t batch) const {
  const std::int64_t k = batch - first_view_;
  if (k < 0 || k >= static_cast<std::int64_t>(views_.size()))
    throw std::logic_error("GridIndex: no view of batch " + std::to_string(batch) +
                           " (batches in flight are at most speculation_depth)");
  return views_[static_cast<std::size_t>(k)];
}

void GridIndex::replay_batch(std::int64_t batch) {
  batch_view(batch);  // throws if the batch is not in flight
  views_[static_cast<std::size_t>(batch - first_view_)] = grid_.view();
}

int GridIndex::nearest(const Config& q, PlanStats& stats) {
  return nearest(q, grid_.view(), stats);
}

void GridIndex::near(const Config& q, double r, std::vector<int>& out, PlanStats& stats) {
  near(q, r, grid_.view(), out, stats);
}

int GridIndex::nearest(const Config& q, const GridView& view, PlanStats& stats) {
  grid_.nearest_candidates(q, view, lookup_);
  ++stats.nn_queries;
  if (lookup_.hit) ++stats.nn_hits;
  // Every cell the hardware probes, the ones past the host's enumeration budget included.
  stats.visited_cells.add(lookup_.cells_probed());
  if (grid_.ball()) {
    const BallPhase& b = lookup_.ball;
    stats.nn_ball_cells.add(
        b.ran ? static_cast<std::int64_t>(lookup_.accesses.size() - b.first_access) : 0);
    stats.nn_ball_queue.add(b.open_peak);
    stats.nn_ball_bounds += b.bounds;
    if (b.capped) ++stats.nn_ball_capped;
    stats.nn_ball_dropped += b.dropped;
  }
  record(lookup_, stats);
  return nearest_of(tree_, lookup_.candidates, q);
}

void GridIndex::near(const Config& q, double r, const GridView& view, std::vector<int>& out,
                     PlanStats& stats) {
  grid_.range_candidates(q, r, view, lookup_);
  record(lookup_, stats);
  out.clear();
  for (std::uint32_t c : lookup_.candidates) {
    const int id = static_cast<int>(c);
    if ((tree_.q(id) - q).squaredNorm() <= r * r) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
}

void GridIndex::finish(PlanStats& stats) const {
  stats.load_factor = std::max(stats.load_factor, grid_.load_factor());
  stats.memory_kb_hashed += grid_.hashed_kb();
  stats.memory_kb_dense += grid_.dense_kb();
}

}  // namespace scalempa
