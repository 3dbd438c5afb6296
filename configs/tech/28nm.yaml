# 28 nm CMOS, 0.72 V, 500 MHz: the primitive table of the power and area model (models/power).
# Energies per action in pJ, areas in um^2, leakage in uW. Every figure is required (no defaults);
# an SRAM macro outside the rows below is an error, between them it is interpolated linearly.
#
# Base figures: M. Horowitz, "Computing's energy problem", ISSCC 2014 (45 nm, 0.9 V: 8/32-bit add
# 0.03/0.1 pJ and 36/137 um^2, 8/32-bit multiply 0.2/3.1 pJ and 282/3495 um^2, 64-bit SRAM reads
# 10 pJ at 8 KB and 20 pJ at 32 KB), scaled to 28 nm 0.72 V by (28/45)(0.72/0.9)^2 = 0.398 for
# energy and (28/45)^2 = 0.387 for area; Accelergy's Aladdin table plug-in (40 nm) for registers
# and leakage; the 0.127 um^2 high-density 6T bit cell of TSMC's 28 nm process for SRAM area.
# 16-bit figures between 8 and 32 bits: linear for adders, quadratic for multipliers.
#
# CALIBRATION, once, at primitive level, against the paper's design point (Sec. V-B: 0.88 mm^2,
# 89.09 mW mean power, 202 KB SRAM, compute logic 33.09% of the area; 486 multipliers, 562
# adders; parallelism 2): configs/arch/scalempa-paper.yaml, the default design with the paper's
# memory sizes (200.75 KB: tree 88, node grid 92, obstacle grid 10.25, OBBs 10.5) and one port per
# port group (the paper's SRAM figures are CACTI-7.0's, whose default is one read-write port),
# run on configs/{drone,viperx300,rozum,baxter}.yaml, 5 tasks each (the workloads' seeds):
#   scalempa run configs/ROBOT.yaml --set architecture=scalempa-paper --set workload.tasks=5
# Three factors are fits, one per target; every other figure is its source's:
#   multiplier area and leakage x0.55     compute-logic area (33.09% of 0.88 mm^2)
#   SRAM macro area x1.6                  SRAM area (66.91% of 0.88 mm^2)
#   clock energy of every sequential bit  mean power 89.09 mW
#     (register, FIFO and LFSR bits) x1.74
# Result: 0.9076 mm^2 (+3.1%), compute logic 35.2% / SRAM 64.8%, SRAM 200.75 KB (-0.6%), mean
# power 89.06 mW (-0.03%; drone 84.6, viperx300 90.8, rozum 92.6, baxter 88.3: clock 49.1,
# leakage 23.0, activity 12.4-20.5 mW). The `power` study of `scalempa evaluate` reruns it on
# certified tasks (5 per robot: 87.8 mW, -1.4%).
# This replaces a calibration against an older design (one batch in flight, Ericson's SAT, free
# memory ports), which also fitted register bits x0.8, FIFO bits x1.5 and SRAM leakage x1.4 and
# clock x2.15: with the paper's design point at one port those three are not needed (register,
# FIFO and SRAM leakage figures are their sources' again) and clock falls to x1.74.
# Not fitted, and not followed: the power split by module. Ours is clock- and leakage-led
# (neighbour search ~18% against the paper's 48.95%, collision check ~38% against 17.4%); the
# study's measured reason: our neighbour search's activity is 0.3-0.6 distance evaluations per
# cycle with its multipliers 3-4% busy, and the paper's share would need 70-110x that, beyond
# its units; collision check's flip-flops alone draw more than the paper's share. Every other
# config, the default design with its 2 ports and 360 KB included, is a prediction.
#
# MEMORY PORTS: the sram rows are single-port macros and the calibration point has one port per
# port group; more ports cost what the sram_ports rows say (not fitted). The default design, with
# 2 ports per port group, is priced at 2-port cost (x1.84 SRAM area), a prediction.
name: 28nm
node_nm: 28
voltage: 0.72
clock_mhz: 500
multiplier16:
  energy_pj: 0.3106
  area_um2: 212.9
  leakage_uw: 2.695
  source: "Horowitz ISSCC 2014, 16-bit between the 8- and 32-bit multipliers (quadratic: 0.78 pJ, 1000 um^2 at 45 nm) scaled to 28 nm 0.72 V; leakage: Aladdin 40 nm 32-bit multiplier 50 uW / 4 for 16 bits, x0.4 for 28 nm 0.72 V (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area and leakage x0.55 (fit to the paper's compute-logic area)"
