// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Benchmark (not a test): observed convergence orders of the Terzaghi and ramp-hold verification
// scenes under mesh refinement (at a small time step) and time-step refinement (on a fine mesh).
// Expected (docs/model.md, Exact solutions and convergence orders): Q1 pressure O(h²) in L², backward Euler O(Δt);
// the settlement (the Q2 displacement of the drained face) is printed as well.
// Usage: jointcal_bench_convergence [terzaghi|mow]   (default: both)
#include "forward/verification/Verification.h"

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace jointcal;

namespace
{
  void study(const char *scene, const char *quantity, const char *label, bool in_space)
  {
    const unsigned int levels[] = {1, 2, 4};
    const double factors[] = {4, 2, 1};
    double previous = 0;
    for (unsigned int i = 0; i < 3; ++i)
      {
        VerificationOptions o;
        o.refinement = in_space ? levels[i] : 4;
        o.time_step_factor = in_space ? 0.125 : factors[i];
        const VerificationReport r = verify(scene, o);
        const double e = r.check(quantity).error;
        char order[16] = "";
        if (i > 0)
          std::snprintf(order, sizeof order, "%.2f", std::log2(previous / e)); // (M43)
        std::printf("| %s | %s | %s | %u | %.4g | %.3e | %s |\n", scene, quantity, label, 8 * o.refinement,
                    o.time_step_factor, e, order);
        std::fflush(stdout);
        previous = e;
      }
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  const std::string only = argc > 1 ? argv[1] : "";
  std::printf("| scene | quantity | refined | elements | dt factor | error | observed order |\n"
              "|---|---|---|---|---|---|---|\n");
  if (only.empty() || only == "terzaghi")
    {
      study("terzaghi", "pressure L2 error / (sigma0 sqrt(V))", "mesh", true);
      study("terzaghi", "pressure L2 error / (sigma0 sqrt(V))", "time step", false);
      study("terzaghi", "settlement error / final settlement", "mesh", true);
      study("terzaghi", "settlement error / final settlement", "time step", false);
    }
  if (only.empty() || only == "mow")
    {
      study("mow", "stress error / peak stress", "mesh", true);
      study("mow", "stress error / peak stress", "time step", false);
    }
}
