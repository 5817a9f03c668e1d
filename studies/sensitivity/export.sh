#!/usr/bin/env bash
# The evidence of a sensitivity study, one row a run, as a CSV to keep
# beside the choice it settles (docs/sensitivity/):
#   studies/sensitivity/export.sh DB STUDY > docs/sensitivity/STUDY.csv
# Columns: the case, its status and label (classifier and version), the
# statistics the classifier decides from, the mean solids velocity and
# pressure drop, and the run's wall seconds.
set -euo pipefail
db=$1 study=$2
pneumap=${PNEUMAP:-$(dirname "${BASH_SOURCE[0]}")/../../build/pneumap}
metric() { echo "(SELECT value FROM metrics m WHERE m.run_id = r.id AND m.name = '$1') AS $1"; }
cols=""
for m in suspended_share heap_share largest_spanning_share spanning_share layer_share wall_band_share \
         wall_band_step axial_cv_excess mean_axial_velocity pressure_drop_mean max_overlap_ratio; do
  cols+=", $(metric "$m")"
done
"$pneumap" query --db "$db" --format csv "SELECT r.case_key, r.status, l.regime, l.classifier_version$cols,
  r.wall_seconds FROM runs r JOIN studies s ON s.id = r.study_id LEFT JOIN labels l ON l.run_id = r.id
  WHERE s.name = '$study' ORDER BY r.id"
