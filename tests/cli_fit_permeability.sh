#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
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
# An instrument export (TriboScan layout, approach from a negative depth, unloading, the depth's
# zero 0.1 um off contact): segments, contact point and the unloading cut are in the summary.
"$jointcal" forward indentation --format triboscan --csv "$dir/export.txt" --K0 1e-3 --mu 100 --lambda 100 \
  --rate-hz 10 --hold 60 --approach 3 --approach-from -0.3 --unload 5 --baseline 0.5 --depth-offset 0.1 --seed 4 > /dev/null
"$jointcal" fit-permeability "$dir/export.txt" --config "$source/configs/gel.prm" --quiet --figure "" \
  --profile-points 0 --output "$dir/export.h5" --summary "$dir/export.json" > /dev/null
/usr/bin/python3 - "$dir/export.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["curves"][0]
assert c["format"] == "TriboScan text export", c["format"]
assert c["segments"]["unloading"]["samples"] > 40 and abs(c["segments"]["unloading"]["start_s"] - 113) < 0.3, c["segments"]
assert abs(c["segments"]["ramp"]["start_s"] - 3) < 0.3, c["segments"]
p = c["contact_point"]
assert p["method"] == "detected" and abs(p["recorded_depth_um"] - 0.1) <= max(p["uncertainty95_um"], 0.01), p
assert abs(c["baseline_uN"] - 0.5) < 0.05, c["baseline_uN"]
PY
# A poroviscoelastic curve (one Prony term, tau = 5 s, well apart from a^2/D = 370 s), compared with
# the poroelastic model on the same curve: the comparison prefers the viscous solid and writes its fit.
"$jointcal" forward indentation --csv "$dir/pve.csv" --K0 1e-3 --mu 100 --lambda 100 --rate-hz 2 --seed 5 \
  --model poroviscoelastic --prony-weights 0.5 --prony-times 5 > /dev/null
"$jointcal" fit-permeability "$dir/pve.csv" --config "$source/configs/gel.prm" --quiet --figure "" \
  --model poroelastic,poroviscoelastic --profile-points 0 --output "$dir/pve.h5" --summary "$dir/pve.json" > "$dir/pve.txt"
grep -q "the data support the poroviscoelastic (1 Prony term) model" "$dir/pve.txt" || { cat "$dir/pve.txt"; exit 1; }
/usr/bin/python3 - "$dir/pve.json" "$dir/pve.h5" <<'PY'
import json, math, sys, h5py
j = json.load(open(sys.argv[1]))
assert j["solid"] == "poroviscoelastic", j["solid"]
rows = {m["model"]: m for m in j["model_comparison"]}
assert rows["poroviscoelastic (1 Prony term)"]["preferred"] and not rows["poroelastic"]["preferred"], rows
assert rows["poroelastic"]["lag1_autocorrelation"] > 0.5 > abs(rows["poroviscoelastic (1 Prony term)"]["lag1_autocorrelation"]), rows
# tau within its statistical interval and the contact point's share, combined (as the fit states them)
t = j["estimates"]["tau_1"]
contact = j["curves"][0]["contact_point"]["uncertainty95_of_log10"]["log10_tau_1"]
half_width = math.log10(t["upper95"] / t["value"])
assert t["unit"] == "s" and abs(math.log10(t["value"] / 5)) <= math.hypot(half_width, contact), (t, contact)
with h5py.File(sys.argv[2]) as h5:
    assert h5["model_comparison"].attrs["preferred"] == 1
    assert h5["inputs"].attrs["solid"] == "poroviscoelastic"
PY
# The bundled testing machine's record (names over units, compression negative, a second load
# channel reading 0, preconditioning, a start in contact under a preload): read as it is, and K0
# recovered within its interval combined with the extrapolated contact point's share.
machine=$source/data/indentation/testing-machine-export.csv
"$jointcal" fit-permeability "$machine" --radius 1500 --config "$source/configs/gel.prm" --free K0,mu --absolute \
  --quiet --figure "" --profile-points 0 --output "$dir/machine.h5" --summary "$dir/machine.json" > "$dir/machine.txt"
/usr/bin/python3 - "$dir/machine.json" <<'PY'
import json, math, sys
j = json.load(open(sys.argv[1]))
c = j["curves"][0]
assert c["format"] == "CSV with a units row", c["format"]
notes = "\n".join(c["notes"])
for said in ("force from column 'Load 1' of 'Load 1', 'Load 2' (the only one that varies)",
             "compression recorded as negative depth and force (detected): both reversed",
             "preconditioning before t = ", "the record starts in contact under a preload of "):
    assert said in notes, (said, notes)
assert c["segments"]["preconditioning"]["samples"] > 100, c["segments"]
k = j["estimates"]["K0"]
contact = c["contact_point"]["uncertainty95_of_log10"]["log10_K0"]
half_width = math.log10(k["upper95"] / k["value"])
assert abs(math.log10(k["value"])) <= math.hypot(half_width, contact), (k, contact)
PY
# --each: every curve of a directory on its own; a broken file is a failed row (exit status 1) that
# stops nothing; the JSON summary holds each row and the group statistics; --resume refits nothing;
# 3 MPI ranks write the same table.
mkdir "$dir/curves"
for seed in 1 2 3; do
  "$jointcal" forward indentation --csv "$dir/curves/gel$seed.csv" --K0 1e-3 --mu 100 --lambda 100 --rate-hz 2 \
    --seed $seed > /dev/null
