#!/bin/bash
# Builds every frame of every built-in creature from scratch (no hint, so each frame stands on
# its own, unlike tst_exampleskins' chain) and counts the frames whose mesh meets the issue's
# bounds: every point within 5% of the local radius both ways, no triangle under 5 degrees.
# A steadier measure of skin quality than the chained test, whose frames all move together.
#
#     tests/bench/skin/frame_sweep.sh build/release [creature...]
#
# Prints one line per creature and the total; the per-frame figures go to $TMPDIR/frame_sweep.txt.
set -e
BUILD=${1:?usage: frame_sweep.sh BUILD_DIR [CREATURE...]}
shift
ROOT=$(cd "$(dirname "$0")/../../.." && pwd)
PROBE=$(cd "$BUILD" && pwd)/tests/bench/skin/skinprobe
OUT=${TMPDIR:-/tmp}/frame_sweep.txt
CREATURES=${*:-octopus fish eel jellyfish manta}
frame() { # creature frame: "creature frame mesh->solid solid->mesh smallest-angle"
    local out
    out=$(PROBE_FRAME=$2 "$PROBE" "$ROOT/resources/creatures/$1.nereid" 2>/dev/null)
    echo "$1 $2 $(echo "$out" | sed -n 's/^distance mesh->solid \([0-9.]*\).*/\1/p') \
$(echo "$out" | sed -n 's/^distance solid->mesh \([0-9.]*\).*/\1/p') \
$(echo "$out" | sed -n 's/^min angle \([0-9.]*\).*/\1/p')"
}
export -f frame
export PROBE ROOT
for c in $CREATURES; do
    last=$(grep -o '"frames": \[[0-9]*, [0-9]*\]' "$ROOT/resources/creatures/$c.nereid" |
        sed 's/.*, \([0-9]*\)\]/\1/')
    for f in $(seq 0 "$last"); do echo "$c $f"; done
done | xargs -P "$(nproc)" -n 2 bash -c 'frame "$0" "$1"' | sort -k1,1 -k2n > "$OUT"
awk '{ n[$1]++; if ($3 != "" && $3 <= 0.05 && $4 <= 0.05 && $5 >= 5) ok[$1]++ }
     END { for (c in n) { printf "%s: %d of %d frames meet the bounds\n", c, ok[c], n[c];
                          t += ok[c]; tn += n[c] }
           printf "total: %d of %d\n", t, tn }' "$OUT"
