// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The hand-derived Jacobian against central finite differences of the residual, at a state with
// finite strain, pore pressure, pressure gradients and growth (ϑ ≠ 1), for both volume conventions,
// in 3-D and in the axisymmetric (r, z) formulation with its hoop terms.
#include "forward/BiphasicSolver.h"
#include "forward/Constraints.h"

#include <deal.II/grid/grid_generator.h>

#include <gtest/gtest.h>

#include <random>

using namespace jointcal;
using namespace dealii;

namespace
{
  // A unit cube (square in r–z) of 2 elements per side, fixed at z = 0, drained on top, with a
  // traction on x = 1 (r = 1); axisymmetric: u_r = 0 on the axis.
  template <int dim>
  class TangentScene : public Scene<dim>
  {
  public:
    std::string name() const override { return "tangent"; }
    void make_mesh(Triangulation<dim> &tria) const override { GridGenerator::subdivided_hyper_cube(tria, 2, 0.0, 1.0, true); }
    void constrain(const DoFHandler<dim> &dof, double, AffineConstraints<double> &c) const override
    {
      for (unsigned int d = 0; d < dim; ++d)
        constrain_component(dof, 2 * (dim - 1), d, 0.0, c);
      drain(dof, 2 * (dim - 1) + 1, c);
      if (dim == 2)
        constrain_component(dof, 0, axisymmetric::ur, 0.0, c);
    }
    bool is_loaded(types::boundary_id b) const override { return b == 1; }
    Tensor<1, dim> traction(const Point<dim> &, const Tensor<1, dim> &N, types::boundary_id, double) const override
    {
      return -50.0 * N;
    }
    double end_time() const override { return 1.0; }
  };

  template <int dim>
  double max_relative_tangent_error(bool consistent, double permeability_exponent)
  {
    const TangentScene<dim> scene;
    MaterialParameters m;
    m.lame_lambda = 5e3; // keep the strains below finite and the state admissible
    m.permeability_exponent = permeability_exponent;
    GrowthParameters g;
    g.consistent_volume = consistent;
    BiphasicSolver<dim> solver(scene, m, g, SolverParameters{});
    solver.begin_step(0.5, 0.1);

    std::mt19937 rng(42);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Vector<double> &x = solver.mutable_solution();
    for (types::global_dof_index i = 0; i < x.size(); ++i)
      x(i) = i < solver.n_displacement_dofs() ? 0.03 * unit(rng) : 200.0 * unit(rng); // µm, kPa
    solver.update_constraints().distribute(x);
    for (auto &h : solver.mutable_history())
      {
        h.theta = 1.05 + 0.04 * unit(rng);
        h.Je_old_minus_one = 0.02 * unit(rng);
      }

    const Vector<double> state = x;
    EXPECT_TRUE(solver.assemble(state, true));
    Vector<double> direction(x.size()), Jv(x.size());
    for (types::global_dof_index i = 0; i < x.size(); ++i)
      direction(i) = i < solver.n_displacement_dofs() ? 1e-2 * unit(rng) : 10.0 * unit(rng);
    solver.update_constraints().set_zero(direction);
    solver.jacobian().vmult(Jv, direction);

    const double eps = 1e-6;
    Vector<double> plus = state, minus = state;
    plus.add(eps, direction);
    minus.add(-eps, direction);
    EXPECT_TRUE(solver.assemble(plus, false));
    Vector<double> fd = solver.residual();
    EXPECT_TRUE(solver.assemble(minus, false));
    fd -= solver.residual();
    fd /= 2 * eps;
    solver.update_constraints().set_zero(Jv);

    Vector<double> diff = Jv;
    diff -= fd;
    return diff.linfty_norm() / Jv.linfty_norm();
  }
} // namespace

TEST(Tangent, MatchesFiniteDifferencesConsistentConvention)
{
  // Central differences with step 1e-6 are accurate to about 1e-8 relative here.
  EXPECT_LT(max_relative_tangent_error<3>(true, 1.0), 1e-6);
}

TEST(Tangent, MatchesFiniteDifferencesPaperConvention)
{
  EXPECT_LT(max_relative_tangent_error<3>(false, 1.0), 1e-6);
}

TEST(Tangent, MatchesFiniteDifferencesNonlinearPermeability)
{
  EXPECT_LT(max_relative_tangent_error<3>(true, 2.5), 1e-6);
}

TEST(Tangent, AxisymmetricMatchesFiniteDifferences)
{
  EXPECT_LT(max_relative_tangent_error<2>(true, 2.5), 1e-6);
  EXPECT_LT(max_relative_tangent_error<2>(false, 1.0), 1e-6);
}
