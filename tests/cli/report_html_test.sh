#!/usr/bin/env bash
# The main job end to end with tiny sample counts (`puma report --quick`): it exits 0, every
# step ran, summary.json names every step and resolves every headline number, report.md and
# index.html are written, and the HTML loads in headless Chromium (Debian's chromium,
# installed by tools/setup) without console or resource errors and shows the findings panel
# first, above the fold of a 1280x800 window (checked in the laid-out DOM and screenshotted),
# with the pass/fail tile, then the steps table, the key figures and one section per step.
#
# Usage: report_html_test.sh PUMA_BINARY   (registered as cli.report_html)
set -euo pipefail

puma="${1:?usage: report_html_test.sh PUMA_BINARY}"
source "$(dirname "${BASH_SOURCE[0]}")/shell_checks.sh"

require_command chromium "tools/setup installs it"
make_temp_dir report_html_test
out="$tmp/report"

if "$puma" report --quick --out "$out" --threads 2 --quiet > "$tmp/stdout.txt" 2> "$tmp/stderr.txt"; then
  ok "puma report --quick exits 0"
else
  fail "puma report --quick exit status $?: $(cat "$tmp/stdout.txt" "$tmp/stderr.txt")"
fi
for f in summary.json timing.json report.md index.html; do
  [ -s "$out/$f" ] && ok "$f written" || fail "$f missing or empty"
done

# summary.json: every step present and ok, every headline resolved (no null value).
steps=$(grep -o '"name": "[a-z_]*"' "$out/summary.json" | sed 's/.*: "\(.*\)"/\1/')
[ -n "$steps" ] || fail "summary.json lists no steps"
if grep -q '"value": null' "$out/summary.json"; then
  fail "a headline number did not resolve: $(grep -B2 '"value": null' "$out/summary.json" | grep label)"
else
  ok "every headline number resolved"
fi
grep -q '"status": "error"' "$out/summary.json" && fail "a step ended in error: $(grep -A2 '"status": "error"' "$out/summary.json")"

# Headless Chromium: load, render, dump the DOM; console and resource errors go to stderr.
chromium --headless --no-sandbox --disable-gpu --enable-logging=stderr --v=0 \
  --virtual-time-budget=5000 --dump-dom "file://$out/index.html" > "$tmp/dom.html" 2> "$tmp/chromium.log" ||
  fail "chromium exited with status $?"
if grep -E "CONSOLE|Uncaught|Failed to load resource|net::ERR" "$tmp/chromium.log"; then
  fail "the page logged errors in Chromium"
else
  ok "loads in Chromium without console or resource errors"
fi
grep -q '<div id="result" class="pass">PASS' "$tmp/dom.html" && ok "pass banner" || fail "no PASS banner in the rendered DOM"
grep -q '<table id="steps">' "$tmp/dom.html" && ok "steps table" || fail "no steps table"
# The findings panel comes first: before the steps table and every step section.
findings_line=$(grep -n '<section id="findings">' "$tmp/dom.html" | head -1 | cut -d: -f1)
steps_line=$(grep -n '<table id="steps">' "$tmp/dom.html" | head -1 | cut -d: -f1)
if [ -n "$findings_line" ] && [ -n "$steps_line" ] && [ "$findings_line" -lt "$steps_line" ]; then
  ok "findings panel before the steps table"
else
  fail "no findings panel before the steps table (lines '$findings_line', '$steps_line')"
fi
grep -q 'thesis claims hold' "$tmp/dom.html" && ok "findings: claims that hold" || fail "the findings panel has no claim counts"
grep -q '<section id="key-figures">' "$tmp/dom.html" && ok "key figures section" || fail "no key figures section"
for s in $steps; do
  grep -q "<section id=\"$s\" class=\"step\">" "$tmp/dom.html" && ok "section $s" || fail "no section for step $s"
done
# Figures: inline SVG (singularity map) and PNG data URIs (experiment figures) are in the page.
grep -q '<svg' "$tmp/dom.html" && ok "inline SVG figures" || fail "no inline SVG figure"
grep -q 'src="data:image/png;base64,' "$tmp/dom.html" && ok "PNG figures as data URIs" || fail "no PNG figure"
grep -q 'src="http\|href="http' "$tmp/dom.html" && fail "the page refers to the network (not self-contained)"

# Above the fold: in a 1280x800 window the findings panel starts on the first screen and its
# tiles (the claim counts, the runs that diverged, the pass/fail tile) end on it. A copy of the
# page with a script that measures the laid-out boxes writes the result into the DOM, which
# --dump-dom prints; the screenshot of the same window is kept for a person to look at
# (REPORT_HTML_SCREENSHOT=FILE).
cat > "$tmp/fold_check.js" <<'EOF'
(function () {
  var panel = document.getElementById("findings").getBoundingClientRect();
  var tiles = document.querySelector("#findings .tiles").getBoundingClientRect();
  var p = document.createElement("p");
  p.id = "fold-check";
  p.textContent = "fold " + window.innerWidth + "x" + window.innerHeight + " panel-top " +
    Math.round(panel.top) + " tiles-bottom " + Math.round(tiles.bottom) + " " +
    (panel.top >= 0 && tiles.bottom <= window.innerHeight ? "above" : "below");
  document.body.appendChild(p);
})();
EOF
sed "s#</body>#<script src=\"file://$tmp/fold_check.js\"></script></body>#" "$out/index.html" > "$tmp/fold_check.html"
chromium --headless --no-sandbox --disable-gpu --window-size=1280,800 --virtual-time-budget=5000 \
  --dump-dom "file://$tmp/fold_check.html" > "$tmp/fold.html" 2> /dev/null || fail "chromium (fold check) exited with status $?"
fold=$(grep -o '<p id="fold-check">[^<]*' "$tmp/fold.html" | sed 's/.*>//')
# (Headless Chromium's viewport in a 1280x800 window is 1280 wide and at most 800 high: the
# measured innerHeight is the fold.)
viewport_height=$(sed -n 's/^fold 1280x\([0-9]*\) .*/\1/p' <<< "$fold")
if [[ "$fold" == *" above" ]] && [ -n "$viewport_height" ] && [ "$viewport_height" -le 800 ]; then
  ok "findings panel above the fold ($fold)"
else
  fail "findings panel not above the fold of a 1280x800 window: '${fold:-no measurement}'"
fi
chromium --headless --no-sandbox --disable-gpu --window-size=1280,800 \
  --screenshot="$tmp/shot.png" "file://$out/index.html" > /dev/null 2>&1 || true
# PNG header: 8-byte signature, IHDR length and type, then width and height (big-endian).
size=$(od -An -tu1 -j16 -N8 "$tmp/shot.png" 2>/dev/null | awk '{print $1*16777216+$2*65536+$3*256+$4 "x" $5*16777216+$6*65536+$7*256+$8}')
[ "$size" = "1280x800" ] && ok "screenshot of the first screen rendered ($size)" || fail "no 1280x800 screenshot (got '${size:-nothing}')"
[ -n "${REPORT_HTML_SCREENSHOT:-}" ] && cp "$tmp/shot.png" "$REPORT_HTML_SCREENSHOT"

echo "$(( $(grep -c . <<< "$steps") )) steps checked"
if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "report_html: all checks passed"
