# The ScaleMPA design at parallelism factor 4 (the paper's design-space sweep, Sec. V-F): 4
# samples per batch, LFSR lanes, neighbour-search lanes and collision-check units.
name: scalempa-p4
clock_mhz: 500
parallelism: 4
tech: 28nm
