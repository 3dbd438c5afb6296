// The module variants, one line each: SCALEMPA_VARIANT(family, name, factory, grid). A new variant
// is a new file defining its factory (a ModuleFactory) plus one line here; the architecture config
// selects it by name (architecture.<family>.variant). `grid` says whether the variant plans with
// the grid (for neighbor_search, the ablation's T2, planner.features.grid_neighbor_search; for
// collision_check, T3, planner.features.grid_collision_check): the software planner follows it.
SCALEMPA_VARIANT(sampling, lfsr, make_lfsr_sampling, true)
SCALEMPA_VARIANT(neighbor_search, grid, make_grid_neighbor_search, true)
SCALEMPA_VARIANT(neighbor_search, brute, make_brute_neighbor_search, false)
SCALEMPA_VARIANT(collision_check, grid, make_grid_collision_check, true)
SCALEMPA_VARIANT(collision_check, brute, make_brute_collision_check, false)
SCALEMPA_VARIANT(tree_refinement, speculative, make_speculative_tree_refinement, true)
