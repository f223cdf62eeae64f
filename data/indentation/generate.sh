#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# Regenerates the bundled indentation curves with the project's axisymmetric FE model at known
# parameters, on a finer mesh (1 µm contact elements, penalty 100) and a smaller first time step
# (0.25 s) than the fit's defaults (2 µm, 30, 0.5 s), so that generator and fit differ.
# The instrument export at the end is made with the closed form, like a user's file.
# Usage: bash data/indentation/generate.sh [path to jointcal]   (about 2 minutes on 2 cores)
set -euo pipefail
jointcal=${1:-build/jointcal}
here=$(dirname "$0")
fine="--fidelity fe --element 1 --penalty 100 --first-step 0.25 --rate-hz 10 --noise 0.002"
# The paper's parameters (Table C.1): the hold relaxes by under 0.1 %.
"$jointcal" forward indentation $fine --seed 11 --name paper --csv "$here/paper-parameters.csv"
# A soft, compressible gel-like tissue (configs/gel.prm): strong relaxation.
"$jointcal" forward indentation $fine --seed 12 --name gel --K0 1e-3 --mu 100 --lambda 100 --csv "$here/gel.csv"
# An instrument export as a TriboScan text export (Latin-1 header, rows between blank lines), made
# like a real sphere indentation: R = 239 um, 60 Hz, a 2 s approach from -0.44 um, a 20 s ramp to
# 4.4 um, a 60 s hold, a 10 s unloading; the gel of configs/gel.prm with K0 = 1e-2 um^2 (closed
# form); force noise 0.3 % of the peak, depth noise 1 nm, a 2 uN baseline drifting by 0.5 nN/s, and
# the recorded depth's zero 0.15 um before the true contact.
"$jointcal" forward indentation --format triboscan --seed 13 --csv "$here/triboscan-export.txt" \
  --K0 1e-2 --mu 100 --lambda 100 --radius 239 --depth 4.4 --ramp-rate 0.22 --hold 60 --unload 10 --rate-hz 60 \
  --approach 2 --approach-from -0.44 --noise 0.003 --depth-noise 0.001 --baseline 2 --drift 0.0005 --depth-offset 0.15
# The same export of a poroviscoelastic gel (closed form, separable): one Prony term w = 0.5,
# tau = 3 s, two decades below the poroelastic time a^2/D = 312 s; the positive case of the model
# comparison.
"$jointcal" forward indentation --format triboscan --seed 14 --csv "$here/triboscan-export-viscous.txt" \
  --model poroviscoelastic --prony-weights 0.5 --prony-times 3 \
  --K0 1e-2 --mu 100 --lambda 100 --radius 239 --depth 4.4 --ramp-rate 0.22 --hold 60 --unload 10 --rate-hz 60 \
  --approach 2 --approach-from -0.44 --noise 0.003 --depth-noise 0.001 --baseline 2 --drift 0.0005 --depth-offset 0.15
# A testing machine's record (names and units rows, Sec/mm/N, compression negative, an unconnected
# second load channel): a 3 mm ball pressed 30 um into the gel with K0 = 1 um^2 (a^2/D = 130 s), the
# record starting in contact under a 3 um preload after two preconditioning cycles of 3 um; 10 Hz,
# a 30 s ramp, a 300 s hold, a 5 s unloading; force noise 0.3 % of the peak, depth noise 20 nm.
"$jointcal" forward indentation --format testing-machine --seed 15 --csv "$here/testing-machine-export.csv" \
  --K0 1 --mu 100 --lambda 100 --radius 1500 --depth 30 --ramp-rate 1 --hold 300 --unload 5 --rate-hz 10 \
  --approach 0 --preload-depth 3 --precondition-cycles 2 --precondition-depth 3 --noise 0.003 --depth-noise 0.02
