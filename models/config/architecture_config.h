#pragma once
// The accelerator's architecture (configs/arch/*.yaml): clock, the resources of every module,
// FIFO depths and memory ports. The parallelism factor N (architecture.parallelism) also sets the
// algorithm's samples per batch (planner.samples_per_batch), which the software planner shares.
//
// Defaults are the paper's design at parallelism factor 2 (Sec. V-B: 486 16-bit multipliers,
// 562 adders, 500 MHz) as we read it; where the paper is silent the choice is ours and said so.
#include <string>

#include "models/config/datapath_config.h"
#include "models/config/variant_keys.h"
#include "models/config/visitor.h"
#include "models/power/tech_table.h"

namespace scalempa {

// A cache in front of a memory whose contents live off chip (MemoryPortsConfig::backing): per
// port group `kb` KB of `ways`-way set-associative lines of `line_bytes`, LRU, write-back with
// write-allocate (plumbing/ported_memory.h). kb 0: no cache (the default: the memory is on-chip
// SRAM and holds its contents itself; a sweep sets 0 for its on-chip points).
struct MemoryCacheConfig {
  int kb = 0;
  int ways = 4;
  int line_bytes = 64;

  bool enabled() const { return kb > 0; }
  template <class V>
  void visit(V& v) {
    v.integer("kb", kb, between(0, 1 << 14), "cache KB per port group (0: none, on-chip SRAM)");
    v.integer("ways", ways, between(1, 64), "ways per set");
    v.integer("line_bytes", line_bytes, between(16, 4096), "bytes per line (a power of two)");
    v.check((line_bytes & (line_bytes - 1)) == 0, "line_bytes", "expected a power of two");
    v.check(
        static_cast<std::int64_t>(kb) * 1024 % (static_cast<std::int64_t>(ways) * line_bytes) == 0,
        "ways", "kb x 1024 must be a whole number of sets of ways x line_bytes");
  }
};

// The off-chip store behind a cached memory: a miss waits `latency` cycles, then its line
// crosses one channel shared by the memory's port groups at `bytes_per_cycle` (so the line
// takes ceil(line_bytes / bytes_per_cycle) cycles of it; a dirty victim's write-back as many).
// latency 0: none (the default).
struct MemoryBackingConfig {
  int latency = 0;
  double bytes_per_cycle = 0;

  bool enabled() const { return latency > 0; }
  template <class V>
  void visit(V& v) {
    v.integer("latency", latency, between(0, 100000),
              "cycles from a miss to its first byte (0: no backing store)");
    v.number("bytes_per_cycle", bytes_per_cycle, between(0, 4096),
             "bytes per cycle of the shared backing channel");
    v.check(bytes_per_cycle == 0 || bytes_per_cycle >= 0.01, "bytes_per_cycle",
            "below 0.01 (a line would take longer than any run)");
  }
};

struct MemoryPortsConfig {
  int ports = 2;    // accesses that can start per port group (Grid, Linked Memory) per cycle
  int latency = 1;  // cycles from issue to data (single-cycle on-chip SRAM)
  // Word-interleaved banks per port group: two accesses whose addresses fall in the same bank
  // (address % banks) cannot issue in the same cycle. 0 or 1: unbanked, the default (the paper
  // does not say the memories are banked).
  int banks = 0;
  MemoryCacheConfig cache;
  MemoryBackingConfig backing;

