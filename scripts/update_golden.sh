#!/usr/bin/env bash
# Rewrites tests/golden/drone-run.json, the report the golden regression test
# (tests/models/golden_test.cpp) expects, from the current build. Run it when a change of the
# model's timing, power or report is intended, and say in the commit why the numbers moved.
#   scripts/update_golden.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
mapfile -t args < <(grep -v '^#' tests/golden/drone-run.args | tr ' ' '\n' | grep -v '^$')
"$build/scalempa" run "${args[@]}" --report tests/golden/drone-run.json > /dev/null
echo "updated tests/golden/drone-run.json"
