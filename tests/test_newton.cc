// Modified Newton (factorisation reuse) must converge to the same solution as full Newton, with
// fewer factorisations, on a problem where the Jacobian really changes (finite-strain consolidation).
#include "forward/BiphasicSolver.h"
#include "forward/verification/ColumnScenes.h"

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
