#define SC_INCLUDE_DYNAMIC_PROCESSES
#include "modules/collision_check/collision_check_module.h"

#include <algorithm>
#include <stdexcept>

#include "models/geometry/sat.h"
#include "models/grid/hash_grid.h"
#include "models/planning/collision_checker.h"
#include "models/power/datapath_widths.h"
#include "models/util/integer_math.h"

namespace scalempa {

CollisionCheckModule::CollisionCheckModule(sc_core::sc_module_name name, BuildContext& ctx)
    : CollisionCheckModule(name, ctx, GatherStages::kBuiltin) {}

CollisionCheckModule::CollisionCheckModule(sc_core::sc_module_name name, BuildContext& ctx,
                                           GatherStages gather)
    : CollisionCheckIf(name, ctx),
      datapath_(ctx.planner.datapath, ctx.robot),
      rom_reads_per_point_(
          datapath_.kinematics() != nullptr && !ctx.robot.is_drone() ? 2 * ctx.robot.dof() : 0) {
  const FifoDepthsConfig& f = ctx.arch.fifos;
  // A point waiting in a buffer waits for the next stage: a free unit, the gather, the OBB
  // load (so the OBB Memory), the SAT units.
  points_ = ctx.fifo<Point>("cc_check_points", f.cc_check_points, {"cc_kinematics"});
  for (int u = 0; u < ctx.arch.collision_check.units; ++u) {
    const std::string p = "cc_unit" + std::to_string(u);
    const std::string cc = "collision_check";
    const Stage gathers = gather == GatherStages::kBuiltin ? ctx.stage(cc, p + ".gather") : Stage{};
    // (A variant's own gather stages start with cell generation: the grid's.)
    const std::string gatherer = gather == GatherStages::kVariant ? "cc_cells" : "cc_kinematics";
    units_.push_back({ctx.fifo<Point>(p + "_gather", f.cc_gather, {"cc_gather", gatherer}),
                      ctx.fifo<Point>(p + "_load", f.cc_load, {"cc_load", "obstacle_obb_memory"}),
                      ctx.fifo<Point>(p + "_sat", f.cc_sat, {"sat"}),
                      ctx.unit(p + ".kinematics", "cc_kinematics"),
                      ctx.unit(p + ".sat", "sat"),
                      p,
                      {},
                      gathers,
                      ctx.stage(cc, p + ".load"),
                      p + ".sat",
                      0});
  }
  // A check point: the robot's forward kinematics (adders in the 3/4 ratio of a 3x4 transform
  // product); a link box written to the link registers; a full SAT test (all 15 axes in the
  // configured formulation, the obstacle OBB into the SAT registers).
  const SatOpCount sat = sat_cost();
  OperationCounts point, link, test;
  point.multiplies = fk_multiplies();
  point.additions = fk_additions();
  link.register_bits_written = obb_bits(ctx_.arch);
  test.multiplies = sat.multiplies;
  test.additions = sat.additions;
  test.comparisons = sat.comparisons;
  test.register_bits_written = obb_bits(ctx_.arch);
  check_point_ = actions_.declare("check_points", point);
  link_box_ = actions_.declare("link_boxes", link);
  sat_test_ = actions_.declare("sat_tests", test);
  gather_entry_ = path_entry("cc_gather", PathKind::kService, "cc_kinematics");
  load_entry_ = path_entry("cc_load", PathKind::kService, "obstacle_obb_memory");
  points_full_ = path_entry("cc_check_points", PathKind::kFifoFull);
  for (int u = 0; u < ctx.arch.collision_check.units; ++u) {
    sc_core::sc_spawn([this, u] { kinematics_stage(u); },
                      sc_core::sc_gen_unique_name("kinematics"));
    if (gather == GatherStages::kBuiltin)
      sc_core::sc_spawn([this, u] { gather_stage(u); }, sc_core::sc_gen_unique_name("gather"));
    sc_core::sc_spawn([this, u] { load_stage(u); }, sc_core::sc_gen_unique_name("load"));
    sc_core::sc_spawn([this, u] { sat_stage(u); }, sc_core::sc_gen_unique_name("sat"));
  }
  sc_core::sc_spawn([this] { extension_dispatcher(); }, "extension_dispatcher");
  sc_core::sc_spawn([this] { request_dispatcher(); }, "request_dispatcher");
}

SatOpCount CollisionCheckModule::sat_cost() const {
  SatOpCount c = sat_formulation_op_count(ctx_.arch.collision_check.sat_formulation);
  if (ctx_.arch.datapath.fixed()) {
    // The per-pair rounding margin (models/fixed/fixed_sat.h): the largest |d_k| (2 compares)
    // and half extent (5), then three affine bounds in the two (6 constant multiplies, 6
    // additions, plus 2 for d_k's rounding allowance) and their maximum (2 compares). Ours.
    c.multiplies += 6;
    c.additions += 8;
    c.comparisons += 9;
  }
  return c;
}

void CollisionCheckModule::gather(Point&, int) {
  throw std::logic_error(std::string(name()) + ": gather() of a variant with its own stages");
}

int CollisionCheckModule::kinematics_multiplies(const Robot& robot) {
  return robot.is_drone() ? 0 : 36 * robot.dof() + 12 * robot.link_count();
}

std::string CollisionCheckModule::rom_bank(int unit) {
  return "cc_unit" + std::to_string(unit) + "_sine_rom";
}

std::vector<BankStats> CollisionCheckModule::rom_reads() const {
  std::vector<BankStats> out;
  if (rom_reads_per_point_ == 0) return out;
  for (std::size_t u = 0; u < units_.size(); ++u)
    out.push_back({rom_bank(static_cast<int>(u)), units_[u].rom_reads, 0});
  return out;
}

// Every sine or cosine read from the table is interpolated: one multiply, two additions.
int CollisionCheckModule::fk_multiplies() const {
  return kinematics_multiplies(ctx_.robot) + rom_reads_per_point_;
}

int CollisionCheckModule::fk_additions() const {
  return static_cast<int>(0.75 * kinematics_multiplies(ctx_.robot)) + 2 * rom_reads_per_point_;
}

std::vector<TunableResource> CollisionCheckModule::tunables() const {
  return {{"collision_check.units",
           {"cc_kinematics", "cc_cells", "cc_collector", "cc_box_test", "sat"},
           ""},
          {"collision_check.sat_units", {"sat"}, ""}};
}

ModuleDesign CollisionCheckModule::inventory() const {
  const int built_dof = ctx_.arch.max_dof;  // joints the datapath is built for
  const auto& cc = ctx_.arch.collision_check;
  const auto& f = ctx_.arch.fifos;
  const std::int64_t units = cc.units;
  const std::int64_t sat_per_unit = cc.sat_units;
  const SatOpCount sat = sat_cost();
  ModuleDesign m{"collision_check", "kinematics, SAT units", {}, {}, {}};
  // A SAT unit: sat_multipliers multipliers and the adders and comparators of the test in the
  // same proportion (models/geometry/sat.h: the paper's 459 multiplies, 315 additions, 15
  // comparisons, or Ericson's 117, 96, 15).
  const std::int64_t sat_adders =
      ceil_div(static_cast<std::int64_t>(cc.sat_multipliers) * sat.additions, sat.multiplies);
  const std::int64_t sat_cmps =
      ceil_div(static_cast<std::int64_t>(cc.sat_multipliers) * sat.comparisons, sat.multiplies);
  m.parts.push_back(
      {"SAT multipliers", Primitive::kMultiplier, units * sat_per_unit * cc.sat_multipliers});
  m.parts.push_back({"SAT adders", Primitive::kAdder, units * sat_per_unit * sat_adders});
  m.parts.push_back({"SAT comparators", Primitive::kComparator, units * sat_per_unit * sat_cmps});
  // SAT registers: the two OBBs and, per pipeline stage, the test's temporaries.
  m.parts.push_back(
      {"SAT registers", Primitive::kRegisterBit,
       units * sat_per_unit *
           (2 * obb_bits(ctx_.arch) + cc.sat_pipeline * kSatTemporaries * word_bits(ctx_.arch))});
  // Forward kinematics: fk_multipliers multipliers, adders in the 3/4 ratio of a 3x4 transform
  // product (36 multiplies, 27 additions); the link OBBs it produces (one per built joint at most).
  m.parts.push_back({"kinematics multipliers", Primitive::kMultiplier, units * cc.fk_multipliers});
  m.parts.push_back(
      {"kinematics adders", Primitive::kAdder, units * ceil_div(3 * cc.fk_multipliers, 4)});
  m.parts.push_back(
      {"link OBB registers", Primitive::kRegisterBit, units * built_dof * obb_bits(ctx_.arch)});
  if (ctx_.arch.datapath.fixed()) {
    // Fixed point: a quarter-wave sine ROM per unit, read once for each joint's sine and once
    // for its cosine: row j holds entries j and j + 1, the two the interpolation needs (rows of
    // at least 32 bits, the table's narrowest macro). Charged as an SRAM macro of its size (a
    // ROM is no larger).
    // Below 12 bits the table has fewer than 32 rows, less than the smallest macro of our tech
    // tables (0.125 KB of 32-bit words): it is built as one.
    const int row_bits = std::max(32, 2 * word_bits(ctx_.arch));
    const int rows = std::max(32, FixedKinematics::rom_words_for(word_bits(ctx_.arch)) - 1);
    for (int u = 0; u < cc.units; ++u)
      m.banks.push_back({"collision_check", rom_bank(u), rows, row_bits, ""});
  }
  // Motion table: one entry per motion in flight (remaining points, collided, origin, tag).
  m.parts.push_back(
      {"motion table", Primitive::kRegisterBit,
       static_cast<std::int64_t>(f.extensions + f.cc_requests + f.cc_check_points) * 48});
  const int point = point_bits();
  m.fifos.push_back({"cc_check_points", f.cc_check_points, point});
  for (int u = 0; u < cc.units; ++u) {
    const std::string unit = "cc_unit" + std::to_string(u);
    m.fifos.push_back({unit + "_gather", f.cc_gather, point + word_bits(ctx_.arch)});
    // Candidate IDs of one obstacle-grid entry.
    m.fifos.push_back({unit + "_load", f.cc_load,
                       point + ctx_.arch.memories.obstacle_hash_grid.local_capacity * kIdBits});
    m.fifos.push_back({unit + "_sat", f.cc_sat, point + obb_bits(ctx_.arch)});
  }
  return m;
}

void CollisionCheckModule::dispatch(int motion_id, const Config& from, const Config& to,
                                    CriticalPath& path, std::int64_t batch) {
  ++task().stats.motions_checked;
  // The same points as CollisionChecker::motion_free, computed the same way.
  const int q = CollisionChecker::check_points(from, to, ctx_.planner.resolution());
  const double margin = datapath_.motion_margin(from, to, q, ctx_.planner.swept_margin);
  motions_[motion_id].remaining = q - 1;
  for (int k = 1; k < q; ++k) {
    Point p;
    if (!spare_points_.empty()) {
      p = std::move(spare_points_.back());
      spare_points_.pop_back();
    }
    p.motion = motion_id;
    p.q = datapath_.check_point(from, to, k, q);
    p.margin = margin;
    p.start = 0;
    p.path = path;
    p.batch = batch;
    points_->write(std::move(p));
    path.charge(points_full_, ctx_.clock.now());  // the next point waited for this one
  }
}

void CollisionCheckModule::extension_dispatcher() {
  for (;;) {
    Extension e = extensions->read();
    const int id = next_motion_++;
    const Config from = task().kernel.tree().q(e.candidate.nearest);
    const Config to = e.candidate.x_new;
    const std::int64_t batch = e.candidate.batch;
    motions_[id] = Motion{false, std::move(e.candidate), 0, 0, false, {}};
    dispatch(id, from, to, e.path, batch);
  }
}

void CollisionCheckModule::request_dispatcher() {
  for (;;) {
    MotionRequest r = requests->read();
    const int id = next_motion_++;
    motions_[id] = Motion{true, Candidate{}, r.tag, 0, false, {}};
    dispatch(id, r.from, r.to, r.path, r.batch);
  }
}

void CollisionCheckModule::kinematics_stage(int unit) {
  Unit& u = units_[static_cast<std::size_t>(unit)];
  const auto& cc = ctx_.arch.collision_check;
  const int cycles = 1 + (fk_multiplies() + cc.fk_multipliers - 1) / cc.fk_multipliers;
  for (;;) {
    Point p = points_->read();
    p.start = ctx_.clock.now();
    if (motions_[p.motion].collided) {  // already decided: drop the point
      point_done(p, true);
      continue;
    }
    datapath_.link_obbs(p.q, p.links);
    if (rom_reads_per_point_ > 0) u.rom_reads += rom_reads_per_point_;
    actions_.count(check_point_);
    actions_.count(link_box_, static_cast<std::int64_t>(p.links.size()));
    for (Obb& link : p.links) link.half_extents.array() += p.margin;
    {
      PathScope scope(ctx_.paths, p.path, u.kinematics->service_entry(), &u.kinematics->name());
      u.kinematics->work(ctx_.clock, cycles);
    }
    u.to_gather->write(std::move(p));
  }
}

void CollisionCheckModule::gather_stage(int unit) {
  Unit& u = units_[static_cast<std::size_t>(unit)];
  for (;;) {
    Point p = u.to_gather->read();
    const std::int64_t t0 = ctx_.clock.now();
    StageBusy busy(u.gather_trace);
    {
      PathScope scope(ctx_.paths, p.path, gather_entry_, u.gather_trace.where());
      gather(p, unit);
    }
    ctx_.trace.record(p.batch, "collision_check", u.gather_trace, "obstacle gather", t0,
                      ctx_.clock.now());
    busy.end();
    u.to_load->write(std::move(p));
  }
}

int CollisionCheckModule::point_bits() const {
  return kIdBits + ctx_.arch.max_dof * word_bits(ctx_.arch);
}

void CollisionCheckModule::start_task(TaskContext& task) {
  CollisionCheckIf::start_task(task);
  sat_ = ObstacleSat(datapath_, ctx_.robot, task.task.obstacles, ctx_.planner.resolution(),
                     ctx_.planner.swept_margin);
}

void CollisionCheckModule::load_stage(int unit) {
  Unit& u = units_[static_cast<std::size_t>(unit)];
  for (;;) {
    Point p = u.to_load->read();
    // Every candidate's OBB is an independent read at its obstacle's address (its ID), so the
    // reads share the memory's ports and, if it is banked, conflict by ID.
    u.loads.clear();
    for (const auto& c : p.candidates)
      for (int id : c) u.loads.single(0, false, id);
    const std::int64_t t0 = ctx_.clock.now();
    StageBusy busy(u.load_trace);
    {
      PathScope scope(ctx_.paths, p.path, load_entry_, u.load_trace.where());
      obb_memory.access_chains(ctx_.clock, u.loads);
      after_load(p, unit);
    }
    ctx_.trace.record(p.batch, "collision_check", u.load_trace, "OBB load", t0, ctx_.clock.now());
    busy.end();
    u.to_sat->write(std::move(p));
  }
}

void CollisionCheckModule::sat_stage(int unit) {
  Unit& u = units_[static_cast<std::size_t>(unit)];
  const auto& cc = ctx_.arch.collision_check;
  const std::int64_t per_test = ceil_div(sat_cost().multiplies, cc.sat_multipliers);
  for (;;) {
    Point p = u.to_sat->read();
    TaskContext& t = task();
    const std::int64_t t0 = ctx_.clock.now();
    ++t.stats.check_points;
    const auto& obstacles = obb_memory.contents<const std::vector<Obb>>();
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
          actions_.count(sat_test_);
          if (sat_.overlap(p.links[l], obstacles[static_cast<std::size_t>(cand[k])]))
            collided = true;
        }
      }
    }
    {
      PathScope scope(ctx_.paths, p.path, u.sat->service_entry(), &u.sat->name());
      u.sat->work(ctx_.clock, rounds * per_test + (rounds > 0 ? cc.sat_pipeline : 0));
    }
    ctx_.trace.record(p.batch, "collision_check", u.sat_trace,
                      collided ? "SAT (collision)" : "SAT (free)", t0, ctx_.clock.now());
    point_done(p, collided);
  }
}

void CollisionCheckModule::reset_candidates(Point& point) {
  point.candidates.resize(point.links.size());
  for (auto& c : point.candidates) c.clear();
}

void CollisionCheckModule::point_done(Point& point, bool collided) {
  const int motion = point.motion;
  Motion& m = motions_[motion];
  // Points finish in time order: the motion's time is its last point's.
  m.path = point.path;
  spare_points_.push_back(std::move(point));
  m.collided |= collided;
  if (--m.remaining > 0) return;
  Motion done = std::move(m);
  motions_.erase(motion);
  if (done.from_refinement) {
    responses->write({done.tag, !done.collided, std::move(done.path)});
  } else if (done.collided) {
    done.candidate.alive = false;
    RefineMessage r{RefineMessage::kDropped, std::move(done.candidate)};
    r.path = std::move(done.path);
    refinement->write(std::move(r));
  } else {
    search_jobs->write(
        {SearchJob::kNeighborhood, std::move(done.candidate), 0, std::move(done.path)});
  }
}

}  // namespace scalempa
