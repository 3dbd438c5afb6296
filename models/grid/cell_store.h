#pragma once
// What a grid index needs from its storage: put an ID in a cell, find a cell, read its IDs, and
// what each of those cost. Two stores: the hash grid (the paper's compressed memory, bounded) and
// a dense grid (an unbounded map, standing for one entry per logical cell: the "hashing off"
// ablation, used to measure the dense footprint).
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "models/grid/hash_grid.h"

namespace scalempa {

class CellStore {
 public:
  virtual ~CellStore() = default;
  virtual InsertStatus insert(const CellKey& cell, std::uint32_t id, MemoryCost* cost) = 0;
  // A handle for the cell's IDs, or -1 if the cell is empty.
  virtual int find(const CellKey& cell, MemoryCost* cost) const = 0;
  virtual int count(int handle) const = 0;
  // Appends the cell's IDs in insertion order.
  virtual void ids(int handle, std::vector<std::uint32_t>& out, MemoryCost* cost) const = 0;
  virtual int occupied() const = 0;
  // Appends every non-empty cell (in no particular order).
  virtual void occupied_cells(std::vector<CellKey>& out) const = 0;
  virtual double load_factor() const = 0;
  // Re-creates the store with `entries` entries (hash grid; a dense store ignores it).
  virtual InsertStatus resize(int entries, MemoryCost* cost) = 0;
  virtual int entries() const = 0;
};

class HashCellStore : public CellStore {
 public:
  HashCellStore(int dims, int entries, int local_capacity, LinkedMemory* linked)
      : grid_(dims, entries, local_capacity, linked) {}
  // A store that goes away (a folded grid level) gives its chunks back to the shared Linked
  // Memory. The Linked Memory must outlive the store.
  ~HashCellStore() override { grid_.clear(); }
  HashCellStore(const HashCellStore&) = delete;
  HashCellStore& operator=(const HashCellStore&) = delete;
  InsertStatus insert(const CellKey& cell, std::uint32_t id, MemoryCost* cost) override {
    return grid_.insert(cell, id, cost);
  }
  int find(const CellKey& cell, MemoryCost* cost) const override { return grid_.find(cell, cost); }
  int count(int handle) const override { return grid_.count(handle); }
  void ids(int handle, std::vector<std::uint32_t>& out, MemoryCost* cost) const override {
    grid_.for_each_id(
        handle, [&out](std::uint32_t id) { out.push_back(id); }, cost);
  }
  int occupied() const override { return grid_.occupied(); }
  void occupied_cells(std::vector<CellKey>& out) const override { grid_.occupied_cells(out); }
  double load_factor() const override { return grid_.load_factor(); }
  InsertStatus resize(int entries, MemoryCost* cost) override {
    return grid_.resize(entries, cost);
  }
  int entries() const override { return grid_.entries(); }
  const HashGrid& grid() const { return grid_; }

 private:
  HashGrid grid_;
};

// The dense store stands for a grid of one entry per logical cell; it holds at most this many
// occupied cells (then it is full, like a hash grid), so no input can exhaust the host's memory.
inline constexpr int kMaxDenseCells = 1 << 24;

class DenseCellStore : public CellStore {
 public:
  InsertStatus insert(const CellKey& cell, std::uint32_t id, MemoryCost* cost) override;
  int find(const CellKey& cell, MemoryCost* cost) const override;
  int count(int handle) const override {
    return static_cast<int>(cells_[static_cast<std::size_t>(handle)].size());
  }
  void ids(int handle, std::vector<std::uint32_t>& out, MemoryCost*) const override {
    const auto& c = cells_[static_cast<std::size_t>(handle)];
    out.insert(out.end(), c.begin(), c.end());
  }
  int occupied() const override { return static_cast<int>(cells_.size()); }
  void occupied_cells(std::vector<CellKey>& out) const override {
    out.insert(out.end(), keys_.begin(), keys_.end());
  }
  double load_factor() const override { return 1.0; }
  InsertStatus resize(int, MemoryCost*) override { return InsertStatus::kOk; }
  int entries() const override { return occupied(); }

 private:
  struct KeyHash {
    std::size_t operator()(const CellKey& k) const {
      return static_cast<std::size_t>(cell_hash(k, 0xFFFFFFFFFFFFFFC5ull));
    }
  };
  std::unordered_map<CellKey, int, KeyHash> handle_;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<CellKey> keys_;
};

}  // namespace scalempa
