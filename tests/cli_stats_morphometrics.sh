#!/bin/bash
# End-to-end: `jointcal stats` and `jointcal morphometrics` on the shared data, their summaries,
# and the one-line messages for bad input.
set -euo pipefail
jointcal=$1
data=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

"$jointcal" stats "$data/morphometrics/humeri_morphometrics.csv" --summary "$out/stats.json" > "$out/stats.txt"
/usr/bin/python3 - "$out/stats.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
p = s["per_limb"]["lateral_epicondyle_area"]["anova"]["p"]
assert abs(p - 4.35e-4) < 1e-5, p
assert s["per_animal"]["medial_epicondyle_volume"]["anova"]["p"] > 0.05
PY

"$jointcal" morphometrics "$data/humerus/humerus_surface_17dpa_coarse.vtk" --frame fe --figure "" \
  --output "$out/m.h5" --summary "$out/m.json" > "$out/m.txt"
/usr/bin/python3 - "$out/m.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["features"]["medial_epicondyle"]["found"]
assert abs(s["features"]["medial_epicondyle"]["centroid_azimuth_deg"] + 88) < 2
PY

printf 'group,animal,side,area\nc,1,left,1\nc,2,left,x\n' > "$out/bad.csv"
if "$jointcal" stats "$out/bad.csv" 2> "$out/err.txt"; then echo "bad CSV accepted"; exit 1; fi
grep -q "bad.csv:3: column 'area': 'x' is not a number" "$out/err.txt"
if "$jointcal" morphometrics "$out/bad.csv" --figure "" --output "$out/x.h5" 2> "$out/err2.txt"; then
  echo "bad surface accepted"; exit 1
fi
grep -q "no POINTS or no CELLS section" "$out/err2.txt"
if "$jointcal" stats "$data/morphometrics/humeri_morphometrics.csv" --summary "$out/no/such/dir/s.json" \
  > /dev/null 2> "$out/err3.txt"; then echo "unwritable summary accepted"; exit 1; fi
grep -q "no/such/dir/s.json: cannot write the summary" "$out/err3.txt"
echo "cli stats and morphometrics: ok"
