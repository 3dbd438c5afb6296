// Collision check through a MOPED-like obstacle MBR-tree (MOPED, HPCA 2024: MBR-trees
// for collision checking, a cheap bounding-volume test before SAT). What is planned is the shared
// kernel's: MbrTreeChecker (models/planning/checker/mbr_tree_checker.h), which the software
// planner builds for this variant (top/sim/variant_list.h), so `run` plans what `plan` does and
// the SAT stage tests the same candidates in the same order. This module adds the time of the
// gather stage, from the kernel tree's recorded queries:
//
// Records. An obstacle MBR-tree node is a record in the Obstacle OBB Memory, through its ports:
// `fanout` entries (an MBR, 6 words, and a child or obstacle ID) and a header (entry count, leaf
// flag), over as many OBB-memory words as that needs, read as a burst. The records are this
// variant's own bank (obstacle_mbr_nodes, sized for a full OBB memory's tree). The tree is built
// when the task's obstacles are loaded, untimed like the OBB load itself. Ours: MOPED says the
// obstacles are in an MBR-tree, not how it is stored or built.
//
// Gather (per unit, per check point). For each link in turn: its OBB's AABB (one cycle on the
// unit's AABB datapath), then the query a level at a time: the level's records as one burst (a
// child read waits for its whole level's parents), then their entries on the unit's box tester,
// `box_testers` entry-against-AABB tests (6 compares each) per cycle. The kept leaf entries
// are the link's candidates; the load and SAT stages are the module's.
#include <memory>

#include "models/grid/hash_grid.h"
#include "models/planning/checker/mbr_tree_checker.h"
#include "models/power/datapath_widths.h"
#include "models/util/integer_math.h"
#include "modules/collision_check/collision_check_module.h"

namespace scalempa {
namespace {

class MbrTreeCollisionCheck : public CollisionCheckModule {
 public:
  MbrTreeCollisionCheck(sc_core::sc_module_name name, BuildContext& ctx)
      : CollisionCheckModule(name, ctx),
        // Its own section (architecture.collision_check.mbr_tree), declared by its twin.
        fanout_(static_cast<int>(
            ctx.arch.collision_check.variant_keys.of(ctx.arch.collision_check.variant)
                .integer_value("fanout"))),
        testers_(ctx.arch.collision_check.box_testers) {
    const int header = 8;  // entry count and leaf flag
    record_words_ = static_cast<int>(
        ceil_div(header + fanout_ * (6 * word_bits(ctx_.arch) + kIdBits), obb_bits(ctx_.arch)));
    OperationCounts aabb, test;
    aabb.multiplies = 9;  // |R| h
    aabb.additions = 12;
    test.comparisons = 6;
    link_aabb_ = actions_.declare("link_aabbs", aabb);
    box_test_ = actions_.declare("mbr_box_tests", test);
    for (int u = 0; u < ctx.arch.collision_check.units; ++u)
      box_units_.push_back(ctx.unit(unit_name(u) + ".box_test", "cc_box_test"));
    queries_.resize(box_units_.size());
  }

  void start_task(TaskContext& task) override {
    CollisionCheckModule::start_task(task);
    tree_ = std::make_unique<ObstacleMbrTree>(task.task.obstacles, fanout_);
  }

  std::vector<TunableResource> tunables() const override {
    std::vector<TunableResource> t = CollisionCheckModule::tunables();
    t.push_back({"collision_check.box_testers", {"cc_box_test"}, ""});
    return t;
  }

  ModuleDesign inventory() const override {
    ModuleDesign m = CollisionCheckModule::inventory();
    m.note += ", obstacle MBR-tree traversal, box testers";
    const std::int64_t units = ctx_.arch.collision_check.units;
    // Per unit: the link AABB datapath (9 multipliers, 12 adders), the box tester (6 comparators
    // per entry tester), a record register and the level's next-record list (a fanout^2 of IDs
    // at most: two levels' worth). Ours: MOPED gives no breakdown.
    m.parts.push_back({"link-AABB multipliers", Primitive::kMultiplier, units * 9});
    m.parts.push_back({"link-AABB adders", Primitive::kAdder, units * 12});
    m.parts.push_back({"box-test comparators", Primitive::kComparator, units * 6 * testers_});
    m.parts.push_back({"mbr record registers", Primitive::kRegisterBit,
                       units * static_cast<std::int64_t>(record_words_) * obb_bits(ctx_.arch)});
    m.parts.push_back({"mbr level lists", Primitive::kFifoBit,
                       units * static_cast<std::int64_t>(fanout_) * fanout_ * kIdBits});
    const std::int64_t records =
        ObstacleMbrTree::max_nodes(ctx_.arch.memories.obstacle_obb.entries, fanout_);
    m.banks.push_back({"obstacle_obb_memory", "obstacle_mbr_nodes", records * record_words_,
                       obb_bits(ctx_.arch), "architecture.collision_check.mbr_tree.fanout"});
    return m;
  }

 protected:
  void gather(Point& p, int unit) override {
    TaskContext& t = task();
    UnitActivity* tester = box_units_[static_cast<std::size_t>(unit)];
    // The unit's own: another unit's query runs while this one waits for its reads.
    ObstacleMbrTree::Query& query = queries_[static_cast<std::size_t>(unit)];
    reset_candidates(p);
    for (std::size_t l = 0; l < p.links.size(); ++l) {
      actions_.count(link_aabb_);
      tester->work(ctx_.clock, 1);
      tree_->query(p.links[l].aabb(), p.candidates[l], query);
      MbrTreeChecker::count(query, t.stats);
      for (std::size_t d = 0; d < query.levels.size(); ++d) {
        const std::int64_t entries = query.level_entries[d];
        obb_memory.access(ctx_.clock, 0, static_cast<int>(query.levels[d].size()) * record_words_,
                          false, false);
        actions_.count(box_test_, entries);
        tester->work(ctx_.clock, ceil_div(entries, testers_));
      }
    }
  }

 private:
  int fanout_;
  int testers_;
  int record_words_ = 1;
  std::unique_ptr<ObstacleMbrTree> tree_;
  std::vector<ObstacleMbrTree::Query> queries_;  // per unit
  std::vector<UnitActivity*> box_units_;
  ActionCounter::Id link_aabb_, box_test_;
};

}  // namespace

std::unique_ptr<CollisionCheckIf> make_mbr_tree_collision_check(const char* name,
                                                                BuildContext& ctx) {
  return std::make_unique<MbrTreeCollisionCheck>(name, ctx);
}

}  // namespace scalempa
