#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# The Slurm example (examples/slurm-fit-growth.sh) run as the batch job would run it, with
# `mpirun -np 2` for srun and small budgets (short cycles, Δt = 0.25 s; no profiles): its summary, and the job run
# again, which reads everything back from its journal and ends with the same result.
set -euo pipefail
jointcal=$1 source=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
small=(--time-step 0.25 --global-evaluations 12 --local-evaluations 8 --profile-points 0 --map-points 0 --quiet)
run() { # OUTPUT-DIRECTORY
  JOINTCAL_LAUNCH="mpirun --allow-run-as-root --oversubscribe -np 2" JOINTCAL="$jointcal" JOINTCAL_SHARE="$source" \
    JOINTCAL_OUTPUT="$1" bash "$source/examples/slurm-fit-growth.sh" "${small[@]}" > "$1.log" 2>&1 ||
    { cat "$1.log"; exit 1; }
}
run "$out/job"
cp "$out/job/fit.json" "$out/first.json"
run "$out/job"
/usr/bin/python3 - "$out/first.json" "$out/job/fit.json" <<'PY'
import json, math, sys
g, r = (json.load(open(f)) for f in sys.argv[1:])
assert [p["name"] for p in g["free_parameters"]] == ["k_b", "k_m", "alpha"], g["free_parameters"]
assert g["chi2_weights"] == "covariance of the metrics", g["chi2_weights"]  # --correlated
assert math.isfinite(g["chi2"]) and g["degrees_of_freedom"] == 5, (g["chi2"], g["degrees_of_freedom"])
assert g["evaluations"] > 0 and g["failed_evaluations"] == 0, g["evaluations"]
assert r["resumed_evaluations"] == r["evaluations"], (r["resumed_evaluations"], r["evaluations"])
assert r["chi2"] == g["chi2"] and r["free_parameters"] == g["free_parameters"]
PY
test -s "$out/job/fit.h5"
test -s "$out/job/fit.png"
echo "examples slurm: ok"
