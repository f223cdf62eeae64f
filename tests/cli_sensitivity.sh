#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# End-to-end: `jointcal sensitivity` under mpirun with 1, 2 and 3 ranks gives the same summary,
# bit for bit; a run stopped by its time limit on 3 ranks resumes on 2 without repeating an
# evaluation and ends with the same summary; bad input gets one line naming it.
set -euo pipefail
jointcal=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mpi="mpirun --allow-run-as-root --oversubscribe"
run="sensitivity indentation --method morris --trajectories 6 --bootstrap 200"
for n in 1 2 3; do
  $mpi -np $n "$jointcal" $run --output "$dir/n$n.h5" --summary "$dir/n$n.json" > "$dir/n$n.txt"
done
# Stopped after its first round (one evaluation per rank), then resumed on another number of ranks.
status=0
$mpi -np 3 "$jointcal" $run --max-time 1e-9 --output "$dir/cut.h5" --summary "$dir/cut-first.json" > "$dir/cut.txt" 2> /dev/null ||
  status=$?
[ "$status" -eq 3 ] || { echo "a run stopped by --max-time must exit with 3, not $status"; exit 1; }
grep -q "stopped by the time limit" "$dir/cut.txt"
[ "$(wc -l < "$dir/cut.h5.journal")" -eq 4 ] || { echo "the stopped run's journal must hold 3 evaluations"; exit 1; }
$mpi -np 2 "$jointcal" $run --resume --output "$dir/cut.h5" --summary "$dir/cut.json" > "$dir/resumed.txt"
grep -q "(3 from the journal)" "$dir/resumed.txt"
/usr/bin/python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
def indices(name):
    j = json.load(open(f"{d}/{name}.json"))
    assert j["complete"], name
    for k in ("cost", "command_line", "outputs", "date"):
        j.pop(k)
    return j
one = indices("n1")
assert one["indices"]["peak_force"]["depth"]["mu_star"]["value"] > 0
for other in ("n2", "n3", "cut"):
    assert indices(other) == one, f"{other} differs from the one-rank run"
assert json.load(open(f"{d}/cut.json"))["cost"]["resumed"] == 3
PY
# Bad input: one line naming it, exit status 2.
check() {
  local expected=$1; shift
  local out status=0
  out=$("$@" 2>&1 > /dev/null) || status=$?
  [ "$status" -eq 2 ] || { echo "exit status $status for: $*"; exit 1; }
  [ "$out" = "$expected" ] || { echo "got: $out"; echo "expected: $expected"; exit 1; }
}
check "jointcal: SCENE: 'knee' is not one of indentation, humerus, ishigami, sobol-g" \
  "$jointcal" sensitivity knee --output "$dir/x.h5"
printf 'parameter,unit,nominal,lower,upper,scale,reason\nK0,um^2,1e-2,1e-4,1,log,why\nR,um,239,100,500,linear,why\n' > "$dir/r.csv"
check "jointcal: $dir/r.csv:3: column 'parameter': 'R' is not a parameter of this scene (K0, mu, lambda, n0S, kappa, mu_f, radius, depth, ramp_time)" \
  "$jointcal" sensitivity indentation --parameters "$dir/r.csv" --output "$dir/x.h5"
check "jointcal: option --level: the indentation scene has levels closed-form and fe, not 'exact'" \
  "$jointcal" sensitivity indentation --level exact --output "$dir/x.h5"
# (mpirun adds its own lines after the program's)
out=$( ($mpi -np 2 "$jointcal" stats "$dir/r.csv" 2>&1 || true) | head -1)
[ "$out" = "jointcal stats: runs on one rank; under mpirun only \`sensitivity\`, \`fit-growth\`, \`compare\`, \`tradeoff\` and \`fit-permeability --each\` spread their evaluations" ] ||
  { echo "got: $out"; exit 1; }
echo "sensitivity CLI: ranks 1, 2, 3 and a resume across ranks agree; bad input named"
