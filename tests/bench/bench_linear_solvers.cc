// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Benchmark (not a test): UMFPACK (forward/DirectSolver, as the solver uses it) against MUMPS
// through deal.II's PETSc wrappers, on the Jacobian of the humerus cycle at peak load: the first
// factorisation (with the symbolic analysis), a numeric refactorisation, and one solve, with the
// two solutions compared. One MPI rank.
// Usage: jointcal_bench_linear_solvers MESH.inp [solves, default 20]
#include "forward/BiphasicSolver.h"
#include "forward/humerus/HumerusConfiguration.h"
#include "forward/humerus/HumerusCycleScene.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/petsc_solver.h>
#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/petsc_vector.h>
#include <deal.II/lac/solver_control.h>

#include <cstdio>
#include <cstdlib>

using namespace jointcal;
using namespace dealii;

namespace
{
  PETScWrappers::MPI::Vector petsc_copy(const Vector<double> &v)
  {
    PETScWrappers::MPI::Vector p(MPI_COMM_WORLD, v.size(), v.size());
    for (types::global_dof_index i = 0; i < v.size(); ++i)
      p(i) = v(i);
    p.compress(VectorOperation::insert);
    return p;
  }

  double relative_difference(const PETScWrappers::MPI::Vector &x, const Vector<double> &reference)
  {
    double d = 0, r = 0;
    for (types::global_dof_index i = 0; i < reference.size(); ++i)
      d += (x(i) - reference(i)) * (x(i) - reference(i)), r += reference(i) * reference(i);
    return std::sqrt(d / r);
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
    {
      std::fprintf(stderr, "usage: %s MESH.inp [solves]\n", argv[0]);
      return 2;
    }
  const unsigned int solves = argc > 2 ? unsigned(std::atoi(argv[2])) : 20;
  HumerusCycleParameters p;
  p.mesh = argv[1];
  const HumerusConfiguration c = humerus_defaults();
  const HumerusCycleScene scene(p);
  BiphasicSolver<3> solver(scene, c.material, c.growth, c.solver);
  solver.begin_step(0.5, 0.01); // peak flexion: the largest load
  solver.assemble(solver.solution(), true);
  const SparseMatrix<double> &A = solver.jacobian();
  Vector<double> rhs = solver.residual();
  rhs *= -1.0;
  std::printf("humerus Jacobian at t = 0.5 s: %u dofs, %zu entries\n", unsigned(A.m()), std::size_t(A.n_nonzero_elements()));

  // UMFPACK
  DirectSolver umfpack;
  Timer t;
  umfpack.factorise(A);
  const double umf_first = t.wall_time();
  t.restart();
  umfpack.factorise(A);
  const double umf_numeric = t.wall_time();
  Vector<double> x_umf = rhs;
  t.restart();
  for (unsigned int k = 0; k < solves; ++k)
    {
      x_umf = rhs;
      umfpack.solve(x_umf);
    }
  const double umf_solve = t.wall_time() / solves;

  // MUMPS: a new solver object analyses and factorises on its first solve and reuses its factors after.
  PETScWrappers::SparseMatrix Ap;
  Ap.reinit(A.get_sparsity_pattern());
  for (auto e = A.begin(); e != A.end(); ++e)
    Ap.set(e->row(), e->column(), e->value());
  Ap.compress(VectorOperation::insert);
  const PETScWrappers::MPI::Vector b = petsc_copy(rhs);
  PETScWrappers::MPI::Vector x(b);
  double mumps_first = 0, mumps_second = 0;
  {
    SolverControl control(1, 0);
    PETScWrappers::SparseDirectMUMPS mumps(control, MPI_COMM_WORLD);
    t.restart();
    mumps.solve(Ap, x, b);
    mumps_first = t.wall_time();
  }
  {
    SolverControl control(1, 0);
    PETScWrappers::SparseDirectMUMPS mumps(control, MPI_COMM_WORLD);
    t.restart();
    mumps.solve(Ap, x, b);
    mumps_second = t.wall_time();
    t.restart();
    for (unsigned int k = 0; k < solves; ++k)
      mumps.solve(Ap, x, b);
    const double mumps_solve = t.wall_time() / solves;
    std::printf("\n%-28s %12s %12s\n", "", "UMFPACK", "MUMPS");
    std::printf("%-28s %10.3f s %10.3f s\n", "first factorisation + solve", umf_first + umf_solve, mumps_first);
    std::printf("%-28s %10.3f s %10.3f s\n", "again (numeric only)", umf_numeric + umf_solve, mumps_second);
    std::printf("%-28s %10.1f ms %9.1f ms\n", "one solve (factors kept)", 1e3 * umf_solve, 1e3 * mumps_solve);
    std::printf("relative difference of the solutions: %.2e\n", relative_difference(x, x_umf));
  }
  return 0;
}
