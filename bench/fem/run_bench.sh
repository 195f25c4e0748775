#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# FEM plate benchmark: chutewear (CHOLMOD and Eigen LDLT) against CalculiX on the same mesh.
# The clamped 1.5 m x 1.0 m x 10 mm steel plate under 1 kPa, 20-node hexahedra (C3D20 in ccx,
# full 3x3x3 integration in both). Single thread for both codes.
#   bench/fem/run_bench.sh [BUILD_DIR] ["NX NY NZ" ...]
# Prints one block per mesh; docs/performance-fem.md holds the measured table.
set -euo pipefail
build=${1:-build-fem}
shift || true
meshes=("$@")
[ ${#meshes[@]} -eq 0 ] && meshes=("30 20 2" "60 40 2" "60 40 4")
bench=${FEM_BENCH:-$build/tests/fem/fem_bench}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 CCX_NPROC_STIFFNESS=1 CCX_NPROC_EQUATION_SOLVER=1
for m in "${meshes[@]}"; do
  read -r nx ny nz <<<"$m"
  echo "== mesh $nx x $ny x $nz hex20"
  "$bench" timing "$nx" "$ny" "$nz" cholmod
  "$bench" timing "$nx" "$ny" "$nz" ldlt
  cat >"$work/case.yaml" <<YAML
name: bench
plate: {length: 1.5, width: 1.0, thickness: 0.010, elements: [$nx, $ny, $nz]}
supports: [{type: clamped, set: [x_min, x_max, y_min, y_max]}]
loads: [{type: pressure, set: top, value: 1000.0}]
YAML
  echo "-- chutewear fem (whole command: parse, mesh, solve, recover, write fem.vtu + summary.json)"
  "$bench" case "$work/case.yaml" "$work/out" | grep -E "total wall|max"
  if command -v ccx >/dev/null; then
    "$bench" ccx "$nx" "$ny" "$nz" "$work/plate.inp"
    (cd "$work" && /usr/bin/time -f "ccx wall %e s | peak RSS %M KiB" ccx -i plate >ccx.log 2>ccx.time) || true
    cat "$work/ccx.time"
    grep -E "Total CalculiX Time" "$work/ccx.log" || true
    # Largest |u_z| in the .frd (DISP block, fixed columns: -1, node (10), 3 x 12-char values).
    awk '/DISP/{d=1;next} d&&/^ -3/{d=0} d&&/^ -1/{v=substr($0,38,12)+0; if (v<0) v=-v; if (v>m) m=v} END{printf "ccx max |u_z| %.6e m\n", m}' "$work/plate.frd"
  fi
done