adder16:
  energy_pj: 0.02111
  area_um2: 27.1
  leakage_uw: 0.47
  source: "Horowitz ISSCC 2014, 16-bit between the 8- and 32-bit adders (linear: 0.053 pJ, 70 um^2 at 45 nm) scaled to 28 nm 0.72 V; leakage: Aladdin 40 nm 32-bit adder 2.4 uW / 2, x0.4 (assumption)"
comparator16:
  energy_pj: 0.0065
  area_um2: 20.33
  leakage_uw: 0.35
  source: "energy: Aladdin 40 nm 32-bit comparator 0.029 pJ / 2 for 16 bits, x0.45 for 28 nm 0.72 V; area and leakage: 3/4 of the 16-bit adder (a subtractor without the sum outputs; assumption)"
mux2_bit:
  energy_pj: 0.0004
  area_um2: 1.125
  leakage_uw: 0.0088
  source: "assumption: a 2:1 multiplexer bit (or one decoder or arbiter gate) of 2.25 NAND2 equivalents at 0.5 um^2 each (the register_bit row's 28 nm NAND2), energy and leakage 0.3 of a 16-bit adder bit (adder16 row / 16); not calibrated"
offchip_byte:
  energy_pj: 162.5
  area_um2: 0
  leakage_uw: 0
  source: "Horowitz ISSCC 2014: DRAM 1.3-2.6 nJ per 64-bit access (20-40 pJ per bit); the low end, 1.3 nJ / 8 bytes, not scaled (the DRAM is off this chip and not at its node); a cached memory's line fills and write-backs; no area or leakage on this chip; not calibrated"
register_bit:
  write_pj: 0.004
  read_pj: 0
  clock_pj: 0.00261
  area_um2: 4.5
  leakage_uw: 0.028
  source: "write: Aladdin 40 nm register 0.009 pJ per bit, x0.45 for 28 nm 0.72 V; clock: 2 fF of clock pin and local clock tree per flop at 0.72 V (assumption); area: a 28 nm D flip-flop of about 9 NAND2 equivalents (assumption); leakage: Aladdin 0.07 uW per bit x0.4; calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): clock energy x1.74 (fit to the paper's 89.09 mW mean power); area and leakage not tuned"
fifo_bit:
  write_pj: 0.005
  read_pj: 0.002
  clock_pj: 0.00261
  area_um2: 5.5
  leakage_uw: 0.035
  source: "a register bit plus its write enable and its share of the read multiplexer (assumption, from the register_bit row: 1.22 x its area and leakage); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): clock energy x1.74 as the register bit; area and leakage not tuned"
lfsr16:
  write_pj: 0.064
  read_pj: 0
  clock_pj: 0.04176
  area_um2: 76.5
  leakage_uw: 0.448
  source: "16 register bits (register_bit row) and 3 XOR taps of 1.5 um^2 (assumption); a step writes all 16 bits; calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): clock energy x1.74 as the register bit; area and leakage not tuned"
sram_macro:
  max_width_bits: 128
  max_macro_kb: 32
  source: "assumption: the largest single-port macro of a typical 28 nm SRAM compiler we model; wider words and larger memories take several macros"