  template <class V>
  void visit(V& v) {
    v.integer("ports", ports, between(1, 64), "accesses issued per cycle per port group");
    v.integer("latency", latency, between(1, 1000), "cycles per access");
    v.integer("banks", banks, between(0, 64), "word banks per port group (0, 1: unbanked)");
    // Absent: on-chip SRAM. A writer of the resolved config writes them only when given, so a
    // design without them reports as before.
    if (v.every_variant_section() || cache.enabled()) v.section("cache", cache);
    if (v.every_variant_section() || backing.enabled()) v.section("backing", backing);
    v.check(cache.enabled() == backing.enabled(), cache.enabled() ? "backing" : "cache",
            cache.enabled() ? "a cache needs its backing store: backing: {latency, bytes_per_cycle}"
                            : "a backing store needs its cache: cache: {kb, ways, line_bytes}");
    v.check(!backing.enabled() || backing.bytes_per_cycle > 0, "backing",
            "backing.bytes_per_cycle missing or 0 (the channel's bandwidth)");
    v.check(backing.enabled() || backing.bytes_per_cycle == 0, "backing",
            "backing.bytes_per_cycle without backing.latency");
  }
  bool cached() const { return cache.enabled(); }
};

// The Exploration Tree Memory's capacity: one word per node (its configuration, parent, cost,
// first child and next sibling). Enforced: a node beyond it ends the task `memory_full`, in the
// timed model and in the software planners alike (RunConfig copies it into the planner).
struct TreeMemoryConfig : MemoryPortsConfig {
  int nodes = 4096;

  template <class V>
  void visit(V& v) {
    MemoryPortsConfig::visit(v);
    v.integer("nodes", nodes, between(1, 1 << 24), "tree nodes the memory holds");
  }
};

// The Obstacle OBB Memory's capacity: one OBB (centre, half extents, rotation: 15 words) per
// entry; 256 holds the paper's largest setting (160 obstacles). Area and power only, as above.
struct ObbMemoryConfig : MemoryPortsConfig {
  int entries = 256;

  template <class V>
  void visit(V& v) {
    MemoryPortsConfig::visit(v);
    v.integer("entries", entries, between(1, 1 << 24), "obstacle OBBs the memory holds");
  }
};

// A hash-grid memory (Sec. IV-B): Grid Memory entries with a local buffer each, and Linked
// Memory chunks for the IDs that overflow it. The grid planner in software uses the same sizes
// (RunConfig copies them into planner.node_grid / planner.obstacle_grid), so a full memory ends a
// task the same way in both.
struct HashMemoryConfig : MemoryPortsConfig {
  HashMemoryConfig(int e, int lc, int chunks, int cc)
      : entries(e), local_capacity(lc), linked_chunks(chunks), chunk_capacity(cc) {}
  int entries;         // Grid Memory entries (per level in the multi-resolution memory)
  int local_capacity;  // IDs in an entry's local buffer
  int linked_chunks;   // Linked Memory chunks (shared by all levels)
  int chunk_capacity;  // IDs per chunk

  template <class V>
  void visit(V& v) {
    MemoryPortsConfig::visit(v);
    v.integer("entries", entries, between(1, 1 << 24), "Grid Memory entries (per level)");
    v.integer("local_capacity", local_capacity, between(1, 1024), "IDs in an entry");
    v.integer("linked_chunks", linked_chunks, between(0, 1 << 24), "Linked Memory chunks");
    v.integer("chunk_capacity", chunk_capacity, between(1, 1024), "IDs per chunk");
  }
};

// One section per memory subsystem: its ports, latency and sizes.
struct MemoriesConfig {
  TreeMemoryConfig exploration_tree;
  HashMemoryConfig multires_hash_grid{1024, 16, 1024, 16};
  HashMemoryConfig obstacle_hash_grid{4096, 4, 512, 4};
  ObbMemoryConfig obstacle_obb;

