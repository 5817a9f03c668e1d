#!/usr/bin/env bash
# pneumap and LAMMPS on the same head-on pair impact, side by side, at the
# same DEM steps; then the error-against-run-time report with LAMMPS drawn
# as peers on pneumap's restitution panel.
#
#   bench/peers-impact-pair.sh        # from anywhere; runs from the repo root
#
# (1) pneumap run studies/convergence-dt-pair.yaml (its dt sweep, eq. 13 on
# and off, central and drift dashpot) into bench/out/peers/pair.sqlite;
# the table's columns: the defaults (eq. 13 on, central dashpot) and
# LAMMPS' scheme (eq. 13 off, drift dashpot); (2) LAMMPS on
# bench/lammps/impact-pair.in at each of the study's dt values, its
# restitution against the same reference (0.30919, the contact law's
# promise) and its Loop time as wall seconds; (3) bench/out/peers/peers.csv
# and pneumap report --peers into bench/out/peers/report. Both pinned to
# core $CORE. Prints the table.
#
# Environment: PNEUMAP (default build/pneumap), LMP (default lmp), CORE (default 0).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

PNEUMAP=${PNEUMAP:-build/pneumap}
LMP=${LMP:-lmp}
CORE=${CORE:-0}
OUT=bench/out/peers
REFERENCE=0.30919
DTS="1e-7 3e-7 1e-6 2.5e-6 5e-6 1e-5"

fail() { echo "peers-impact-pair: $*" >&2; exit 1; }
command -v "$LMP" >/dev/null || fail "LAMMPS ($LMP) not found (apt-get install lammps)"
[[ -x $PNEUMAP ]] || fail "$PNEUMAP not built (cmake --build build)"
rm -rf "$OUT"
mkdir -p "$OUT"

# --- (1) pneumap -----------------------------------------------------------
taskset -c "$CORE" "$PNEUMAP" run studies/convergence-dt-pair.yaml --db "$OUT/pair.sqlite" -j 1 --quiet ||
  fail "pneumap run failed"

# --- (2) LAMMPS --------------------------------------------------------------
echo "code,setting,value,reference,error,wall_seconds" >"$OUT/peers.csv"
for dt in $DTS; do
  log=$OUT/lammps-$dt.txt
  OMP_NUM_THREADS=1 taskset -c "$CORE" "$LMP" -in bench/lammps/impact-pair.in -var dt "$dt" -log none >"$log" 2>&1 ||
    fail "LAMMPS failed at dt $dt (see $log)"
  e=$(sed -n 's/^pneumap-restitution \(.*\)/\1/p' "$log")
  loop=$(sed -n 's/^Loop time of \([0-9.eE+-]*\) on 1 procs.*/\1/p' "$log")
  [[ -n $e && -n $loop ]] || fail "no restitution or Loop time in $log"
  python3 -c "import sys; e, r, dt, loop = map(float, sys.argv[1:]); print(f'LAMMPS,time.dt,{dt:g},restitution,{abs(e / r - 1):.6g},{loop:.6g}')" \
    "$e" "$REFERENCE" "$dt" "$loop" >>"$OUT/peers.csv"
done

# --- (3) the table and the report ----------------------------------------------
echo "restitution against $REFERENCE (the contact law's promise), relative error:"
printf '%-10s %-18s %-18s %-18s\n' "dt (s)" "pneumap, defaults" "pneumap, LAMMPS'" "LAMMPS"
for dt in $DTS; do
  key=$(python3 -c "import sys; print(f'{float(sys.argv[1]):g}')" "$dt")
  on=$(sqlite3 "$OUT/pair.sqlite" "select m.value from runs r join metrics m on m.run_id = r.id where m.name = 'restitution' and r.case_key = 'time.dt=$key;time.contact_onset=true;time.dashpot_velocity=central'")
  off=$(sqlite3 "$OUT/pair.sqlite" "select m.value from runs r join metrics m on m.run_id = r.id where m.name = 'restitution' and r.case_key = 'time.dt=$key;time.contact_onset=false;time.dashpot_velocity=drift'")
  lmp=$(awk -F, -v v="$key" '$3 == v {print $5}' "$OUT/peers.csv")
  python3 -c "import sys; r = float(sys.argv[1]); on, off, lmp = map(float, sys.argv[3:]); print(f'{sys.argv[2]:<10} {100*abs(on/r-1):>8.3f} %         {100*abs(off/r-1):>8.3f} %         {100*lmp:>8.3f} %')" \
    "$REFERENCE" "$key" "$on" "$off" "$lmp"
done
"$PNEUMAP" report --db "$OUT/pair.sqlite" --out "$OUT/report" --peers "$OUT/peers.csv" ||
  fail "pneumap report failed"
echo "figure: $OUT/report/convergence-dt-pair/error-vs-runtime.png"
