// The memory subsystems, one line each: a new memory is its own file plus a line here.
#include "memories/exploration_tree_memory.h"
#include "memories/multires_hash_grid_memory.h"
#include "memories/obstacle_hash_grid_memory.h"
#include "memories/obstacle_obb_memory.h"

#include <stdexcept>

namespace scalempa {
namespace {

template <class M>
std::unique_ptr<PortedMemory> make(BuildContext& ctx) {
  return std::make_unique<M>(M::kName, ctx);
}

struct Entry {
  const char* name;
  std::unique_ptr<PortedMemory> (*make)(BuildContext&);
};

constexpr Entry kMemories[] = {
    {ExplorationTreeMemory::kName, &make<ExplorationTreeMemory>},
    {MultiresHashGridMemory::kName, &make<MultiresHashGridMemory>},
    {ObstacleHashGridMemory::kName, &make<ObstacleHashGridMemory>},
    {ObstacleObbMemory::kName, &make<ObstacleObbMemory>},
};

}  // namespace

std::unique_ptr<PortedMemory> make_memory(const std::string& name, BuildContext& ctx) {
  for (const Entry& e : kMemories) {
    if (name == e.name) return e.make(ctx);
  }
  throw std::logic_error("no memory subsystem named '" + name + "'");
}

std::vector<std::string> memory_names() {
  std::vector<std::string> out;
  for (const Entry& e : kMemories) out.emplace_back(e.name);
  return out;
}

}  // namespace scalempa
