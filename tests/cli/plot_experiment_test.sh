#!/usr/bin/env bash
# The contract of tools/plot-experiment: from short runs of a planar and a 3-D scenario
# (`puma sim`), every panel is drawn as SVG and PNG, the SVGs are whole documents carrying
# their panel titles (and the torque panel its limit lines), the PNGs are real images, and
# the script refuses a missing or malformed trace with a non-zero exit.
#
# Usage: plot_experiment_test.sh PUMA_BINARY SOURCE_DIR   (registered as cli.plot_experiment)
set -euo pipefail

puma="${1:?usage: plot_experiment_test.sh PUMA_BINARY SOURCE_DIR}"
src="${2:?usage: plot_experiment_test.sh PUMA_BINARY SOURCE_DIR}"
plot="$src/tools/plot-experiment"

source "$(dirname "${BASH_SOURCE[0]}")/shell_checks.sh"

require_command gnuplot "tools/setup installs gnuplot-nox"
[ -x "$puma" ] || { echo "FAIL: no puma binary at $puma" >&2; exit 1; }
[ -x "$plot" ] || { echo "FAIL: $plot is missing or not executable" >&2; exit 1; }

make_temp_dir plot_experiment_test

# panel file name -> the title its SVG must carry
declare -A title=(
  [01_cartesian_path]="Cartesian path of the tool point"
  [02_joint_angles]="Joint angles and joint limits"
  [03_joint_velocities]="Joint velocities"
  [04_joint_torques]="Joint torques and torque limits"
  [05_errors_base]="Errors in the base frame"
  [06_errors_compliance]="Errors in the compliance frame"
  [07_forces_moments]="Forces and moments"
  [08_normal_velocity]="Normal velocity"
  [09_penetration_force_integral]="Penetration and force integral"
)

# run SCENARIO END_TIME VIEW_TEXT: a shortened copy of scenarios/SCENARIO.json, simulated
# and plotted; VIEW_TEXT is what the path panel must say (planar or 3-D views).
run() {
  local name="$1" end="$2" view="$3" dir="$tmp/$1"
  mkdir -p "$dir"
  sed -E "s/(\"end_time_s\"[[:space:]]*:[[:space:]]*)[-+0-9.eE]+/\1$end/" \
    "$src/scenarios/$name.json" >"$dir/scenario.json"
  grep -q "\"end_time_s\": $end" "$dir/scenario.json" || { fail "$name: could not shorten the run"; return; }
  "$puma" sim "$dir/scenario.json" --out "$dir/run" --quiet || { fail "$name: puma sim failed"; return; }
  if ! "$plot" "$dir/run" "$dir/fig" >"$dir/plot.log" 2>&1; then
    cat "$dir/plot.log" >&2
    fail "$name: tools/plot-experiment failed"
    return
  fi
  grep -q warning "$dir/plot.log" && { cat "$dir/plot.log" >&2; fail "$name: plot-experiment warned"; }
  local panel f size sig
  for panel in "${!title[@]}"; do
    f="$dir/fig/$panel.svg"
    if [ ! -s "$f" ]; then fail "$name: no $panel.svg"; else
      grep -q '<svg' "$f" && grep -q '</svg>' "$f" || fail "$name: $panel.svg is not a whole SVG document"
      grep -qF "${title[$panel]}" "$f" || fail "$name: $panel.svg lacks its title '${title[$panel]}'"
    fi
    f="$dir/fig/$panel.png"
    if [ ! -s "$f" ]; then fail "$name: no $panel.png"; else
      sig="$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')"
      [ "$sig" = 89504e470d0a1a0a ] || fail "$name: $panel.png does not start with the PNG signature ($sig)"
      size="$(wc -c <"$f")"
      [ "$size" -gt 5120 ] || fail "$name: $panel.png is only $size bytes"
    fi
    grep -qF "($panel.svg)" "$dir/fig/index.md" && grep -qF "($panel.png)" "$dir/fig/index.md" ||
      fail "$name: index.md does not list $panel"
  done
  grep -q 'limit' "$dir/fig/04_joint_torques.svg" || fail "$name: the torque panel has no limit lines"
  [ "$(grep -c '<title>limit</title>' "$dir/fig/04_joint_torques.svg")" -eq 6 ] ||
    fail "$name: the torque panel should have a limit line per joint"
  grep -qF "$view" "$dir/fig/01_cartesian_path.svg" || fail "$name: the path panel is not the '$view' kind"
  grep -q 'contact mode' "$dir/fig/05_errors_base.svg" || fail "$name: the contact-mode switch is not marked"
  ok "$name: 9 panels as SVG and PNG"
}

start=$SECONDS
run planar_dnl_case1 3.3 "x-z plane"
run sphere_passive_case1 2.3 "x-y view"

