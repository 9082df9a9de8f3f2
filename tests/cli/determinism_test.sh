#!/usr/bin/env bash
# Determinism (issue 9): the same input gives byte-identical JSON, CSV and Markdown across
# runs and across --threads values, for every command and program that writes results.
#
#   puma verify --json / --out     run twice, same seed: stdout and summary.json, report.md
#   puma check-dh --json / --out   run twice
#   puma sim --out                 a planar run through the contact onset and a 3-D run, twice:
#                                  trace.csv and summary.json; without --out the printed
#                                  summary equals summary.json
#   puma report --quick --only ... --threads 1 vs 2: every file of the report folder
#                                  (summary.json, report.md, index.html and each step's own
#                                  JSON/CSV/Markdown/SVG: verify, check_dh, ik_verify,
#                                  singularity_map, workspace, lyapunov_check, gain_margins,
#                                  equation_audit, golden) except the wall-clock files
#   golden_traces record --threads 1 vs 2 (one scenario set, the IK and dynamics sets)
# thesis_claims, worst_case and the gnuplot figures are the slow steps of the report; their
# --threads 1 vs 2 identity is tested by their own program tests
# (ThesisClaimsProgram.OutputDoesNotDependOnTheThreadCount,
# WorstCaseProgram.QuickRunWritesResultsAndIsIdenticalForAnyThreadCount) and is not repeated
# here to keep this test to seconds.
#
# Usage: determinism_test.sh PUMA_BINARY SOURCE_DIR   (registered as cli.determinism)
# The analysis programs are found next to PUMA_BINARY.
set -euo pipefail

puma="${1:?usage: determinism_test.sh PUMA_BINARY SOURCE_DIR}"
src="${2:?usage: determinism_test.sh PUMA_BINARY SOURCE_DIR}"
bin="$(dirname "$puma")"

source "$(dirname "${BASH_SOURCE[0]}")/shell_checks.sh"
make_temp_dir determinism_test

# same A B LABEL: A and B exist, are non-empty and byte-identical.
same() {
  if [ ! -s "$1" ] || [ ! -s "$2" ]; then fail "$3: missing or empty ($1, $2)"; return; fi
  if cmp -s "$1" "$2"; then ok "$3"; else
    fail "$3 differs:"; diff "$1" "$2" | head -5 >&2 || true
  fi
}

# run LABEL CMD...: runs CMD, fails the test (not the script) on a non-zero exit.
run() {
  local label="$1"; shift
  local rc=0
  "$@" > "$tmp/last.out" 2> "$tmp/last.err" || rc=$?
  if [ "$rc" != 0 ]; then
    fail "$label exited with $rc: $(head -c 600 "$tmp/last.err")"
    return 1
  fi
}

# --- puma verify ---------------------------------------------------------------------------
for i in 1 2; do
  run "verify --json #$i" "$puma" verify --samples 300 --seed 7 --json && cp "$tmp/last.out" "$tmp/verify$i.json"
  run "verify --out #$i" "$puma" verify --samples 300 --seed 7 --out "$tmp/verify$i" || true
done
same "$tmp/verify1.json" "$tmp/verify2.json" "puma verify --json stdout"
same "$tmp/verify1/summary.json" "$tmp/verify2/summary.json" "puma verify summary.json"
same "$tmp/verify1/report.md" "$tmp/verify2/report.md" "puma verify report.md"

# --- puma check-dh -------------------------------------------------------------------------
for i in 1 2; do
  run "check-dh --json #$i" "$puma" check-dh --json && cp "$tmp/last.out" "$tmp/check_dh$i.json"
  run "check-dh --out #$i" "$puma" check-dh --out "$tmp/check_dh$i" || true
done
same "$tmp/check_dh1.json" "$tmp/check_dh2.json" "puma check-dh --json stdout"
same "$tmp/check_dh1/check_dh.json" "$tmp/check_dh2/check_dh.json" "puma check-dh check_dh.json"
same "$tmp/check_dh1/check_dh.md" "$tmp/check_dh2/check_dh.md" "puma check-dh check_dh.md"

