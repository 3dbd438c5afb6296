#pragma once
// The critical path of a run report (`critical_path.parts`) by the paper's modules, so a study
// can say how much of a design's time a technique could remove at most.
#include <string>

#include <nlohmann/json.hpp>

namespace scalempa {

// The paper's module a critical-path part belongs to, by the part's name: ns_*, grid_engine_* and
// the Exploration Tree Memory (whose records neighbour search reads; the brute search scans
// them) to neighbor_search; cc_*, sat and the obstacle memories to collision_check; tr_* to
// tree_refinement; sampling; the node grid's memory to multires_hash_grid_memory; anything
// else to "other".
std::string module_of_part(const std::string& part);

// {module: share of the critical path}, or null without a critical path.
nlohmann::ordered_json path_shares_by_module(const nlohmann::ordered_json& report);

}  // namespace scalempa
