#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "modules/collision_check/collision_check_module.h"

#include "models/geometry/sat.h"
#include "models/planning/collision_checker.h"

namespace scalempa {

CollisionCheckModule::CollisionCheckModule(sc_core::sc_module_name name, Netlist& net)
    : sc_core::sc_module(name), obb_memory("obb_memory"), net_(net) {
  obb_memory.socket.bind(net.obstacle_obb_memory->socket);
  const FifoDepthsConfig& f = net.arch.fifos;
  points_ = net.own_fifo<Point>("cc_check_points", f.cc_check_points);
  for (int u = 0; u < net.arch.collision_check.units; ++u) {
    const std::string p = "cc_unit" + std::to_string(u);
    units_.push_back({net.own_fifo<Point>((p + "_gather").c_str(), f.cc_gather),
                      net.own_fifo<Point>((p + "_load").c_str(), f.cc_load),
                      net.own_fifo<Point>((p + "_sat").c_str(), f.cc_sat),
                      net.unit(p + ".kinematics", "cc_kinematics"), net.unit(p + ".sat", "sat"),
                      p});
  }
  for (int u = 0; u < net.arch.collision_check.units; ++u) {
    sc_core::sc_spawn([this, u] { kinematics_stage(u); },
                      sc_core::sc_gen_unique_name("kinematics"));
    sc_core::sc_spawn([this, u] { gather_stage(u); }, sc_core::sc_gen_unique_name("gather"));
    sc_core::sc_spawn([this, u] { load_stage(u); }, sc_core::sc_gen_unique_name("load"));
    sc_core::sc_spawn([this, u] { sat_stage(u); }, sc_core::sc_gen_unique_name("sat"));
  }
  sc_core::sc_spawn([this] { extension_dispatcher(); }, "extension_dispatcher");
  sc_core::sc_spawn([this] { request_dispatcher(); }, "request_dispatcher");
}

int CollisionCheckModule::kinematics_multiplies(const Robot& robot) {
  return robot.is_drone() ? 0 : 36 * robot.dof() + 12 * robot.link_count();
}

void CollisionCheckModule::dispatch(int motion_id, const Config& from, const Config& to) {
  SimTask& t = *net_.task;
  ++t.stats.motions_checked;
  // The same points as CollisionChecker::motion_free, computed the same way.
  const int q = CollisionChecker::check_points(from, to, net_.planner.resolution());
  const double margin =
      CollisionChecker::motion_margin(net_.robot, from, to, q, net_.planner.swept_margin);
  motions_[motion_id].remaining = q - 1;
  for (int k = 1; k < q; ++k) {
    const double s = static_cast<double>(k) / (q - 1);
    Point p;
    p.motion = motion_id;
    p.q = from + s * (to - from);
    p.margin = margin;
    points_->write(p);
  }
}

void CollisionCheckModule::extension_dispatcher() {
  for (;;) {
    const int c = net_.extensions->read();
    SimTask& t = *net_.task;
    const Candidate& cand = t.batch[static_cast<std::size_t>(c)];
    const int id = next_motion_++;
    motions_[id] = Motion{false, c, 0, 0, false};
    dispatch(id, t.kernel.tree().q(cand.nearest), cand.x_new);
  }
}

void CollisionCheckModule::request_dispatcher() {
  for (;;) {
    const MotionRequest r = net_.cc_requests->read();
    const int id = next_motion_++;
    motions_[id] = Motion{true, 0, r.tag, 0, false};
    dispatch(id, r.from, r.to);
  }
}

void CollisionCheckModule::kinematics_stage(int unit) {
  Unit& U = units_[static_cast<std::size_t>(unit)];
  const auto& cc = net_.arch.collision_check;
  const int cycles =
      1 + (kinematics_multiplies(net_.robot) + cc.fk_multipliers - 1) / cc.fk_multipliers;
  for (;;) {
    Point p = points_->read();
    p.start = net_.clock.now();
    if (motions_[p.motion].collided) {  // already decided: drop the point
      point_done(p, true);
      continue;
    }
    net_.robot.link_obbs(p.q, p.links);
    auto& act = net_.activity.collision_check;
    ++act.check_points;
    act.fk_multiplies += kinematics_multiplies(net_.robot);
    act.link_boxes += static_cast<std::int64_t>(p.links.size());
    for (Obb& link : p.links) link.half_extents.array() += p.margin;
    U.kinematics->work(net_.clock, cycles);
    U.to_gather->write(std::move(p));
  }
}

void CollisionCheckModule::gather_stage(int unit) {
  Unit& U = units_[static_cast<std::size_t>(unit)];
  for (;;) {
    Point p = U.to_gather->read();
    const std::int64_t t0 = net_.clock.now();
    gather(p, unit);
    net_.trace.record("collision_check", U.name + ".gather", "obstacle gather", t0,
                      net_.clock.now());
    U.to_load->write(std::move(p));
  }
}

void CollisionCheckModule::load_stage(int unit) {
  Unit& U = units_[static_cast<std::size_t>(unit)];
  for (;;) {
    Point p = U.to_load->read();
    int n = 0;
    for (const auto& c : p.candidates) n += static_cast<int>(c.size());
    const std::int64_t t0 = net_.clock.now();
    obb_memory.access(net_.clock, 0, n, false, false);
    net_.trace.record("collision_check", U.name + ".load", "OBB load", t0, net_.clock.now());
    U.to_sat->write(std::move(p));
  }
}

void CollisionCheckModule::sat_stage(int unit) {
  Unit& U = units_[static_cast<std::size_t>(unit)];
  const auto& cc = net_.arch.collision_check;
  const int per_test =
      (sat_full_op_count().multiplies + cc.sat_multipliers - 1) / cc.sat_multipliers;
  for (;;) {
    Point p = U.to_sat->read();
    SimTask& t = *net_.task;
    const std::int64_t t0 = net_.clock.now();
    ++t.stats.check_points;
    const auto& obstacles = t.task.obstacles;
    bool collided = false;
    std::int64_t rounds = 0;
    // Links in order, each link's candidates on the SAT units a round at a time: a round's
    // tests all run, and the first round with an overlap ends the point.
    for (std::size_t l = 0; l < p.links.size() && !collided; ++l) {
      const auto& cand = p.candidates[l];
      t.stats.sat_candidates_per_obb.add(static_cast<std::int64_t>(cand.size()));
      for (std::size_t i = 0; i < cand.size() && !collided;
           i += static_cast<std::size_t>(cc.sat_units)) {
        ++rounds;
        for (std::size_t k = i; k < cand.size() && k < i + static_cast<std::size_t>(cc.sat_units);
             ++k) {
          ++t.stats.sat_tests;
          ++net_.activity.collision_check.sat_tests;
          if (obb_overlap(p.links[l], obstacles[static_cast<std::size_t>(cand[k])]))
            collided = true;
        }
      }
    }
    U.sat->work(net_.clock, rounds * per_test + (rounds > 0 ? cc.sat_pipeline : 0));
    net_.trace.record("collision_check", U.name + ".sat",
                      collided ? "SAT (collision)" : "SAT (free)", t0, net_.clock.now());
    point_done(p, collided);
  }
}

void CollisionCheckModule::point_done(const Point& point, bool collided) {
  Motion& m = motions_[point.motion];
  m.collided |= collided;
  if (--m.remaining > 0) return;
  const Motion done = m;
  motions_.erase(point.motion);
  if (done.from_refinement) {
    net_.cc_responses->write({done.tag, !done.collided});
  } else if (done.collided) {
    net_.task->batch[static_cast<std::size_t>(done.candidate)].alive = false;
    net_.refinement->write({RefineMessage::kDropped, done.candidate});
  } else {
    net_.search_jobs->write({SearchJob::kNeighborhood, done.candidate});
  }
}

}  // namespace scalempa
