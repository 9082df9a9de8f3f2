#!/usr/bin/env bash
# The installed package as a user meets it: `cmake --install` of this build into a temporary
# prefix, the installed files, the installed `puma --version`, an installed program reading
# the installed data (not the source tree), and a downstream project
# (tests/package/downstream) configured with find_package(puma560) against that prefix only,
# built and run; its numbers are checked against hand-derived values at qz.
#
# With PUMA_PYTHON set (the module was built), the installed Python package is imported from an
# empty folder with only <prefix>/lib/python3/dist-packages on PYTHONPATH.
#
# usage: downstream_test.sh BUILD_DIR SOURCE_DIR VERSION COMMIT GENERATOR CXX "CXXFLAGS" \
#                           "LDFLAGS" PROGRAM...
set -euo pipefail
build_dir="$1" source_dir="$2" version="$3" commit="$4" generator="$5" cxx="$6"
cxx_flags="$7" ld_flags="$8"
shift 8
programs=("$@")

work="$(mktemp -d "${TMPDIR:-/tmp}/puma560-package.XXXXXX")"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# --- install ---------------------------------------------------------------------------------
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log" 2>&1 ||
  { cat "$work/install.log" >&2; echo "FAIL: cmake --install" >&2; exit 1; }

for f in lib/libpuma560.a \
         lib/cmake/puma560/puma560Config.cmake lib/cmake/puma560/puma560ConfigVersion.cmake \
         lib/cmake/puma560/puma560Targets.cmake \
         include/puma560/kinematics/forward_kinematics.hpp include/puma560/model/model.hpp \
         include/puma560/dynamics/inverse_dynamics.hpp include/puma560/sim/simulate.hpp \
         share/puma560/puma560_akb.json share/puma560/scenarios/planar_dnl_case1.json \
         share/puma560/scenarios/variants/planar_dnl_case1_unilateral.json \
         share/puma560/tests/golden/traces \
         share/puma560/tools/plot-experiment share/puma560/lib/puma560/model/puma560_akb.json; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
for p in "${programs[@]}" puma-plot-experiment; do
  [ -x "$prefix/bin/$p" ] || fail "program not installed: bin/$p"
done
# Internal headers stay internal; every installed header compiles without the source tree.
[ ! -e "$prefix/include/puma560/io" ] || fail "internal header folder include/puma560/io installed"
[ ! -e "$prefix/include/puma560/internal" ] ||
  fail "internal header folder include/puma560/internal installed"
cmp -s "$source_dir/lib/puma560/model/puma560_akb.json" "$prefix/share/puma560/puma560_akb.json" ||
  fail "share/puma560/puma560_akb.json differs from lib/puma560/model/puma560_akb.json"
