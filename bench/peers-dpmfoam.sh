#!/usr/bin/env bash
# OpenFOAM's DPMFoam and pneumap on the horizontal conveying scene, one after
# the other in one sitting, both pinned to core $CORE: CPU seconds (user +
# sys, bash `time`) per simulated second for each, and their ratio.
#
#   bench/peers-dpmfoam.sh [END_TIME]      # simulated seconds, default 0.05
#
# (1) DPMFoam: bench/dpmfoam-horizontal/ copied to a run folder under /tmp,
#     positions generated (make_positions.sh), endTime / deltaT /
#     writeInterval set with foamDictionary, blockMesh, then DPMFoam.
# (2) pneumap: a scene made from bench/coupled-1000.yaml's pipe, particles
#     and gas blocks, with gas.start: 0 (gas from t = 0, as DPMFoam),
#     time.duration = END_TIME and the accuracy defaults (dt, fluid_dt auto),
#     one output at the end, no frames, no gas fields.
# What the two scenes share and where they differ:
# bench/dpmfoam-horizontal/README.md.
#
# Environment: PNEUMAP (default build/pneumap), CORE (default 0), DELTA_T
# (DPMFoam's fixed step, default 1e-5 s), RUN (run folder, default a new
# /tmp/peers-dpmfoam.XXXXXX; kept for inspection).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

END_TIME=${1:-0.05}
PNEUMAP=${PNEUMAP:-build/pneumap}
CORE=${CORE:-0}
DELTA_T=${DELTA_T:-1e-5}
CASE=bench/dpmfoam-horizontal
PY=/usr/bin/python3
[[ -x $PY ]] || PY=python3

fail() { echo "peers-dpmfoam: $*" >&2; exit 1; }

[[ -x $PNEUMAP ]] || fail "$PNEUMAP is missing: build it first (cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build)"
[[ -f bench/coupled-1000.yaml ]] || fail "bench/coupled-1000.yaml is missing"
$PY -c "import sys; t = float(sys.argv[1]); assert t > 0" "$END_TIME" 2>/dev/null ||
  fail "END_TIME must be a number above 0, not '$END_TIME'"

if ! command -v DPMFoam >/dev/null 2>&1 && [[ ! -x /usr/bin/DPMFoam ]]; then
  echo "peers-dpmfoam: DPMFoam not found, installing Debian's openfoam package"
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y openfoam
fi

RUN=${RUN:-$(mktemp -d /tmp/peers-dpmfoam.XXXXXX)}
mkdir -p "$RUN"
FOAM=$RUN/dpmfoam
PNE=$RUN/pneumap
rm -rf "$FOAM" "$PNE"
mkdir -p "$FOAM" "$PNE"
repo=$(pwd)
TIMEFORMAT='%U %S %R'   # user, sys, wall seconds

# --- (1) DPMFoam ------------------------------------------------------------
cp -r "$CASE/0" "$CASE/constant" "$CASE/system" "$FOAM/"
sh "$CASE/make_positions.sh" "$FOAM"
(
  # Debian's bashrc complains about foamEtcFile/foamCleanPath and trips
  # set -eu, but it is what sets WM_PROJECT_DIR (etc/controlDict).
  set +eu
  source /usr/share/openfoam/etc/bashrc >/dev/null 2>&1
  set -eu
  cd "$FOAM"
  foamDictionary -entry endTime -set "$END_TIME" system/controlDict >/dev/null
  foamDictionary -entry deltaT -set "$DELTA_T" system/controlDict >/dev/null
  foamDictionary -entry writeInterval -set "$END_TIME" system/controlDict >/dev/null
  blockMesh >log.blockMesh 2>&1 || { tail -20 log.blockMesh >&2; exit 1; }
  { time taskset -c "$CORE" DPMFoam >log.DPMFoam 2>&1; } 2>time.txt ||
    { tail -30 log.DPMFoam >&2; exit 1; }
) || fail "DPMFoam run failed (see $FOAM/log.*)"
read -r foam_user foam_sys foam_wall <"$FOAM/time.txt"
foam_steps=$(grep -c '^Time = ' "$FOAM/log.DPMFoam" || true)
foam_end=$(sed -n 's/^Time = //p' "$FOAM/log.DPMFoam" | tail -1)
foam_parcels=$(sed -n 's/^ *Current number of parcels *= *//p' "$FOAM/log.DPMFoam" | tail -1)
grep -q '^End' "$FOAM/log.DPMFoam" || fail "DPMFoam did not reach End (see $FOAM/log.DPMFoam)"

