#!/usr/bin/env bash
# test/browser/run.sh — opens the teaching report in headless Chromium.
#
# Generates the report of fixtures/demo.cnt (cmbg reconstruct --html) and a
# one-slab page (cmbg explain --slab 2), loads both in headless Chromium and
# checks that
#   * the browser logs no console message at all (the page logs nothing; an
#     uncaught exception or console.error shows up as a CONSOLE line),
#   * the script ran to its end (the canvas carries data-drawn = the mesh's
#     triangle count, which the script sets after drawing),
#   * the DOM has one <section class="slab"> per slab (slices + 1), the 3D
#     canvas, the Reeb graph and the check section;
# and saves screenshots to $BUILD/report.png and $BUILD/report_explain.png.
#
# Chromium is Debian's `chromium` package: installed with apt-get when
# missing and running as root; otherwise the test is skipped (exit 0) with a
# message saying so. Usage (from the repository root, after `make`):
#   bash test/browser/run.sh            # BUILD=build by default
set -u
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build}
CMBG="$BUILD/cmbg"
if [ ! -x "$CMBG" ]; then
  echo "browser test: $CMBG not found; run 'make' first" >&2
  exit 1
fi

find_chromium() {
  for c in chromium chromium-browser google-chrome; do
    if command -v "$c" >/dev/null 2>&1; then command -v "$c"; return 0; fi
  done
  return 1
}
CHROME=$(find_chromium)
if [ -z "$CHROME" ] && [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
  echo "browser test: installing Debian's chromium package (apt-get) ..."
  (DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null 2>&1 ||
   (apt-get update -qq >/dev/null 2>&1 &&
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null 2>&1)) || true
  CHROME=$(find_chromium)
fi
if [ -z "$CHROME" ]; then
  echo "browser test SKIPPED: no chromium and it could not be installed (apt-get install chromium)"
  exit 0
fi

OUT="$BUILD/browser"
mkdir -p "$OUT"
"$CMBG" reconstruct fixtures/demo.cnt -o "$OUT/demo.obj" --html "$OUT/report.html" >"$OUT/reconstruct.log" 2>&1 ||
  { echo "browser test: cmbg reconstruct failed"; cat "$OUT/reconstruct.log"; exit 1; }
"$CMBG" explain fixtures/demo.cnt --slab 2 -o "$OUT/explain.html" >/dev/null 2>&1 ||
  { echo "browser test: cmbg explain failed"; exit 1; }
SLICES=$(awk '$1 == "s" { print $2; exit }' fixtures/demo.cnt)
TRIANGLES=$(grep -c '^f ' "$OUT/demo.obj")

# Headless flags: no sandbox (root in CI), no GPU, no network access needed.
FLAGS=(--headless --no-sandbox --disable-gpu --hide-scrollbars --no-first-run
       --disable-extensions --enable-logging=stderr --v=0 --virtual-time-budget=5000)

fail=0
check_page() {  # page, expected slab sections, screenshot, window size
  local page="$1" slabs="$2" png="$3" size="$4" url
  url="file://$(cd "$(dirname "$page")" && pwd)/$(basename "$page")"
  timeout 120 "$CHROME" "${FLAGS[@]}" --dump-dom "$url" >"$page.dom" 2>"$page.log"
  timeout 120 "$CHROME" "${FLAGS[@]}" --window-size="$size" --screenshot="$png" "$url" \
    >/dev/null 2>>"$page.log"
  # The page logs nothing itself: any console line (console.error is logged
  # as INFO:CONSOLE too, uncaught exceptions as "Uncaught ...") is a failure.
  if grep -qE ':CONSOLE|Uncaught' "$page.log"; then
    echo "FAIL $page: console output:"; grep -E ':CONSOLE|Uncaught' "$page.log"; fail=1
  fi
  local n
  n=$(grep -o '<section class="slab"' "$page.dom" | wc -l)
  [ "$n" = "$slabs" ] || { echo "FAIL $page: $n slab sections, expected $slabs"; fail=1; }
  grep -q "<canvas id=\"view3d\"[^>]*data-drawn=\"$TRIANGLES\"" "$page.dom" ||
    { echo "FAIL $page: the 3D view did not draw $TRIANGLES triangles (script error?)"; fail=1; }
  for id in 'id="reeb"' 'id="check"' '<svg class="panel contours"'; do
    grep -q "$id" "$page.dom" || { echo "FAIL $page: missing $id"; fail=1; }
  done
  [ -s "$png" ] || { echo "FAIL $page: no screenshot $png"; fail=1; }
}
check_page "$OUT/report.html" $((SLICES + 1)) "$BUILD/report.png" 1500,2400
check_page "$OUT/explain.html" 1 "$BUILD/report_explain.png" 1500,3600
if [ "$fail" = 0 ]; then
  echo "browser test passed: $((SLICES + 1)) slab sections, $TRIANGLES triangles drawn, no console errors;"
  echo "  screenshots: $BUILD/report.png, $BUILD/report_explain.png"
fi
exit $fail
