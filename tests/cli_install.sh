#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# The installed tool works from anywhere: `cmake --install` into a temporary prefix, then, from an
# empty directory, the installed jointcal finds its report scripts, configurations and reference data under
# PREFIX/share/jointcal (not in the source tree), draws a fit's figure and writes its HTML report.
set -euo pipefail
build=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cmake --install "$build" --prefix "$dir/prefix" > /dev/null
jointcal=$dir/prefix/bin/jointcal
share=$dir/prefix/share/jointcal
for file in configs/gel.prm reports/html_report.py data/humerus/humerus_mesh_17dpa_coarse.inp data/README.md; do
  [ -f "$share/$file" ] || { echo "not installed: $share/$file"; exit 1; }
done
mkdir "$dir/elsewhere" && cd "$dir/elsewhere"
"$jointcal" --version | grep -qx "reports and configurations: $share (installed)"
"$jointcal" forward indentation --csv gel.csv --K0 1e-3 --mu 100 --lambda 100 --rate-hz 2 --seed 9 > /dev/null
"$jointcal" fit-permeability gel.csv --config "$share/configs/gel.prm" --quiet --profile-points 11 \
  --output fit.h5 --figure fit.png --summary fit.json > /dev/null
test -s fit.png
"$jointcal" report fit.h5 > /dev/null
grep -q "<img" fit.html
# A missing resource is named with where it was looked for.
rm "$share/reports/html_report.py"
if "$jointcal" report fit.h5 2> err.txt; then echo "report ran without its script" >&2; exit 1; fi
grep -q "cannot find reports/html_report.py in $share (installed" err.txt
# Without its resources the tool still starts; a command that needs one names it and exits 2.
JOINTCAL_DATA_DIR=/nonexistent "$jointcal" stats --help > /dev/null
status=0
JOINTCAL_DATA_DIR=/nonexistent "$jointcal" tradeoff indentation --output t.h5 2> err.txt || status=$?
[ "$status" = 2 ] || { echo "tradeoff without configs/gel.prm: status $status" >&2; exit 1; }
[ "$(cat err.txt)" = "jointcal: cannot find configs/gel.prm in /nonexistent (JOINTCAL_DATA_DIR; an installed jointcal looks in PREFIX/share/jointcal, or set JOINTCAL_DATA_DIR)" ] ||
  { echo "tradeoff without configs/gel.prm:"; cat err.txt; exit 1; }
echo "installed jointcal: ok"
