#include "models/planning/plan_stats.h"

#include <algorithm>

namespace scalempa {

void PlanStats::merge(const PlanStats& o) {
  nn_queries += o.nn_queries;
  nn_hits += o.nn_hits;
  visited_cells.merge(o.visited_cells);
  probe_depth.merge(o.probe_depth);
  obstacle_probe_depth.merge(o.obstacle_probe_depth);
  linked_hops += o.linked_hops;
  distance_evals += o.distance_evals;
  bound_evals += o.bound_evals;
  index_records.merge(o.index_records);
  obstacle_box_tests += o.obstacle_box_tests;
  obstacle_records.merge(o.obstacle_records);
  motions_checked += o.motions_checked;
  speculative_motions += o.speculative_motions;
  check_points += o.check_points;
  sat_tests += o.sat_tests;
  sat_candidates_per_obb.merge(o.sat_candidates_per_obb);
  iterations += o.iterations;
  batches += o.batches;
  filtered_samples += o.filtered_samples;
  deduplicated += o.deduplicated;
  rewires += o.rewires;
  rewire_conflicts += o.rewire_conflicts;
  folds += o.folds;
  stale_checks += o.stale_checks;
  replayed_batches += o.replayed_batches;
  replayed_samples += o.replayed_samples;
  load_factor = std::max(load_factor, o.load_factor);
  obstacle_load_factor = std::max(obstacle_load_factor, o.obstacle_load_factor);
  memory_kb_hashed = std::max(memory_kb_hashed, o.memory_kb_hashed);
  memory_kb_dense = std::max(memory_kb_dense, o.memory_kb_dense);
  nn_checked += o.nn_checked;
  nn_exact += o.nn_exact;
  nn_distance_increase.merge(o.nn_distance_increase);
}

nlohmann::ordered_json PlanStats::to_json() const {
  auto ratio = [](std::int64_t a, std::int64_t b) {
    return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
  };
  nlohmann::ordered_json j;
  j["grid_hit_rate"] = ratio(nn_hits, nn_queries);
  j["visited_cells"] = visited_cells.summary();
  j["probe_depth"] = probe_depth.summary();
  j["obstacle_probe_depth"] = obstacle_probe_depth.summary();
  j["load_factor"] = load_factor;
  j["obstacle_load_factor"] = obstacle_load_factor;
  j["memory_kb"] = {{"hashed", memory_kb_hashed}, {"dense", memory_kb_dense}};
  j["sat_candidates_per_obb"] = sat_candidates_per_obb.summary();
  j["rewire_rate"] = ratio(rewires, iterations);
  j["rewire_conflicts"] = rewire_conflicts;
  j["iterations"] = iterations;
  j["batches"] = batches;
  j["filtered_samples"] = filtered_samples;
  j["deduplicated"] = deduplicated;
  j["folds"] = folds;
  j["nn_queries"] = nn_queries;
  j["distance_evals"] = distance_evals;
  j["linked_hops"] = linked_hops;
  j["motions_checked"] = motions_checked;
  j["speculative_motions"] = speculative_motions;
  j["check_points"] = check_points;
  j["sat_tests"] = sat_tests;
  if (obstacle_box_tests > 0) j["obstacle_box_tests"] = obstacle_box_tests;
  if (obstacle_records.count() > 0) j["obstacle_records"] = obstacle_records.summary();
  if (index_records.count() > 0) {
    j["bound_evals"] = bound_evals;
    j["index_records"] = index_records.summary();
  }
  if (stale_checks > 0 || replayed_batches > 0) {
    j["reexecution"] = {{"stale_checks", stale_checks},
                        {"replayed_batches", replayed_batches},
                        {"replayed_samples", replayed_samples},
                        {"replay_rate", ratio(replayed_batches, batches)}};
  }
  if (nn_checked > 0) {
    j["nn_exact_match_rate"] = ratio(nn_exact, nn_checked);
    j["nn_distance_increase"] = nn_distance_increase.mean();
  }
  return j;
}

}  // namespace scalempa
