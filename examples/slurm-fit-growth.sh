#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# A Slurm batch job: the growth fit on the real 17-dpa coarse mesh against the measured per-limb table
# (chi2 with the metrics' covariance), with the treated group's share alpha of the mechanosensitivity
# free, its evaluations spread over ranks.
#
#   sbatch examples/slurm-fit-growth.sh [more fit-growth options]
#
# What to expect per rank (measured on the coarse mesh, docs/guide.md "fit-growth" and BENCHMARKS.md):
# - the three response cycles run one per rank, so up to 3 ranks shorten them (about 30-45 s each
#   at the default time step of 0.01 s; a fourth rank waits); each rank holds one cycle's solver:
#   about 1 GB;
# - the search, the chi2 map and the profiles then evaluate the extrapolated shape (level a, about
#   0.1 s each) on rank 0 while the others wait, about 2-3 minutes here;
# - with free load parameters (--free k_b,k_m,radius_azimuth, ...) each loading's two cycles run on
#   two ranks; more ranks than that do not shorten a load fit today;
# - the result does not depend on the number of ranks (one thread per rank: the same numbers to the
#   last digit, tested by ctest `cli.fit_growth.rates`, 3 ranks against 1; ctest `examples.slurm`
#   runs this script under `mpirun -np 2`).
# The job is resumable: submitted again from the same directory with the same options, it reads
# back what its journal (OUTPUT/fit.h5.journal) holds and solves only what is missing; with other
# options it is refused naming the one that differs (set JOINTCAL_OUTPUT to another directory).
# The data are looked for in PREFIX/share/jointcal of an installed jointcal (cmake --install); for a
# build-tree binary set JOINTCAL_SHARE to the source tree.
#
#SBATCH --job-name=jointcal-fit-growth
#SBATCH --ntasks=3
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=2G
#SBATCH --time=00:30:00
#SBATCH --output=jointcal-fit-growth-%j.log
set -euo pipefail

# Overridable for a test or another site: the launcher, the program, where its data are, the output.
launch=${JOINTCAL_LAUNCH:-srun}
jointcal=${JOINTCAL:-jointcal}
if [ -z "${JOINTCAL_SHARE:-}" ]; then
  where=$(command -v "$jointcal") || { echo "no $jointcal on PATH: set JOINTCAL or PATH" >&2; exit 2; }
fi
share=${JOINTCAL_SHARE:-$(dirname "$(dirname "$where")")/share/jointcal}
out=${JOINTCAL_OUTPUT:-${SLURM_SUBMIT_DIR:-.}/fit-growth}
mkdir -p "$out"

data=$share/data
$launch "$jointcal" fit-growth --mesh "$data/humerus/humerus_mesh_17dpa_coarse.inp" --free k_b,k_m,alpha \
  --targets "$data/morphometrics/humeri_morphometrics.csv" --correlated \
  --output "$out/fit.h5" --summary "$out/fit.json" --figure "$out/fit.png" --resume "$@"
