#!/usr/bin/env bash
# Re-runs the commands behind docs/user-guide/design-space.md's numbers and writes their tables to
# docs/results/: the parallelism factor on certified tasks (bench-sim), memory-port sweeps on the
# drone and the ViperX 300 paired against the default 2 ports (sweep + sweep collect --baseline),
# resource sensitivity (bench-resources) on both, and compare of a report with itself. Takes
# about 15 minutes on 2 cores.
#   scripts/docs/design_space.sh [BUILD_DIR]     (default build/)
set -euo pipefail
cd "$(dirname "$0")/../.."
exe="$PWD/${1:-build}/scalempa"
out=docs/results
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
tasks=20

echo "== parallelism factor: bench-sim, $tasks RRT*-certified tasks per robot"
"$exe" bench-sim --tasks "$tasks" --parallelism 1,2,4,8 -j 2 --out "$out/parallelism.md"
echo "== the same at equal work: every task runs exactly 2,000 iterations"
"$exe" bench-sim --tasks "$tasks" --parallelism 1,2,4,8 -j 2 --set planner.termination=budget \
  --set planner.max_iterations=2000 --out "$out/parallelism-budget.md"

for robot in drone viperx300; do
  echo "== memory ports, $robot: $tasks RRT*-certified tasks of configs/$robot.yaml"
  # The setting of configs/$robot.yaml's workload section.
  if [[ $robot == drone ]]; then setting="--workspace 160 --obstacles 40 --seed 1"
  else setting="--obstacles 15 --seed 1"; fi
  # shellcheck disable=SC2086
  "$exe" gen-tasks --robot "$robot" $setting --tasks "$tasks" --certify \
    --certify-planner rrtstar --config "configs/$robot.yaml" --out "$work/$robot-tasks.json"
  for which in tree all; do
    sweep="$work/ports-$robot-$which.yaml"
    {
      echo "base: $PWD/configs/$robot.yaml"
      echo "tasks: $work/$robot-tasks.json"
      if [[ $which == tree ]]; then
        echo "axes: {architecture.memories.exploration_tree.ports: [1, 2, 4, 8]}"
      else
        echo "mode: zip"
        echo "axes:"
        for m in exploration_tree multires_hash_grid obstacle_hash_grid obstacle_obb; do
          echo "  architecture.memories.$m.ports: [1, 2, 4, 8]"
        done
      fi
    } > "$sweep"
    "$exe" sweep "$sweep" -j 2 --out "$work/sweep-$robot-$which" > /dev/null
    # The default design, 2 ports, is the second point of either sweep.
    "$exe" sweep collect "$work/sweep-$robot-$which" --baseline 1 > /dev/null
    cp "$work/sweep-$robot-$which/results.md" "$out/ports-$robot-$which.md"
    cp "$work/sweep-$robot-$which/baseline.md" "$out/ports-$robot-$which-paired.md"
  done
done
# The port sweeps in one table: per point its area and the paired ratios against 2 ports.
python3 - "$work" > "$out/ports-summary.md" <<'PY'
import csv, sys
print("Ports per port group; cycles and energy per task: the geometric mean over the tasks both")
print("solved of the per-task ratio against 2 ports, with its 95% bootstrap interval.\n")
print("| robot | memories | ports | success | both solved | cycles ratio | energy per task ratio | area mm² |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
for robot in ("drone", "viperx300"):
    for which, label in (("tree", "Exploration Tree"), ("all", "all four")):
        d = f"{sys.argv[1]}/sweep-{robot}-{which}"
        paired = list(csv.DictReader(open(f"{d}/baseline.csv")))
        plain = list(csv.DictReader(open(f"{d}/results.csv")))
        for p, r in zip(paired, plain):
            ports = p["architecture.memories.exploration_tree.ports"]
            ratio = lambda m: f"{float(p[m]):.3f} [{float(p[m + '_lo']):.3f}, {float(p[m + '_hi']):.3f}]"
            success = f"{float(p['success']):.2f} [{float(p['success_lo']):.2f}, {float(p['success_hi']):.2f}]"
            print(f"| {robot} | {label} | {ports} | {success} | {p['both_solved']} | {ratio('cycles')} "
                  f"| {ratio('energy_uj')} | {float(r['area_mm2']):.3f} |")
PY

for robot in drone viperx300; do
  echo "== resource sensitivity, $robot: every resource halved and doubled, paired per task"
  "$exe" bench-resources "configs/$robot.yaml" --tasks "$tasks" -j 2 \
    --out "$out/resources-$robot.md"
done

echo "== compare of a report with itself"
"$exe" run configs/drone.yaml --tasks "$work/drone-tasks.json" --no-wall-time \
  --report "$work/self.json" > /dev/null
(cd "$work" && "$exe" compare self.json self.json) > "$out/compare-self.txt"
echo "wrote $out/"
