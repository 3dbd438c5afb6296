#pragma once
// The Collision Check Module. Every motion to check (extensions from Neighbor Search; parent,
// rewire and goal motions from Tree Refinement) is cut into its Q check points, which go into
// one shared queue; `units` collision-check units take points from it as they come free
// (dynamic scheduling). A unit is a chain of buffered pipeline stages, so consecutive check
// points overlap:
//   kinematics  the robot's link OBBs at the check point
//   gather      each link's candidate obstacles (variant-specific: every obstacle in one stage,
//               or the grid's own stages: obstacle-cell generation, address collection from the
//               obstacle hash grid, and the obstacle collector merging repeated IDs)
//   load        the candidates' OBBs from the Obstacle OBB Memory, independent reads
//   sat         SAT tests on the unit's SAT units, stopping at the first overlap; a test costs
//               ceil(multiplies / sat_multipliers) cycles in the configured formulation
// A motion is decided when all its points are done or one collides; points of a motion already
// known to collide are dropped as they reach a unit.
#include <map>
#include <string>
#include <vector>

#include "models/geometry/sat.h"
#include "models/planning/obstacle_sat.h"
#include "models/planning/robot_datapath.h"
#include "modules/collision_check/collision_check_if.h"

namespace scalempa {

class CollisionCheckModule : public CollisionCheckIf {
 public:
  CollisionCheckModule(sc_core::sc_module_name name, BuildContext& ctx);

  // The units, SAT units, kinematics, motion table and stage buffers; a variant adds its own.
  ModuleDesign inventory() const override;
  // Its units and their SAT units; a variant adds its own (cell lanes, box testers).
  std::vector<TunableResource> tunables() const override;
  // The task's SAT decision in the planner's arithmetic (ObstacleSat), as the kernel's checker.
  void start_task(TaskContext& task) override;
  // Multiplies of the robot's forward kinematics for one configuration (our estimate: a 3x4
  // transform product per joint, 36, plus 12 per link box; a drone needs none).
  static int kinematics_multiplies(const Robot& robot);
  // What one configuration's kinematics costs on this datapath: in fixed mode each joint's sine
  // and cosine add an interpolation (a multiply and two additions each) after the table read.
  int fk_multiplies() const;
  int fk_additions() const;
  // The units' sine ROM reads (fixed point: a sine and a cosine per joint and check point).
  std::vector<BankStats> rom_reads() const override;

 protected:
  // Who fills a point's candidates between the kinematics and OBB-load stages: the module's
  // gather stage calling gather(), or the variant's own stages, reading gather_input(unit) and
  // writing gather_output(unit), which it spawns itself.
  enum class GatherStages { kBuiltin, kVariant };
  CollisionCheckModule(sc_core::sc_module_name name, BuildContext& ctx, GatherStages gather);

  struct Point {
    int motion = 0;
    Config q;
    double margin = 0;  // swept margin of the point's motion (CollisionChecker::motion_margin)
    std::vector<Obb> links;
    std::vector<std::vector<int>> candidates;  // per link
    std::int64_t start = 0;
    CriticalPath path;  // its motion's, from the dispatch on
    std::int64_t batch = 0;  // its motion's, for the trace
  };
  // Fills point.candidates; waits for its own lookups and merging (GatherStages::kBuiltin only).
  virtual void gather(Point& point, int unit);
  // After the load stage has read a point's candidate OBBs and before SAT: a variant may drop
  // candidates here (and wait for the tests that drop them). Nothing by default.
  virtual void after_load(Point& /*point*/, int /*unit*/) {}
  BoundedFifo<Point>* gather_input(int unit) const {
    return units_[static_cast<std::size_t>(unit)].to_gather;
  }
  BoundedFifo<Point>* gather_output(int unit) const {
    return units_[static_cast<std::size_t>(unit)].to_load;
  }
  const std::string& unit_name(int unit) const {
    return units_[static_cast<std::size_t>(unit)].name;
  }
  // A check point in a stage buffer: its motion's ID and its configuration.
  int point_bits() const;
  // One full SAT test's operations in the configured formulation.
  SatOpCount sat_cost() const;
  // Empties a point's per-link lists for a new check point, keeping their storage.
  static void reset_candidates(Point& point);

 private:
  struct Motion {
    bool from_refinement = false;
    Candidate candidate;  // an extension's sample
    int tag = 0;
    int remaining = 0;
    bool collided = false;
    CriticalPath path;  // of the point done last
  };
  // Cuts the motion into its points, each carrying `path` (which moves on as they go in) and
  // its batch (for the trace).
  void dispatch(int motion_id, const Config& from, const Config& to, CriticalPath& path,
                std::int64_t batch);
  void extension_dispatcher();
  void request_dispatcher();
  void kinematics_stage(int unit);
  void gather_stage(int unit);
  void load_stage(int unit);
  void sat_stage(int unit);
  void point_done(Point& point, bool collided);

  struct Unit {
    BoundedFifo<Point>* to_gather;
    BoundedFifo<Point>* to_load;
    BoundedFifo<Point>* to_sat;
    UnitActivity* kinematics;
    UnitActivity* sat;
    std::string name;
    AccessChains loads;  // the load stage's OBB reads, rebuilt per point
    // The stages' trace names, built once rather than per point (gather and load are no one
    // unit's work: they carry their own busy signal).
    Stage gather_trace, load_trace;
    std::string sat_trace;
    std::int64_t rom_reads = 0;
  };
  static std::string rom_bank(int unit);
  BoundedFifo<Point>* points_;  // the shared check-point queue: the module's input FIFO
  std::vector<Unit> units_;
  std::map<int, Motion> motions_;
  // Points whose check is done, kept with their lists' storage for the next ones: a check point
  // would otherwise allocate its link boxes and candidate lists afresh (host time only).
  std::vector<Point> spare_points_;
  int next_motion_ = 0;
  RobotDatapath datapath_;   // check points and link boxes as the kernel's checker makes them
  int rom_reads_per_point_;  // sine and cosine reads: 2 D with a fixed datapath, none for a drone
  ObstacleSat sat_;          // this task's
  ActionCounter::Id check_point_, link_box_, sat_test_;
  int gather_entry_ = 0, load_entry_ = 0, points_full_ = 0;  // critical-path entries
};

}  // namespace scalempa
