#pragma once
// The module variants by family and name. builtin_variants() holds the ones of variant_list.h; a
// test or a tool may add its own to a copy (add()) and hand it to simulate(), so plugging a
// variant in needs no edit in the tree.
#include <string>
#include <vector>

#include "models/config/architecture_config.h"
#include "models/config/kernel_twin.h"
#include "models/config/variant_keys.h"
#include "modules/collision_check/collision_check_if.h"
#include "modules/grid_engine/grid_engine_if.h"
#include "modules/neighbor_search/neighbor_search_if.h"
#include "modules/sampling/sampling_if.h"
#include "modules/tree_refinement/tree_refinement_if.h"

namespace scalempa {

// What a registration says about its variant besides its factory: one value, of the same type
// in every family, built with the helpers below (top/sim/variant_list.h):
//   technique(true)                          sampling, grid_engine, tree_refinement
//   index_twin("mbr_tree").keys(VariantKeys().integer(...))   neighbor_search
//   filter_twin("grid")                      collision_check
struct VariantTraits {
  // Its family's ScaleMPA technique is on, which the software planner then follows:
  // tree_refinement T1 (planner.features.parallel_batches), neighbor_search T2
  // (grid_neighbor_search), collision_check T3 (grid_collision_check), sampling the LFSR lanes
  // (planner.sampler lfsr). The grid engine follows Neighbor Search's.
  bool technique = false;
  // Neighbor Search: the kernel index the software planner builds to plan what it does; Collision
  // Check: the kernel pre-filter (models/config/kernel_twin.h). Empty: the one the technique
  // implies (the grid's if on, brute force if off).
  NeighborIndexTwin index;
  CollisionFilterTwin filter;
  // Its own keys, architecture.<family>.<variant>.* (models/config/variant_keys.h), after the
  // keys its twin declares.
  VariantKeys own_keys;

  VariantTraits& keys(VariantKeys k) {
    own_keys = std::move(k);
    return *this;
  }
  VariantTraits& with_technique(bool on) {
    technique = on;
    return *this;
  }
  // The variant's whole section: its twins' keys, then its own.
  VariantKeys section() const;
};

inline VariantTraits technique(bool on) {
  return VariantTraits{}.with_technique(on);
}
// A kernel index: one built in, by name (models/planning/kernel_twins.h), or one of its own. T2
// is on exactly for the built-in grid index (with_technique to say otherwise).
VariantTraits index_twin(const std::string& builtin);
VariantTraits index_twin(NeighborIndexTwin twin);
// A kernel pre-filter, the same way (T3 on exactly for the built-in grid filter).
VariantTraits filter_twin(const std::string& builtin);
VariantTraits filter_twin(CollisionFilterTwin twin);

template <class FamilyIf>
class VariantFamily {
 public:
  using Made = std::unique_ptr<FamilyIf>;
  struct Entry {
    std::string name;
    VariantFactory<FamilyIf> make;
    VariantTraits traits;
  };
  explicit VariantFamily(std::string family) : family_(std::move(family)) {}

  const std::string& family() const { return family_; }
  // Throws std::logic_error if the name is taken, or if a family other than Neighbor Search
  // (Collision Check) is given an index (pre-filter) twin.
  void add(const std::string& name, VariantFactory<FamilyIf> make, VariantTraits traits);
  // Throws KeyError (architecture.<family>.variant) if the variant is unknown.
  const Entry& find(const std::string& name) const;
  // The first variant whose technique is `technique`, if any (empty name otherwise).
  std::string first_with(bool technique) const;
  std::vector<std::string> names() const;
  // Gives every variant that has keys its section in `sections` (the family's config struct).
  void declare_keys(VariantSections& sections) const;

 private:
  std::string family_;
  std::vector<Entry> entries_;
};

struct VariantRegistry {
  VariantFamily<SamplingIf> sampling{"sampling"};
  VariantFamily<NeighborSearchIf> neighbor_search{"neighbor_search"};
  VariantFamily<GridEngineIf> grid_engine{"grid_engine"};
  VariantFamily<CollisionCheckIf> collision_check{"collision_check"};
  VariantFamily<TreeRefinementIf> tree_refinement{"tree_refinement"};

  // By family name, for the config checks: every known name, and a variant's technique (throws
  // KeyError for an unknown family or variant).
  std::vector<std::string> names(const std::string& family) const;
  bool has_technique(const std::string& family, const std::string& name) const;
  // The grid engine a config builds: architecture.grid_engine.variant, or the one following
  // the Neighbor Search variant's technique.
  std::string grid_engine_for(const ArchitectureConfig& arch) const;
  // Gives each family of `arch` its variants' own key sections, before a config is loaded into
  // it (load_run_config's `declare`).
  void declare_keys(ArchitectureConfig& arch) const;
};

// The variants of top/sim/variant_list.h.
VariantRegistry builtin_variants();

}  // namespace scalempa
