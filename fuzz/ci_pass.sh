#!/bin/sh
# fuzz/ci_pass.sh — a bounded libFuzzer pass over the targets of fuzz/
# (issue 9): builds them (make fuzz-build) and runs each for SECONDS
# (default 60) with the seeds of fixtures/fuzz/<name>/, one at a time, at
# nice 10. Exit 1 on the first finding (the crashing input is in
# build-fuzz/findings/), 0 when every target ran its time without one.
# Prints one summary line per target: runs, cov, ft.
#
#   fuzz/ci_pass.sh                 every target, 60 s each
#   fuzz/ci_pass.sh 600 clip        one target, 10 minutes
set -eu
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
[ $# -gt 0 ] && shift
TARGETS=${*:-$(for f in fuzz/fuzz_*.cpp; do n=$(basename "$f" .cpp); echo "${n#fuzz_}"; done)}
BUILD=${FUZZ_BUILD:-build-fuzz}
bins=""
for t in $TARGETS; do bins="$bins $BUILD/fuzz_$t"; done
make -s -j2 FUZZ_BUILD="$BUILD" $bins
mkdir -p "$BUILD/findings" "$BUILD/logs"
for t in $TARGETS; do
    mkdir -p "$BUILD/corpus/$t" "fixtures/fuzz/$t"
    log="$BUILD/logs/$t.log"
    if ! nice -n 10 "$BUILD/fuzz_$t" -max_total_time="$SECONDS_PER_TARGET" -timeout=10 \
            -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$BUILD/findings/$t-" \
            "$BUILD/corpus/$t" "fixtures/fuzz/$t" >"$log" 2>&1; then
        echo "fuzz $t: FINDING (see $log and $BUILD/findings/)"
        tail -n 40 "$log"
        exit 1
    fi
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    last=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
    cov=$(echo "$last" | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
    ft=$(echo "$last" | sed -n 's/.*ft: \([0-9]*\).*/\1/p')
    extra=$(grep '^fuzz_' "$log" | tail -n 1 || true)
    echo "fuzz $t: ${SECONDS_PER_TARGET} s, runs $runs, cov $cov, ft $ft${extra:+; $extra}"
done
