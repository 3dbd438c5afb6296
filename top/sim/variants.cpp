#include "top/sim/variants.h"

#include <stdexcept>

#include "models/planning/kernel_twins.h"
#include "models/util/input_error.h"

namespace scalempa {

// Each line's factory, and a traits function its variant's file may define (a line whose traits
// are more than a few helpers names it: SCALEMPA_VARIANT(f, n, make_n, f_n_traits())); a
// declaration no line uses is harmless.
#define SCALEMPA_VARIANT(family, name, factory, traits)                        \
  decltype(VariantRegistry::family)::Made factory(const char*, BuildContext&); \
  VariantTraits family##_##name##_traits();
#include "top/sim/variant_list.h"
#undef SCALEMPA_VARIANT

VariantKeys VariantTraits::section() const {
  VariantKeys all = index.declared;
  all.add(filter.declared);
  all.add(own_keys);
  return all;
}

VariantTraits index_twin(const std::string& builtin) {
  return index_twin(builtin_index_twin(builtin)).with_technique(builtin == "grid");
}

VariantTraits index_twin(NeighborIndexTwin twin) {
  VariantTraits t;
  t.index = std::move(twin);
  return t;
}

VariantTraits filter_twin(const std::string& builtin) {
  return filter_twin(builtin_filter_twin(builtin)).with_technique(builtin == "grid");
}

VariantTraits filter_twin(CollisionFilterTwin twin) {
  VariantTraits t;
  t.filter = std::move(twin);
  return t;
}

template <class FamilyIf>
void VariantFamily<FamilyIf>::add(const std::string& name, VariantFactory<FamilyIf> make,
                                  VariantTraits traits) {
  for (const Entry& e : entries_) {
    if (e.name == name) throw std::logic_error(family_ + " variant '" + name + "' added twice");
  }
  if (traits.index.make && family_ != "neighbor_search")
    throw std::logic_error(family_ + " variant '" + name + "': only Neighbor Search has an index");
  if (traits.filter.make && family_ != "collision_check")
    throw std::logic_error(family_ + " variant '" + name + "': only Collision Check has a filter");
  (void)traits.section();  // a key its twin and its own list both declare throws here
  entries_.push_back({name, std::move(make), std::move(traits)});
}

template <class FamilyIf>
void VariantFamily<FamilyIf>::declare_keys(VariantSections& sections) const {
  for (const Entry& e : entries_) {
    VariantKeys keys = e.traits.section();
    if (!keys.empty()) sections.declare(e.name, std::move(keys));
  }
}

template <class FamilyIf>
const typename VariantFamily<FamilyIf>::Entry& VariantFamily<FamilyIf>::find(
    const std::string& name) const {
  for (const Entry& e : entries_) {
    if (e.name == name) return e;
  }
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw KeyError("architecture." + family_ + ".variant",
                 "unknown variant '" + name + "' (known: " + known + ")");
}

template <class FamilyIf>
std::string VariantFamily<FamilyIf>::first_with(bool technique) const {
  for (const Entry& e : entries_) {
    if (e.traits.technique == technique) return e.name;
  }
  return {};
}

template <class FamilyIf>
std::vector<std::string> VariantFamily<FamilyIf>::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.name);
  return out;
}

// Every family's members, for callers outside this file (tests adding or listing variants).
template class VariantFamily<SamplingIf>;
template class VariantFamily<NeighborSearchIf>;
template class VariantFamily<GridEngineIf>;
template class VariantFamily<CollisionCheckIf>;
template class VariantFamily<TreeRefinementIf>;

namespace {

// Calls f(family) on the family named `name`.
template <class F>
auto with_family(const VariantRegistry& r, const std::string& name, F&& f) {
  if (name == "sampling") return f(r.sampling);
  if (name == "neighbor_search") return f(r.neighbor_search);
  if (name == "grid_engine") return f(r.grid_engine);
  if (name == "collision_check") return f(r.collision_check);
  if (name == "tree_refinement") return f(r.tree_refinement);
  throw std::logic_error("no module family '" + name + "'");
}

}  // namespace

std::vector<std::string> VariantRegistry::names(const std::string& family) const {
  return with_family(*this, family, [](const auto& f) { return f.names(); });
}

bool VariantRegistry::has_technique(const std::string& family, const std::string& name) const {
  return with_family(*this, family, [&](const auto& f) { return f.find(name).traits.technique; });
}

std::string VariantRegistry::grid_engine_for(const ArchitectureConfig& arch) const {
  if (!arch.grid_engine.variant.empty()) return arch.grid_engine.variant;
  const bool grid = neighbor_search.find(arch.neighbor_search.variant).traits.technique;
  return grid_engine.first_with(grid);
}

void VariantRegistry::declare_keys(ArchitectureConfig& arch) const {
  sampling.declare_keys(arch.sampling.variant_keys);
  neighbor_search.declare_keys(arch.neighbor_search.variant_keys);
  grid_engine.declare_keys(arch.grid_engine.variant_keys);
  collision_check.declare_keys(arch.collision_check.variant_keys);
  tree_refinement.declare_keys(arch.tree_refinement.variant_keys);
}

VariantRegistry builtin_variants() {
  VariantRegistry r;
#define SCALEMPA_VARIANT(family, name, factory, traits) r.family.add(#name, &factory, traits);
#include "top/sim/variant_list.h"
#undef SCALEMPA_VARIANT
  return r;
}

}  // namespace scalempa
