#include "models/planning/plan_stats.h"

namespace scalempa {
namespace {

using D = StatDecl<PlanStats>;
using S = PlanStats;

double ratio(std::int64_t a, std::int64_t b) {
  return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
}

// The statistics reported only when the part that counts them ran.
bool box_tests_ran(const S& s) {
  return s.obstacle_box_tests > 0;
}
bool obstacle_tree_ran(const S& s) {
  return s.obstacle_records.count() > 0;
}
bool mbr_index_ran(const S& s) {
  return s.index_records.count() > 0;
}
bool reexecution_ran(const S& s) {
  return s.stale_checks > 0 || s.replayed_batches > 0;
}
bool nn_check_ran(const S& s) {
  return s.nn_checked > 0;
}
bool ball_ran(const S& s) {
  return s.nn_ball_cells.count() > 0;
}
bool lookup_cycles_ran(const S& s) {
  return s.nn_lookup_cycles.count() > 0;
}

}  // namespace

// In the order of the report's `stats` object. A new statistic: its member in plan_stats.h and
// one row here.
const StatTable<PlanStats>& PlanStats::table() {
  static const StatTable<PlanStats> t({
      D(
          "grid_hit_rate", "ratio", StatMerge::kDerived,
          +[](const S& s) { return ratio(s.nn_hits, s.nn_queries); },
          "nearest queries whose (clamped) cell held nodes, of all nearest queries"),
      D("nn_hits", "queries", StatMerge::kSum, &S::nn_hits,
        "nearest queries whose (clamped) cell held nodes")
          .shown(StatShown::kCsvOnly),
      D("visited_cells", "cells", StatMerge::kDistribution, &S::visited_cells,
        "cells probed per nearest query (those past the host's enumeration budget included)"),
      D("nn_lookup_cycles", "cycles", StatMerge::kDistribution, &S::nn_lookup_cycles,
        "run --lookup-cycles: each nearest lookup's cycles in the Grid Search Engine")
          .when(lookup_cycles_ran),
      D("nn_ball_cells", "cells", StatMerge::kDistribution, &S::nn_ball_cells,
        "nn_search ball: cells read after the first ring, per nearest query")
          .when(ball_ran),
      D("nn_ball_queue", "cells", StatMerge::kDistribution, &S::nn_ball_queue,
        "nn_search ball: the most cells waiting in its walk's queue at once, per nearest query")
          .when(ball_ran),
      D("nn_ball_bounds", "bounds", StatMerge::kSum, &S::nn_ball_bounds,
        "nn_search ball: cell-to-query distance bounds computed")
          .when(ball_ran),
      D("nn_ball_capped", "queries", StatMerge::kSum, &S::nn_ball_capped,
        "nn_search ball: nearest queries nn_ball_cells stopped before the bound did")
          .when(ball_ran),
      D("nn_ball_dropped", "cells", StatMerge::kSum, &S::nn_ball_dropped,
        "nn_search ball: cells dropped from its full queue (nn_ball_queue)")
          .when(ball_ran),
      D("probe_depth", "entries", StatMerge::kDistribution, &S::probe_depth,
        "node Grid Memory entries read per hash access"),
      D("obstacle_probe_depth", "entries", StatMerge::kDistribution, &S::obstacle_probe_depth,
        "obstacle Grid Memory entries read per hash access"),
      D("load_factor", "ratio", StatMerge::kMax, &S::load_factor,
        "node Grid Memory occupied / entries at the end of a task"),
      D("obstacle_load_factor", "ratio", StatMerge::kMax, &S::obstacle_load_factor,
        "obstacle Grid Memory occupied / entries"),
      D("memory_kb_hashed", "KB", StatMerge::kMax, &S::memory_kb_hashed,
        "node and obstacle hash grids as configured")
          .in_group("memory_kb", "hashed"),
      D("memory_kb_dense", "KB", StatMerge::kMax, &S::memory_kb_dense,
        "the same grids stored densely over the whole space")
          .in_group("memory_kb", "dense"),
      D("sat_candidates_per_obb", "obstacles", StatMerge::kDistribution, &S::sat_candidates_per_obb,
        "SAT candidates per robot OBB per check point"),
      D(
          "rewire_rate", "ratio", StatMerge::kDerived,
          +[](const S& s) { return ratio(s.rewires, s.iterations); }, "rewires per iteration"),
      D("rewires", "rewires", StatMerge::kSum, &S::rewires, "rewires committed")
          .shown(StatShown::kCsvOnly),
      D("rewire_conflicts", "rewires", StatMerge::kSum, &S::rewire_conflicts,
        "speculative rewires discarded by the commit protocol"),
      D("iterations", "iterations", StatMerge::kSum, &S::iterations, "samples drawn"),
      D("batches", "batches", StatMerge::kSum, &S::batches, "batches (sequential: iterations)"),
      D("filtered_samples", "samples", StatMerge::kSum, &S::filtered_samples,
        "samples rejected by the sample filter"),
      D("deduplicated", "samples", StatMerge::kSum, &S::deduplicated,
        "x_new dropped: same cell as an earlier one in the batch"),
      D("folds", "folds", StatMerge::kSum, &S::folds, "coarse grid levels folded into finer ones"),
      D("nn_queries", "queries", StatMerge::kSum, &S::nn_queries, "nearest-neighbour queries"),
      D("distance_evals", "evaluations", StatMerge::kSum, &S::distance_evals, "distances computed"),
      D("linked_hops", "hops", StatMerge::kSum, &S::linked_hops, "Linked Memory entries followed"),
      D("motions_checked", "motions", StatMerge::kSum, &S::motions_checked,
        "motions collision-checked (as the software planner checks them)"),
      D("speculative_motions", "motions", StatMerge::kSum, &S::speculative_motions,
        "parent checks issued ahead of the parent found, in parallel"),
      D("check_points", "points", StatMerge::kSum, &S::check_points,
        "robot poses checked along motions"),
      D("sat_tests", "tests", StatMerge::kSum, &S::sat_tests, "OBB-OBB SAT tests"),
      D("obstacle_box_tests", "tests", StatMerge::kSum, &S::obstacle_box_tests,
        "box tests before SAT (MBR-tree entries or obstacles' AABBs)")
          .when(box_tests_ran),
      D("obstacle_records", "records", StatMerge::kDistribution, &S::obstacle_records,
        "obstacle MBR-tree nodes read per robot OBB")
          .when(obstacle_tree_ran),
      D("bound_evals", "evaluations", StatMerge::kSum, &S::bound_evals,
        "MBR-tree index: query to box distances evaluated")
          .when(mbr_index_ran),
      D("index_records", "records", StatMerge::kDistribution, &S::index_records,
        "MBR-tree index: records read per query")
          .when(mbr_index_ran),
      D("stale_checks", "checks", StatMerge::kSum, &S::stale_checks,
        "correctness-ensured speculation: (node, sample) pairs compared for stale fronts")
          .in_group("reexecution", "stale_checks")
          .when(reexecution_ran),
      D("replayed_batches", "batches", StatMerge::kSum, &S::replayed_batches,
        "batches whose fronts ran again")
          .in_group("reexecution", "replayed_batches")
          .when(reexecution_ran),
      D("replayed_samples", "samples", StatMerge::kSum, &S::replayed_samples,
        "samples whose fronts ran again")
          .in_group("reexecution", "replayed_samples")
          .when(reexecution_ran),
      D(
          "replay_rate", "ratio", StatMerge::kDerived,
          +[](const S& s) { return ratio(s.replayed_batches, s.batches); },
          "replayed batches of all batches")
          .in_group("reexecution", "replay_rate")
          .when(reexecution_ran),
      D("nn_checked", "queries", StatMerge::kSum, &S::nn_checked,
        "--nn-check: queries whose exact nearest neighbour was computed on the side")
          .shown(StatShown::kCsvOnly),
      D("nn_exact", "queries", StatMerge::kSum, &S::nn_exact,
        "--nn-check: queries that found the exact nearest neighbour")
          .shown(StatShown::kCsvOnly),
      D(
          "nn_exact_match_rate", "ratio", StatMerge::kDerived,
          +[](const S& s) { return ratio(s.nn_exact, s.nn_checked); },
          "--nn-check: queries that found the exact nearest neighbour, of those checked")
          .when(nn_check_ran),
      D("nn_distance_increase", "ratio", StatMerge::kDistribution, &S::nn_distance_increase,
        "--nn-check: (d_found - d_exact) / d_exact per query (JSON: the mean)")
          .as(StatForm::kMean)
          .when(nn_check_ran),
      D("nn_mismatch_increase", "ratio", StatMerge::kDistribution, &S::nn_mismatch_increase,
        "--nn-check: (d_found - d_exact) / d_exact over the queries that missed the exact "
        "nearest (JSON: the mean)")
          .as(StatForm::kMean)
          .when(nn_check_ran),
  });
  return t;
}

const std::vector<std::string>& PlanStats::text_lines() {
  static const std::vector<std::string> lines = {
      "  work: {sat_tests} SAT tests, {distance_evals} distance evaluations; grid hit rate "
      "{grid_hit_rate}, rewire rate {rewire_rate}",
      "  nearest neighbour: exact match {nn_exact_match_rate}, mean distance increase "
      "{nn_distance_increase} ({nn_mismatch_increase} over the misses)",
  };
  return lines;
}

void PlanStats::merge(const PlanStats& o) {
  table().merge(*this, o);
}

nlohmann::ordered_json PlanStats::to_json() const {
  return table().to_json(*this);
}

}  // namespace scalempa