# A run that never touches the surface (summary.json: onset_time_s = -1) plots its 9 panels,
# and a scenario name with backquotes stays text: gnuplot runs `...` inside double-quoted
# strings as a shell command.
hostile="$tmp/hostile"
mkdir -p "$hostile"
# (the command is relative: gptext's escapes of a path's underscores would spoil it)
sed -E "s/(\"end_time_s\"[[:space:]]*:[[:space:]]*)[-+0-9.eE]+/\10.5/; s/\"name\": \"[^\"]*\"/\"name\": \"x\`touch PWNED\`\"/" \
  "$src/scenarios/planar_dnl_case1.json" >"$hostile/scenario.json"
if ! grep -q 'PWNED`' "$hostile/scenario.json"; then
  fail "could not write the hostile scenario"
elif ! "$puma" sim "$hostile/scenario.json" --out "$hostile/run" --quiet; then
  fail "puma sim refused the hostile scenario"
elif ! (cd "$hostile" && "$plot" run fig >plot.log 2>&1); then
  cat "$hostile/plot.log" >&2
  fail "a run without contact did not plot"
elif [ -e "$hostile/PWNED" ]; then
  fail "a backquoted scenario name ran as a shell command"
elif [ "$(ls "$hostile/fig"/*.svg | wc -l)" -ne 9 ] || [ ! -s "$hostile/fig/index.md" ]; then
  fail "a run without contact: not 9 panels and index.md"
else
  ok "a run without contact, named with backquotes, plots its 9 panels as text"
fi

# Refusals: a missing trace, a trace with a column missing, a row with a bad number.
expect_refusal() {  # expect_refusal WHAT DIR MESSAGE_PART
  local out rc=0
  out="$("$plot" "$2" "$tmp/refused" 2>&1)" || rc=$?
  if [ "$rc" -eq 0 ]; then fail "accepted $1"
  elif ! grep -qi "$3" <<<"$out"; then fail "refused $1 without saying '$3': $out"
  else ok "refuses $1 (exit $rc)"; fi
}
good="$tmp/planar_dnl_case1/run"
if [ -f "$good/trace.csv" ]; then
  mkdir -p "$tmp/missing" "$tmp/nocolumn" "$tmp/badnumber"
  cp "$good/summary.json" "$tmp/missing/"
  expect_refusal "a missing trace" "$tmp/missing" "no trace"
  cp "$good/summary.json" "$tmp/nocolumn/"
  sed '1s/,F_contact_N,/,F_other_N,/' "$good/trace.csv" >"$tmp/nocolumn/trace.csv"
  expect_refusal "a trace without F_contact_N" "$tmp/nocolumn" "F_contact_N"
  cp "$good/summary.json" "$tmp/badnumber/"
  sed '3s/^[^,]*,/oops,/' "$good/trace.csv" >"$tmp/badnumber/trace.csv"
  expect_refusal "a row with a bad number" "$tmp/badnumber" "not a number"
fi

# A chattering run's summary lists tens of thousands of contact events (the variant
# planar_dnl_case1_unilateral: 17 830, 2 MB): the script used to parse them with bash regular
# expressions and took over 10 min; it must plot such a run like any other (60 s guard).
if [ -f "$good/trace.csv" ]; then
  mkdir -p "$tmp/chatter"
  cp "$good/trace.csv" "$tmp/chatter/"
  awk 'BEGIN { for (i = 0; i < 20000; ++i) printf "%s{\"t_s\": %.6f, \"kind\": \"%s\", \"normal_speed_m_s\": 0.001}", (i ? ", " : ""), 3 + i * 1e-5, (i % 2 ? "release" : "onset") }' >"$tmp/events.txt"
  tr -d '\n' <"$good/summary.json" | awk -v events="$tmp/events.txt" \
    'BEGIN { getline ev < events } { sub(/"events": \[[^]]*\]/, "\"events\": [" ev "]"); print }' \
    >"$tmp/chatter/summary.json"
  if ! grep -q '"release"' "$tmp/chatter/summary.json"; then
    fail "the chattering summary was not built"
  elif timeout 60 "$plot" "$tmp/chatter" "$tmp/chatter/fig" >"$tmp/chatter.log" 2>&1 &&
      [ "$(ls "$tmp/chatter/fig"/*.svg 2>/dev/null | wc -l)" -eq 9 ]; then
    ok "a summary with 20 000 contact events plots its 9 panels"
  else
    fail "a summary with 20 000 contact events: $(tail -2 "$tmp/chatter.log")"
  fi
fi

echo "plot_experiment_test: $((SECONDS - start)) s, $failures failure(s)"
[ "$failures" -eq 0 ]
