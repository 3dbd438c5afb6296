#pragma once
// The multi-resolution node grid (Sec. IV-A): L levels of cells over the configuration space,
// each level a cell store holding the IDs of all nodes. A node counter and the explored region's
// AABB choose the level nearest-node queries use: the finest level whose cells covering the AABB
// hold at least `density_threshold` nodes on average (neighbourhood queries use the finest level
// unless `range_level` says otherwise). Queries are clamped into the AABB; a query whose cell is
// empty scans rings of growing Manhattan distance (in cells, within the AABB) until it finds
// non-empty cells; with node_grid.nn_search "ball" it then reads, nearest first, every further
// cell whose box is nearer to the query than the best node found (see ball_search). With folding,
// when the finest level's Grid Memory fills beyond `fold_load` and the coarsest level is not in
// use, the coarsest level is released and its entries are given to the finest level (which is
// re-hashed into the larger table).
//
// The planner and the accelerator model both drive this class, so they find the same candidates;
// every lookup also reports the memory accesses it made, which the model turns into time.
#include <memory>
#include <vector>

#include "models/config/planner_config.h"
#include "models/grid/cell_store.h"

namespace scalempa {

// One lookup of a grid cell: Grid Memory probes and Linked Memory hops it took.
struct CellAccess {
  MemoryCost cost;
  bool found = false;
};

// Cells the hardware probes that the host did not list one by one: past the enumeration budget
// a nearest lookup turns to the occupied cells for its candidates, but the hardware still scans
// every cell of the rings up to the first non-empty one. Counted in closed form, they held no
// visible node; `probes` and `hops` are their Grid Memory probe sequences and Linked Memory hops
// (each cell at the mean cost of the misses the host did enumerate before it turned).
struct UnlistedCells {
  std::int64_t cells = 0;
  std::int64_t probes = 0;
  std::int64_t hops = 0;
};

// A nearest lookup's ball phase (node_grid.nn_search "ball"): the cells it read after the first
// ring come last in GridLookup's accesses and candidates, from these indices on; it can only
// begin once the first ring's nodes are compared (its radius is their best distance).
struct BallPhase {
  std::size_t first_access = 0;
  std::size_t first_candidate = 0;
  std::int64_t bounds = 0;     // cell-to-query distance bounds computed (cells considered)
  std::int64_t open_peak = 0;  // the most cells waiting in the walk's queue at once
  std::int64_t dropped = 0;    // cells a full queue dropped (node_grid.nn_ball_queue)
  bool capped = false;         // nn_ball_cells stopped it before the bound did
  bool ran = false;
};

struct GridLookup {
  std::vector<std::uint32_t> candidates;  // node IDs from the cells read, in cell order
  std::vector<CellAccess> accesses;       // one per cell looked up
  bool hit = false;                       // nearest: the (clamped) query cell held nodes
  UnlistedCells unlisted;
  BallPhase ball;
  // Every cell probed: those listed in `accesses` and the unlisted ones.
  std::int64_t cells_probed() const {
    return static_cast<std::int64_t>(accesses.size()) + unlisted.cells;
  }
  void clear() {
    candidates.clear();
    accesses.clear();
    hit = false;
    unlisted = {};
    ball = {};
  }
};

// Cells at Manhattan distance 1 .. k (in cells) from `center` inside [lo, hi], per distance
// (index r - 1 for distance r), counted per dimension and convolved, never enumerated; each count
// saturates at kMaxProbedCells.
std::vector<std::int64_t> ring_cell_counts(const CellKey& center, const CellKey& lo,
                                           const CellKey& hi, int k);
// The most cells one lookup is charged for (a bound on the timed model's numbers, far beyond
// any lookup that finishes in a simulated lifetime).
inline constexpr std::int64_t kMaxProbedCells = std::int64_t{1} << 40;
// Most cells one lookup reads before it turns to the list of occupied cells (which gives the same
// candidates in the same order): a query in a huge, sparsely explored region stays bounded. The
// ball walk stops after as many steps.
inline constexpr std::int64_t kNodeEnumerationBudget = 1 << 16;

// What one batch's lookups see (Sec. III-B2, speculative batches): the level it selected and
// the grid as it was when the batch began, i.e. node IDs below `visible` and their explored
// region. Nodes inserted after that (IDs >= visible, committed by earlier batches still in
// flight) are skipped, and "hit" and "first non-empty ring" are judged on visible nodes only, so
// a lookup finds the same candidates whenever it runs.
struct GridView {
  int level = 0;
  std::uint32_t visible = 0;
  Config box_min, box_max;
};

class MultiResGrid {
 public:
  // `lower`/`upper`: the configuration space's bounds (cells are anchored at `lower`).
  MultiResGrid(const Config& lower, const Config& upper, const NodeGridConfig& config,
               double stride, bool multi_resolution, bool hashing);

