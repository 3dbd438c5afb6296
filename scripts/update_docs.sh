#!/usr/bin/env bash
# Re-runs the commands behind the numbers in README.md and docs/ and rewrites them.
#
#   scripts/update_docs.sh [BUILD_DIR]                 the cheap recipes (about a minute)
#   scripts/update_docs.sh --all [BUILD_DIR]           also the long benchmarks (hours on 2 cores)
#   scripts/update_docs.sh --only NAME [BUILD_DIR]     one recipe
#   scripts/update_docs.sh --check NAME [BUILD_DIR]    re-runs one recipe and compares it with the
#                                                      doc: exit 1 with the first differing line
#   scripts/update_docs.sh --list                      the recipes, their files and tiers
#   --docs DIR: read and write the docs under DIR instead of the repository (a copy, for tests)
#
# BUILD_DIR (default build) holds the scalempa program. A generated block of a doc sits between
#   <!-- begin: NAME -->  and  <!-- end: NAME -->
# and is filled by recipe NAME below. A "session" recipe takes its commands from its own block:
# the lines starting with "$ " are run in order (bash, with BUILD_DIR on PATH) and each one's
# stdout is written after it, so the doc's commands are the ones that run and cannot drift from
# what they print. Recipes whose output is a whole file (scripts/docs/*.sh, evaluate reports)
# rewrite that file. Everything runs in a temporary folder (with a `configs` link to the repo's
# configs/ and an empty traces/), so no stray outputs are left; the outputs are deterministic
# and host-dependent values are masked as "…" (mask below), so running it twice changes
# nothing. The worked-example test (tests/models/docs_test.cpp) runs --check worked-example.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

# name | file the block (or output) is in | tier (cheap: default; long: --all only)
recipes="
worked-example|README.md|cheap
usage|docs/user-guide/commands.md|cheap
check-config-keys|docs/user-guide/configs.md|cheap
netlist-drone|docs/model/netlist.md|cheap
critical-path|docs/model/critical-path.md|cheap
serial-variant|docs/model/pipeline.md|cheap
reexecution|docs/model/pipeline.md|cheap
mbr-tree-neighbor-search|docs/model/prior-accelerators.md|cheap
prior-budgets|docs/model/prior-accelerators.md|cheap
datapath-area-power|docs/model/datapath.md|long
datapath-plans|docs/model/datapath.md|long
bench-planners|docs/results/cpu-planners.md|long
design-space|docs/results/|long
certified-success|docs/results/success-per-setting.md|long
nn-search|docs/results/nn-search.md|long
evaluate-k20-prior|docs/results/evaluation/report-k20-prior.md|long
evaluate-k50-accelerator|docs/results/evaluation/report-k50-accelerator.md|long
evaluate-k10|docs/results/evaluation/report-k10.md|long
evaluate-k20|docs/results/evaluation/report-k20.md|long
"

mode=cheap
name=""
build=build
docs="$root"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --all) mode=all ;;
    --only) mode=only; name="$2"; shift ;;
    --check) mode=check; name="$2"; shift ;;
    --docs) docs=$(cd "$2" && pwd); shift ;;
    --list) echo "$recipes" | sed '/^$/d' | tr '|' '\t'; exit 0 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "update_docs.sh: unknown option $1" >&2; exit 2 ;;
    *) build="$1" ;;
  esac
  shift
