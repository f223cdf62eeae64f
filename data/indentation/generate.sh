#!/bin/bash
# Regenerates the bundled indentation curves with the project's axisymmetric FE model at known
# parameters, on a finer mesh (1 µm contact elements, penalty 100) and a smaller first time step
# (0.25 s) than the fit's defaults (2 µm, 30, 0.5 s), so that generator and fit differ.
# Usage: bash data/indentation/generate.sh [path to jointcal]   (about 2 minutes on 2 cores)
set -euo pipefail
jointcal=${1:-build/jointcal}
here=$(dirname "$0")
fine="--model fe --element 1 --penalty 100 --first-step 0.25 --rate-hz 10 --noise 0.002"
# The paper's parameters (Table C.1): the hold relaxes by under 0.1 %.
"$jointcal" forward indentation $fine --seed 11 --name paper --csv "$here/paper-parameters.csv"
# A soft, compressible gel-like tissue (configs/gel.prm): strong relaxation.
"$jointcal" forward indentation $fine --seed 12 --name gel --K0 1e-3 --mu 100 --lambda 100 --csv "$here/gel.csv"
