#include "models/grid/cell_store.h"

namespace scalempa {

InsertStatus DenseCellStore::insert(const CellKey& cell, std::uint32_t id, MemoryCost* cost) {
  if (cost) ++cost->probes;  // a dense grid is indexed directly: one access
  if (handle_.size() >= static_cast<std::size_t>(kMaxDenseCells) && !handle_.count(cell))
    return InsertStatus::kGridFull;
  auto [it, added] = handle_.emplace(cell, static_cast<int>(cells_.size()));
  if (added) {
    cells_.emplace_back();
    keys_.push_back(cell);
  }
  cells_[static_cast<std::size_t>(it->second)].push_back(id);
  return InsertStatus::kOk;
}

int DenseCellStore::find(const CellKey& cell, MemoryCost* cost) const {
  if (cost) ++cost->probes;
  const auto it = handle_.find(cell);
  return it == handle_.end() ? -1 : it->second;
}

}  // namespace scalempa
