# The ScaleMPA design at parallelism factor 2 (the paper's design-space sweep, Sec. V-F): 2
# samples per batch, LFSR lanes, neighbour-search lanes and collision-check units.
name: scalempa-p2
clock_mhz: 500
parallelism: 2
tech: 28nm
