#pragma once
// The run report's `critical_path` section: the cycle stack of the run's critical path
// (plumbing/critical_path.h), read as a CPI stack is read. Every simulated cycle is charged to
// exactly one entry (a resource and what it did), so the entries sum to bounds.simulated_cycles:
//   stack:   [{resource, kind, part, cycles, share}], largest first
//   parts:   the same summed per part (a unit kind, a memory, a FIFO): what an architect would
//            make faster, largest first
//   latency_critical: the parts with at least 10% of the stack
//   dependence_bound_cycles: the stack without its waiting (queue, port_wait, fifo_full): the
//            cycles the chain of dependent work would take with no resource contended
//   chain:   the commits the path ran through, and how many of them it reached through the
//            commit before (Tree Refinement's order) or through the front of a batch, which
//            waited for the commit D batches back (the speculation's dependence)
//   batches: within the trace window, each batch's share: from the commit it continued to its
//            own, with its stack and whether the run's path goes through it
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "plumbing/critical_path_book.h"

namespace scalempa {

// Parts at or above this share of the stack are latency-critical.
inline constexpr double kLatencyCriticalShare = 0.10;

nlohmann::ordered_json critical_path_json(const CriticalPathResult& path);

// The text summary's line: the top five entries and the latency-critical parts.
std::string critical_path_text(const nlohmann::ordered_json& section);

}  // namespace scalempa
