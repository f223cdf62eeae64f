#!/bin/bash
# End-to-end: generate a gel-like curve, fit it from the command line, check the JSON summary
# (K0 recovered inside its interval) and the exit status and message of bad input.
set -euo pipefail
jointcal=$1 source=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$jointcal" forward indentation --csv "$dir/gel.csv" --K0 1e-3 --mu 100 --lambda 100 --rate-hz 2 --seed 9 > /dev/null
"$jointcal" fit-permeability "$dir/gel.csv" --config "$source/configs/gel.prm" --quiet --figure "" \
  --output "$dir/fit.h5" --summary "$dir/fit.json" > "$dir/report.txt"
/usr/bin/python3 - "$dir/fit.json" <<'PY'
import json, sys
k = json.load(open(sys.argv[1]))["estimates"]["K0"]
assert k["unit"] == "um^2" and k["lower95"] <= 1e-3 <= k["upper95"], k
assert abs(k["value"] / 1e-3 - 1) < 0.02, k
PY
grep -q "K0 .*95 % interval" "$dir/report.txt"
# Bad input: one line naming the file and line, exit status 2.
printf 'time_s,depth_um,force_uN\n0,0,0\n1,x,1\n' > "$dir/bad.csv"
set +e
message=$("$jointcal" fit-permeability "$dir/bad.csv" 2>&1)
status=$?
set -e
[ "$status" -eq 2 ] || { echo "exit status $status"; exit 1; }
[ "$message" = "jointcal: $dir/bad.csv:3: column 'depth_um': 'x' is not a number" ] || { echo "$message"; exit 1; }
echo "cli fit-permeability: ok"
