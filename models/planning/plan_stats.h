#pragma once
// What planners measure while they plan, per task and merged over a task set. The neighbour
// index and the collision checker record into it; nothing here changes what is planned.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/planning/distribution.h"
#include "models/util/stat_table.h"

namespace scalempa {

// Work in one batch (one iteration for a sequential planner): the paper's Fig. 12 series.
struct BatchWork {
  std::int64_t batch = 0;
  int samples = 0;
  std::int64_t sat_tests = 0;
  std::int64_t distance_evals = 0;
};

// Statistics are declared in plan_stats.cpp (PlanStats::table()): a new one is a member here
// plus one row there.
struct PlanStats {
  // Neighbour search.
  std::int64_t nn_queries = 0;
  std::int64_t nn_hits = 0;       // the query's (clamped) cell held nodes
  IntDistribution visited_cells;  // cells probed per nearest query
  // The accelerator model only (run --lookup-cycles): each nearest lookup's cycles in the Grid
  // Search Engine, from its call to its last cell's data (address unit, probes, port waits).
  IntDistribution nn_lookup_cycles;
  // node_grid.nn_search "ball" only: cells its ball phase read per nearest query, the
  // cell-to-query bounds it computed, and the lookups nn_ball_cells stopped short.
  IntDistribution nn_ball_cells;
  IntDistribution nn_ball_queue;  // the most cells waiting in its walk's queue, per query
  std::int64_t nn_ball_bounds = 0;
  std::int64_t nn_ball_capped = 0;
  std::int64_t nn_ball_dropped = 0;      // cells its full queue dropped
  IntDistribution probe_depth;           // Grid Memory entries read per hash access (node grid)
  IntDistribution obstacle_probe_depth;  // same, obstacle grid
  std::int64_t linked_hops = 0;
  std::int64_t distance_evals = 0;
  // MBR-tree index only (reported when it ran): MBR bounds evaluated (query to box distances)
  // and records read per query.
  std::int64_t bound_evals = 0;
  IntDistribution index_records;
  // Collision checking.
  std::int64_t motions_checked = 0;
  // Parent checks the accelerator issued ahead of the parent it found, in parallel (Sec.
  // IV-C2), which the one-by-one software planner never makes (not in motions_checked; their
  // check points and SAT tests are in the counts below).
  std::int64_t speculative_motions = 0;
  std::int64_t check_points = 0;
  std::int64_t sat_tests = 0;
  IntDistribution sat_candidates_per_obb;  // per robot OBB per check point
  // Box tests before SAT (reported when made): entry MBRs of the obstacle MBR-tree, or (grid,
  // obstacle_grid.aabb_test) collected obstacles' AABBs, tested against robot OBBs' AABBs; and
  // the MBR-tree's nodes read per robot OBB.
  std::int64_t obstacle_box_tests = 0;
  IntDistribution obstacle_records;
  // Iterations and tree updates.
  std::int64_t iterations = 0;
  std::int64_t batches = 0;
  std::int64_t filtered_samples = 0;  // rejected by the sample filter
  std::int64_t deduplicated = 0;      // x_new dropped: same cell as an earlier one in the batch
  std::int64_t rewires = 0;
  std::int64_t rewire_conflicts = 0;  // speculative rewires discarded by the commit protocol
  std::int64_t folds = 0;             // coarse grid levels folded into finer ones
  // Correctness-ensured speculation only (reported when it ran): (node, sample) pairs compared
  // to find stale fronts, and the batches and samples whose fronts ran again.
  std::int64_t stale_checks = 0;
  std::int64_t replayed_batches = 0;
  std::int64_t replayed_samples = 0;
  // Memory.
  double load_factor = 0;  // node Grid Memory, occupied / entries, at the end (max over tasks)
  double obstacle_load_factor = 0;  // obstacle Grid Memory, the same
  double memory_kb_hashed = 0;      // node + obstacle hash grids as configured
  double memory_kb_dense = 0;       // the same grids stored densely over the whole space
  // --nn-check only: the exact nearest neighbour computed on the side.
  std::int64_t nn_checked = 0;
  std::int64_t nn_exact = 0;
  RealDistribution nn_distance_increase;  // (d_found - d_exact) / d_exact, per query
  // The same over the queries that missed the exact nearest only (the paper's Table II figure:
  // "the remaining mismatches increase the distance by 1.2% on average").
  RealDistribution nn_mismatch_increase;

  std::vector<BatchWork> per_batch;  // filled only when requested

  // Every statistic above declared once (name, unit, merge rule, description): merge, to_json,
  // the CSV (plan --csv-dir) and the text lines come from it. per_batch is not in it.
  static const StatTable<PlanStats>& table();
  // The text summary's lines about these statistics ({name}: see StatTable::write_text).
  static const std::vector<std::string>& text_lines();
  void merge(const PlanStats& o);
  nlohmann::ordered_json to_json() const;
};

}  // namespace scalempa