# SRAM macros: read energy 3.98 pJ x sqrt(C / 8 KB) x (0.35 + 0.65 w / 64) (Horowitz's 64-bit 8 and
# 32 KB reads scaled to 28 nm 0.72 V; the width split is an assumption), write 1.1 x read
# (assumption); area C x 8192 bits x 0.127 um^2 / array efficiency (0.14 at 0.125 KB rising to 0.63 at
# 32 KB: assumption); leakage per KB and per macro (assumption, CACTI-style high-performance cells).
sram:
  - {capacity_kb: 0.125, width_bits: 32, read_pj: 0.3358, write_pj: 0.3694, leakage_uw: 17.5, area_um2: 1486,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 0.125 KB x 32 bits; area from the 0.127 um^2 bit cell at array efficiency 0.14 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 0.25, width_bits: 32, read_pj: 0.4749, write_pj: 0.5224, leakage_uw: 30, area_um2: 2190,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 0.25 KB x 32 bits; area from the 0.127 um^2 bit cell at array efficiency 0.19 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 0.5, width_bits: 32, read_pj: 0.6716, write_pj: 0.7388, leakage_uw: 55, area_um2: 3329,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 0.5 KB x 32 bits; area from the 0.127 um^2 bit cell at array efficiency 0.25 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 1, width_bits: 32, read_pj: 0.9498, write_pj: 1.045, leakage_uw: 105, area_um2: 5370,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 1 KB x 32 bits; area from the 0.127 um^2 bit cell at array efficiency 0.31 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 2, width_bits: 32, read_pj: 1.343, write_pj: 1.478, leakage_uw: 205, area_um2: 8761,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 2 KB x 32 bits; area from the 0.127 um^2 bit cell at array efficiency 0.38 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 4, width_bits: 32, read_pj: 1.9, write_pj: 2.09, leakage_uw: 405, area_um2: 1.48e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 4 KB x 32 bits; area from the 0.127 um^2 bit cell at array efficiency 0.45 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 8, width_bits: 32, read_pj: 2.687, write_pj: 2.955, leakage_uw: 805, area_um2: 2.561e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 8 KB x 32 bits; area from the 0.127 um^2 bit cell at array efficiency 0.52 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 16, width_bits: 32, read_pj: 3.799, write_pj: 4.179, leakage_uw: 1605, area_um2: 4.592e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 16 KB x 32 bits; area from the 0.127 um^2 bit cell at array efficiency 0.58 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 32, width_bits: 32, read_pj: 5.373, write_pj: 5.91, leakage_uw: 3205, area_um2: 8.455e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 32 KB x 32 bits; area from the 0.127 um^2 bit cell at array efficiency 0.63 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 0.125, width_bits: 64, read_pj: 0.4975, write_pj: 0.5473, leakage_uw: 17.5, area_um2: 1486,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 0.125 KB x 64 bits; area from the 0.127 um^2 bit cell at array efficiency 0.14 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 0.25, width_bits: 64, read_pj: 0.7036, write_pj: 0.7739, leakage_uw: 30, area_um2: 2190,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 0.25 KB x 64 bits; area from the 0.127 um^2 bit cell at array efficiency 0.19 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 0.5, width_bits: 64, read_pj: 0.995, write_pj: 1.095, leakage_uw: 55, area_um2: 3329,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 0.5 KB x 64 bits; area from the 0.127 um^2 bit cell at array efficiency 0.25 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 1, width_bits: 64, read_pj: 1.407, write_pj: 1.548, leakage_uw: 105, area_um2: 5370,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 1 KB x 64 bits; area from the 0.127 um^2 bit cell at array efficiency 0.31 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 2, width_bits: 64, read_pj: 1.99, write_pj: 2.189, leakage_uw: 205, area_um2: 8761,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 2 KB x 64 bits; area from the 0.127 um^2 bit cell at array efficiency 0.38 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 4, width_bits: 64, read_pj: 2.814, write_pj: 3.096, leakage_uw: 405, area_um2: 1.48e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 4 KB x 64 bits; area from the 0.127 um^2 bit cell at array efficiency 0.45 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 8, width_bits: 64, read_pj: 3.98, write_pj: 4.378, leakage_uw: 805, area_um2: 2.561e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 8 KB x 64 bits; area from the 0.127 um^2 bit cell at array efficiency 0.52 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 16, width_bits: 64, read_pj: 5.629, write_pj: 6.191, leakage_uw: 1605, area_um2: 4.592e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 16 KB x 64 bits; area from the 0.127 um^2 bit cell at array efficiency 0.58 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 32, width_bits: 64, read_pj: 7.96, write_pj: 8.756, leakage_uw: 3205, area_um2: 8.455e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 32 KB x 64 bits; area from the 0.127 um^2 bit cell at array efficiency 0.63 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 0.125, width_bits: 128, read_pj: 0.8209, write_pj: 0.903, leakage_uw: 17.5, area_um2: 1486,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 0.125 KB x 128 bits; area from the 0.127 um^2 bit cell at array efficiency 0.14 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 0.25, width_bits: 128, read_pj: 1.161, write_pj: 1.277, leakage_uw: 30, area_um2: 2190,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 0.25 KB x 128 bits; area from the 0.127 um^2 bit cell at array efficiency 0.19 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 0.5, width_bits: 128, read_pj: 1.642, write_pj: 1.806, leakage_uw: 55, area_um2: 3329,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 0.5 KB x 128 bits; area from the 0.127 um^2 bit cell at array efficiency 0.25 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 1, width_bits: 128, read_pj: 2.322, write_pj: 2.554, leakage_uw: 105, area_um2: 5370,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 1 KB x 128 bits; area from the 0.127 um^2 bit cell at array efficiency 0.31 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 2, width_bits: 128, read_pj: 3.283, write_pj: 3.612, leakage_uw: 205, area_um2: 8761,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 2 KB x 128 bits; area from the 0.127 um^2 bit cell at array efficiency 0.38 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 4, width_bits: 128, read_pj: 4.644, write_pj: 5.108, leakage_uw: 405, area_um2: 1.48e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 4 KB x 128 bits; area from the 0.127 um^2 bit cell at array efficiency 0.45 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 8, width_bits: 128, read_pj: 6.567, write_pj: 7.224, leakage_uw: 805, area_um2: 2.561e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 8 KB x 128 bits; area from the 0.127 um^2 bit cell at array efficiency 0.52 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 16, width_bits: 128, read_pj: 9.287, write_pj: 10.22, leakage_uw: 1605, area_um2: 4.592e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 16 KB x 128 bits; area from the 0.127 um^2 bit cell at array efficiency 0.58 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
  - {capacity_kb: 32, width_bits: 128, read_pj: 13.13, write_pj: 14.45, leakage_uw: 3205, area_um2: 8.455e+04,
     source: "Horowitz 64-bit SRAM reads scaled to 28 nm and to 32 KB x 128 bits; area from the 0.127 um^2 bit cell at array efficiency 0.63 (assumption); leakage 100 uW/KB + 5 uW per macro (assumption); calibrated at the paper's design point (configs/arch/scalempa-paper.yaml; header): area x1.6 (fit to the paper's SRAM area); leakage not tuned"}
# Multi-port macros: figures of the single-port rows above times these factors (ports per port
# group; every port reads and writes). Interpolated linearly between rows, an error beyond 64.
sram_ports:
  - {ports: 1, area: 1, read: 1, write: 1, leakage: 1,
     source: "the sram rows: single-port 6T macros"}
  - {ports: 2, area: 1.842, read: 1.357, write: 1.357, leakage: 1.333,
     source: "CACTI's multi-port cell (Wilton and Jouppi, WRL 93/5; CACTI 3-7): each port beyond the first adds a wordline track to the cell's height and a bitline pair to its width, here one 0.09 um metal pitch each (28 nm 1x metal pitch) on a 0.50 x 0.254 um cell (the 0.127 um^2 6T cell at 2:1, assumption), so a 2-port cell is 0.68 x 0.344 um; area: the whole macro by the cell's growth (periphery pitch-matched to the array and replicated per port; assumption); read, write: by the mean growth of the cell's two edges (wordline and bitline length; assumption); leakage: by transistors per cell, (4 + 2 x 2) / 6 (two access transistors per port; assumption)"}
  - {ports: 4, area: 4.291, read: 2.071, write: 2.071, leakage: 2,
     source: "CACTI's multi-port cell (Wilton and Jouppi, WRL 93/5; CACTI 3-7): each port beyond the first adds a wordline track to the cell's height and a bitline pair to its width, here one 0.09 um metal pitch each (28 nm 1x metal pitch) on a 0.50 x 0.254 um cell (the 0.127 um^2 6T cell at 2:1, assumption), so a 4-port cell is 1.04 x 0.524 um; area: the whole macro by the cell's growth (periphery pitch-matched to the array and replicated per port; assumption); read, write: by the mean growth of the cell's two edges (wordline and bitline length; assumption); leakage: by transistors per cell, (4 + 2 x 4) / 6 (two access transistors per port; assumption)"}
  - {ports: 8, area: 12.25, read: 3.5, write: 3.5, leakage: 3.333,
     source: "CACTI's multi-port cell (Wilton and Jouppi, WRL 93/5; CACTI 3-7): each port beyond the first adds a wordline track to the cell's height and a bitline pair to its width, here one 0.09 um metal pitch each (28 nm 1x metal pitch) on a 0.50 x 0.254 um cell (the 0.127 um^2 6T cell at 2:1, assumption), so a 8-port cell is 1.76 x 0.884 um; area: the whole macro by the cell's growth (periphery pitch-matched to the array and replicated per port; assumption); read, write: by the mean growth of the cell's two edges (wordline and bitline length; assumption); leakage: by transistors per cell, (4 + 2 x 8) / 6 (two access transistors per port; assumption)"}
  - {ports: 16, area: 40.42, read: 6.357, write: 6.357, leakage: 6,
     source: "CACTI's multi-port cell (Wilton and Jouppi, WRL 93/5; CACTI 3-7): each port beyond the first adds a wordline track to the cell's height and a bitline pair to its width, here one 0.09 um metal pitch each (28 nm 1x metal pitch) on a 0.50 x 0.254 um cell (the 0.127 um^2 6T cell at 2:1, assumption), so a 16-port cell is 3.20 x 1.604 um; area: the whole macro by the cell's growth (periphery pitch-matched to the array and replicated per port; assumption); read, write: by the mean growth of the cell's two edges (wordline and bitline length; assumption); leakage: by transistors per cell, (4 + 2 x 16) / 6 (two access transistors per port; assumption)"}
  - {ports: 32, area: 145.7, read: 12.07, write: 12.07, leakage: 11.33,
     source: "CACTI's multi-port cell (Wilton and Jouppi, WRL 93/5; CACTI 3-7): each port beyond the first adds a wordline track to the cell's height and a bitline pair to its width, here one 0.09 um metal pitch each (28 nm 1x metal pitch) on a 0.50 x 0.254 um cell (the 0.127 um^2 6T cell at 2:1, assumption), so a 32-port cell is 6.08 x 3.044 um; area: the whole macro by the cell's growth (periphery pitch-matched to the array and replicated per port; assumption); read, write: by the mean growth of the cell's two edges (wordline and bitline length; assumption); leakage: by transistors per cell, (4 + 2 x 32) / 6 (two access transistors per port; assumption)"}
  - {ports: 64, area: 552.3, read: 23.5, write: 23.5, leakage: 22,
     source: "CACTI's multi-port cell (Wilton and Jouppi, WRL 93/5; CACTI 3-7): each port beyond the first adds a wordline track to the cell's height and a bitline pair to its width, here one 0.09 um metal pitch each (28 nm 1x metal pitch) on a 0.50 x 0.254 um cell (the 0.127 um^2 6T cell at 2:1, assumption), so a 64-port cell is 11.84 x 5.924 um; area: the whole macro by the cell's growth (periphery pitch-matched to the array and replicated per port; assumption); read, write: by the mean growth of the cell's two edges (wordline and bitline length; assumption); leakage: by transistors per cell, (4 + 2 x 64) / 6 (two access transistors per port; assumption)"}
