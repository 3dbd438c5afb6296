# The ScaleMPA design at parallelism factor 8 (the paper's design-space sweep, Sec. V-F): 8
# samples per batch, LFSR lanes, neighbour-search lanes and collision-check units.
name: scalempa-p8
clock_mhz: 500
parallelism: 8
tech: 28nm