done
[[ $build = /* ]] || build="$PWD/$build"
if [[ ! -x "$build/scalempa" ]]; then
  echo "update_docs.sh: no scalempa program in $build (build it, or name the build folder)" >&2
  exit 2
fi
export PATH="$build:$PATH"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Host-dependent values, masked as "…": a command's own timing ("in 0.02 s"), the planners'
# wall time per task and the simulator's host line. Everything else a command prints is a
# function of the config and seed.
mask() {
  sed -E \
    -e 's/ in [0-9][0-9.e+-]* s$/ in … s/' \
    -e '/wall time/ s/(mean|p50|p99) [0-9][0-9.e+-]* ms/\1 … ms/g' \
    -e 's/^( *host: )[0-9][0-9.e+-]* s, [0-9][0-9.e+-]* iterations\/s/\1… s, … iterations\/s/'
}

# A fresh folder for one recipe: configs/ (a link to the repo's), traces/, and nothing else.
fresh_dir() {
  local d="$work/$1"
  mkdir -p "$d/traces"
  ln -s "$root/configs" "$d/configs"
  echo "$d"
}

# Runs one shell command line in folder $1; its stdout, masked, goes to stdout. A failing
# command stops the script with its stderr.
run_in() {
  local dir="$1" cmd="$2"
  if ! (cd "$dir" && bash -o pipefail -c "$cmd") > "$dir/.out" 2> "$dir/.err"; then
    echo "update_docs.sh: command failed: $cmd" >&2
    cat "$dir/.err" >&2
    exit 1
  fi
  mask < "$dir/.out"
}

# The text between the markers of block $2 in file $1 (fails if the block is missing).
block_of() {
  python3 - "$1" "$2" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
m = re.search(r"<!-- begin: %s -->\n(.*?)<!-- end: %s -->" % ((re.escape(sys.argv[2]),) * 2),
              text, re.S)
if not m:
    sys.exit(f"update_docs.sh: {sys.argv[1]} has no block '{sys.argv[2]}'")
sys.stdout.write(m.group(1))
PY
}

# Replaces block $2 of file $1 with the contents of file $3.
set_block() {
  python3 - "$1" "$2" "$3" <<'PY'
import re, sys
path, name, body = sys.argv[1], sys.argv[2], open(sys.argv[3], encoding="utf-8").read()
text = open(path, encoding="utf-8").read()
pattern = re.compile(r"(<!-- begin: %s -->\n)(.*?)(<!-- end: %s -->)" % ((re.escape(name),) * 2), re.S)
if not pattern.search(text):
    sys.exit(f"update_docs.sh: {path} has no block '{name}'")
new = pattern.sub(lambda m: m.group(1) + body + m.group(3), text, count=1)
if new != text:
    open(path, "w", encoding="utf-8").write(new)
PY
}

# Compares block $2 of file $1 with the contents of file $3; prints the first differing line.
check_block() {
  python3 - "$1" "$2" "$3" <<'PY'
import sys
path, name = sys.argv[1], sys.argv[2]
import re
text = open(path, encoding="utf-8").read()
m = re.search(r"<!-- begin: %s -->\n(.*?)<!-- end: %s -->" % ((re.escape(name),) * 2), text, re.S)
if not m:
    sys.exit(f"{path} has no block '{name}'")
doc = m.group(1).split("\n")
new = open(sys.argv[3], encoding="utf-8").read().split("\n")
line0 = text[: m.start(1)].count("\n") + 1
for i in range(max(len(doc), len(new))):
    a = doc[i] if i < len(doc) else "(end of block)"
    b = new[i] if i < len(new) else "(end of output)"
    if a != b:
        print(f"{path}:{line0 + i}: block '{name}' differs from what the commands print now")
        print(f"  doc:    {a}")
        print(f"  now:    {b}")
        print("  (scripts/update_docs.sh rewrites the block)")
        sys.exit(1)
print(f"{path}: block '{name}' matches ({len(doc) - 1} lines)")
PY
}

# ---- recipes: each prints its block's new body on stdout ----

# The commands of a session block, one per "$ " line, re-run; output after each, a blank line
# between commands, inside one code fence.
session() {
  local file="$1" name="$2" dir
  dir=$(fresh_dir "$name")
  block_of "$docs/$file" "$name" | sed -n 's/^\$ //p' > "$dir/.commands"
  if [[ ! -s "$dir/.commands" ]]; then
    echo "update_docs.sh: block '$name' of $file holds no \"\$ \" command line" >&2
    exit 1
  fi
  echo '```'
  local first=1 cmd
  while IFS= read -r cmd; do
    [[ $first ]] || echo
    first=""
    echo "\$ $cmd"
    run_in "$dir" "$cmd"
  done < "$dir/.commands"
  echo '```'
}

recipe_worked-example() { session README.md worked-example; }
# The usage: every command, then one command's options.
recipe_usage() {
  local dir
  dir=$(fresh_dir usage)
  echo '```'
  echo '$ scalempa --help'
  run_in "$dir" "scalempa --help"
  echo
  echo '$ scalempa run --help'
  run_in "$dir" "scalempa run --help"
  echo '```'
}
recipe_check-config-keys() { session docs/user-guide/configs.md check-config-keys; }
recipe_prior-budgets() { session docs/model/prior-accelerators.md prior-budgets; }
recipe_critical-path() { session docs/model/critical-path.md critical-path; }

# The netlist of the default drone design: its first sections, then the SRAM macros and the area.
recipe_netlist-drone() {
  local dir
  dir=$(fresh_dir netlist-drone)
  echo '```'
  echo '$ scalempa netlist configs/drone.yaml'
  # Blank lines are held back so that none is left before "..." or the closing fence.
  run_in "$dir" "scalempa netlist configs/drone.yaml" | awk '
    /^[a-zA-Z]/ { keep = ($1 == "modules" || $1 == "channels" || $1 == "memories" ||
                          $1 == "SRAM" || $1 == "area")
                  if (keep && $1 == "SRAM") { print "..."; blank = 0 } }
    !keep { next }
    /^$/ { blank++; next }
    { for (; blank > 0; blank--) print ""; print }'
  echo '```'
}

# Cycles and iterations of the five drone tasks of the worked example, per variant of a family.
# $1: recipe name; $2: the --set key; then the variants.
variant_table() {
  local name="$1" key="$2" dir v
  shift 2
  dir=$(fresh_dir "$name")
  run_in "$dir" "scalempa gen-tasks --robot drone --workspace 160 --obstacles 40 --tasks 5 --seed 7 --out drone-160-40.json" > /dev/null
  echo '```'
  for v in "$@"; do
    echo "\$ scalempa run configs/drone.yaml --tasks drone-160-40.json --set $key=$v --no-wall-time --report $v.json"
    run_in "$dir" "scalempa run configs/drone.yaml --tasks drone-160-40.json --set $key=$v --no-wall-time --report $v.json" > /dev/null
  done
  echo '```'
  echo
  python3 - "$dir" "$@" <<'PY'
import json, sys
d, variants = sys.argv[1], sys.argv[2:]
print("| variant | success | cycles | iterations | cycles per iteration | binding | schedule efficiency | area mm² |")
print("| --- | ---: | ---: | ---: | ---: | --- | ---: | ---: |")
for v in variants:
    r = json.load(open(f"{d}/{v}.json"))
    cycles = sum(t["cycles"] for t in r["tasks"])
    its = sum(t["iterations"] for t in r["tasks"])
    b = r["bounds"]
    print(f"| `{v}` | {r['summary']['success_rate']:.2f} | {cycles:,} | {its:,} | {cycles / its:.1f} "
          f"| {b['binding_resource']} | {b['schedule_efficiency']:.3f} | {r['area']['total_mm2']:.3f} |")
PY
}

recipe_serial-variant() {
  variant_table serial-variant architecture.tree_refinement.variant speculative serial
}
recipe_mbr-tree-neighbor-search() {
  variant_table mbr-tree-neighbor-search architecture.neighbor_search.variant grid mbr_tree
}

# MOPED-like re-execution on ten drone tasks, on and off.
recipe_reexecution() {
  local dir on off
  dir=$(fresh_dir reexecution)
  on="scalempa run configs/drone.yaml --set architecture=moped --set workload.tasks=10 --no-wall-time --report on.json"
  off="$on --set architecture.tree_refinement.reexecute=false"
  off="${off/on.json/off.json}"
  echo '```'
  echo "\$ $on"
  echo "\$ $off"
  echo '```'
  run_in "$dir" "$on" > /dev/null
  run_in "$dir" "$off" > /dev/null
  echo
  python3 - "$dir" <<'PY'
import json, sys
print("| `reexecute` | replay rate (`stats.reexecution.replay_rate`) | cycles per iteration |")
print("| --- | ---: | ---: |")
for f, label in (("off", "false"), ("on", "true")):
    r = json.load(open(f"{sys.argv[1]}/{f}.json"))
    cycles = sum(t["cycles"] for t in r["tasks"])
    its = sum(t["iterations"] for t in r["tasks"])
    rate = r["stats"].get("reexecution", {}).get("replay_rate")
    print(f"| {label} | {'–' if rate is None else f'{rate:.3f}'} | {cycles / its:.1f} |")
PY
}

# Area and power per datapath width and robot (5 tasks each).
recipe_datapath-area-power() {
  local dir robot w
  dir=$(fresh_dir datapath)
  echo '```'
  echo '$ scalempa run configs/ROBOT.yaml --set workload.tasks=5 --no-wall-time --report ROBOT-float.json'
  echo '$ scalempa run configs/ROBOT.yaml --set workload.tasks=5 --set architecture.datapath.format=fixed --set architecture.datapath.bits=B --no-wall-time --report ROBOT-B.json'
  echo '```'
  for robot in drone viperx300 rozum baxter; do
    run_in "$dir" "scalempa run configs/$robot.yaml --set workload.tasks=5 --no-wall-time --report $robot-float.json" > /dev/null
    for w in 16 24 32; do
      run_in "$dir" "scalempa run configs/$robot.yaml --set workload.tasks=5 --set architecture.datapath.format=fixed --set architecture.datapath.bits=$w --no-wall-time --report $robot-$w.json" > /dev/null
    done
  done
  echo
  python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
print("| datapath | area mm² | SRAM KB | power mW: drone / ViperX 300 / ROZUM / Baxter (mean) |")
print("| --- | ---: | ---: | --- |")
for w, label in (("float", "float (charged as 16 bits)"), ("16", "fixed 16"), ("24", "fixed 24"), ("32", "fixed 32")):
    rs = [json.load(open(f"{d}/{r}-{w}.json")) for r in ("drone", "viperx300", "rozum", "baxter")]
    mw = [r["power"]["total_mw"] for r in rs]
    print(f"| {label} | {rs[0]['area']['total_mm2']:.3f} | {rs[0]['area']['sram_kb']:.1f} | "
          + " / ".join(f"{x:.1f}" for x in mw) + f" ({sum(mw) / len(mw):.1f}) |")
PY
}

# Plan quality per datapath width on 20 certified tasks of each robot's middle setting.
recipe_datapath-plans() {
  local dir robot w setting
  dir=$(fresh_dir datapath-plans)
  echo '```'
  echo '$ scalempa gen-tasks --robot ROBOT SETTING --tasks 20 --seed 1 --certify --out ROBOT.json'
  echo '$ scalempa plan configs/ROBOT.yaml --tasks ROBOT.json --planner grid --nn-check --no-wall-time --report ROBOT-float.json'
  echo '$ scalempa plan configs/ROBOT.yaml --tasks ROBOT.json --planner grid --nn-check --no-wall-time --set architecture.datapath.format=fixed --set architecture.datapath.bits=B --report ROBOT-B.json'
  echo '```'
  echo
  # shellcheck disable=SC2016  # backquotes are markdown here
  echo 'SETTING: `--workspace 160 --obstacles 40` for the drone, `--obstacles 15` for the arms.'
  for robot in drone viperx300 rozum baxter; do
    if [[ $robot == drone ]]; then setting="--workspace 160 --obstacles 40"; else setting="--obstacles 15"; fi
    run_in "$dir" "scalempa gen-tasks --robot $robot $setting --tasks 20 --seed 1 --certify --out $robot.json" > /dev/null
    run_in "$dir" "scalempa plan configs/$robot.yaml --tasks $robot.json --planner grid --nn-check --no-wall-time --report $robot-float.json" > /dev/null
    for w in 12 16 20 24 32; do
      run_in "$dir" "scalempa plan configs/$robot.yaml --tasks $robot.json --planner grid --nn-check --no-wall-time --set architecture.datapath.format=fixed --set architecture.datapath.bits=$w --report $robot-$w.json" > /dev/null
    done
  done
  echo
  python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
names = {"drone": "drone 160/40", "viperx300": "ViperX 300, 15", "rozum": "ROZUM, 15", "baxter": "Baxter, 15"}
print("| robot, setting | datapath | success | mean path cost | mean iterations | NN exact match | SAT candidates per OBB | SAT tests per iteration |")
print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
for robot, label in names.items():
    for i, w in enumerate(("float", "12", "16", "20", "24", "32")):
        r = json.load(open(f"{d}/{robot}-{w}.json"))
        s, st = r["summary"], r["stats"]
        solved = [t for t in r["tasks"] if t["success"]]
        cost = sum(t["path_cost"] for t in solved) / len(solved) if solved else float("nan")
        its = sum(t["iterations"] for t in r["tasks"])
        print(f"| {label if i == 0 else ''} | {'float' if w == 'float' else 'fixed ' + w} "
              f"| {s['success_rate']:.2f} | {cost:.2f} | {its / len(r['tasks']):.0f} "
              f"| {st.get('nn_exact_match_rate', float('nan')):.3f} "
              f"| {st['sat_candidates_per_obb']['mean']:.3f} | {st['sat_tests'] / its:.2f} |")
PY
}

recipe_bench-planners() {
  local dir cmd
  dir=$(fresh_dir bench-planners)
  cmd="scalempa bench-planners --tasks 10 --planners tree,tree-brute,grid-serial,grid --out planners.md"
  echo '```'
  echo "\$ $cmd"
  echo '```'
  echo
  run_in "$dir" "$cmd" > /dev/null
  cat "$dir/planners.md"
}

# Whole-file recipes: they write their files themselves.
recipe_design-space() { "$root/scripts/docs/design_space.sh" "$build" >&2; }
recipe_certified-success() { "$root/scripts/docs/certified_success.sh" "$build" >&2; }
recipe_nn-search() { "$root/scripts/docs/nn_search.sh" "$build" >&2; }
evaluate_into() {
  local out="$1" dir
  shift
  dir=$(fresh_dir "evaluate-$(basename "$out" .md)")
  run_in "$dir" "scalempa evaluate $* --out eval --no-plots" > /dev/null
  cp "$dir/eval/report.md" "$docs/$out"
}
recipe_evaluate-k20-prior() {
  evaluate_into docs/results/evaluation/report-k20-prior.md --tasks-per-setting 20 -j 2 \
    --parts accelerator,moped,racod,cpu-tree,cpu-tree-brute,cpu-grid,cpu-grid-serial
}
recipe_evaluate-k50-accelerator() {
  evaluate_into docs/results/evaluation/report-k50-accelerator.md --tasks-per-setting 50 -j 2 \
    --parts accelerator
}
recipe_evaluate-k10() { evaluate_into docs/results/evaluation/report-k10.md --tasks-per-setting 10 -j 2; }
# Every part and study at K = 20 but cpu-ompl (OMPL's RRT* runs its whole budget, a third of the
# host time, and no claim reads it): the report and the claims ledger of the same run.
recipe_evaluate-k20() {
  local dir
  dir=$(fresh_dir "evaluate-report-k20")
  run_in "$dir" "scalempa evaluate --tasks-per-setting 20 -j 2 --parts accelerator,moped,racod,cpu-tree,cpu-tree-brute,cpu-grid,cpu-grid-serial,ablation,multires,dse-parallelism,dse-memory,dse-levels,scaling,moped-conditions,multires-conditions,t3-conditions,nn-exactness,power --out eval --no-plots" > /dev/null
  cp "$dir/eval/report.md" "$docs/docs/results/evaluation/report-k20.md"
  cp "$dir/eval/claims.md" "$docs/docs/results/evaluation/claims.md"
}

# ---- driver ----

is_block() { [[ $1 == *.md ]] && grep -q "<!-- begin: $2 -->" "$docs/$1"; }

do_recipe() {
  local name="$1" file="$2" body="$work/$1.body" start=$SECONDS
  if ! declare -F "recipe_$name" > /dev/null; then
    echo "update_docs.sh: no recipe named '$name' (--list shows them)" >&2
    exit 2
  fi
  if is_block "$file" "$name"; then
    "recipe_$name" > "$body"
    if [[ $mode == check ]]; then
      check_block "$docs/$file" "$name" "$body"
    else
      set_block "$docs/$file" "$name" "$body"
      echo "$name: $file ($((SECONDS - start)) s)"
    fi
  else
    if [[ $mode == check ]]; then
      echo "update_docs.sh: '$name' writes whole files; --check compares blocks only" >&2
      exit 2
    fi
    "recipe_$name"
    echo "$name: $file ($((SECONDS - start)) s)"
  fi
}

found=""
while IFS='|' read -r r file tier; do
  [[ -n $r ]] || continue
  case "$mode" in
    cheap) [[ $tier == cheap ]] || continue ;;
    only|check) [[ $r == "$name" ]] || continue ;;
  esac
  found=1
  do_recipe "$r" "$file"
done <<< "$recipes"
if [[ -z $found ]]; then
  echo "update_docs.sh: no recipe named '$name' (--list shows them)" >&2
  exit 2
fi
