#!/bin/sh
# rigid-optimize on generated sphere graphs (2,500 poses, 4,949 edges): the
# g2o file with its vertices (its information in g2o's own convention), and
# the TORO file without vertices (posed by composing the odometry); both
# must reach the same final chi² and rewrite a file that reads back; the
# exit codes of convergence, of running out of iterations and of bad usage;
# and a generated BAL scene (scripts/gen_bal.py along49), solved to the
# cost its noise predicts, with and without eliminating the points.
# Usage: test_rigid_optimize.sh RIGID_OPTIMIZE PYTHON GEN
set -eu
ro=$1 py=$2 gen=$3
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$py" "$gen" sphere --poses 2500 -o "$d/s.g2o"
"$py" "$gen" sphere --poses 2500 --format toro --no-vertices -o "$d/s.toro"
"$ro" "$d/s.g2o" --information g2o -o "$d/out.g2o" > "$d/g2o.log"
"$ro" "$d/s.toro" --quiet --solver gn -o "$d/out.toro" > "$d/toro.log"
cat "$d/g2o.log" "$d/toro.log"
a=$(sed -n 's/^final chi2 \([^ ]*\) .*/\1/p' "$d/g2o.log")
b=$(sed -n 's/^final chi2 \([^ ]*\) .*/\1/p' "$d/toro.log")
# The expected minimum: 6·(edges − poses + 1) = 14694 ± 4σ (σ = √(2·14694)).
"$py" - "$a" "$b" <<'PY'
import sys
a, b = map(float, sys.argv[1:])
assert abs(a - 14694) < 4 * (2 * 14694) ** 0.5, a
assert abs(a - b) <= 1e-6 * a, (a, b)
PY
# The rewritten file is at the optimum: one iteration, the same chi².
"$ro" "$d/out.g2o" --information g2o --init none --quiet > "$d/again.log"
c=$(sed -n 's/^initial chi2 \([^ ]*\)$/\1/p' "$d/again.log")
"$py" -c "import sys; a, c = map(float, sys.argv[1:]); assert abs(a - c) <= 1e-9 * a, (a, c)" "$a" "$c"
# There the default start (auto) keeps the file's poses; from the generated
# file's start it takes the chordal relaxation.
"$ro" "$d/out.g2o" --information g2o --quiet > "$d/auto.log"
grep -q "^no chordal initialization: the file's poses fit" "$d/auto.log"
grep -q "^chordal initialization: " "$d/toro.log"
# The same graph read on the log weighs the rotations 4x: another minimum.
"$ro" "$d/s.g2o" --quiet > "$d/log.log"
grep -q "information on the rotation's log" "$d/log.log"
e=$(sed -n 's/^final chi2 \([^ ]*\) .*/\1/p' "$d/log.log")
"$py" -c "import sys; a, e = map(float, sys.argv[1:]); assert e > 1.5 * a, (a, e)" "$a" "$e"
# Out of iterations: exit 3, or 0 when asked; the output in another format.
set +e
"$ro" "$d/s.g2o" --quiet -n 1 > /dev/null; rc=$?
set -e
[ "$rc" -eq 3 ]
"$ro" "$d/s.g2o" --quiet -n 1 --accept-max-iterations --output-format toro -o "$d/one.toro" > /dev/null
head -1 "$d/one.toro" | grep -q '^VERTEX3 '
"$ro" --help | grep -q -- "--information"
"$ro" --version | grep -q "^rigid-optimize [0-9]"
# Bad usage and bad files: exit 2 and 1, with the line.
for bad in "" "--max-iterations x $d/s.g2o" "--robust-width -1 $d/s.g2o" "--cost-tolerance 1e999 $d/s.g2o" \
           "--solver newton $d/s.g2o" "--bogus $d/s.g2o" "$d/s.g2o $d/s.g2o" "$d/s.g2o -o"; do
  set +e
  # shellcheck disable=SC2086
  "$ro" $bad > /dev/null 2>&1; rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "rigid-optimize $bad: exit $rc, expected 2"; exit 1; }
done
printf 'VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nEDGE_SE3:QUAT 0 1 2\n' > "$d/bad.g2o"
if "$ro" "$d/bad.g2o" 2> "$d/err"; then exit 1; fi
grep -q "bad.g2o:2: " "$d/err"
# Bundle adjustment: 49 cameras, 7,800 points, σ = 1 px. The expected
# minimum cost: half the degrees of freedom, 2·observations − (9·cameras +
# 3·points − 7), within 4σ of χ²/2 (σ = √(2·dof)/2).
"$py" "$(dirname "$gen")/gen_bal.py" along49 "$d/a.bal" > /dev/null
"$ro" "$d/a.bal" --quiet -o "$d/out.bal" > "$d/bal.log"
"$ro" "$d/a.bal" --format bal --eliminate none --quiet > "$d/bal_full.log"
cat "$d/bal.log"
grep -q "49 cameras, 7800 points" "$d/bal.log"
f=$(sed -n 's/^final cost \([^ ]*\) .*/\1/p' "$d/bal.log")
g=$(sed -n 's/^final cost \([^ ]*\) .*/\1/p' "$d/bal_full.log")
"$ro" "$d/out.bal" --quiet -n 0 --accept-max-iterations > "$d/bal_again.log"
h=$(sed -n 's/^initial cost \([^ ]*\)$/\1/p' "$d/bal_again.log")
"$py" - "$(head -1 "$d/a.bal")" "$f" "$g" "$h" <<'PY'
import sys
cameras, points, observations = map(int, sys.argv[1].split())
f, g, h = map(float, sys.argv[2:])
dof = 2 * observations - (9 * cameras + 3 * points - 7)
assert abs(f - dof / 2) < 4 * (2 * dof) ** 0.5 / 2, (f, dof)
# The street's soft mode leaves the two paths' cost-tolerance stops up to
# 1.1e-5 apart (the minimum, 17613.547, below both).
assert abs(f - g) <= 1e-4 * f, (f, g)
assert abs(g - dof / 2) < 4 * (2 * dof) ** 0.5 / 2, (g, dof)
assert abs(f - h) <= 1e-9 * f, (f, h)
PY
printf '2 1 1\n0 0 1 1\n' > "$d/bad.bal"
if "$ro" "$d/bad.bal" 2> "$d/err"; then exit 1; fi
grep -q "bad.bal:2: the file ends after 0 of the 21" "$d/err"
echo "rigid_optimize: ok"