  template <class V>
  void visit(V& v) {
    v.section("exploration_tree", exploration_tree);
    v.section("multires_hash_grid", multires_hash_grid);
    v.section("obstacle_hash_grid", obstacle_hash_grid);
    v.section("obstacle_obb", obstacle_obb);
  }
};

// Depths of the FIFO channels, one key per channel and named as the channel (the per-lane and
// per-unit stage buffers: one key for the buffer of that stage in every lane or unit).
struct FifoDepthsConfig {
  int search_jobs = 4;      // Sampling and Collision Check -> Neighbor Search jobs
  int ns_collect = 2;       // in each Neighbor Search lane: lookup -> candidate collection
  int ns_distance = 2;      //   collection -> distance evaluation
  int ns_finish = 2;        //   distance -> steering / neighbour list
  int ns_dedup = 2;         // lanes -> deduplication
  int ns_chunks = 4;        // lanes -> the shared distance units: distance tasks
  int extensions = 4;       // Neighbor Search (dedup) -> Collision Check motion requests
  int cc_check_points = 8;  // Collision Check's shared check-point queue
  int cc_gather = 2;        // in each collision-check unit: kinematics -> obstacle gather
  int cc_cells = 2;         //   (grid) obstacle-cell generation -> address collection
  int cc_collect = 2;       //   (grid) address collection -> obstacle collector
  int cc_load = 2;          //   gather -> OBB load
  int cc_sat = 2;           //   load -> SAT
  int refinement = 4;       // -> Tree Refinement (neighbour lists and drop notices)
  int cc_requests = 4;      // Tree Refinement -> Collision Check
  int cc_responses = 4;     // Collision Check -> Tree Refinement (also its credit limit)

  template <class V>
  void visit(V& v) {
    const Range depth = between(1, 4096);
    v.integer("search_jobs", search_jobs, depth, "neighbour-search job queue");
    v.integer("ns_collect", ns_collect, depth, "per lane: lookup -> collection buffer");
    v.integer("ns_distance", ns_distance, depth, "per lane: collection -> distance buffer");
    v.integer("ns_finish", ns_finish, depth, "per lane: distance -> finish buffer");
    v.integer("ns_dedup", ns_dedup, depth, "lanes -> deduplication");
    v.integer("ns_chunks", ns_chunks, depth, "lanes -> distance units: distance tasks");
    v.integer("extensions", extensions, depth, "motion requests to collision check");
    v.integer("cc_check_points", cc_check_points, depth, "shared check-point queue");
    v.integer("cc_gather", cc_gather, depth, "per unit: kinematics -> gather buffer");
    v.integer("cc_cells", cc_cells, depth, "per unit: cell generation -> address collection");
    v.integer("cc_collect", cc_collect, depth, "per unit: address collection -> collector");
    v.integer("cc_load", cc_load, depth, "per unit: gather -> OBB load buffer");
    v.integer("cc_sat", cc_sat, depth, "per unit: OBB load -> SAT buffer");
    v.integer("refinement", refinement, depth, "tree refinement input");
    v.integer("cc_requests", cc_requests, depth, "refinement -> collision check");
    v.integer("cc_responses", cc_responses, depth, "collision check -> refinement");
  }
};

struct SamplingConfig {
  std::string variant = "lfsr";
  int lfsr_lanes = 2;            // LFSR lanes (one sample each per batch); set by parallelism
  int filter_comparators = 8;    // distance/cell comparisons per cycle in the sample filter
  VariantSections variant_keys;  // architecture.sampling.<variant>.* (variant_keys.h)

  template <class V>
  void visit(V& v) {
    v.text("variant", variant, {}, "module variant");
    v.integer("lfsr_lanes", lfsr_lanes, between(1, 64),
              "LFSR lanes (default: architecture.parallelism)");
    v.integer("filter_comparators", filter_comparators, between(1, 1024), "filter width");
    variant_keys.visit(v, variant);
  }
};

struct NeighborSearchConfig {
  std::string variant = "grid";
  int lanes = 2;  // parallel lanes (parallelism factor)
  // The distance units, a pool shared by the lanes (Sec. IV-C2 task-level parallelism): a job's
  // candidates are cut into tasks of distance_chunk candidates, each run on whichever unit is
  // free. One per lane by default (set by parallelism), so the default design keeps one lane's
  // worth of multipliers per lane.
  int distance_units = 2;
  int distance_chunk = 8;        // candidates per distance task
  int distance_multipliers = 8;  // per unit; a distance issues every ceil(D / m) cycles
  int distance_pipeline = 3;
  int steer_latency = 12;   // divide + square root + scale, per x_new
  int address_latency = 2;  // cell address (clamp + hash) per cell looked up
  // The variants' own keys (architecture.neighbor_search.<variant>.*), declared by their
  // registrations: mbr_tree's fanout, bound_multipliers and nn_leaves.
  VariantSections variant_keys;

