# The ScaleMPA design at parallelism factor 1 (the paper's design-space sweep, Sec. V-F): 1
# samples per batch, LFSR lanes, neighbour-search lanes and collision-check units.
name: scalempa-p1
clock_mhz: 500
parallelism: 1
tech: 28nm
