// A variant's own keys (architecture.<family>.<variant>.*): declared by its registration, loaded
// and checked on the commands' path, read by its module and its software twin, and shown in the
// resolved config for the selected variant only. The keys they replaced are "moved to" errors.
#include <fstream>
#include <string>

#include "models/util/input_error.h"
#include "tests/sim/sim_fixture.h"
#include "top/sim/design_description.h"

namespace scalempa::simtest {
namespace {

std::string error_of(const std::string& name, const Overrides& sets) {
  try {
    load_config(name, sets, 1);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST_F(SimTest, OldVariantKeysSayWhereTheyMoved) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"architecture.neighbor_search.mbr_fanout",
            "architecture.neighbor_search.mbr_tree.fanout"},
           {"architecture.neighbor_search.mbr_bound_multipliers",
            "architecture.neighbor_search.mbr_tree.bound_multipliers"},
           {"architecture.neighbor_search.mbr_nn_leaves",
            "architecture.neighbor_search.mbr_tree.nn_leaves"},
           {"architecture.collision_check.mbr_fanout",
            "architecture.collision_check.mbr_tree.fanout"}}) {
    const std::string e = error_of("drone", {{from, "8"}});
    EXPECT_NE(e.find(from + ": unknown key"), std::string::npos) << e;
    EXPECT_NE(e.find("it moved to " + to), std::string::npos) << e;
    // The new name loads.
    EXPECT_EQ(error_of("drone", {{to, "8"}}), "(loaded)");
  }
  // In a file, too, with its line.
  const std::string path = std::string(::testing::TempDir()) + "/old_mbr.yaml";
  std::ofstream(path) << "robot: drone\narchitecture:\n  neighbor_search:\n    variant: mbr_tree\n"
                         "    mbr_nn_leaves: 2\n";
  try {
    load_checked_config(path, {});
    ADD_FAILURE() << "the old key loaded";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":5: architecture.neighbor_search.mbr_nn_leaves"), std::string::npos)
        << what;
    EXPECT_NE(what.find("moved to architecture.neighbor_search.mbr_tree.nn_leaves"),
              std::string::npos)
        << what;
  }
}

TEST_F(SimTest, OwnKeysReachTheModuleAndTheTwinAndOnlyTheSelectedOnesArePrinted) {
  // configs/arch/moped.yaml sets mbr_tree.nn_leaves 2 and bound_multipliers 32.
  const RunConfig moped = load_config("drone", {{"architecture", "moped"}}, 1);
  const VariantKeys& ns = moped.architecture.neighbor_search.variant_keys.of("mbr_tree");
  EXPECT_EQ(ns.integer_value("nn_leaves"), 2);
  EXPECT_EQ(ns.integer_value("bound_multipliers"), 32);
  EXPECT_EQ(ns.integer_value("fanout"), 8);
  EXPECT_EQ(moped.planner.features.neighbor_index.name, "mbr_tree");
  EXPECT_EQ(moped.planner.features.neighbor_index.keys.integer_value("nn_leaves"), 2);
  EXPECT_EQ(moped.planner.features.collision_filter.keys.integer_value("fanout"), 8);
  const auto printed = resolved_config_json(moped)["architecture"];
  EXPECT_EQ(printed["neighbor_search"]["mbr_tree"]["nn_leaves"], 2);
  EXPECT_EQ(printed["collision_check"]["mbr_tree"]["fanout"], 8);
  // The default design selects grid variants, which have no keys of their own: no section.
  const auto stock = resolved_config_json(load_config("drone", {}, 1))["architecture"];
  EXPECT_FALSE(stock["neighbor_search"].contains("mbr_tree"));
  EXPECT_FALSE(stock["collision_check"].contains("mbr_tree"));
  // A non-selected variant's key is accepted (as every shared key is), and not printed.
  const RunConfig set =
      load_config("drone", {{"architecture.neighbor_search.mbr_tree.fanout", "16"}}, 1);
  EXPECT_EQ(set.architecture.neighbor_search.variant_keys.of("mbr_tree").integer_value("fanout"),
            16);
  // The fan-out reaches the module: a wider node needs fewer, longer records (area changes).
  const Workload workload = make_workload(moped);
  fresh_context();
  const double base = describe_design(moped, workload).area.area_um2;
  fresh_context();
  const double wide =
      describe_design(load_config("drone",
                                  {{"architecture", "moped"},
                                   {"architecture.neighbor_search.mbr_tree.fanout", "16"}},
                                  1),
                      workload)
          .area.area_um2;
  EXPECT_NE(wide, base);
}

TEST_F(SimTest, OnlyItsFamilyTakesATwin) {
  VariantRegistry r = builtin_variants();
  EXPECT_THROW(r.sampling.add("twin", r.sampling.find("lfsr").make, index_twin("brute")),
               std::logic_error);
  EXPECT_THROW(
      r.neighbor_search.add("twin", r.neighbor_search.find("brute").make, filter_twin("brute")),
      std::logic_error);
  // A key declared twice in one section is refused.
  EXPECT_THROW(
      r.neighbor_search.add(
          "twice", r.neighbor_search.find("brute").make,
          index_twin("mbr_tree").keys(VariantKeys().integer("fanout", 8, between(1, 8), "again"))),
      std::logic_error);
}

}  // namespace
}  // namespace scalempa::simtest
