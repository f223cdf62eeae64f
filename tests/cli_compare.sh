#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# End-to-end: `jointcal compare` on the idealised humerus with short cycles (Δt = 0.25 s) and small
# budgets: two nested hypotheses (the paper's, and alpha free) share one journal of cycles, the
# summary holds the ranked table and the nested test with the boundary mixture and its parametric
# bootstrap, a resumed run
# solves no cycle again, and bad lists are refused naming their file and line.
set -euo pipefail
jointcal=$1
data=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fit=(--time-step 0.25 --global-evaluations 20 --local-evaluations 20 --profile-points 0
     --targets "$data/morphometrics/humeri_morphometrics.csv" --correlated)
printf '# two nested hypotheses\npaper - k_b,k_m\nalpha - k_b,k_m,alpha\n' > "$out/h.txt"

"$jointcal" compare --hypotheses "$out/h.txt" "${fit[@]}" --output "$out/c.h5" --summary "$out/c.json" \
  --figure "$out/c.png" --bootstrap 2 --bootstrap-evaluations 10 > "$out/c.txt"
grep -q "parametric bootstrap: p = " "$out/c.txt"
[ -s "$out/c.png" ]
grep -q "hypotheses ranked by AICc (8 observations; chi2 covariance of the metrics)" "$out/c.txt"
grep -q "nested: paper within alpha (+1)" "$out/c.txt"
[ -f "$out/c.paper.h5" ]
[ -f "$out/c.alpha.h5" ]
[ -f "$out/c.paper.journal" ]
[ ! -f "$out/c.alpha.journal" ]
"$jointcal" compare --hypotheses "$out/h.txt" "${fit[@]}" --output "$out/c.h5" --summary "$out/r.json" \
  --figure "" --resume > "$out/r.txt"
[ "$(grep -c "from the journal;" "$out/r.txt")" = 6 ] || { echo "resumed run solved cycles:"; cat "$out/r.txt"; exit 1; }
/usr/bin/python3 - "$out/c.json" "$out/r.json" <<'PY'
import json, math, sys
c, r = (json.load(open(f)) for f in sys.argv[1:])
h = c["hypotheses"]
assert sorted(c["ranking"]) == ["alpha", "paper"] and c["criterion"] == "AICc" and c["observations"] == 8
for name, k in (("paper", 2), ("alpha", 3)):
    s = h[name]
    assert s["dof"] == 8 - k and abs(s["aic"] - (s["chi2"] + 2 * k)) < 1e-9 * s["aic"], s
    assert abs(s["bic"] - (s["chi2"] + k * math.log(8))) < 1e-9 * s["bic"]
    assert set(s["free_parameters"]) == ({"k_b", "k_m"} | ({"alpha"} if k == 3 else set())), s["free_parameters"]
# The alpha search started from the paper's optimum: it cannot end above it.
assert h["alpha"]["chi2"] <= h["paper"]["chi2"] * (1 + 1e-9), (h["alpha"]["chi2"], h["paper"]["chi2"])
t = c["nested"]["paper within alpha"]
assert t["added"] == ["alpha"] and t["boundary_mixture"] is True
# ½ P(chi2_1 > delta) for delta > 0; 1 at delta = 0 (the mixture's atom at 0).
assert (t["likelihood_ratio_p"] <= 0.5) if t["delta_chi2"] > 0 else (t["likelihood_ratio_p"] == 1), t
assert abs(sum(x["weight"] for x in h.values()) - 1) < 1e-12
b = t["bootstrap"]  # two replicates: p = (1 + exceed)/3
assert b["replicates"] == 2 and len(b["delta_chi2"]) == 2 and abs(b["p_value"] - (1 + b["exceed"]) / 3) < 1e-15, b
assert min(b["delta_chi2"]) >= 0, b
assert "bootstrap" not in r["nested"]["paper within alpha"]  # not asked for
assert r["hypotheses"]["paper"]["chi2"] == h["paper"]["chi2"] and r["ranking"] == c["ranking"]
PY

# --journal: a fit-growth run's journal read back, so that neither hypothesis solves a cycle; a missing one named.
"$jointcal" fit-growth "${fit[@]}" --output "$out/g.h5" --figure "" --quiet > /dev/null
"$jointcal" compare --hypotheses "$out/h.txt" "${fit[@]}" --journal "$out/g.h5.journal" --output "$out/j.h5" \
  --figure "" > "$out/j.txt"
[ "$(grep -c "from the journal;" "$out/j.txt")" = 6 ] || { echo "compare --journal solved cycles:"; cat "$out/j.txt"; exit 1; }
if "$jointcal" compare --hypotheses "$out/h.txt" --journal "$out/none.journal" --output "$out/x.h5" 2> "$out/err.txt"; then
  echo "accepted a missing journal"; exit 1
fi
grep -qxF "jointcal: option --journal: no such file $out/none.journal (fit-growth writes OUTPUT.journal)" "$out/err.txt" ||
  { echo "missing journal:"; cat "$out/err.txt"; exit 1; }

expect_error() { # expected message, then the list's text
  printf "$2" > "$out/bad.txt"
  if "$jointcal" compare --hypotheses "$out/bad.txt" --output "$out/x.h5" > /dev/null 2> "$out/err.txt"; then
    echo "accepted: $2"; exit 1
  fi
  grep -qF -- "$1" "$out/err.txt" || { echo "expected '$1', got:"; cat "$out/err.txt"; exit 1; }
}
expect_error "bad.txt:2: expected NAME CONFIGURATION FREE (3 columns), found 2" 'paper - k_b,k_m\nalpha -\n'
expect_error "bad.txt:1: unknown setting 'kmrange=1,2' (known: km-range=LOWER,UPPER)" 'a - k_b,k_m kmrange=1,2\n'
expect_error "bad.txt:1: km-range: give two positive rates, lower < upper" 'a - k_b,k_m km-range=2,1\n'
expect_error "option --free: unknown load parameter 'elbow' (known:" 'a - k_b,k_m,elbow\n'
echo "cli compare: ok"
