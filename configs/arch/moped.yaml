# A MOPED-like RRT* accelerator (MOPED, HPCA 2024; the ScaleMPA paper, Sec. V-A: "a SOTA RRT*
# accelerator that utilizes MBR-trees for collision checking and neighbor search"), in this
# simulator's module families, on the same 28 nm tables, 16-bit datapaths and 500 MHz clock as
# configs/arch/scalempa.yaml, at the same multiplier budget (the run report's area line).
# What each choice rests on:
#  - neighbour search over an MBR-tree of the tree's nodes, traversals as dependent reads of the
#    Exploration Tree Memory (MOPED; layout, fan-out 8 and bound units ours):
#    neighbor_search.variant mbr_tree, modules/neighbor_search/mbr_tree_neighbor_search.cpp.
#  - collision check through an MBR-tree over the obstacles, a cheap box test before SAT (MOPED's
#    two-stage collision processing; packing, layout and fan-out 8 ours):
#    collision_check.variant mbr_tree, modules/collision_check/mbr_tree_collision_check.cpp.
#  - one sample per iteration (MOPED is sequential RRT*; ScaleMPA's batches are its own T1), with
#    its correctness-ensured speculative processing read as the next iteration's search
#    overlapping this one's commit (speculation depth 2), then checked against the node this
#    commit added: if that node is nearer the sample than the x_nearest found, or within r_near
#    of x_new, the iteration's search, steering and extension check run again on the tree as it
#    is now (tree_refinement.reexecute; kernel RrtKernel::revalidate, so `plan` plans alike).
#    The check's rule and its unit (one distance per cycle) are ours: MOPED names the technique,
#    not its mechanism. With exact search this plans what sequential RRT* plans.
#  - approximate neighbour search (MOPED names it, not its rule): a nearest query stops after
#    reading mbr_tree.nn_leaves = 2 leaf records (ours; kernel MbrTreeIndex, so `plan` plans alike).
#    On 10 drone / ViperX 300 tasks it keeps 0.99 / 0.91 of the exact nearest answers (1 leaf:
#    0.93 / 0.74); neighbourhoods stay exact.
#  - records on chip: every record read goes to its on-chip memory, one cycle. MOPED's records
#    off chip behind a cache are a condition of the study moped-conditions, set on the tree
#    memory: architecture.memories.exploration_tree.cache {kb, ways, line_bytes} and .backing
#    {latency, bytes_per_cycle} (plumbing/ported_memory.h); absent here.
#  - two neighbour-search lanes and two collision-check units, as ScaleMPA's default, set here
#    because parallelism 1 would otherwise give one of each. The MBR-tree's leaves hold the
#    configurations, so the distance pool is left at one unit and the multipliers go to the
#    lanes' bound units (32 each) instead: 516 multipliers against ScaleMPA's 519.
name: moped
clock_mhz: 500
tech: 28nm
parallelism: 1
neighbor_search:
  variant: mbr_tree
  lanes: 2
  distance_units: 1
  mbr_tree:
    bound_multipliers: 32
    nn_leaves: 2   # approximate nearest search: at most 2 leaf records per query (ours; see above)
collision_check:
  variant: mbr_tree
  units: 2
  box_testers: 8   # a node's 8 entries tested in one cycle (mbr_tree.fanout 8)
tree_refinement:
  variant: speculative
  speculation_depth: 2
  reexecute: true   # correctness-ensured speculation (see above)