  template <class V>
  void visit(V& v) {
    v.text("variant", variant, {}, "module variant");
    v.integer("lanes", lanes, between(1, 64), "parallel lanes (default: architecture.parallelism)");
    v.integer("distance_units", distance_units, between(1, 64),
              "distance units shared by the lanes (default: architecture.parallelism)");
    v.integer("distance_chunk", distance_chunk, between(1, 4096), "candidates per distance task");
    v.integer("distance_multipliers", distance_multipliers, between(1, 64),
              "multipliers per distance unit");
    v.integer("distance_pipeline", distance_pipeline, between(0, 64), "distance unit depth");
    v.integer("steer_latency", steer_latency, between(1, 1000), "steering cycles");
    v.integer("address_latency", address_latency, between(1, 1000), "cycles per cell address");
    variant_keys.visit(v, variant);
  }
};

// The Grid Search Engine's variant. Empty: the one that follows the Neighbor Search variant's
// technique (the multi-resolution engine for grid search, none for brute force); a variant named
// here must agree with it.
struct GridEngineConfig {
  std::string variant;
  VariantSections variant_keys;  // architecture.grid_engine.<variant>.* (variant_keys.h)

  template <class V>
  void visit(V& v) {
    v.text("variant", variant, {}, "module variant (empty: follows neighbor_search.variant)");
    variant_keys.visit(v, variant);
  }
};

struct CollisionCheckConfig {
  std::string variant = "grid";
  int units = 2;             // collision-check units sharing the check-point queue
  int sat_units = 2;         // SAT units per collision-check unit
  int sat_multipliers = 78;  // per SAT unit: a test takes ceil(multiplies / m) cycles + pipeline
  int sat_pipeline = 4;
  int fk_multipliers = 48;  // per unit, for the robot's forward kinematics
  // The SAT datapath's formulation: "paper" counts 459 multiplies and 315 additions per OBB-OBB
  // test (Sec. III-A), "ericson" the 117 and 96 of models/geometry/sat.h. It sets the cycles per
  // test, the SAT adders and comparators per multiplier, and the energy of a test.
  std::string sat_formulation = "paper";
  // Box testers per unit, each a box against a link's AABB per cycle: the mbr_tree variant's
  // record entries, or the grid variant's loaded obstacle AABBs with
  // planner.obstacle_grid.aabb_test. 2 is for the grid: a link collects few obstacles, and 8
  // testers ran the arms within 0.6% of 2, 1 within 5% (viperx300, 25 obstacles);
  // configs/arch/moped.yaml sets 8, one node's entries per cycle.
  int box_testers = 2;
  // The variants' own keys (architecture.collision_check.<variant>.*), declared by their
  // registrations: mbr_tree's fanout.
  VariantSections variant_keys;

  template <class V>
  void visit(V& v) {
    v.text("variant", variant, {}, "module variant");
    v.integer("units", units, between(1, 64),
              "collision-check units (default: architecture.parallelism)");
    v.integer("sat_units", sat_units, between(1, 64), "SAT units per unit");
    v.integer("sat_multipliers", sat_multipliers, between(1, 1024), "multipliers per SAT unit");
    v.integer("sat_pipeline", sat_pipeline, between(0, 64), "SAT pipeline depth");
    v.integer("fk_multipliers", fk_multipliers, between(1, 1024), "forward-kinematics multipliers");
    v.text("sat_formulation", sat_formulation, {"paper", "ericson"},
           "SAT operation counts: paper 459/315, ericson 117/96 multiplies/additions");
    v.integer("box_testers", box_testers, between(1, 512),
              "box-against-link-AABB tests per cycle per unit (mbr_tree; grid with aabb_test)");
    variant_keys.visit(v, variant);
  }
};

struct TreeRefinementConfig {
  std::string variant = "speculative";
  int cost_units = 8;  // cost-to-come adders / comparators per cycle
  // D, batches in flight (Sec. III-B2): batch k searches the tree as committed through batch
  // k - D, so its sampling, search and extension checks overlap the commits of the D - 1 before
  // it. 1: each batch waits for the previous commit. It changes what is planned, so the planner
  // gets it too (planner.speculation_depth, copied by RunConfig). The default, 2, is the
  // smallest depth at which the front of one batch overlaps the commit of the one before, as the
  // paper's pipeline does (our choice: the paper gives no depth).
  int speculation_depth = 2;
  // Correctness-ensured speculation (MOPED's): at its back a batch whose front a later commit
  // made stale (a node committed since its view is nearer a sample than its x_nearest, or within
  // r_near of an x_new) runs its front again on the tree as it is now; with exact neighbour
  // search the plan is then the D = 1 plan. false: ScaleMPA's, the front's result stands.
  // It changes what is planned, so the planner gets it too (planner.reexecute_stale).
  bool reexecute = false;
  VariantSections variant_keys;  // architecture.tree_refinement.<variant>.* (variant_keys.h)

