#!/usr/bin/env bash
# A fuzz campaign by hand: every fuzz test of the suite (Fuzz.*, tests/models/fuzz_*) with a new
# seed and SCALE times its cases. Each whole-command or hostile case is a process of its own;
# a failure is a signal, an exit other than 0 or 2, a run over its time limit, a malformed error
# line or a wrong file on disk, and is printed with how to reproduce it.
#   scripts/fuzz_campaign.sh [SEED] [SCALE] [BUILD_DIR]   (defaults: the time, 10, build)
set -euo pipefail
cd "$(dirname "$0")/.."
seed="${1:-$(date +%s)}"
scale="${2:-10}"
build="${3:-build}"
echo "== fuzz campaign: SCALEMPA_FUZZ_SEED=$seed SCALEMPA_FUZZ_SCALE=$scale"
status=0
SCALEMPA_FUZZ_SEED="$seed" SCALEMPA_FUZZ_SCALE="$scale" \
  "$build/tests/model_tests" --gtest_filter='Fuzz.*' > "$build/fuzz-campaign.log" 2>&1 || status=$?
grep -E '^(fuzz |  [A-Za-z-]+.*cases|\[  FAILED  \])' "$build/fuzz-campaign.log" || true
echo "== full log: $build/fuzz-campaign.log (exit $status)"
exit "$status"
