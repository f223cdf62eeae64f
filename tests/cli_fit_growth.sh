#!/bin/bash
# End-to-end: `jointcal fit-growth` on the idealised humerus with short cycles (Δt = 0.25 s) and
# small budgets: its summary, a resumed run that solves nothing again, the same fit with its cycles
# on 3 MPI ranks, and the one-line messages for bad options.
set -euo pipefail
jointcal=$1
data=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fit=(--time-step 0.25 --global-evaluations 12 --local-evaluations 8 --map-points 3 --profile-points 3 --figure "")

"$jointcal" fit-growth "${fit[@]}" --targets "$data/morphometrics/humeri_morphometrics.csv" \
  --output "$out/g.h5" --summary "$out/g.json" > "$out/g.txt"
grep -q "k_b is" "$out/g.txt"
"$jointcal" fit-growth "${fit[@]}" --targets "$data/morphometrics/humeri_morphometrics.csv" \
  --output "$out/g.h5" --summary "$out/r.json" --resume > "$out/r.txt"
grep -q "cycle 1/3 (no growth): from the journal;" "$out/r.txt"
/usr/bin/python3 - "$out/g.json" "$out/r.json" <<'PY'
import json, sys
g, r = (json.load(open(f)) for f in sys.argv[1:])
assert g["objective"] == "absolute" and g["fidelity"] == "extrapolated" and g["horizon_cycles"] == 3600
assert len(g["terms"]) == 8 and g["degrees_of_freedom"] == 6
assert abs(g["chi2"] - sum(t["chi2"] for t in g["terms"])) < 1e-9 * g["chi2"]
# The 17-dpa-like idealised humerus has no lateral epicondyle without mechanical growth: the floor.
assert g["floor"] > 100, g["floor"]
assert g["estimates"]["kb"]["unit"] == "1/s" and g["estimates"]["km"]["unit"] == "1/(kPa s)"
assert r["resumed_evaluations"] == r["evaluations"] - r["failed_evaluations"], r
assert r["chi2"] == g["chi2"] and r["estimates"]["km"]["value"] == g["estimates"]["km"]["value"]
PY
# The three response cycles spread over 3 MPI ranks: the same fit to the last digit.
mpirun --allow-run-as-root --oversubscribe -np 3 "$jointcal" fit-growth "${fit[@]}" --quiet \
  --targets "$data/morphometrics/humeri_morphometrics.csv" --output "$out/m.h5" --summary "$out/m.json" > /dev/null
/usr/bin/python3 - "$out/g.json" "$out/m.json" <<'PY'
import json, sys
g, m = (json.load(open(f)) for f in sys.argv[1:])
assert m["chi2"] == g["chi2"] and m["estimates"] == g["estimates"] and m["terms"] == g["terms"], (m["chi2"], g["chi2"])
PY

expect_error() { # expected message, then the command's options
  local message=$1; shift
  if "$jointcal" fit-growth "$@" --output "$out/x.h5" > /dev/null 2> "$out/err.txt"; then
    echo "accepted: $*"; exit 1
  fi
  grep -qF -- "$message" "$out/err.txt" || { echo "expected '$message', got:"; cat "$out/err.txt"; exit 1; }
}
expect_error "--objective: unknown value 'relative' (known: absolute, treatment-effect)" --objective relative
expect_error "--se-unit: unknown value 'mouse' (known: limb, animal)" --se-unit mouse
expect_error "option --kb-range: give two positive rates, lower,upper" --kb-range 1e-3,1e-5
expect_error "option --fidelity: 'epochs' (level c) takes 2E cycles per shape" --fidelity epochs
expect_error "--horizon: must be a positive finite number, not '-1'" --horizon -1
expect_error "--reference-kb: must be a positive finite number, not 'nan'" --reference-kb nan
expect_error "g.h5: not a permeability-fit result (no /estimates/K0 value)" --permeability-from "$out/g.h5"
printf 'group,metric,unit,n,mean,sd,se\ncontrol,lateral_epicondyle_area,limb,10,1.4,0.2,x\n' > "$out/t.csv"
expect_error "t.csv:2: column 'se': 'x' is not a number" --targets "$out/t.csv"
# An output that cannot be written is refused before the cycles start.
if "$jointcal" fit-growth --output /nonexistent/x.h5 > /dev/null 2> "$out/err.txt"; then echo "accepted an unwritable output"; exit 1; fi
[ "$(head -1 "$out/err.txt")" = "jointcal: --output /nonexistent/x.h5: cannot write in /nonexistent (No such file or directory)" ] ||
  { echo "unwritable output:"; cat "$out/err.txt"; exit 1; }
echo "cli fit-growth: ok"
