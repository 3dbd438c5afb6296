// The module variants, one line each: SCALEMPA_VARIANT(family, name, factory, traits). A new
// variant is its own file(s), defining its factory (std::unique_ptr<FamilyIf> factory(const
// char*, BuildContext&)), plus one line here; the architecture config selects it by name
// (architecture.<family>.variant). `traits` (a VariantTraits, top/sim/variants.h) is the same
// kind of value in every family:
//  - technique(on): whether the variant has its family's ScaleMPA technique, which the software
//    planner then follows: tree_refinement T1 (planner.features.parallel_batches), sampling the
//    LFSR lanes (planner.sampler lfsr; without it, rng), grid_engine the node grid. The grid
//    engine follows Neighbor Search: the first grid_engine variant with the same technique is
//    built unless architecture.grid_engine.variant names one.
//  - index_twin(NAME) (neighbor_search) and filter_twin(NAME) (collision_check): the software
//    twin, the kernel index or collision pre-filter the software planner builds so that it plans
//    what the variant does (models/planning/kernel_twins.h, or a twin value of its own). T2 (T3)
//    is on exactly for the grid's: the others keep no node grid (and build grid engine none).
//  - .keys(VariantKeys()...): the variant's own keys, architecture.<family>.<name>.<key>, after
//    those its twin declares (models/config/variant_keys.h). Its module reads them from
//    ctx.arch.<family>.variant_keys.
// A variant whose traits are more than a few helpers (a twin of its own, several keys) defines
// `VariantTraits <family>_<name>_traits()` in its own file and names it on its line, e.g.
// SCALEMPA_VARIANT(neighbor_search, recent, make_recent_neighbor_search,
//                  neighbor_search_recent_traits()); the line's declaration is made here.
// A test (or a tool) may add variants at run time to a VariantRegistry of its own
// (top/sim/variants.h), the same way.
SCALEMPA_VARIANT(sampling, lfsr, make_lfsr_sampling, technique(true))
SCALEMPA_VARIANT(sampling, rng, make_rng_sampling, technique(false))
SCALEMPA_VARIANT(neighbor_search, grid, make_grid_neighbor_search, index_twin("grid"))
SCALEMPA_VARIANT(neighbor_search, brute, make_brute_neighbor_search, index_twin("brute"))
SCALEMPA_VARIANT(neighbor_search, mbr_tree, make_mbr_tree_neighbor_search,
                 index_twin("mbr_tree")
                     .keys(VariantKeys().integer("bound_multipliers", 8, between(1, 512),
                                                 "multipliers of a lane's bound unit")))
SCALEMPA_VARIANT(grid_engine, multires, make_multires_grid_engine, technique(true))
SCALEMPA_VARIANT(grid_engine, none, make_no_grid_engine, technique(false))
SCALEMPA_VARIANT(collision_check, grid, make_grid_collision_check,
                 filter_twin("grid").keys(
                     VariantKeys()
                         .integer("cell_latency", 1, between(1, 1000), "cycles per obstacle cell")
                         .integer("cell_lanes", 1, between(1, 64),
                                  "obstacle cells generated and tested at once per unit")))
SCALEMPA_VARIANT(collision_check, brute, make_brute_collision_check, filter_twin("brute"))
SCALEMPA_VARIANT(collision_check, mbr_tree, make_mbr_tree_collision_check, filter_twin("mbr_tree"))
SCALEMPA_VARIANT(tree_refinement, speculative, make_speculative_tree_refinement, technique(true))
SCALEMPA_VARIANT(tree_refinement, serial, make_serial_tree_refinement, technique(false))
