#include "models/config/moved_keys.h"

namespace scalempa {
namespace {

enum class Moved {
  kSection,    // a section and every key in it
  kSizesOnly,  // only the hash-memory size keys of a section
  kKey,        // one key
};

struct Move {
  const char* from;  // a section prefix with its trailing dot, or (kKey) the key's path
  const char* to;
  Moved what;
};

constexpr Move kMoves[] = {
    // December 2026: each memory subsystem got one config section (ports, latency and sizes).
    {"planner.node_grid.", "architecture.memories.multires_hash_grid.", Moved::kSizesOnly},
    {"planner.obstacle_grid.", "architecture.memories.obstacle_hash_grid.", Moved::kSizesOnly},
    {"architecture.memories.node_grid.", "architecture.memories.multires_hash_grid.",
     Moved::kSection},
    {"architecture.memories.obstacle_grid.", "architecture.memories.obstacle_hash_grid.",
     Moved::kSection},
    // The box testers serve the grid variant's AABB stage too, no longer the mbr_tree's alone.
    {"architecture.collision_check.mbr_box_testers", "architecture.collision_check.box_testers",
     Moved::kKey},
    // December 2026: keys only one variant reads moved into its own section
    // (architecture.<family>.<variant>, models/config/variant_keys.h).
    {"architecture.neighbor_search.mbr_fanout", "architecture.neighbor_search.mbr_tree.fanout",
     Moved::kKey},
    {"architecture.neighbor_search.mbr_bound_multipliers",
     "architecture.neighbor_search.mbr_tree.bound_multipliers", Moved::kKey},
    {"architecture.neighbor_search.mbr_nn_leaves",
     "architecture.neighbor_search.mbr_tree.nn_leaves", Moved::kKey},
    {"architecture.collision_check.mbr_fanout", "architecture.collision_check.mbr_tree.fanout",
     Moved::kKey},
    {"architecture.collision_check.cell_latency", "architecture.collision_check.grid.cell_latency",
     Moved::kKey},
    {"architecture.collision_check.cell_lanes", "architecture.collision_check.grid.cell_lanes",
     Moved::kKey},
};

bool is_size_key(const std::string& k) {
  return k == "entries" || k == "local_capacity" || k == "linked_chunks" || k == "chunk_capacity";
}

}  // namespace

std::string moved_key_hint(const std::string& path) {
  for (const Move& m : kMoves) {
    const std::string from = m.from;
    const std::string to = m.to;
    if (m.what == Moved::kKey) {
      if (path == from) return "; it moved to " + to;
      continue;
    }
    // The whole section moved (an old section name on its own).
    if (m.what == Moved::kSection && path + "." == from)
      return "; it moved to " + to.substr(0, to.size() - 1);
    if (path.compare(0, from.size(), from) != 0) continue;
    const std::string key = path.substr(from.size());
    if (m.what == Moved::kSizesOnly && !is_size_key(key)) continue;
    return "; it moved to " + to + key;
  }
  return {};
}

}  // namespace scalempa
