#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# End-to-end: small results of every type (forward verify, forward indentation, forward humerus,
# fit-permeability (joint and --each), fit-growth, compare, tradeoff indentation and humerus, morphometrics, synthetic
# sensitivity results of each method and two real ones, a file of no known type), the page of
# each (written by one index of them all; `jointcal report` of two, one compared byte for byte),
# each page loaded in headless Chromium (check_report_pages.py: it loads, every image decodes, the
# expected tables are there, the screenshot is not blank); the checker's own failures on a broken
# and an empty page; an index of two results; the one-line messages for a missing and a non-HDF5 file.
set -euo pipefail
jointcal=$1 source=$2 data=$3 chromium=${4:-/usr/bin/chromium}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
[ -x "$chromium" ] || { echo "no $chromium (Debian package chromium; .ci/setup installs it)"; exit 1; }
quick_humerus=(--time-step 0.25)

"$jointcal" forward verify terzaghi --output "$out" > /dev/null
"$jointcal" forward indentation --csv "$out/gel.csv" --result "$out/curve.h5" --K0 1e-3 --mu 100 --lambda 100 \
  --rate-hz 2 --seed 9 > /dev/null
"$jointcal" forward humerus "${quick_humerus[@]}" --output "$out/cycle.h5" > /dev/null 2>&1
"$jointcal" fit-permeability "$out/gel.csv" --config "$source/configs/gel.prm" --quiet --figure "" \
  --output "$out/fit.h5" > /dev/null
mkdir "$out/curves"
cp "$out/gel.csv" "$out/curves/a.csv"
printf 'time_s,depth_um,force_uN\n0,0,0\n1,x,1\n' > "$out/curves/broken.csv"
"$jointcal" fit-permeability --each "$out/curves" --config "$source/configs/gel.prm" --quiet --figure "" \
  --profile-points 0 --output "$out/each.h5" > /dev/null || [ $? -eq 1 ] # 1: a curve failed
"$jointcal" fit-growth "${quick_humerus[@]}" --global-evaluations 6 --local-evaluations 4 --map-points 3 \
  --profile-points 3 --quiet --figure "" --output "$out/growth.h5" > /dev/null
printf 'paper - k_b,k_m\nalpha - k_b,k_m,alpha\n' > "$out/hypotheses.txt"
"$jointcal" compare --hypotheses "$out/hypotheses.txt" "${quick_humerus[@]}" --global-evaluations 6 --local-evaluations 4 \
  --profile-points 0 --quiet --figure "" --output "$out/compare.h5" > /dev/null
"$jointcal" tradeoff indentation --levels closed-form,fe-coarse --quiet --figure "" --output "$out/tradeoff.h5" > /dev/null
"$jointcal" tradeoff humerus --fit "$out/growth.h5" "${quick_humerus[@]}" --levels extrapolated,equilibrium --quiet \
  --figure "" --output "$out/tradeoff-humerus.h5" > /dev/null
"$jointcal" morphometrics "$data/humerus/humerus_surface_17dpa_coarse.vtk" --frame fe --figure "" \
  --output "$out/morphometrics.h5" > /dev/null
/usr/bin/python3 "$source/tests/sensitivity_fixture.py" "$out"
"$jointcal" sensitivity ishigami --method sobol --samples 256 --output "$out/real-sobol.h5" > /dev/null 2>&1
"$jointcal" sensitivity indentation --method local --output "$out/real-local.h5" > /dev/null 2>&1
/usr/bin/python3 -c "import h5py, sys; f = h5py.File(sys.argv[1], 'w'); f.attrs['what'] = 'other'; f['x'] = [1.0, 2.0]" \
  "$out/other.h5"

# What the writers record for the page: the run record at the root and the inputs' hashes.
/usr/bin/python3 - "$out" <<'PY'
import h5py, sys
d = sys.argv[1]
types = {"terzaghi": "forward verify", "curve": "forward indentation", "cycle": "forward humerus",
         "fit": "fit-permeability", "each": "fit-permeability --each", "growth": "fit-growth", "tradeoff": "tradeoff indentation",
         "tradeoff-humerus": "tradeoff humerus", "morphometrics": "morphometrics"}
for name, kind in types.items():
    with h5py.File(f"{d}/{name}.h5", "r") as f:
        a = f.attrs
        assert a["result_type"] == kind, (name, a["result_type"])
        assert "jointcal" in a["command_line"] and a["version"].startswith("jointcal") and a["date"].endswith("Z"), dict(a)
with h5py.File(f"{d}/fit.h5", "r") as f:
    assert len(f["inputs"].attrs["configuration_file_fnv1a64"]) == 16 and "--config" in f.attrs["command_line"]
with h5py.File(f"{d}/morphometrics.h5", "r") as f:
    assert len(f["inputs"].attrs["surface_fnv1a64"]) == 16
with h5py.File(f"{d}/tradeoff-humerus.h5", "r") as f:
    assert len(f["inputs"].attrs["fit_fnv1a64"]) == 16
with h5py.File(f"{d}/terzaghi.h5", "r") as f:
    assert f["checks"].attrs["passed"] == 1 and len(f["checks"]) >= 2
PY

