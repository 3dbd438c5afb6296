#!/usr/bin/env bash
# Re-runs the commands behind docs/user-guide/design-space.md's success table: the default design on
# RRT*-certified sets of every setting (evaluate's accelerator part), then, on each setting it
# solves less than 95% of, the same tasks with the tree and node-grid memories 2x, 4x and 16x as
# large, and at 16x with 5x the iteration budget. Writes docs/results/success-per-setting.md.
# Takes about 15 minutes on 2 cores.
#   scripts/docs/certified_success.sh [BUILD_DIR] [TASKS_PER_SETTING]   (default build/, 20)
set -euo pipefail
cd "$(dirname "$0")/../.."
exe="$PWD/${1:-build}/scalempa"
k="${2:-20}"
out=docs/results/success-per-setting.md
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== the default design on RRT*-certified sets, $k tasks per setting"
"$exe" evaluate --tasks-per-setting "$k" -j 2 --parts accelerator --out "$work/eval" --no-plots \
  > /dev/null

# The planned result of `run` is `plan --planner grid`'s (a test), so the memory study plans.
# Scale s multiplies the tree memory (4,096 nodes) and the node grid's entries and linked chunks
# (1,024 each).
python3 - "$exe" "$work" "$k" > "$out" <<'PY'
import glob, json, os, subprocess, sys
exe, work, k = sys.argv[1], sys.argv[2], sys.argv[3]

def ended(report):
    """Tasks solved, and how the others ended."""
    n, ok, why = len(report["tasks"]), 0, {}
    for t in report["tasks"]:
        if t["success"]:
            ok += 1
        else:
            why[t["termination"]] = why.get(t["termination"], 0) + 1
    rest = ", ".join(f"{c} {w}" for w, c in sorted(why.items()))
    return ok, n, f"{ok}/{n}" + (f" ({rest})" if rest else "")

def planned(robot, tasks, scale, iterations):
    report = f"{work}/plan.json"
    cmd = [exe, "plan", f"configs/{robot}.yaml", "--planner", "grid", "--tasks", tasks,
           "--no-wall-time", "--report", report]
    for s in (f"architecture.memories.exploration_tree.nodes={4096 * scale}",
              f"architecture.memories.multires_hash_grid.entries={1024 * scale}",
              f"architecture.memories.multires_hash_grid.linked_chunks={1024 * scale}",
              f"planner.max_iterations={iterations}"):
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return ended(json.load(open(report)))[2]

rows = []
for path in glob.glob(f"{work}/eval/accelerator/points/*/report.json"):
    r = json.load(open(path))
    w = r["workload"]
    s = w["setting"]
    drone = w["robot"] == "drone"
    rows.append(((["drone", "viperx300", "rozum", "baxter"].index(w["robot"]), s["obstacles"]),
                 w["robot"], f"{int(s['workspace'])}/{s['obstacles']}" if drone
                 else str(s["obstacles"]), w["source"], r))

print(f"The default design (`scalempa run configs/ROBOT.yaml`) on {k} RRT*-certified tasks per")
print("setting (OMPL's RRTstar at the design's 20,000 iterations and 4,096-node tree memory) and,")
print("where it solves less than 95%, the same tasks planned (`plan --planner grid`, the plan")
print("`run` makes) with the tree and node-grid memories s times as large (tree 4,096 s nodes,")
print("node grid 1,024 s entries and linked chunks) and, at s = 16, with 100,000 iterations.")
print("A cell is the tasks solved and how the others ended.\n")
print("| robot | setting | default design | s = 2 | s = 4 | s = 16 | s = 16, 100,000 iterations |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: |")
for _, robot, setting, tasks, r in sorted(rows, key=lambda row: row[0]):
    ok, n, cell = ended(r)
    cells = [cell]
    if ok < 0.95 * n:
        cells += [planned(robot, tasks, s, i) for s, i in ((2, 20000), (4, 20000), (16, 20000),
                                                           (16, 100000))]
    else:
        cells += [""] * 4
    print(f"| {robot} | {setting} | " + " | ".join(cells) + " |")
PY
echo "wrote $out"
