#pragma once
// The RRT* parameters shared by every planner (and by the accelerator model, which plans the
// same way).
#include <cstdint>
#include <string>

#include "models/config/datapath_config.h"
#include "models/config/kernel_twin.h"
#include "models/config/visitor.h"

namespace scalempa {

// A grid memory's IDs are held on the host too: at most this many, so that no config can exhaust
// the host's memory (the paper's memories hold about 100,000).
inline constexpr double kMaxGridIds = 1 << 26;

// The multi-resolution node grid (Sec. IV-A) and its hash-grid storage (Sec. IV-B).
struct NodeGridConfig {
  int levels = 3;          // resolution levels (1: single resolution)
  double finest_cell = 0;  // cell side of the finest level; 0: 10 x stride
  double level_ratio = 2;  // each coarser level's cell is this much larger
  // Use the finest level with >= this many nodes per cell of the explored region's AABB. 8 gives
  // the drone the paper's hit rate (71% against 72%, Sec. IV-A) with 2.2 cells per query; 16
  // reads twice the nodes per hit for 12 points more hit rate.
  double density_threshold = 8;
  bool folding = true;  // the coarsest level, when not in use, gives its entries to
                        // the finest level once that fills beyond fold_load
  double fold_load = 0.75;
  // The level of neighbourhood (radius) queries: "finest", the finest level still active, or
  // "selected", the level the density rule chose for the batch's nearest-node queries. The r-box
  // (side 2 r <= 4 x stride) is small against even the finest cell (10 x stride), so the finest
  // level reads at most 2 cells per dimension and, of their nodes, only the box's neighbourhood;
  // a coarse level would hand every node of its large cells to the distance units.
  std::string range_level = "finest";
  // The nearest-node search: "ring", the paper's (the hit cell, or the first non-empty ring of
  // Manhattan distance, and the nearest of their nodes: approximate), or "ball", the classic
  // grid stopping rule after it: every further cell whose box is nearer to the query than the
  // best node found so far, nearest cell first, until none is or `nn_ball_cells` cells were read
  // (exact when the bound does not stop it).
  std::string nn_search = "ring";
  int nn_ball_cells = 8;
  // The walk's queue of cells still to consider, nearest first (entries; a full queue drops
  // its farthest): the hardware's, so the software planner's walk is the same.
  int nn_ball_queue = 16;
  // The level the ball walks: "selected", the first ring's, or "finest" (every level holds every
  // node, and a fine cell brings fewer nodes from beyond the radius, but the ball spans more
  // cells). 8 cells at the selected level is the cheapest point that reaches the paper's 92.5%
  // exact on every robot (docs/results/nn-search.md).
  std::string nn_ball_level = "selected";
  // The Multi-resolution Hash-grid Memory's sizes. Not keys here: they are the memory's, set in
  // architecture.memories.multires_hash_grid and copied in when a run config is loaded, so the
  // software planner and the model size the same memory from one key each.
  int entries = 1024;        // Grid Memory entries per level
  int local_capacity = 16;   // node IDs in an entry's local buffer
  int linked_chunks = 1024;  // Linked Memory chunks, shared by all levels
  int chunk_capacity = 16;   // node IDs per chunk

  double cell(double stride) const { return finest_cell > 0 ? finest_cell : 10 * stride; }
  bool ball() const { return nn_search == "ball"; }  // the ball phase is built and runs