# --- puma sim ------------------------------------------------------------------------------
# shorten NAME END: a copy of scenarios/NAME.json ending at END s.
shorten() {
  sed -E "s/(\"end_time_s\"[[:space:]]*:[[:space:]]*)[-+0-9.eE]+/\1$2/" \
    "$src/scenarios/$1.json" > "$tmp/$1.json"
  grep -q "\"end_time_s\": $2" "$tmp/$1.json" || fail "$1: could not shorten the run"
}
# planar_dnl_case3: free motion until 3 s, contact from then on (onset, events, force).
shorten planar_dnl_case3 3.3
shorten sphere_passive_case2 0.4
for name in planar_dnl_case3 sphere_passive_case2; do
  for i in 1 2; do
    run "sim $name #$i" "$puma" sim "$tmp/$name.json" --out "$tmp/sim_${name}_$i" --quiet || true
  done
  same "$tmp/sim_${name}_1/trace.csv" "$tmp/sim_${name}_2/trace.csv" "puma sim $name trace.csv"
  same "$tmp/sim_${name}_1/summary.json" "$tmp/sim_${name}_2/summary.json" "puma sim $name summary.json"
done
# Without --out the summary goes to stdout: the same bytes as the file.
run "sim to stdout" "$puma" sim "$tmp/sphere_passive_case2.json" && cp "$tmp/last.out" "$tmp/sim_stdout.json"
same "$tmp/sim_stdout.json" "$tmp/sim_sphere_passive_case2_1/summary.json" "puma sim stdout = summary.json"
grep -q '"onset_time_s": [0-9]' "$tmp/sim_planar_dnl_case3_1/summary.json" ||
  fail "the planar run did not reach the contact phase (the test would not cover it)"

# --- puma report --quick, --threads 1 vs 2 ---------------------------------------------------
steps=verify,check_dh,ik_verify,singularity_map,workspace,lyapunov_check,gain_margins,equation_audit,golden
# Both runs write to the same folder (moved away after each run): the report quotes the
# steps' output paths.
for t in 1 2; do
  run "report --quick --threads $t" "$puma" report --quick --only "$steps" --threads "$t" --quiet \
    --source "$src" --out "$tmp/report" || true
  mv "$tmp/report" "$tmp/report$t"
done
# Files that legitimately differ: wall-clock timings, the captured progress and throughput
# lines (stderr/stdout of the steps), and the recorded thread count of summary.json's
# settings (an input, not a result; compared with that one line removed).
compared=0
while IFS= read -r rel; do
  case "$rel" in
    timing.json | */timing.json | */stderr.txt | */stdout.txt) continue ;;
  esac
  a="$tmp/report1/$rel" b="$tmp/report2/$rel"
  if [ ! -f "$b" ]; then fail "report: $rel written with --threads 1 only"; continue; fi
  if [ "$rel" = summary.json ]; then
    grep -q '^    "threads": 1,\?$' "$a" || fail "report summary.json: settings.threads line not found"
    grep -v '^    "threads": [12],\?$' "$a" > "$tmp/summary1.json"
    grep -v '^    "threads": [12],\?$' "$b" > "$tmp/summary2.json"
    a="$tmp/summary1.json" b="$tmp/summary2.json"
  fi
  if cmp -s "$a" "$b"; then compared=$((compared + 1)); else
    fail "report --threads 1 vs 2: $rel differs"; diff "$a" "$b" | head -5 >&2 || true
  fi
done < <(cd "$tmp/report1" && find . -type f | sed 's|^\./||' | sort)
[ "$compared" -ge 20 ] && ok "report --quick: $compared files byte-identical for --threads 1 and 2" ||
  fail "report --quick: only $compared files compared"
for f in verify/summary.json check_dh/check_dh.json ik_verify/ik_verify.json ik_verify/worst_cases.csv \
         singularity_map/singularity_map.json workspace/convergence.csv lyapunov_check/lyapunov_check.json \
         gain_margins/gain_margins.json equation_audit/equation_audit.json golden/golden_traces.json; do
  [ -s "$tmp/report1/$f" ] || fail "report: $f was not written"
done

# --- golden_traces record, --threads 1 vs 2 --------------------------------------------------
shorten planar_passive_case1 0.3
mkdir -p "$tmp/golden_scenarios"
cp "$tmp/planar_passive_case1.json" "$tmp/golden_scenarios/"
for t in 1 2; do
  for set in planar_passive_case1 ik_reference dynamics_reference; do
    run "golden_traces record $set --threads $t" "$bin/golden_traces" record --only "$set" \
      --scenarios "$tmp/golden_scenarios" --threads "$t" --out "$tmp/golden$t" || true
  done
done
for set in planar_passive_case1 ik_reference dynamics_reference; do
  same "$tmp/golden1/$set.csv" "$tmp/golden2/$set.csv" "golden_traces record $set.csv"
done

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "determinism: all checks passed"
