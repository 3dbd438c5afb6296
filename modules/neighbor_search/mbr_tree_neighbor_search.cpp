#define SC_INCLUDE_DYNAMIC_PROCESSES
// Neighbor Search over a MOPED-like MBR-tree (MOPED, HPCA 2024). What is planned is
// the shared kernel's MbrTreeIndex (models/planning/index/mbr_tree_index.h: exact nearest by
// best-first branch and bound, exact radius search, both over the batch's view), which the
// software planner builds for this variant too (top/sim/variant_list.h), so `run` plans what
// `plan` does. This module adds the time, from the index's recorded traversals:
//
// Records. An MBR-tree node is one record in the Exploration Tree Memory, beside the tree's
// node words and through the same ports: `fanout` entries (internal: a child pointer and its
// MBR, 2 x max_dof words; leaf: a node ID and its configuration, max_dof words) and a header
// (parent pointer, entry count), laid out over as many tree-memory words as that needs
// (a record is read or written whole, its words as a burst). The record SRAM is this variant's
// own part of the inventory (bank mbr_nodes, sized for the most records a full tree memory can
// need), so the tree memory's own bank and every other design are unchanged. Ours: MOPED says
// the tree is an MBR-tree, not how it is stored.
//
// Lookups (lookup stage, per lane). A record's read issues only once the read that found it has
// its data back and its entries are evaluated: nearest's best-first search reads one record
// after another (the next is chosen from every bound so far); near reads depth by depth, the
// records of one depth as one burst (a child waits for its whole depth's parents, a little
// stricter than for its own parent). Each record's entries are evaluated on the lane's bound
// unit (`bound_multipliers` multipliers: an entry, a box bound or a point distance, is
// max(1, D) multiplies, so a record takes ceil(entries x D / multipliers) cycles). The leaf
// entries hold the configurations, so nothing is left for the candidate collection and the
// distance units (Found::candidates is 0).
//
// Inserts. Nodes go into the MBR-tree in commit (ID) order; the insert unit brings it up to a
// batch's view before that batch's first lookup (the nodes committed since the last batch
// began): per node, the records from the root to the chosen leaf are read one after another
// (each choice is ceil(entries x D / multipliers) cycles of margin arithmetic), then every record
// the insert changed is written (a burst), and a split costs (fanout + 1)^2 entry margins.
// Ours: MOPED inserts as nodes commit; doing it at the next batch's first lookup puts the same
// work on the same critical path (a batch begins once the one D earlier committed) without a
// commit hook in Tree Refinement, and a lane whose batch needs nodes still being inserted
// waits for them. The structure does not depend on when the inserts run (ID order), only the
// records a query reads may (MBRs may hold newer nodes); results never do.
#include <algorithm>
#include <memory>

#include "memories/exploration_tree_memory.h"
#include "models/grid/hash_grid.h"
#include "models/planning/index/mbr_tree_index.h"
#include "models/power/datapath_widths.h"
#include "models/util/integer_math.h"
#include "modules/neighbor_search/neighbor_search_module.h"

namespace scalempa {
namespace {

class MbrTreeNeighborSearch : public NeighborSearchModule {
 public:
  MbrTreeNeighborSearch(sc_core::sc_module_name name, BuildContext& ctx)
      : NeighborSearchModule(name, ctx),
        // Its own section (architecture.neighbor_search.mbr_tree): fanout and nn_leaves from its
        // twin's keys, bound_multipliers from its registration's.
        keys_(ctx.arch.neighbor_search.variant_keys.of(ctx.arch.neighbor_search.variant)),
        fanout_(static_cast<int>(keys_.integer_value("fanout"))),
        multipliers_(static_cast<int>(keys_.integer_value("bound_multipliers"))),
        dof_(ctx.robot.dof()) {
    const int built_dof = ctx.arch.max_dof;
    const int W = word_bits(ctx.arch);
    const int tree_word = ExplorationTreeMemory::node_bits(ctx.arch);
    const int header = kIdBits + 8;  // parent pointer, entry count and leaf flag
    internal_words_ =
        static_cast<int>(ceil_div(header + fanout_ * (kIdBits + 2 * built_dof * W), tree_word));
    leaf_words_ =
        static_cast<int>(ceil_div(header + fanout_ * (kIdBits + built_dof * W), tree_word));
    word_bits_ = tree_word;
    insert_unit_ = ctx.unit("ns.mbr_insert", "ns_mbr_insert");
    insert_stage_ = ctx.stage("neighbor_search", "mbr_insert");
    const double d = dof_;
    // A box bound: q clamped into the box (2D comparisons), D differences, D squares summed, one
    // comparison with the best (or r_near). A point distance: as a distance unit's. A margin
    // enlargement (insert): D min/max (2D comparisons), D differences and the sum.
    OperationCounts bound, point, margin;
    bound.comparisons = 2 * d + 1;
    bound.multiplies = d;
    bound.additions = 2 * d - 1;
    point.multiplies = d;
    point.additions = 2 * d - 1;
    point.comparisons = 1;
    margin.comparisons = 2 * d;
    margin.additions = 2 * d;
    bound_ = actions_.declare("mbr_bound_evals", bound);
    point_ = actions_.declare("mbr_point_distances", point);
    margin_ = actions_.declare("mbr_entry_margins", margin);
  }