  template <class V>
  void visit(V& v) {
    v.text("variant", variant, {}, "module variant");
    v.integer("cost_units", cost_units, between(1, 1024), "cost adders and comparators");
    v.integer("speculation_depth", speculation_depth, between(1, 8),
              "batches in flight: batch k searches the tree committed through batch k - D");
    v.flag("reexecute", reexecute,
           "re-run a batch's front that later commits made stale (MOPED's speculation)");
    v.check(!reexecute || speculation_depth > 1, "reexecute",
            "re-execution needs speculation_depth > 1 (at 1 no front is ever stale)");
    variant_keys.visit(v, variant);
  }
};

// MatchLib-Pacer-style random backpressure: every FIFO write is refused with this probability
// for a random 1..max_cycles cycles. It changes timing, never the plan.
struct BackpressureConfig {
  double probability = 0;
  int max_cycles = 8;
  std::int64_t seed = 1;

  template <class V>
  void visit(V& v) {
    v.number("probability", probability, between(0, 0.99), "chance a write is refused");
    v.integer("max_cycles", max_cycles, between(1, 1 << 20), "longest refusal");
    v.integer("seed", seed, between(0, 9.0e15), "backpressure seed");
  }
};

struct ArchitectureConfig {
  std::string name = "scalempa";
  double clock_mhz = 500;  // the paper's 28 nm prototype
  // The robot DOF the datapaths and memory words are built for: one chip for all four robots, so
  // Baxter's 7. A robot with more joints (or more link OBBs) does not fit.
  int max_dof = 7;
  // The parallelism factor N (Sec. IV-C2): samples per batch (planner.samples_per_batch), LFSR
  // lanes, neighbour-search lanes and distance units and collision-check units, each unless set
  // on its own.
  int parallelism = 2;
  // The technology table (configs/tech/NAME.yaml) for area and power; absent: "28nm".
  TechTable tech;
  SamplingConfig sampling;
  NeighborSearchConfig neighbor_search;
  GridEngineConfig grid_engine;
  CollisionCheckConfig collision_check;
  TreeRefinementConfig tree_refinement;
  FifoDepthsConfig fifos;
  MemoriesConfig memories;
  BackpressureConfig backpressure;
  DatapathConfig datapath;

  template <class V>
  void visit(V& v) {
    v.text("name", name, {}, "architecture name");
    v.number("clock_mhz", clock_mhz, between(1, 10000), "clock frequency");
    v.integer("max_dof", max_dof, between(1, 16), "robot DOF the datapaths are built for");
    v.integer("parallelism", parallelism, between(1, 64),
              "parallelism factor N: batch size, LFSR lanes, NS lanes, distance units, CC units");
    v.section("sampling", sampling);
    v.section("neighbor_search", neighbor_search);
    v.section("grid_engine", grid_engine);
    v.section("collision_check", collision_check);
    v.section("tree_refinement", tree_refinement);
    v.section("fifos", fifos);
    v.section("memories", memories);
    v.section("backpressure", backpressure);
    v.section("datapath", datapath);
    v.section("tech", tech, "tech");
  }
};

}  // namespace scalempa
