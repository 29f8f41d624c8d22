#!/bin/sh
# Nereid's skin, Open3D's ball pivoting (on Nereid's own samples) and Blender's Skin modifier
# (on the same balls) for each example creature, in one run, for the README's comparison.
#
#     tests/bench/skin/compare_skins.sh build/h-skins [octopus fish ...]
#
# Needs python3-open3d and blender (Debian packages). Nereid's figures are the first build in a
# fresh process (no alpha hint) as `nereid-cli skin` does it, and the best of it and three more
# in that process ("best of 4"); Open3D's the first call and the best of three. See bench_skin
# for the warm, hinted figure.
set -e
BUILD=${1:?usage: compare_skins.sh BUILD_DIR [CREATURE...]}
shift
HERE=$(dirname "$0")
ROOT=$HERE/../../..
TMP=${TMPDIR:-/tmp}/nereid-compare
mkdir -p "$TMP"
CREATURES=${*:-octopus fish eel jellyfish manta}
WARM=3 # builds before the one probed, in the same process
for c in $CREATURES; do
    doc=$ROOT/resources/creatures/$c.nereid
    echo "== $c"
    PROBE_REPEAT=$WARM PROBE_XYZN=$TMP/$c.xyzn "$BUILD/tests/bench/skin/skinprobe" "$doc" \
        > "$TMP/$c.probe"
    sed -n "$((WARM + 1)),\$p" "$TMP/$c.probe" # past the first builds' timing lines
    awk '/^ms /{ if (n == 0) first = $2; if (n == 0 || $2 < best) best = $2; n++ }
         END { printf "nereid: %.1f ms first, %.1f ms best of %d\n", first, best, n }' \
        "$TMP/$c.probe"
    target=$(sed -n 's/.* target \([0-9.]*\) .*/\1/p' "$TMP/$c.probe")
    /usr/bin/python3 "$HERE/compare_open3d.py" "$TMP/$c.xyzn" "$target"
    "$BUILD/app/cli/nereid-cli" pose "$doc" > "$TMP/$c-pose.json"
    blender -b --factory-startup --python "$HERE/compare_blender.py" -- "$TMP/$c-pose.json" \
        "$doc" 2>&1 | grep '^blender'
done
