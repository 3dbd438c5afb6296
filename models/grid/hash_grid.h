#pragma once
// The paper's hash-grid memory (Sec. IV-B): a sparse grid of cells holding IDs (node or obstacle
// indices), stored in
//   - Grid Memory: M entries, each with a cell tag, an ID count, a fixed local buffer of B IDs and
//     an overflow pointer. A cell goes to entry h(cell); conflicts between occupied cells are
//     resolved by fixed-step linear probing on the tags.
//   - Linked Memory: a pool of chunks of C IDs plus a next pointer, shared by every HashGrid that
//     uses the same pool; a full local buffer continues in a chain of chunks.
// Every call reports what it cost: entries read while probing and chunks followed. A full Grid
// Memory or Linked Memory is a status the caller must handle, never silent loss.
#include <cstdint>
#include <vector>

#include "models/grid/cell_key.h"

namespace scalempa {

struct MemoryCost {
  int probes = 0;  // Grid Memory entries read (1 for a direct hit)
  int hops = 0;    // Linked Memory chunks read
  void add(const MemoryCost& o) {
    probes += o.probes;
    hops += o.hops;
  }
};

enum class InsertStatus { kOk, kGridFull, kLinkedFull };

// Bits of one stored field, for memory-size accounting.
constexpr int kIdBits = 16;
constexpr int kCoordBits = 16;
constexpr int kCountBits = 16;
constexpr int kPointerBits = 16;

class LinkedMemory {
 public:
  LinkedMemory(int chunks, int chunk_capacity);

  int chunk_capacity() const { return capacity_; }
  int capacity() const { return static_cast<int>(next_.size()); }
  int used() const { return used_; }
  int peak_used() const { return peak_; }
  // Adds `chunks` chunks to the pool (memory given back by a folded grid level).
  void grow(int chunks);
  // Returns a fresh chunk, or -1 if none is free.
  int allocate();
  void release_chain(int head);
  std::uint32_t& slot(int chunk, int i) {
    return ids_[static_cast<std::size_t>(chunk * capacity_ + i)];
  }
  std::uint32_t slot(int chunk, int i) const {
    return ids_[static_cast<std::size_t>(chunk * capacity_ + i)];
  }
  int& next(int chunk) { return next_[static_cast<std::size_t>(chunk)]; }
  int next(int chunk) const { return next_[static_cast<std::size_t>(chunk)]; }
  double size_kb() const;

 private:
  int capacity_;
  std::vector<std::uint32_t> ids_;
  std::vector<int> next_;
  std::vector<int> free_;
  int used_ = 0;
  int peak_ = 0;
};

class HashGrid {
 public:
  // `entries` M, `local_capacity` B. `linked` is shared and must outlive the grid.
  HashGrid(int dims, int entries, int local_capacity, LinkedMemory* linked);

  int dims() const { return dims_; }
  int entries() const { return static_cast<int>(count_.size()); }
  int local_capacity() const { return local_capacity_; }
  int occupied() const { return occupied_; }
  double load_factor() const { return entries() ? static_cast<double>(occupied_) / entries() : 0; }

  InsertStatus insert(const CellKey& cell, std::uint32_t id, MemoryCost* cost);
  // Entry index holding `cell`, or -1 if the cell is empty (not stored).
  int find(const CellKey& cell, MemoryCost* cost) const;
  int count(int entry) const { return count_[static_cast<std::size_t>(entry)]; }
  // Calls f(id) for every ID of `entry`, in insertion order; adds the chunks read to cost->hops.
  template <class F>
  void for_each_id(int entry, F&& f, MemoryCost* cost) const;

  // Appends the tag of every occupied entry, in table order.
  void occupied_cells(std::vector<CellKey>& out) const {
    for (std::size_t e = 0; e < count_.size(); ++e)
      if (count_[e] >= 0) out.push_back(tag_[e]);
  }
  // Empties the grid (and gives its chunks back to the Linked Memory).
  void clear();
  // Re-creates the table with `entries` entries and re-inserts every stored (cell, id). Returns
  // the status of the re-insertion and the cost of reading and writing everything.
  InsertStatus resize(int entries, MemoryCost* cost);

  // Bytes of one Grid Memory entry and of the whole Grid Memory.
  int entry_bits() const;
  double size_kb() const;

 private:
  int dims_;
  int local_capacity_;
  LinkedMemory* linked_;
  std::vector<CellKey> tag_;
  std::vector<std::int32_t> count_;   // -1: empty entry
  std::vector<std::uint32_t> local_;  // entries * B
  std::vector<int> head_;             // first overflow chunk, -1 none
  std::vector<int> tail_;             // last overflow chunk (for appending without walking)
  int occupied_ = 0;
};

template <class F>
void HashGrid::for_each_id(int entry, F&& f, MemoryCost* cost) const {
  const auto e = static_cast<std::size_t>(entry);
  const int n = count_[e];
  const int local = n < local_capacity_ ? n : local_capacity_;
  for (int i = 0; i < local; ++i)
    f(local_[e * static_cast<std::size_t>(local_capacity_) + static_cast<std::size_t>(i)]);
  int remaining = n - local;
  for (int chunk = head_[e]; chunk >= 0 && remaining > 0; chunk = linked_->next(chunk)) {
    if (cost) ++cost->hops;
    const int k = remaining < linked_->chunk_capacity() ? remaining : linked_->chunk_capacity();
    for (int i = 0; i < k; ++i) f(linked_->slot(chunk, i));
    remaining -= k;
  }
}

}  // namespace scalempa