  template <class V>
  void visit(V& v) {
    v.integer("levels", levels, between(1, 8), "resolution levels");
    v.number("finest_cell", finest_cell, between(0, 1e6), "finest cell side (0: 10 x stride)");
    v.number("level_ratio", level_ratio, between(1.01, 64), "cell growth per coarser level");
    v.number("density_threshold", density_threshold, {0, 1e6, false},
             "nodes per cell to use a level");
    v.flag("folding", folding, "give coarse levels' memory to finer levels");
    v.number("fold_load", fold_load, between(0, 1),
             "finest-level load factor that triggers a fold");
    v.text("range_level", range_level, {"finest", "selected"},
           "level of neighbourhood queries (finest active, or the nearest query's)");
    v.text("nn_search", nn_search, {"ring", "ball"},
           "nearest search: first non-empty ring, or also the cells nearer than the best found");
    v.integer("nn_ball_cells", nn_ball_cells, between(1, 1 << 20),
              "most cells the ball search reads after the first ring");
    v.text("nn_ball_level", nn_ball_level, {"finest", "selected"},
           "level of the ball search's cells (finest active, or the first ring's)");
    v.integer("nn_ball_queue", nn_ball_queue, between(1, 1 << 16),
              "entries of the ball search's queue of cells to consider");
    v.check(finest_cell == 0 || finest_cell >= 1e-6, "finest_cell",
            "a cell side must be 0 (10 x stride) or at least 1e-6");
  }
};

// The obstacle hash grid over the 3D workspace (Sec. III-A).
struct ObstacleGridConfig {
  double cell = 0;  // cell side; 0: automatic (obstacle_cell_side, models/grid/obstacle_grid.h)
  // Which cells a box (an obstacle when it is stored, a link at a check point) is in: "obb", the
  // cells of its AABB that its own three axes do not separate from it (a conservative 6-axis
  // test: no cell it touches is left out), or "aabb", every cell of its AABB. A long link at an
  // angle has an AABB far larger than itself, and the cells in its AABB but off the link only
  // bring SAT candidates it cannot touch.
  std::string cell_test = "obb";
  // A collected obstacle is a SAT candidate only if its AABB meets the link's AABB (six compares,
  // the AABB stored with the OBB): the bounding-volume stage MOPED puts before SAT, here after
  // the grid's cells. On by default, though the paper describes none: with cells the size of a
  // link (the automatic cell), it is what brings SAT candidates per OBB to the paper's 0.91
  // (0.07-1.15 over the 20 settings, against 1.1-11 without it). It changes the SAT tests made,
  // never their answers.
  bool aabb_test = true;
  // The Obstacle Hash-grid Memory's sizes, set in architecture.memories.obstacle_hash_grid (see
  // NodeGridConfig).
  int entries = 4096;
  int local_capacity = 4;
  int linked_chunks = 512;
  int chunk_capacity = 4;

  template <class V>
  void visit(V& v) {
    v.number("cell", cell, between(0, 1e6), "cell side (0: robot OBB or obstacle size)");
    v.text("cell_test", cell_test, {"obb", "aabb"},
           "cells of a box: those its OBB meets, or all of its AABB");
    v.flag("aabb_test", aabb_test, "SAT only for collected obstacles whose AABB meets the link's");
    v.check(cell == 0 || cell >= 1e-6, "cell",
            "a cell side must be 0 (automatic) or at least 1e-6");
  }
};

// The ablation switches of the paper's Fig. 14 and Sec. V-E, for the grid planner. A feature
// that is off falls back to the baseline's brute force.
struct FeatureConfig {
  bool parallel_batches = true;      // T1: batches of samples_per_batch samples
  bool grid_neighbor_search = true;  // T2
  bool grid_collision_check = true;  // T3
  bool multi_resolution = true;      // off: one level (the finest)
  bool hashing = true;               // off: a dense grid (unbounded, to measure its footprint)
  // Not keys: the software twins of the Neighbor Search and Collision Check variants
  // (kernel_twin.h), set with grid_neighbor_search and grid_collision_check by the checked
  // config. Empty: the grid's if the switch is on, brute force if it is off.
  NeighborIndexTwin neighbor_index;
  CollisionFilterTwin collision_filter;
  // The twins the planner builds (defined in models/planning/kernel_twins.cpp).
  NeighborIndexTwin index() const;
  CollisionFilterTwin filter() const;

