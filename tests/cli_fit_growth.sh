#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# End-to-end: `jointcal fit-growth` on the idealised humerus with short cycles (Δt = 0.25 s) and
# small budgets: its summary, a resumed run that solves nothing again, the same fit with its cycles
# on 3 MPI ranks; a fit with the radius patch's path free, resumed and on 2 ranks; and the one-line
# messages for bad options. PART (rates | loads) runs one half: two ctest tests that run side by side.
set -euo pipefail
jointcal=$1
data=$2
part=$3
case $part in rates | loads) ;; *) echo "usage: cli_fit_growth.sh JOINTCAL DATA rates|loads"; exit 2 ;; esac
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fit=(--time-step 0.25 --global-evaluations 12 --local-evaluations 8 --map-points 3 --profile-points 3 --figure "")

if [ "$part" = rates ]; then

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

fi

if [ "$part" = loads ]; then
# The radius patch's path free: a small load search, its summary, and a resumed run that solves no cycle.
load=(--free k_b,k_m,radius_azimuth --load-evaluations 2,1 --load-profile-points 2
      --mean-maps "$data/maps/heatmap_means.h5" --map-noise 0.05 --map-from 3)
"$jointcal" fit-growth "${fit[@]}" "${load[@]}" --output "$out/l.h5" --summary "$out/l.json" > "$out/l.txt"
grep -q "load search over 1 free load parameter; budget: at most 6 loadings (1 configured, 2 DIRECT-L, 1 local, 2 profile)" "$out/l.txt"
"$jointcal" fit-growth "${fit[@]}" "${load[@]}" --output "$out/l.h5" --summary "$out/lr.json" --resume > /dev/null
/usr/bin/python3 - "$out/l.json" "$out/lr.json" <<'PY'
import json, sys
g, r = (json.load(open(f)) for f in sys.argv[1:])
names = [p["name"] for p in g["free_parameters"]]
assert names == ["k_b", "k_m", "radius_azimuth"], names
a = g["free_parameters"][2]
assert a["unit"] == "deg" and a["configured"] == 192.5 and 182.5 <= a["value"] <= 357.5 and a["anatomical_range"] == [180, 360]
assert a["interval95"]["lower"] <= a["value"] <= a["interval95"]["upper"], a
for group in ("control", "gsk101"):
    assert set(g["predicted"][group]) == {"lateral_epicondyle", "medial_epicondyle", "anterior_concavity",
                                          "posterior_concavity"}, g["predicted"]
    assert 100 < g["measured"][group]["lateral_epicondyle"]["centroid_azimuth_deg"] < 120, g["measured"]
L = g["loading"]
assert abs(L["likelihood_ratio"] - (L["configured_chi2"] - L["fitted_chi2"])) < 1e-9 * L["configured_chi2"] and L["loadings"] <= L["budget_loadings"]
assert [t["name"] for t in g["terms"]][-2:] == ["control map", "gsk101 map"] and g["degrees_of_freedom"] == 7
assert r["loading"]["cycles_solved"] == 0 and r["chi2"] == g["chi2"] and r["free_parameters"] == g["free_parameters"]
PY
# Each loading's two cycles on 2 MPI ranks: the same load fit to the last digit, resumed from its
# journal cut before the last loading's cycles (the ranks solve those two, side by side).
/usr/bin/python3 - "$out/l.h5.journal" "$out/lm.h5.journal" <<'PY'
import json, sys
lines = open(sys.argv[1]).read().split("\n")[:-1]
cycles = [k for k, line in enumerate(lines) if k > 0 and "cycle" in json.loads(line)]
open(sys.argv[2], "w").write("\n".join(lines[:cycles[-2]]) + "\n")
PY
mpirun --allow-run-as-root --oversubscribe -np 2 "$jointcal" fit-growth "${fit[@]}" "${load[@]}" --quiet --resume \
  --output "$out/lm.h5" --summary "$out/lm.json" > /dev/null
/usr/bin/python3 - "$out/l.json" "$out/lm.json" <<'PY'
import json, sys
g, m = (json.load(open(f)) for f in sys.argv[1:])
assert m["chi2"] == g["chi2"] and m["free_parameters"] == g["free_parameters"], (m["chi2"], g["chi2"])
assert m["loading"]["loadings"] == g["loading"]["loadings"] and m["loading"]["cycles_solved"] == 2, m["loading"]
PY
fi

[ "$part" = rates ] || { echo "cli fit-growth $part: ok"; exit 0; }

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
expect_error "option --free: the growth rates k_b and k_m are always free" --free k_b,radius_azimuth
expect_error "option --free: unknown load parameter 'elbow_angle' (known: radius_polar_start," --free k_b,k_m,elbow_angle
expect_error "option --map-noise: the map term needs the measured maps (--mean-maps)" --map-noise 0.05
printf 'subsection Loading\n  set radius azimuth start [deg] = 110\n  set radius azimuth end [deg] = 100\nend\n' > "$out/l.prm"
expect_error "load parameter 'radius_azimuth' = 105 is outside its range [185, 355]: the radial head articulates on the lateral (radius) half" \
  --config "$out/l.prm" --free k_b,k_m,radius_azimuth
# An output that cannot be written is refused before the cycles start.
if "$jointcal" fit-growth --output /nonexistent/x.h5 > /dev/null 2> "$out/err.txt"; then echo "accepted an unwritable output"; exit 1; fi
[ "$(head -1 "$out/err.txt")" = "jointcal: --output /nonexistent/x.h5: cannot write in /nonexistent (No such file or directory)" ] ||
  { echo "unwritable output:"; cat "$out/err.txt"; exit 1; }
echo "cli fit-growth rates: ok"
