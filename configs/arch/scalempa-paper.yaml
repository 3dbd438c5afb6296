# The paper's design point (Sec. V-B: 0.88 mm^2, 89.09 mW, 202 KB of SRAM, 486 multipliers, 562
# adders, parallelism 2), the point configs/tech/28nm.yaml is calibrated against.
#  - the default design's units and FIFOs (configs/arch/scalempa.yaml, parallelism 2);
#  - memories at the paper's size: the default memories hold 360 KB so that fewer arm tasks end
#    memory_full; the hash-grid memories cut to 512 entries (512 and 128 linked chunks) hold
#    198 KB with the tree and OBB memories, the paper's 202 KB within 2%;
#  - one port per port group: the paper gives its SRAM area and energy from CACTI-7.0 (Sec. V-A,
#    "Hardware Implementation") and says nothing of ports or banks; CACTI's default memory has a
#    single read-write port, so that is what the paper's 202 KB and 66.91% buffer area describe.
#    (The default design keeps 2 ports per port group, priced by the table's sram_ports rows.)
# Run it with --set architecture=scalempa-paper on any robot's config.
name: scalempa-paper
clock_mhz: 500
parallelism: 2
tech: 28nm
memories:
  exploration_tree:
    ports: 1
  multires_hash_grid:
    entries: 512
    linked_chunks: 512
    ports: 1
  obstacle_hash_grid:
    entries: 512
    linked_chunks: 128
    ports: 1
  obstacle_obb:
    ports: 1
