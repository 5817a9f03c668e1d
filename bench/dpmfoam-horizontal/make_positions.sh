#!/bin/sh
# make_positions.sh [CASE_DIR]   (default: the current directory)
#
# Writes CASE_DIR/constant/kinematicCloudPositions: the 1000 particle centres
# of the DPMFoam case, a 100 (along x) by 10 (across y) lattice at the 4 mm
# cell centres, from x = 0.010 m to 0.406 m and y = 0.002 m to 0.038 m, all
# on the mid-plane z = 1.4 mm of the 2.8 mm deep slab.  POSIX sh and awk.
set -eu
case_dir=${1:-.}
[ -d "$case_dir/constant" ] || { echo "make_positions.sh: no $case_dir/constant" >&2; exit 1; }
awk -v nx=100 -v ny=10 -v x0=0.010 -v y0=0.002 -v pitch=0.004 -v z=0.0014 'BEGIN {
    print "FoamFile"
    print "{"
    print "    version     2.0;"
    print "    format      ascii;"
    print "    class       vectorField;"
    print "    object      kinematicCloudPositions;"
    print "}"
    print ""
    print nx * ny
    print "("
    for (i = 0; i < nx; i++)
        for (j = 0; j < ny; j++)
            printf "(%.6f %.6f %.6f)\n", x0 + pitch * i, y0 + pitch * j, z
    print ")"
}' > "$case_dir/constant/kinematicCloudPositions"