# --- (2) pneumap ------------------------------------------------------------
SCENE=$PNE/scene.yaml
{
  echo "# bench/coupled-1000.yaml's pipe, particles and gas, gas from t = 0:"
  echo "# the pneumap half of bench/peers-dpmfoam.sh"
  echo "name: coupled-1000-vs-dpmfoam"
  # the three top-level blocks, as written, with gas.start set to 0
  awk '/^[^ #]/ { keep = ($1 == "pipe:" || $1 == "particles:" || $1 == "gas:") }
       keep && /^  start:/ { print "  start: 0.0"; next }
       keep' bench/coupled-1000.yaml
  echo "time:"
  echo "  duration: $END_TIME     # dt, steps_per_collision, fluid_dt: the defaults"
  echo "output:"
  echo "  every: $END_TIME"
  echo "  frames: false"
  echo "  gas: false"
} >"$SCENE"
grep -q '^  start: 0.0' "$SCENE" || fail "no gas.start in bench/coupled-1000.yaml's gas block"
{ time taskset -c "$CORE" "$PNEUMAP" sim "$SCENE" --out "$PNE/out" --quiet >"$PNE/log.pneumap" 2>&1; } 2>"$PNE/time.txt" ||
  { tail -20 "$PNE/log.pneumap" >&2; fail "pneumap run failed (see $PNE/log.pneumap)"; }
read -r pne_user pne_sys pne_wall <"$PNE/time.txt"
[[ -f $PNE/out/summary.json ]] || fail "no $PNE/out/summary.json"

# --- table ------------------------------------------------------------------
$PY - "$END_TIME" "$foam_end" "$foam_user" "$foam_sys" "$foam_wall" "$foam_steps" "${foam_parcels:-?}" \
  "$pne_user" "$pne_sys" "$pne_wall" "$PNE/out/summary.json" "$DELTA_T" "$CORE" <<'PYEOF'
import json, sys
(end, foam_end, fu, fs, fw, fsteps, fparcels, pu, ps, pw, summary, dt_foam, core) = sys.argv[1:]
s = json.load(open(summary))
gas = s.get("gas") or {}
foam_sim = float(foam_end)
pne_sim = float(s.get("simulated_seconds", end))
foam_cpu = float(fu) + float(fs)
pne_cpu = float(pu) + float(ps)
rows = [
    ("DPMFoam", foam_sim, foam_cpu, float(fw), foam_cpu / foam_sim),
    ("pneumap", pne_sim, pne_cpu, float(pw), pne_cpu / pne_sim),
]
print()
print(f"DPMFoam vs pneumap, horizontal pipe, 1000 particles, both on core {core}")
print()
print("| code | simulated s | CPU s | wall s | CPU s per simulated s |")
print("| --- | --- | --- | --- | --- |")
for name, sim, cpu, wall, per in rows:
    print(f"| {name} | {sim:g} | {cpu:.2f} | {wall:.2f} | {per:.4g} |")
print()
print(f"ratio DPMFoam / pneumap (CPU s per simulated s): {rows[0][4] / rows[1][4]:.3g}")
print()
def g(key, d=s):
    v = d.get(key)
    return "?" if v is None else f"{v:.4g}" if isinstance(v, float) else str(v)
print(f"DPMFoam: {fsteps} steps of {float(dt_foam):g} s, {fparcels} parcels left at the end")
print(f"pneumap: {g('steps')} DEM steps (dt {g('dt')} s), {g('fluid_steps', gas)} fluid steps, "
      f"{g('simple_iterations_mean', gas)} outer iterations per fluid step, status {g('status')}")
print(f"pneumap: summary wall {g('wall_seconds')} s, gas {g('wall_seconds', gas)} s, "
      f"{g('ns_per_particle_step')} ns per particle-step")
PYEOF
echo
echo "run folder: $RUN"
