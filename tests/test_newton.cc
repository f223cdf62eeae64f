// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Modified Newton (factorisation reuse) must converge to the same solution as full Newton, with
// fewer factorisations, on a problem where the Jacobian really changes (finite-strain consolidation).
#include "forward/AndersonMixing.h"
#include "forward/BiphasicSolver.h"
#include "forward/verification/ColumnScenes.h"

#include <deal.II/lac/full_matrix.h>

#include <gtest/gtest.h>

using namespace jointcal;

namespace
{
  struct Result
  {
    dealii::Vector<double> solution;
    SolverStatistics stats;
  };

  // A 100 µm column under 1 MPa: about 1 % strain, with the Je-dependent permeability.
  Result consolidate(bool reuse)
  {
    MaterialParameters m;
    m.permeability_exponent = 2.5;
    const double T = 100.0 * 100.0 / m.consolidation_coefficient();
    const TerzaghiScene scene(100.0, 4, 1000.0, 0.2 * T, {0.2 * T});
    SolverParameters s;
    s.time_step = 0.01 * T;
    s.adaptive_time_step = false;
    s.reuse_factorisation = reuse;
    BiphasicSolver<3> solver(scene, m, GrowthParameters{}, s);
    solver.run();
    return {solver.solution(), solver.statistics()};
  }
} // namespace

TEST(ModifiedNewton, ReachesTheFullNewtonSolutionWithFewerFactorisations)
{
  const Result full = consolidate(false), modified = consolidate(true);
  EXPECT_EQ(full.stats.factorisations, full.stats.newton_iterations);
  EXPECT_LT(modified.stats.factorisations, full.stats.factorisations / 2);
  dealii::Vector<double> difference = modified.solution;
  difference -= full.solution;
  // Both stop at a residual of 1e-10 of its scale; the solutions agree far below the 1 % strain.
  EXPECT_LT(difference.linfty_norm(), 1e-7 * full.solution.linfty_norm());
  EXPECT_EQ(modified.stats.cutbacks, 0u);
}

// Anderson mixing of a linear fixed-point iteration x ← x − M⁻¹(A x − b) is GMRES in disguise (Walker
// & Ni 2011): with a depth of n it solves an n × n system in n + 1 steps, to round-off, while the
// plain iteration of the same stale operator M (here the diagonal of A) is still far off.
TEST(AndersonMixing, SolvesALinearSystemInNPlusOneSteps)
{
  const unsigned int n = 6;
  dealii::FullMatrix<double> A(n, n);
  dealii::Vector<double> b(n);
  for (unsigned int i = 0; i < n; ++i)
    {
      b(i) = 1.0 + i;
      for (unsigned int j = 0; j < n; ++j)
        A(i, j) = i == j ? 1.2 + 0.1 * i : 1.0 / (1.0 + i + 2.0 * j); // non-symmetric; Jacobi contracts by 0.6
    }
  const auto residual_after = [&](unsigned int depth, unsigned int steps) {
    AndersonMixing mixing(depth);
    dealii::Vector<double> x(n), r(n), step(n);
    for (unsigned int k = 0;; ++k)
      {
        A.vmult(r, x);
        r -= b;
        if (k == steps)
          return r.l2_norm() / b.l2_norm();
        for (unsigned int i = 0; i < n; ++i)
          step(i) = -r(i) / A(i, i);
        mixing.mix(r, step);
        x += step;
        mixing.moved(step);
      }
  };
  EXPECT_LT(residual_after(n, n + 1), 1e-12);
  EXPECT_GT(residual_after(0, n + 1), 1e-3); // measured 1.8e-2 (0.6 per step)
}
