#pragma once
// The Collision Check Module. Every motion to check (extensions from Neighbor Search; parent,
// rewire and goal motions from Tree Refinement) is cut into its Q check points, which go into
// one shared queue; `units` collision-check units take points from it as they come free
// (dynamic scheduling). A unit is four buffered pipeline stages:
//   kinematics  the robot's link OBBs at the check point
//   gather      each link's candidate obstacles (variant-specific: the obstacle hash grid with
//               the obstacle collector merging repeated IDs, or every obstacle)
//   load        the candidates' OBBs from the Obstacle OBB Memory
//   sat         SAT tests on the unit's SAT units, stopping at the first overlap
// A motion is decided when all its points are done or one collides; points of a motion already
// known to collide are dropped as they reach a unit.
#include <map>
#include <string>
#include <vector>

#include "modules/collision_check/collision_check_if.h"

namespace scalempa {

class CollisionCheckModule : public CollisionCheckIf {
 public:
  CollisionCheckModule(sc_core::sc_module_name name, BuildContext& ctx);

  // The units, SAT units, kinematics, motion table and stage buffers; a variant adds its own.
  ModuleDesign inventory() const override;
  // Multiplies of the robot's forward kinematics for one configuration (our estimate: a 3x4
  // transform product per joint, 36, plus 12 per link box; a drone needs none).
  static int kinematics_multiplies(const Robot& robot);

 protected:
  struct Point {
    int motion = 0;
    Config q;
    double margin = 0;  // swept margin of the point's motion (CollisionChecker::motion_margin)
    std::vector<Obb> links;
    std::vector<std::vector<int>> candidates;  // per link
    std::int64_t start = 0;
  };
  // Fills point.candidates; waits for its own lookups and merging.
  virtual void gather(Point& point, int unit) = 0;

 private:
  struct Motion {
    bool from_refinement = false;
    Candidate candidate;  // an extension's sample
    int tag = 0;
    int remaining = 0;
    bool collided = false;
  };
  void dispatch(int motion_id, const Config& from, const Config& to);
  void extension_dispatcher();
  void request_dispatcher();
  void kinematics_stage(int unit);
  void gather_stage(int unit);
  void load_stage(int unit);
  void sat_stage(int unit);
  void point_done(const Point& point, bool collided);

  struct Unit {
    BoundedFifo<Point>* to_gather;
    BoundedFifo<Point>* to_load;
    BoundedFifo<Point>* to_sat;
    UnitActivity* kinematics;
    UnitActivity* sat;
    std::string name;
  };
  BoundedFifo<Point>* points_;  // the shared check-point queue: the module's input FIFO
  std::vector<Unit> units_;
  std::map<int, Motion> motions_;
  int next_motion_ = 0;
  ActionCounter::Id check_point_, link_box_, sat_test_;
};

}  // namespace scalempa