# The exported package must not point back into the source or build tree.
if grep -l -e "$source_dir" -e "$build_dir" "$prefix"/lib/cmake/puma560/*.cmake >/dev/null; then
  fail "the exported package refers to the source or build tree:"
  grep -n -e "$source_dir" -e "$build_dir" "$prefix"/lib/cmake/puma560/*.cmake >&2
fi

# --- the installed programs -------------------------------------------------------------------
got="$("$prefix/bin/puma" --version)"
[ "$got" = "puma $version (commit $commit)" ] || fail "installed puma --version: '$got'"
help="$("$prefix/bin/puma" --help)" || fail "installed puma --help"
grep -q "  check-dh " <<<"$help" || fail "installed puma --help lacks check-dh"
"$prefix/bin/puma" fk --q "0 0 0 0 0 0" --model "$prefix/share/puma560/puma560_akb.json" --json \
  >"$work/fk.json" || fail "installed puma fk with the installed model file"
"$prefix/bin/puma-plot-experiment" --help >/dev/null || fail "puma-plot-experiment --help"
# An installed program reads the data installed with it (<prefix>/share/puma560), not the
# source tree it was built from, whatever the current folder: the golden comparison of one
# experiment passes from an empty folder and names the installed golden folder; with that
# installed golden file removed it fails (the source tree's copy is not used).
mkdir -p "$work/elsewhere"
(cd "$work/elsewhere" && "$prefix/bin/golden_traces" compare --only planar_dnl_case1) \
  >"$work/golden.txt" 2>&1 || { cat "$work/golden.txt" >&2; fail "installed golden_traces compare"; }
grep -q "($prefix/share/puma560/tests/golden/traces," "$work/golden.txt" ||
  { cat "$work/golden.txt" >&2; fail "installed golden_traces did not use $prefix/share/puma560"; }
mv "$prefix/share/puma560/tests/golden/traces/planar_dnl_case1.csv" "$work/moved.csv"
if (cd "$work/elsewhere" && "$prefix/bin/golden_traces" compare --only planar_dnl_case1) \
     >"$work/golden_missing.txt" 2>&1; then
  fail "installed golden_traces passed without its installed golden file (used the source tree?)"
fi
grep -q "$prefix/share/puma560/tests/golden/traces/planar_dnl_case1.csv: cannot open" \
  "$work/golden_missing.txt" || { cat "$work/golden_missing.txt" >&2; fail "missing golden file not named"; }
mv "$work/moved.csv" "$prefix/share/puma560/tests/golden/traces/planar_dnl_case1.csv"

# --- the Python package (PUMA_PYTHON: the interpreter it was built for, when it was built) ------
# From an empty folder, with only the installed package on the path: it imports from the prefix,
# and its model (embedded in the extension) gives the hand-derived tool position at qz.
if [ -n "${PUMA_PYTHON:-}" ]; then
  site="$prefix/lib/python3/dist-packages"
  [ -f "$site/puma560/__init__.py" ] || fail "not installed: lib/python3/dist-packages/puma560"
  [ -f "$site/puma560/_puma560.pyi" ] || fail "not installed: the type stub puma560/_puma560.pyi"
  if ! (cd "$work/elsewhere" && PYTHONPATH="$site" "$PUMA_PYTHON" -c '
import sys, numpy as np, puma560
assert puma560.__file__.startswith(sys.argv[1]), puma560.__file__
T = puma560.Model.default().fk([0] * 6)
np.testing.assert_allclose(T[:3, 3], [0.4115, 0.1501, 0.4331], atol=1e-12)
print(T)' "$site") >"$work/python.txt" 2>&1; then
    cat "$work/python.txt" >&2
    fail "the installed Python package does not import or compute from an empty folder"
  fi
fi

# --- the downstream project -------------------------------------------------------------------
# Same compiler and flags as this build (an instrumented library needs an instrumented link).
if ! (cmake -S "$source_dir/tests/package/downstream" -B "$work/downstream" -G "$generator" \
        -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
        -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$ld_flags" &&
      cmake --build "$work/downstream") >"$work/downstream.log" 2>&1; then
  cat "$work/downstream.log" >&2
  echo "FAIL: the downstream project does not configure or build against the installed tree" >&2
  exit 1
fi
# It really used the installed package, not a tree found some other way.
grep -q "puma560_DIR:PATH=$prefix/lib/cmake/puma560" "$work/downstream/CMakeCache.txt" ||
  fail "the downstream project found puma560 elsewhere: $(grep puma560_DIR "$work/downstream/CMakeCache.txt")"
"$work/downstream/downstream" >"$work/out.txt" || { cat "$work/out.txt"; fail "downstream run"; }
cat "$work/out.txt"

# expect NAME TOLERANCE V1 V2 ...: the printed line NAME has these values within TOLERANCE.
expect() {
  local name="$1" tol="$2"
  shift 2
  local line
  line="$(grep "^$name " "$work/out.txt" || true)"
  [ -n "$line" ] || { fail "downstream printed no $name"; return; }
  awk -v tol="$tol" -v want="$*" -v name="$name" '{
      n = split(want, w, " ");
      if (NF - 1 != n) { printf "FAIL: %s has %d values, expected %d\n", name, NF - 1, n; exit 1 }
      for (i = 1; i <= n; ++i) {
        d = $(i + 1) - w[i]; if (d < 0) d = -d;
        if (d > tol) { printf "FAIL: %s[%d] = %s, expected %s (tolerance %s)\n", name, i, $(i + 1), w[i], tol; exit 1 }
      } }' <<<"$line" >&2 || failures=$((failures + 1))
}
grep -qx "version $version" "$work/out.txt" || fail "downstream: library version is not $version"
# SPEC.md: at qz the wrist centre is (a2 + a3, d2 + d3, d4) = (0.4318 - 0.0203, 0.2435 - 0.0934, 0.4331).
expect wrist_centre_qz_m 1e-12 0.4115 0.1501 0.4331
expect tool_position_qz_m 1e-12 0.4115 0.1501 0.4331
# g(qz) by hand from the data file (statics, not the library): joint axes 1, 4, 6 are vertical
# at qz (no gravity moment); joints 2, 3, 5 turn about y0, so tau_i = -g sum_{k>=i} m_k (x_Ck - x_Oi)
# with the link COMs in frame 0 at qz: x_C2 = 0.068 (m2 = 17.4), x_C3 = a2 = 0.4318 (m3 = 4.8),
# x_C4 = x_C5 = x_C6 = a2 + a3 = 0.4115 (m4 + m5 + m6 = 1.25), x_O2 = 0, x_O3 = 0.4318, x_O5 = 0.4115:
#   tau2 = -9.81 (17.4*0.068 + 4.8*0.4318 + 1.25*0.4115) = -36.98580915 N m
#   tau3 = -9.81 * 1.25 * (0.4115 - 0.4318)              =   0.24892875 N m
# (friction is zero at rest; Corke's puma560 gives the same |tau3| = 0.2489).
expect inverse_dynamics_rest_qz_N_m 1e-9 0 -36.98580915 0.24892875 0 0 0
expect inverse_dynamics_rest_qz_embedded_N_m 1e-9 0 -36.98580915 0.24892875 0 0 0

if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "installed package: every check passed"
