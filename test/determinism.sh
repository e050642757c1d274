#!/bin/sh
# test/determinism.sh — the same bytes from every build and thread count
# (issue 9): reconstructs fixtures/demo.cnt and fixtures/real/*.cnt with the
# g++ build (build/) and the clang++ build (build-clang/), each with
# --threads 1 and 2, and compares the OBJ files by sha256. Builds what is
# missing (make, make CXX=clang++ BUILD=build-clang). Exit 0 when all match.
set -eu
cd "$(dirname "$0")/.."
make -s -j2 build/cmbg
make -s -j2 CXX=clang++ BUILD=build-clang build-clang/cmbg
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
status=0
for f in fixtures/demo.cnt fixtures/real/*.cnt; do
    [ -f "$f" ] || continue
    name=$(basename "$f" .cnt)
    sums=""
    for b in build build-clang; do
        for t in 1 2; do
            o="$out/$name.$b.$t.obj"
            "$b/cmbg" reconstruct "$f" -o "$o" --threads "$t" >/dev/null 2>&1 || [ $? -eq 3 ] || {
                echo "determinism: $b --threads $t failed on $f"; status=1; continue; }
            sums="$sums $(sha256sum "$o" | cut -c1-16)"
        done
    done
    distinct=$(echo $sums | tr ' ' '\n' | sort -u | wc -l)
    if [ "$distinct" -eq 1 ]; then
        echo "determinism: $name: same bytes (g++ and clang++, --threads 1 and 2):$sums"
    else
        echo "determinism: $name: DIFFERENT (g++ t1, g++ t2, clang t1, clang t2):$sums"
        status=1
    fi
done
exit $status
