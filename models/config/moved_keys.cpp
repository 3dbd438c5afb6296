#include "models/config/moved_keys.h"

namespace scalempa {
namespace {

struct Move {
  const char* from;  // a section prefix, with its trailing dot
  const char* to;
  bool sizes_only;  // only the hash-memory size keys moved
};

// December 2026: each memory subsystem got one config section (ports, latency and sizes).
constexpr Move kMoves[] = {
    {"planner.node_grid.", "architecture.memories.multires_hash_grid.", true},
    {"planner.obstacle_grid.", "architecture.memories.obstacle_hash_grid.", true},
    {"architecture.memories.node_grid.", "architecture.memories.multires_hash_grid.", false},
    {"architecture.memories.obstacle_grid.", "architecture.memories.obstacle_hash_grid.", false},
};

// One key each. December 2026: keys only one variant reads moved into its own section
// (architecture.<family>.<variant>, models/config/variant_keys.h).
struct KeyMove {
  const char* from;
  const char* to;
};
constexpr KeyMove kKeyMoves[] = {
    {"architecture.neighbor_search.mbr_fanout", "architecture.neighbor_search.mbr_tree.fanout"},
    {"architecture.neighbor_search.mbr_bound_multipliers",
     "architecture.neighbor_search.mbr_tree.bound_multipliers"},
    {"architecture.neighbor_search.mbr_nn_leaves",
     "architecture.neighbor_search.mbr_tree.nn_leaves"},
    {"architecture.collision_check.mbr_fanout", "architecture.collision_check.mbr_tree.fanout"},
};

bool is_size_key(const std::string& k) {
  return k == "entries" || k == "local_capacity" || k == "linked_chunks" || k == "chunk_capacity";
}

}  // namespace

std::string moved_key_hint(const std::string& path) {
  for (const KeyMove& m : kKeyMoves) {
    if (path == m.from) return std::string("; it moved to ") + m.to;
  }
  for (const Move& m : kMoves) {
    const std::string from = m.from;
    const std::string to = m.to;
    // The whole section moved (an old section name on its own).
    if (!m.sizes_only && path + "." == from) return "; it moved to " + to.substr(0, to.size() - 1);
    if (path.compare(0, from.size(), from) != 0) continue;
    const std::string key = path.substr(from.size());
    if (m.sizes_only && !is_size_key(key)) continue;
    return "; it moved to " + to + key;
  }
  return {};
}

}  // namespace scalempa
