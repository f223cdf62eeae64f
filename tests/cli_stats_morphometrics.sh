#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# End-to-end: `jointcal stats` and `jointcal morphometrics` on the reference data (data/), their summaries,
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
assert not s["features"]["lateral_epicondyle"]["found"]  # only slivers below 0.05 R2 on the radius side
assert all(r["chosen_as"] is None for r in s["regions"] if r["level"] > 0 and r["centroid_azimuth_deg"] > 0)
PY

# The published mean surface in its own frame, the published map (--map) and the refit: the first two
# agree; the refit passes over the slivers at the proximal edge for the lateral epicondyle.
maps="$data/maps/heatmap_means.h5"
surfaces="$data/maps/mean_surfaces.h5"
"$jointcal" morphometrics "$maps" --map /DMSO_HeatmapMean --figure "" --output "$out/map.h5" --summary "$out/map.json" \
  > "$out/map.txt"
"$jointcal" morphometrics "$surfaces" --dataset /humerus_DMSO/Location --frame given --figure "" \
  --output "$out/given.h5" --summary "$out/given.json" > "$out/given.txt"
"$jointcal" morphometrics "$surfaces" --dataset /humerus_DMSO/Location --figure "" \
  --output "$out/refit.h5" --summary "$out/refit.json" > "$out/refit.txt"
grep -q "lateral_epicondyle" "$out/refit.txt"
# The map of a result (h[i * 152 + j] in a row) measured again.
"$jointcal" morphometrics "$out/given.h5" --map /map/h --figure "" --output "$out/again.h5" --summary "$out/again.json" \
  > /dev/null
/usr/bin/python3 - "$out/map.json" "$out/given.json" "$out/refit.json" "$out/again.json" <<'PY'
import json, sys
published, given, refit, again = (json.load(open(f)) for f in sys.argv[1:])
assert again["features"] == given["features"] and again["regions"] == given["regions"]
assert published["fitted_diameter"] is None and published["frame"] == "(a given map)"
for name, f in published["features"].items():
    g = given["features"][name]
    assert f["found"] and g["found"], name
    for key in ("area", "volume", "centroid_azimuth_deg"):
        assert abs(f[key] - g[key]) < 1e-9, (name, key, f[key], g[key])
assert abs(published["features"]["lateral_epicondyle"]["area"] - 1.612) < 1e-3
chosen = [r for r in published["regions"] if r["chosen_as"]]
assert sorted(r["chosen_as"] for r in chosen) == sorted(published["features"]), chosen
lateral = refit["features"]["lateral_epicondyle"]
assert lateral["found"] and 105 < lateral["centroid_azimuth_deg"] < 120 and lateral["area"] > 1.6, lateral
edge = [r for r in refit["regions"] if r["touches_proximal_edge"]]
assert edge and all(not r["candidate"] and r["chosen_as"] is None for r in edge), edge
PY

printf 'group,animal,side,area\nc,1,left,1\nc,2,left,x\n' > "$out/bad.csv"
if "$jointcal" stats "$out/bad.csv" 2> "$out/err.txt"; then echo "bad CSV accepted"; exit 1; fi
grep -q "bad.csv:3: column 'area': 'x' is not a number" "$out/err.txt"
if "$jointcal" morphometrics "$out/bad.csv" --figure "" --output "$out/x.h5" 2> "$out/err2.txt"; then
  echo "bad surface accepted"; exit 1
fi
grep -q "no POINTS or no CELLS section" "$out/err2.txt"
for bad in "--map /azimuth_rad:heatmap_means.h5: dataset '/azimuth_rad' is 209, a map is 209 x 152" \
           "--map /NoSuchMap:heatmap_means.h5: no readable dataset '/NoSuchMap' (a map of 209 x 152 bins)" \
           "--dataset /DMSO_HeatmapMean:heatmap_means.h5: dataset '/DMSO_HeatmapMean' is 209 x 152, a point cloud is (points) x 3"; do
  if "$jointcal" morphometrics "$maps" ${bad%%:*} --figure "" --output "$out/x.h5" 2> "$out/err4.txt"; then
    echo "bad dataset accepted: ${bad%%:*}"; exit 1
  fi
  [ "$(wc -l < "$out/err4.txt")" -eq 1 ] || { cat "$out/err4.txt"; exit 1; }
  grep -qF "${bad#*:}" "$out/err4.txt" || { cat "$out/err4.txt"; exit 1; }
done
if "$jointcal" morphometrics "$surfaces" --map /humerus_DMSO/Location --figure "" --output "$out/x.h5" \
  2> "$out/err5.txt"; then echo "a point cloud accepted as a map"; exit 1; fi
grep -qF "dataset '/humerus_DMSO/Location' is 31559 x 3, a map is 209 x 152" "$out/err5.txt"
if "$jointcal" stats "$data/morphometrics/humeri_morphometrics.csv" --summary "$out/no/such/dir/s.json" \
  > /dev/null 2> "$out/err3.txt"; then echo "unwritable summary accepted"; exit 1; fi
grep -q "no/such/dir/s.json: cannot write in .*/no/such/dir (No such file or directory)" "$out/err3.txt"
echo "cli stats and morphometrics: ok"
