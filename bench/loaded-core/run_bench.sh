#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# cases/settle widened to 8 000 spheres and END s (default 0.1 s, 1 961 steps), on 1 thread and on
# 2 threads with libgomp's spinning wait (GOMP_SPINCOUNT=300000, its default before the program
# set a passive policy), with a bounded spin (GOMP_SPINCOUNT=10000, ~0.1 ms) and with the
# program's passive default; then the same three while a
# busy loop (`yes > /dev/null`) holds the last CPU of this process's affinity mask. Prints wall
# time, CPU time (user + sys) and the load average before each run (docs/performance.md,
# "Threads on a busy machine").
# Usage: bench/loaded-core/run_bench.sh [BUILD_DIR] [OUT_DIR] [END]
set -euo pipefail
build=${1:-build}
out=${2:-/tmp/chutewear-bench-loaded-core}
end=${3:-0.5}
here=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
sed -e "s/^end_time: 0.6 /end_time: $end /" -e "s/max: \[0.06, 0.06, 0.15\]/max: [0.12, 0.12, 0.15]/" \
  -e "s/count: 2000/count: 8000/" -e "s/max: \[0.06, 0.06, 0.2\]/max: [0.12, 0.12, 0.2]/" \
  -e "s/every: 0.02 /every: 0.05 /" -e "/trace:/,/every_steps/d" "$here/cases/settle/case.yaml" \
  >"$out/case.yaml"
[[ $(grep -c "end_time: $end \|0.12, 0.12\|count: 8000" "$out/case.yaml") == 4 ]]
last_cpu=$(python3 -c 'import os; print(max(os.sched_getaffinity(0)))')
one() {  # LABEL THREADS [ENV...]
  local label=$1 threads=$2
  shift 2
  local load
  load=$(cut -d' ' -f1 /proc/loadavg)
  env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT "$@" /usr/bin/time -f "%e %U %S" -o "$out/time" \
    "$build/chutewear" run "$out/case.yaml" --out "$out/run" --threads "$threads" --quiet \
    --no-report
  read -r wall user sys <"$out/time"
  printf '%-34s load %5s  wall %7.1f s  cpu %7.1f s\n' "$label" "$load" "$wall" \
    "$(echo "$user + $sys" | bc)"
}
for busy in no yes; do
  pid=
  if [[ $busy == yes ]]; then
    taskset -c "$last_cpu" yes >/dev/null &
    pid=$!
  fi
  one "busy loop $busy, 1 thread" 1
  one "busy loop $busy, 2 threads, spinning" 2 GOMP_SPINCOUNT=300000
  one "busy loop $busy, 2 threads, spin 10000" 2 GOMP_SPINCOUNT=10000
  one "busy loop $busy, 2 threads, passive" 2
  [[ -n $pid ]] && kill "$pid"
done
