#!/usr/bin/env bash
# Cost against size: the paper's horizontal pipe at a loading of 0.32
# (about 2000 particles per metre) from 0.248 m to 16 m long, so from ~500
# to ~32,000 particles and from 62 x 10 to 4000 x 10 gas cells; Table 1's
# contact, the engine's accuracy defaults (dt: auto, fluid_dt: auto).
#
#   bench/scaling.sh              # from anywhere; runs from the repo root
#
# Two runs a size, one core each (taskset to core $CORE), one after the
# other:
#   dem:     no gas, for $DEM_TIME s: ns per particle-step
#            (summary.json ns_per_particle_step);
#   coupled: gas at 10 m/s from t = 0 for $GAS_TIME s: the
#            DEM part per particle-step (wall less the gas stages) and the
#            gas part per fluid step and per cell-iteration (gas.wall_seconds
#            over fluid steps, over cells x outer iterations).
# The issue's target: the DEM cost per particle-step within 15 % from 500
# to 32,000 particles, and the gas cost linear in cells (a flat cost per
# cell-iteration).
#
# Environment: PNEUMAP (default build/pneumap), INIT (random or block, see
# scene() below), CORE (0: the cores a run may use, a taskset list such as
# 0,1), THREADS (1: sim --threads), LENGTHS
# ("0.248 0.5 1 2 4 8 16"), DEM_TIME (0.02), GAS_TIME (0.01), OUT
# (bench/out/scaling). Two threads on two cores:
#   CORE=0,1 THREADS=2 LENGTHS=16 bench/scaling.sh
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

PNEUMAP=${PNEUMAP:-build/pneumap}
CORE=${CORE:-0}
THREADS=${THREADS:-1}
INIT=${INIT:-random}
[[ $INIT == random || $INIT == block ]] || { echo "scaling: INIT is random or block" >&2; exit 2; }
LENGTHS=${LENGTHS:-"0.248 0.5 1 2 4 8 16"}
DEM_TIME=${DEM_TIME:-0.02}
GAS_TIME=${GAS_TIME:-0.01}
OUT=${OUT:-bench/out/scaling}

fail() { echo "scaling: $*" >&2; exit 1; }
command -v taskset >/dev/null || fail "taskset not found (util-linux)"
command -v python3 >/dev/null || fail "python3 not found"
[[ -x $PNEUMAP ]] || fail "$PNEUMAP not built (cmake --build build)"
mkdir -p "$OUT"

scene() {  # scene LENGTH KIND DURATION
  # INIT=random (the default): the particles placed at random over the
  # whole pipe and falling, the same state at every length, so that a
  # difference per particle-step is the code's. INIT=block: the block the
  # paper's studies start from, touching (dem) or at 1.2 d (coupled); it
  # fills the width from x = 0, so a short pipe's block is mostly its two
  # slumping ends and costs more per particle for its physics (through a
  # touching block 8 m long the gas needs up to 1.4 GPa, where a step can
  # stop at the round-off of its pressure forces: gas.roundoff_steps).
  local gas="" init="init: random"
  [[ $2 == coupled ]] && gas="gas: {velocity: 10.0, start: 0.0, cell: 4.0e-3}"
  if [[ $INIT == block ]]; then
    init="init: block, spacing: 1.0"
    [[ $2 == coupled ]] && init="init: block, spacing: 1.2"
  fi
  cat <<EOF
name: scaling-$2-$1
pipe: {orientation: horizontal, length: $1, diameter: 0.04, ends: periodic}
particles: {loading: 0.32, diameter: 2.8e-3, density: 1123, $init}
contact: {stiffness: 5.0e3, damping: 0.35, friction: 0.3}
$gas
time: {duration: $3}
output: {every: $3, frames: false, gas: false}
EOF
}

summary() {  # summary DIR KIND LENGTH -> one table row
  python3 - "$1" "$2" "$3" <<'PY'
import json, sys
d = json.load(open(sys.argv[1] + "/summary.json"))
cells = round(float(sys.argv[3]) / 4.0e-3) * 10  # the scene's 4 mm cells, 10 across
n, steps, wall = d["particles"], d["steps"], d["wall_seconds"]
if sys.argv[2] == "dem":
    print(f"{n}\t{steps}\t{wall:.2f}\t{d['ns_per_particle_step']:.1f}")
else:
    g = d["gas"]
    gas_wall, fluid = g["wall_seconds"], g["fluid_steps"]
    dem_ns = 1e9 * (wall - gas_wall) / (n * steps)
    per_step = 1e6 * gas_wall / fluid if fluid else 0.0
    its = g["simple_iterations_mean"]
    print(f"{n}\t{steps}\t{wall:.2f}\t{dem_ns:.1f}\t{fluid}\t{its:.2f}\t{per_step:.0f}", end="")
    print(f"\t{per_step * 1e3 / (its * cells):.1f}" if cells and its else "\t-")
PY
}

table() {  # table KIND DURATION: one run a length
  for L in $LENGTHS; do
    dir=$OUT/$1-$INIT-$L-t$THREADS
    scene "$L" "$1" "$2" > "$OUT/$1-$L.yaml"
    taskset -c "$CORE" "$PNEUMAP" sim "$OUT/$1-$L.yaml" --out "$dir" --threads "$THREADS" > /dev/null ||
      fail "$1 run at $L m failed"
    echo -e "$L\t$(summary "$dir" "$1" "$L")"
  done
}

echo "# dem: $INIT start, $DEM_TIME s, cores $CORE, $THREADS thread(s)"
echo -e "length_m\tparticles\tsteps\twall_s\tns_per_particle_step"
table dem "$DEM_TIME"
echo "# coupled: $INIT start, 10 m/s from t = 0 for $GAS_TIME s, cores $CORE, $THREADS thread(s)"
echo -e "length_m\tparticles\tsteps\twall_s\tdem_ns_per_particle_step\tfluid_steps\titerations_per_step\tgas_us_per_fluid_step\tgas_ns_per_cell_iteration"
table coupled "$GAS_TIME"
