#!/usr/bin/env bash
# Records what vdt produces for fixed seeds, so that a change meant to leave
# behaviour alone (a refactoring) can be checked bit for bit:
#   scripts/record_behaviour.sh build/vdt /tmp/before   # on the old commit
#   scripts/record_behaviour.sh build/vdt /tmp/after    # on the new one
#   diff -r /tmp/before /tmp/after && echo unchanged
# Covers triangulate (every format), optimize (both schemes, 2D and 3D, both
# 3D constructions: stats.json, before/after meshes and pictures, history),
# eval and render. Wall-clock times are the only thing removed: the
# "seconds" keys of stats.json and the seconds column of history.csv.
# Results do not depend on the thread count (README), so neither do these.
set -euo pipefail
vdt=$(realpath "$1")
out=$2
rm -rf "$out"
mkdir -p "$out"
cd "$out"

run() { "$vdt" "$@" > /dev/null 2>&1 || { echo "failed: vdt $*" >&2; exit 1; }; }

# Drops wall-clock times, keeps everything else as written.
normalise() {
  /usr/bin/python3 - "$1" << 'EOF'
import csv, io, json, pathlib, sys
d = pathlib.Path(sys.argv[1])
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if k != "seconds"}
    return o
s = d / "stats.json"
s.write_text(json.dumps(strip(json.loads(s.read_text())), indent=1, sort_keys=True) + "\n")
h = d / "history.csv"
rows = list(csv.reader(io.StringIO(h.read_text())))
keep = [i for i, name in enumerate(rows[0]) if name != "seconds"]
h.write_text("".join(",".join(r[i] for i in keep) + "\n" for r in rows))
EOF
}

# triangulate: 2D domains in each 2D format, 3D in each 3D format and both constructions.
for domain in disk disk-ring square; do
  for fmt in off obj ply; do run triangulate --random 500 --domain $domain --seed 3 --out tri2_${domain}.$fmt; done
done
for construction in incremental quickhull; do
  for domain in cube cube-shell; do
    for fmt in mesh ele vtk; do
      run triangulate --random 400 --domain $domain --seed 2 --delaunay $construction --out tri3_${domain}_${construction}.$fmt
    done
  done
done

# optimize: both schemes in 2D and 3D, both 3D constructions.
opt() {
  local name=$1
  shift
  run optimize "$@" --quiet --out "opt_$name"
  normalise "opt_$name"
}
opt 2d_fast_disk --random 400 --seed 5 --iters 40
opt 2d_fast_ring --random 300 --domain disk-ring --seed 2
opt 2d_thesis_square --random 200 --domain square --seed 4 --scheme thesis --step 0.002 --iters 15
opt 2d_fast_file --in tri2_disk-ring.off --iters 20
opt 3d_fast_cube --random 300 --dim 3 --seed 6 --iters 25
opt 3d_fast_shell_quickhull --random 400 --domain cube-shell --delaunay quickhull --seed 2 --iters 25
opt 3d_thesis_cube --random 200 --dim 3 --seed 3 --scheme thesis --step 0.01 --iters 6
opt 3d_thesis_shell_quickhull --random 250 --domain cube-shell --delaunay quickhull --seed 7 --scheme thesis --iters 4
opt 3d_fast_file --in tri3_cube_incremental.mesh --iters 10 --format vtk

# eval of meshes as they are, and of the optimised ones.
for f in tri2_disk.off tri2_square.ply tri3_cube_incremental.mesh tri3_cube-shell_quickhull.ele \
  opt_2d_fast_disk/after.off opt_3d_fast_cube/after.mesh; do
  "$vdt" eval "$f" > "eval_$(echo "$f" | tr / _).json"
done

# render: each colouring, 2D and 3D, a scene and a file.
for by in energy-ratio min-angle radius-ratio; do run render --random 300 --domain disk-ring --color-by $by --out render2_$by.png; done
for by in min-dihedral energy-ratio radius-ratio; do run render --random 300 --dim 3 --color-by $by --out render3_$by.png; done
run render tri2_square.off --size 640x480 --out render2_file.png
run render tri3_cube-shell_incremental.mesh --size 640x480 --out render3_file.png

echo "recorded $(find . -type f | wc -l) files in $out"
