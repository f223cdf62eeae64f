#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# The speed-up of a humerus sensitivity run over MPI ranks (BENCHMARKS.md): an OAT sweep of K0 and
# mu (3 points each: 5 loadings, 15 response cycles of the idealised humerus at dt = 0.05 s),
# level (a), on 1 and on 2 ranks (one thread per rank, as every distributing command runs).
# Usage: bash tests/bench/sensitivity_mpi.sh [path to jointcal] [output directory]
set -euo pipefail
jointcal=${1:-build/jointcal}
out=${2:-$(mktemp -d)}
here=$(dirname "$0")
run="sensitivity humerus --method oat --samples 3 --parameters $here/sensitivity-humerus-material.csv --time-step 0.05"
mpi="mpirun --allow-run-as-root --oversubscribe"
for n in 1 2; do
  start=$(date +%s.%N)
  $mpi -np $n "$jointcal" $run --output "$out/np$n.h5" --summary "$out/np$n.json" > "$out/np$n.txt"
  end=$(date +%s.%N)
  printf "ranks %s: %.1f s\n" "$n" "$(echo "$end - $start" | bc)"
  grep "cost:" "$out/np$n.txt"
done
/usr/bin/python3 - "$out" <<'PY'
import json, sys
d = sys.argv[1]
def strip(name):
    j = json.load(open(f"{d}/{name}.json"))
    for k in ("cost", "command_line", "outputs", "date"):
        j.pop(k, None)
    return j
print("summaries identical:", strip("np1") == strip("np2"))
PY