results=() pages=()
expect() { # RESULT MIN_IMAGES TABLES: queue the result for its page and the page for the check
  results+=("$out/$1.h5")
  pages+=("$out/$1.html:$2:run-record,$3")
}
expect terzaghi 1 checks,steps,inputs-inputs
expect curve 1 curve,settings,inputs-inputs
expect cycle 1 extremes,cost,inputs-inputs
expect fit 1 estimates,fit-quality,curves,inputs-inputs,inputs-inputs-file0
expect each 2 curves,group-statistics
expect growth 1 estimates,fit-quality,chi2-terms,cycles,inputs-inputs
expect compare 1 ranking,nested
expect tradeoff 1 levels,inputs-inputs
expect tradeoff-humerus 1 rates,levels,inputs-inputs
expect morphometrics 1 features,frame,regions,inputs-inputs
expect sensitivity-local 2 run,parameters,indices-peak_force_uN,indices-relaxed_fraction,fisher,inputs-inputs
expect sensitivity-oat 1 run,parameters,inputs-inputs
expect sensitivity-morris 1 run,parameters,indices-y,inputs-inputs
expect sensitivity-sobol 2 run,parameters,indices-y,inputs-inputs
expect real-sobol 2 run,parameters,indices-y,inputs-inputs
expect real-local 2 run,parameters,fisher,inputs-inputs
expect other 0 tree-root
# Every page in one Python process: an index of all the results writes each one's page beside it,
# the page `jointcal report` writes (one process per page would take 2 s each).
/usr/bin/python3 "$source/reports/html_report.py" --index "$out/all.html" "${results[@]}"
"$jointcal" report "$out/growth.h5" -o "$out/growth-alone.html" > /dev/null
cmp "$out/growth.html" "$out/growth-alone.html"
# The default page is RESULT.html beside the result.
rm "$out/fit.html"
"$jointcal" report "$out/fit.h5" > /dev/null
[ -s "$out/fit.html" ]
grep -q 'result type</td><td>sensitivity' "$out/sensitivity-sobol.html"
grep -q 'x3 has a first-order index of 0' "$out/sensitivity-sobol.html"
grep -q 'result type</td><td>(unknown)' "$out/other.html"
# The headlines: the fit's quality and, for a comparison, the hypothesis ranked first.
grep -Eq '<p class="headline">chi2 = [0-9.e+-]+ on 6 degrees of freedom: chi2/nu = ' "$out/growth.html"
grep -Eq '<p class="headline">(alpha|paper) ranks first by AICc \(Akaike weight [0-9.e+-]+\): chi2 = ' "$out/compare.html"
# The index of several results (what `jointcal demo` writes as jointcal-demo/index.html), each page beside its result.
mkdir "$out/index"
cp "$out/fit.h5" "$out/curve.h5" "$out/index/"
/usr/bin/python3 "$source/reports/html_report.py" --index "$out/index/index.html" "$out/index/fit.h5" "$out/index/curve.h5"
grep -q '<a href="fit.html">fit-permeability</a>' "$out/index/index.html"
grep -q '<a href="curve.html">forward indentation</a>' "$out/index/index.html"
# Each result's key results: the estimates with their intervals, the residual, the warnings' count, a thumbnail per figure.
grep -q '<p class="headline">K0 = .* um^2, 95 % interval \[' "$out/index/index.html"
grep -q '<p class="headline">RMS residual .* % of the peak force</p>' "$out/index/index.html"
grep -Eq '<p class="warning-count">(no warnings|<a href="fit.html#warnings">[0-9]+ warnings?</a>)</p>' "$out/index/index.html"
pages+=("$out/index/index.html:2:fit-estimates,fit-fit-quality" "$out/index/fit.html:1:estimates" "$out/index/curve.html:1:curve")
/usr/bin/python3 "$source/tests/check_report_pages.py" "$chromium" "$out" "${pages[@]}"

# The checker fails a page with an image that does not decode, a missing table, and a blank page.
printf '<!DOCTYPE html><html><body><p>x</p><img src="data:image/png;base64,AAAA"></body></html>' > "$out/broken.html"
printf '<!DOCTYPE html><html><body></body></html>' > "$out/blank.html"
if /usr/bin/python3 "$source/tests/check_report_pages.py" "$chromium" "$out" "$out/broken.html:1:estimates" \
  > "$out/broken.txt"; then echo "a broken page passed"; exit 1; fi
grep -q "1 of 1 images do not decode" "$out/broken.txt"
grep -q "tables missing: estimates" "$out/broken.txt"
if /usr/bin/python3 "$source/tests/check_report_pages.py" "$chromium" "$out" "$out/blank.html:0:" > "$out/blank.txt"; then
  echo "a blank page passed"; exit 1
fi
grep -q "the screenshot has 1 colour" "$out/blank.txt"

# Bad input: one line naming the file, exit status 2.
for bad in "$out/no-such.h5:no such file" "$out/gel.csv:not an HDF5 file"; do
  set +e
  message=$("$jointcal" report "${bad%%:*}" -o "$out/x.html" 2>&1)
  status=$?
  set -e
  [ "$status" -eq 2 ] || { echo "exit status $status for ${bad%%:*}"; exit 1; }
  [ "$(printf '%s\n' "$message" | wc -l)" -eq 1 ] || { echo "$message"; exit 1; }
  [[ "$message" == "jointcal: ${bad%%:*}: ${bad#*:}"* ]] || { echo "$message"; exit 1; }
done
echo "cli report: ok"
