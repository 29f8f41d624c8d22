#!/bin/sh
# Runs two builds' octopus benchmarks alternately, so that both see the same minutes of this
# machine (whose speed wanders by a third): hinted (as the editor's worker builds), from scratch,
# and hinted on one thread. Prints one line per binary and round, in milliseconds.
#
#     tests/bench/skin/alternate_builds.sh OLD/bench_skin NEW/bench_skin [ROUNDS]
#
# To get the older binary, build a commit in a worktree:
#     git worktree add /tmp/old COMMIT && cd /tmp/old && cmake --preset release &&
#     cmake --build --preset release --target bench_skin
set -e
A=${1:?usage: alternate_builds.sh BENCH_A BENCH_B [ROUNDS]}
B=${2:?usage: alternate_builds.sh BENCH_A BENCH_B [ROUNDS]}
ROUNDS=${3:-6}
time_of() { # binary filter [threads]
    NEREID_SKIN_THREADS=${3:-} "$1" --benchmark_filter="$2" --benchmark_min_time=1 2>/dev/null |
        awk '/^BM_/ { print $2 }'
}
i=0
while [ "$i" -lt "$ROUNDS" ]; do
    for bin in "$A" "$B"; do
        echo "$bin hinted $(time_of "$bin" 'BuildSkinOctopus/1') cold $(time_of "$bin" \
            'BuildSkinOctopusCold') one-thread $(time_of "$bin" 'BuildSkinOctopus/1' 1)"
    done
    i=$((i + 1))
done