  int levels() const { return static_cast<int>(levels_.size()); }
  int selected_level() const { return selected_; }
  int active_levels() const { return active_; }
  double cell_size(int level) const { return levels_[static_cast<std::size_t>(level)].cell; }
  int nodes() const { return nodes_; }
  bool ball() const { return ball_; }  // node_grid.nn_search "ball"

  // Chooses the level from the node count and the AABB (once per batch). Returns the number of
  // levels folded by this call; `fold_cost` gets the cost of re-inserting into the finest level.
  // `level_in_use`: the coarsest level a batch still in flight looks up (-1: none); folding
  // never releases it.
  int select_level(MemoryCost* fold_cost, int level_in_use = -1);
  // The grid as it stands, with the selected level: what a batch beginning now sees.
  GridView view() const;

  // Inserts node `id` at q into every active level. Returns false if a memory is full. Each
  // level's insertion is one access in `accesses`.
  bool insert(std::uint32_t id, const Config& q, std::vector<CellAccess>* accesses);

  // Candidates for the nearest node to q at the view's level (hit cell or first non-empty ring).
  void nearest_candidates(const Config& q, const GridView& view, GridLookup& out) const;
  // Candidates within the cells overlapped by the box q +- r, at the finest active level or the
  // view's (node_grid.range_level).
  void range_candidates(const Config& q, double r, const GridView& view, GridLookup& out) const;
  // The same against the grid as it stands (view()).
  void nearest_candidates(const Config& q, GridLookup& out) const {
    nearest_candidates(q, view(), out);
  }
  void range_candidates(const Config& q, double r, GridLookup& out) const {
    range_candidates(q, r, view(), out);
  }

  // Node Grid Memory load factor (finest level), and the sizes of the grid as configured and as
  // a dense grid over the whole configuration space.
  double load_factor() const;
  double hashed_kb() const;
  double dense_kb() const;

 private:
  struct Level {
    double cell = 1;
    std::unique_ptr<CellStore> store;
  };
  CellKey cell_at(const Config& q, int level) const;
  // Nodes per cell of `level` over the explored region's AABB.
  double density(int level) const;
  // Reads a cell's IDs and keeps those below `visible`.
  void read_cell(const CellKey& cell, int level, std::uint32_t visible, GridLookup& out) const;
  void read_occupied(const std::vector<CellKey>& cells, int level, std::uint32_t visible,
                     GridLookup& out) const;
  // True if the cell holds a node below `visible` (a host-side scan for the large-box fallback).
  bool holds_visible(const CellKey& cell, int level, std::uint32_t visible) const;
  // The first-ring phase of a nearest lookup (the paper's search); returns the Manhattan
  // distance of the ring it ended with (0: the query cell held nodes).
  int first_ring(const Config& q, const GridView& view, GridLookup& out) const;
  // After the first ring, ending at Manhattan distance `ring` from the cell of `clamped`: the cells
  // whose box is nearer to q than the best node found so far, nearest box first (a best-first walk
  // of the cell offsets, each offset reached from exactly one parent), skipping the cells within
  // `ring`, which the first ring already read or counted. Stops when the nearest unread box is
  // no nearer than the best node (the result is then the exact nearest of the visible nodes,
  // unless the walk's bounded queue dropped a cell) or after nn_ball_cells cells.
  // The walk runs at the finest level (node_grid.nn_ball_level "finest"), whose small cells
  // hold fewer nodes beyond the radius, or at the view's; `clamped` is q clamped into the box.
  void ball_search(const Config& q, const GridView& view, int ring, const Config& clamped,
                   GridLookup& out) const;

  Config lower_, upper_;
  NodeGridConfig config_;
  bool hashing_;
  bool range_finest_;
  std::unique_ptr<LinkedMemory> linked_;
  std::vector<Level> levels_;
  int configured_levels_;
  int active_;  // levels 0 .. active_-1 are in use (coarser ones were folded)
  int selected_;
  int nodes_ = 0;
  Config box_min_, box_max_;  // explored region AABB
  bool ball_;
  bool ball_finest_;
  std::vector<Config> positions_;  // by node ID: the ball search compares as it goes
};

}  // namespace scalempa