done
printf 'time_s,depth_um,force_uN\n0,0,0\n1,x,1\n' > "$dir/curves/broken.csv"
each() {
  set +e
  "$jointcal" fit-permeability --each "$dir/curves" --config "$source/configs/gel.prm" --quiet --figure "" \
    --profile-points 0 --output "$dir/each.h5" --summary "$dir/each.json" "$@" > "$dir/each.txt"
  status=$?
  set -e
  [ "$status" -eq 1 ] || { echo "--each: exit status $status"; cat "$dir/each.txt"; exit 1; }
}
each
/usr/bin/python3 - "$dir/each.json" "$dir/each.csv" "$dir/curves/broken.csv" <<'PY'
import csv, json, sys
j = json.load(open(sys.argv[1]))
assert j["counts"] == {"curves": 4, "fitted": 3, "not_converged": 0, "failed": 1, "resumed": 0}, j["counts"]
rows = [j["rows"][k] for k in sorted(j["rows"])]
assert rows[0]["message"] == sys.argv[3] + ":3: column 'depth_um': 'x' is not a number", rows[0]
for r in rows[1:]:
    k = r["estimates"]["K0"]
    assert r["status"] == "fitted" and k["lower95"] <= 1e-3 <= k["upper95"], r
g = j["group_statistics"]["K0"]
assert g["n"] == 3 and g["scale"] == "log10" and g["lower95_of_mean"] <= 1e-3 <= g["upper95_of_mean"], g
table = list(csv.DictReader(open(sys.argv[2])))
assert len(table) == 4 and table[0]["status"] == "failed" and abs(float(table[1]["K0 [um^2]"]) / rows[1]["estimates"]["K0"]["value"] - 1) < 1e-9, table[1]
PY
each --resume
grep -q "(4 resumed)" "$dir/each.txt" || { cat "$dir/each.txt"; exit 1; }
# The same curves over 3 ranks (one curve at a time each): the same table.
mv "$dir/each.csv" "$dir/each-one-rank.csv"
set +e
mpirun --allow-run-as-root --oversubscribe -np 3 "$jointcal" fit-permeability --each "$dir/curves" --threads 1 \
  --config "$source/configs/gel.prm" --quiet --figure "" --profile-points 0 --output "$dir/each.h5" > /dev/null 2>&1
status=$?
set -e
[ "$status" -eq 1 ] || { echo "--each on 3 ranks: exit status $status"; exit 1; } # 1: the broken file
cmp "$dir/each.csv" "$dir/each-one-rank.csv" || { diff "$dir/each.csv" "$dir/each-one-rank.csv" | head; exit 1; }
# The columns chosen by name: an unknown one is refused naming the file's columns.
set +e
message=$("$jointcal" fit-permeability "$machine" --columns "force=Load 3" --quiet --figure "" --output "$dir/c.h5" 2>&1)
status=$?
set -e
[ "$status" -eq 2 ] || { echo "--columns: exit status $status"; exit 1; }
[ "$message" = "jointcal: $machine:2: option --columns: no column 'Load 3' (the columns are 'Elapsed Time', 'Disp', 'Load 1', 'Load 2')" ] ||
  { echo "$message"; exit 1; }
# Refusals of the options: exit status 2 and one line. The fidelity words --model once took point to
# --fidelity.
refused() {
  local expected=$1 message status
  shift
  set +e
  message=$("$jointcal" fit-permeability "$dir/gel.csv" --config "$source/configs/gel.prm" --quiet --figure "" \
            --output "$dir/refused.h5" "$@" 2>&1)
  status=$?
  set -e
  [ "$status" -eq 2 ] || { echo "$*: exit status $status"; exit 1; }
  [ "$message" = "jointcal: $expected" ] || { echo "$*: $message"; exit 1; }
}
refused "option --model: 'fe' is a fidelity level: give --fidelity fe (--model names the solid: poroelastic, viscoelastic, poroviscoelastic)" --model fe
refused "option --model: unknown solid 'elastic' (known: poroelastic, viscoelastic, poroviscoelastic)" --model poroelastic,elastic
refused "option --prony: 1 to 3 terms" --model poroviscoelastic --prony 4
refused "option --free: the viscoelastic model has no fluid, so no permeability K0 to fit" --model viscoelastic --free K0,mu
refused "option --model: the FE level has a poroelastic solid only; fit a viscous solid with --fidelity closed-form" \
  --model poroviscoelastic --fidelity fe
refused "option --columns: 'force' is not QUANTITY=NAME with QUANTITY time, depth or force (e.g. --columns force='Load 2')" \
  --columns force
# Bad input: one line naming the file and line, exit status 2.
printf 'time_s,depth_um,force_uN\n0,0,0\n1,x,1\n' > "$dir/bad.csv"
set +e
message=$("$jointcal" fit-permeability "$dir/bad.csv" 2>&1)
status=$?
set -e
[ "$status" -eq 2 ] || { echo "exit status $status"; exit 1; }
[ "$message" = "jointcal: $dir/bad.csv:3: column 'depth_um': 'x' is not a number" ] || { echo "$message"; exit 1; }
echo "cli fit-permeability: ok"