  void start_task(TaskContext& task) override {
    NeighborSearchModule::start_task(task);
    // The planner's search rule (exact or approximate), so the answers are the kernel's.
    index_ = std::make_unique<MbrTreeIndex>(task.kernel.tree(), fanout_,
                                            static_cast<int>(keys_.integer_value("nn_leaves")));
    ready_ = 0;
    inserting_ = false;
  }

  ModuleDesign inventory() const override {
    ModuleDesign m = NeighborSearchModule::inventory();
    const auto& ns = ctx_.arch.neighbor_search;
    const std::int64_t L = ns.lanes;
    // Per lane a bound unit (m multipliers, subtractors and clamp comparators, an m-input adder
    // tree) and a record register; one insert unit (margin arithmetic: adders and comparators)
    // with the path's records; per lane a best-first queue of 4 x fanout (bound, record) pairs.
    // Ours: MOPED gives no breakdown. The queue's depth is not a limit of the functional search.
    m.parts.push_back({"mbr bound multipliers", Primitive::kMultiplier, L * multipliers_});
    m.parts.push_back({"mbr bound adders", Primitive::kAdder, L * 2 * multipliers_});
    m.parts.push_back(
        {"mbr bound comparators", Primitive::kComparator, L * (2 * multipliers_ + 1)});
    m.parts.push_back({"mbr insert adders", Primitive::kAdder, 2 * multipliers_});
    m.parts.push_back({"mbr insert comparators", Primitive::kComparator, 2 * multipliers_});
    m.parts.push_back({"mbr record registers", Primitive::kRegisterBit,
                       (L + 1) * static_cast<std::int64_t>(internal_words_) * word_bits_});
    m.parts.push_back(
        {"mbr best-first queues", Primitive::kFifoBit, L * 4 * fanout_ * (32 + kIdBits)});
    // The records, for a full Exploration Tree Memory; off chip with it when it has a backing
    // store (its cache holds them).
    if (ctx_.arch.memories.exploration_tree.cached()) return m;
    const std::int64_t nodes = ctx_.arch.memories.exploration_tree.nodes;
    const std::int64_t records = MbrTreeIndex::max_records(nodes, fanout_);
    const std::int64_t m_fill = std::max(2, fanout_ / 2);
    const std::int64_t leaves = std::max<std::int64_t>(1, ceil_div(nodes, m_fill));
    const std::int64_t words = leaves * leaf_words_ + (records - leaves) * internal_words_;
    m.banks.push_back({"exploration_tree_memory", "mbr_nodes", words, word_bits_,
                       "architecture.neighbor_search.mbr_tree.fanout"});
    return m;
  }

 protected:
  Found find(const SearchJob& job) override {
    TaskContext& t = task();
    const Candidate& c = job.candidate;
    const BatchView& view = t.kernel.view(c.batch);
    catch_up(view.visible, c.batch);
    Found f;
    f.candidates = 0;  // the leaves hold the configurations: compared during the traversal
    const bool nearest = job.kind == SearchJob::kNearest;
    const std::int64_t dist0 = t.stats.distance_evals, bound0 = t.stats.bound_evals;
    if (nearest) {
      f.nearest = index_->nearest(c.x_rand, view.visible, t.stats);
    } else {
      index_->near(c.x_new, view.radius, view.visible, f.near, t.stats);
    }
    actions_.count(point_, t.stats.distance_evals - dist0);
    actions_.count(bound_, t.stats.bound_evals - bound0);
    // Kept before waiting: another lane's query replaces the index's record of the last one.
    const std::vector<MbrTreeIndex::Read> reads = index_->last_traversal();
    std::vector<std::int64_t> at;  // the words read
    if (nearest) {
      for (const MbrTreeIndex::Read& r : reads) {
        at.clear();
        add_words(r.record, r.leaf, at);
        tree_memory.access_words(ctx_.clock, 0, at, false, false);
        ctx_.clock.wait(evaluate_cycles(r.entries));
      }
    } else {
      std::size_t i = 0;
      while (i < reads.size()) {
        const int depth = reads[i].depth;
        int entries = 0;
        at.clear();
        for (; i < reads.size() && reads[i].depth == depth; ++i) {
          add_words(reads[i].record, reads[i].leaf, at);
          entries += reads[i].entries;
        }
        tree_memory.access_words(ctx_.clock, 0, at, false, false);
        ctx_.clock.wait(evaluate_cycles(entries));
      }
    }
    return f;
  }

