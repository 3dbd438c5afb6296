#pragma once
// The kernel's built-in software twins by name, which a variant's registration names
// (top/sim/variant_list.h): neighbour indexes grid, brute and mbr_tree, collision pre-filters
// grid, brute and mbr_tree. A twin that is not built in is a NeighborIndexTwin or
// CollisionFilterTwin value of its own (models/config/kernel_twin.h), handed to the
// registration the same way; nothing here lists it.
#include <string>

#include "models/config/kernel_twin.h"

namespace scalempa {

// Throws std::logic_error for a name that is not built in (a registration's bug).
NeighborIndexTwin builtin_index_twin(const std::string& name);
CollisionFilterTwin builtin_filter_twin(const std::string& name);

}  // namespace scalempa
