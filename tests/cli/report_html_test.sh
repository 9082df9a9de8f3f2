#!/usr/bin/env bash
# The main job end to end with tiny sample counts (`puma report --quick`): it exits 0, every
# step ran, summary.json names every step and resolves every headline number, report.md and
# index.html are written, and the HTML loads in headless Chromium (Debian's chromium,
# installed by tools/setup) without console or resource errors and shows the pass/fail
# banner, the steps table and one section per step.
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
for s in $steps; do
  grep -q "<section id=\"$s\">" "$tmp/dom.html" && ok "section $s" || fail "no section for step $s"
done
# Figures: inline SVG (singularity map) and PNG data URIs (experiment figures) are in the page.
grep -q '<svg' "$tmp/dom.html" && ok "inline SVG figures" || fail "no inline SVG figure"
grep -q 'src="data:image/png;base64,' "$tmp/dom.html" && ok "PNG figures as data URIs" || fail "no PNG figure"
grep -q 'src="http\|href="http' "$tmp/dom.html" && fail "the page refers to the network (not self-contained)"

chromium --headless --no-sandbox --disable-gpu --window-size=1200,1600 \
  --screenshot="$tmp/shot.png" "file://$out/index.html" > /dev/null 2>&1 || true
[ -s "$tmp/shot.png" ] && ok "screenshot rendered" || fail "no screenshot"

echo "$(( $(grep -c . <<< "$steps") )) steps checked"
if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "report_html: all checks passed"