  template <class V>
  void visit(V& v) {
    v.flag("parallel_batches", parallel_batches, "T1: conditional parallelism");
    v.flag("grid_neighbor_search", grid_neighbor_search, "T2: grid-based neighbour search");
    v.flag("grid_collision_check", grid_collision_check, "T3: grid-based collision check");
    v.flag("multi_resolution", multi_resolution, "multi-resolution node grid");
    v.flag("hashing", hashing, "hash-grid storage (off: dense)");
  }
};

struct PlannerConfig {
  double stride = 2.0;              // steering step (C-space units): 2 for the drone, 0.1 arms
  double collision_resolution = 0;  // spacing of the Q check points; 0: stride / 8
  bool swept_margin = true;         // check points with links grown to cover the motion between
  double goal_bias = 0.05;          // probability that x_rand is the goal
  double goal_tolerance = 0;        // a node this close to the goal connects to it; 0: stride
  int max_iterations = 20000;       // samples drawn per task: a cap, or the budget (below)
  double time_limit_s = 60;         // host seconds per task (as OMPL's solve time); 0: none
  std::int64_t seed = 1;            // sample stream seed (task t uses derive_seed(seed, t))
  int refine_iterations = 0;        // samples drawn after the first solution
  double near_gamma = 0;            // r_near = min(gamma (log n / n)^(1/d), max); 0: 10 x stride
  double near_radius_max = 0;       // 0: 2 x stride
  int samples_per_batch = 2;        // N (T1); set by architecture.parallelism unless given
  double min_sample_distance = 0;   // sample filter distance; 0: stride
  // When a task ends: "first_solution", refine_iterations samples after the first path (or at
  // max_iterations), or "budget", after exactly max_iterations samples of the stream whether
  // or not (and however early) a path was found, refining it all along; the path reported is
  // the best at the end. Budget runs give every design the same work (the same samples), so
  // cycles and energy per iteration compare designs without success or first-solution luck in
  // the ratio (the paper's ablation runs so). A full memory or time_limit_s still ends a task.
  std::string termination = "first_solution";
  // Where x_rand comes from: "lfsr", the Sampling Module's 16-bit LFSR lanes (the paper's
  // hardware), or "rng", a 64-bit software generator (the reference). It follows
  // architecture.sampling.variant, or sets it when the variant is not given.
  std::string sampler = "lfsr";
  FeatureConfig features;
  NodeGridConfig node_grid;
  ObstacleGridConfig obstacle_grid;
  // Not keys of their own: the architecture's, copied by RunConfig (as the grid memory sizes),
  // because they change what is planned. Batches in flight (architecture.tree_refinement.
  // speculation_depth), and the tree nodes the Exploration Tree Memory holds
  // (architecture.memories.exploration_tree.nodes; 0: no limit).
  int speculation_depth = 1;
  int tree_capacity = 0;
  // Re-run a batch's front that later commits made stale
  // (architecture.tree_refinement.reexecute; see RrtKernel::revalidate).
  bool reexecute_stale = false;
  // The datapath's arithmetic (architecture.datapath): configurations, distances, kinematics
  // and the SAT in fixed point.
  DatapathConfig datapath;

  double resolution() const { return collision_resolution > 0 ? collision_resolution : stride / 8; }
  double tolerance() const { return goal_tolerance > 0 ? goal_tolerance : stride; }
  double gamma() const { return near_gamma > 0 ? near_gamma : 10 * stride; }
  double radius_max() const { return near_radius_max > 0 ? near_radius_max : 2 * stride; }
  double filter_distance() const { return min_sample_distance > 0 ? min_sample_distance : stride; }
  // Samples per batch as planned: N with conditional parallelism (T1), else one.
  int batch_size() const { return features.parallel_batches ? samples_per_batch : 1; }
  bool lfsr_sampler() const { return sampler == "lfsr"; }
  bool budget() const { return termination == "budget"; }

  template <class V>
  void visit(V& v) {
    v.number("stride", stride, between(1e-6, 1e6), "steering step");
    v.number("collision_resolution", collision_resolution, between(0, 1e6),
             "distance between motion check points (0: stride / 8)");
    v.flag("swept_margin", swept_margin, "grow links so motions are free between check points");
    v.number("goal_bias", goal_bias, between(0, 1), "probability of sampling the goal");
    v.number("goal_tolerance", goal_tolerance, between(0, 1e6),
             "goal connection distance (0: stride)");
    v.integer("max_iterations", max_iterations, between(1, 1e7), "samples per task at most");
    v.number("time_limit_s", time_limit_s, between(0, 86400),
             "host seconds per task before it ends `time_limit` (0: no limit)");
    v.integer("seed", seed, between(0, 9.0e15), "sample stream seed");
    v.integer("refine_iterations", refine_iterations, between(0, 1e7),
              "samples after first solution");
    v.text("termination", termination, {"first_solution", "budget"},
           "task end: first solution (+ refine_iterations), or exactly max_iterations samples");
    v.check(!budget() || refine_iterations == 0, "refine_iterations",
            "has no effect with planner.termination: budget (a budget run refines until "
            "max_iterations); leave it 0");
    v.number("near_gamma", near_gamma, between(0, 1e6), "RRT* radius constant (0: 10 x stride)");
    v.number("near_radius_max", near_radius_max, between(0, 1e6),
             "RRT* radius bound (0: 2 x stride)");
    v.integer("samples_per_batch", samples_per_batch, between(1, 64),
              "samples per batch (default: architecture.parallelism)");
    v.number("min_sample_distance", min_sample_distance, between(0, 1e6),
             "sample filter (0: stride)");
    v.text("sampler", sampler, {"lfsr", "rng"},
           "sample source: LFSR lanes or software RNG (follows architecture.sampling.variant)");
    v.section("features", features);
    v.section("node_grid", node_grid);
    v.section("obstacle_grid", obstacle_grid);
  }
};

}  // namespace scalempa