 private:
  int words(bool leaf) const { return leaf ? leaf_words_ : internal_words_; }
  // Record r's words in the Exploration Tree Memory: after the tree's node words, a record in
  // every internal_words_ (the larger kind), for a cached memory to know its lines.
  void add_words(int record, bool leaf, std::vector<std::int64_t>& out) const {
    const std::int64_t first = ctx_.arch.memories.exploration_tree.nodes +
                               static_cast<std::int64_t>(record) * internal_words_;
    for (int w = 0; w < words(leaf); ++w) out.push_back(first + w);
  }
  std::int64_t evaluate_cycles(std::int64_t entries) const {
    return ceil_div(entries * std::max(1, dof_), multipliers_);
  }

  // Inserts the nodes below `visible` not yet in the MBR-tree (or waits for the lane doing so),
  // for a job of `batch`.
  void catch_up(int visible, std::int64_t batch) {
    TaskContext& t = task();
    while (ready_ < visible) {
      if (inserting_) {
        sc_core::wait(inserted_);
        continue;
      }
      inserting_ = true;
      while (index_->size() < visible) {
        index_->insert(index_->size(), t.stats);
        const MbrTreeIndex::Insertion& ins = index_->last_insert();
        const std::vector<int> path = ins.path, written = ins.written;
        const int splits = ins.splits;
        const std::int64_t t0 = ctx_.clock.now();
        StageBusy busy(insert_stage_);
        std::int64_t compute = 0;
        std::vector<std::int64_t> at;
        for (int r : path) {
          at.clear();
          add_words(r, index_->leaf(r), at);
          tree_memory.access_words(ctx_.clock, 0, at, false, false);
          if (!index_->leaf(r)) {
            const std::int64_t cycles = evaluate_cycles(index_->entries(r));
            actions_.count(margin_, index_->entries(r));
            ctx_.clock.wait(cycles);
            insert_unit_->charge_service(ctx_.clock.now());
            compute += cycles;
          }
        }
        if (splits > 0) {
          const std::int64_t pairs = static_cast<std::int64_t>(fanout_ + 1) * (fanout_ + 1);
          actions_.count(margin_, splits * pairs);
          const std::int64_t cycles = evaluate_cycles(splits * pairs);
          ctx_.clock.wait(cycles);
          insert_unit_->charge_service(ctx_.clock.now());
          compute += cycles;
        }
        at.clear();
        for (int r : written) add_words(r, index_->leaf(r), at);
        tree_memory.access_words(ctx_.clock, 0, at, false, true);
        insert_unit_->add_busy(compute);
        ctx_.trace.record(batch, "neighbor_search", insert_stage_, "mbr insert", t0,
                          ctx_.clock.now());
        ready_ = index_->size();
      }
      inserting_ = false;
      inserted_.notify(sc_core::SC_ZERO_TIME);
    }
  }

  const VariantKeys keys_;
  int fanout_;
  int multipliers_;
  int dof_;
  int word_bits_ = 0;
  int internal_words_ = 0;
  int leaf_words_ = 0;
  UnitActivity* insert_unit_;
  Stage insert_stage_;
  ActionCounter::Id bound_, point_, margin_;
  std::unique_ptr<MbrTreeIndex> index_;
  int ready_ = 0;  // nodes inserted and written back
  bool inserting_ = false;
  sc_core::sc_event inserted_;
};

}  // namespace

std::unique_ptr<NeighborSearchIf> make_mbr_tree_neighbor_search(const char* name,
                                                                BuildContext& ctx) {
  return std::make_unique<MbrTreeNeighborSearch>(name, ctx);
}

}  // namespace scalempa
