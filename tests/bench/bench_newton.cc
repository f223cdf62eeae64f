// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Benchmark (not a test): cost of a Newton iteration on a humerus-sized problem (Q2–Q1 on 512
// hexahedra) split into assembly, factorisation and solve, and a 101-step flexion–extension-like
// cycle with full Newton against modified Newton (factorisation reuse).
// Usage: jointcal_bench_newton [full-Newton steps, default 101]
#include "forward/BiphasicSolver.h"
#include "forward/Constraints.h"
#include "forward/geometry/IdealisedHumerusMesh.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/timer.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace jointcal;
using namespace dealii;

namespace
{
  // The idealised humerus under one sweeping contact patch (radius side of docs/model.md (M25)–(M28)):
  // bottom fixed and undrained, shaft and head drained; Δt = 0.01 s, 100 loading steps + 1 unloading.
  class CycleScene : public Scene<3>
  {
  public:
    explicit CycleScene(double end) : end_(end) {}
    std::string name() const override { return "idealised humerus cycle"; }
    void make_mesh(Triangulation<3> &tria) const override { make_idealised_humerus(tria, IdealisedHumerusGeometry{}); }
    void constrain(const DoFHandler<3> &dof, double, AffineConstraints<double> &c) const override
    {
      for (unsigned int d = 0; d < 3; ++d)
        constrain_component(dof, boundary::bottom, d, 0.0, c);
      drain(dof, boundary::shaft, c);
      drain(dof, boundary::head, c);
    }
    bool is_loaded(types::boundary_id b) const override { return b != boundary::bottom; }
    Tensor<1, 3> traction(const Point<3> &X, const Tensor<1, 3> &N, types::boundary_id, double t) const override
    {
      if (t > 1.0 + 1e-9)
        return {};
      const double s = 0.5 * (1 - std::sin(M_PI * (2 * t + 0.5)));      // sweep position 0 → 1 → 0
      const double polar = (60 + 40 * s) * M_PI / 180, azimuth = (195 - 5 * s) * M_PI / 180;
      const Tensor<1, 3> centre({std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar)});
      const double d = std::acos(std::max(-1.0, std::min(1.0, centre * X / X.norm())));
      const double rho = 0.4, q = -20 + 10 * (1 + std::cos(2 * M_PI * t)) / 2; // kPa, doubles at mid-cycle
      return d < rho ? q * std::cos(M_PI * d / (2 * rho)) * N : Tensor<1, 3>();
    }
    double end_time() const override { return end_; }
    bool growth_active(double, double t_end) const override { return t_end > 0.015 && t_end < 1.005; }

  private:
    double end_;
  };

  struct Run
  {
    SolverStatistics stats;
    double seconds;
    Vector<double> solution;
    types::global_dof_index dofs;
  };

  Run cycle(bool reuse, unsigned int steps)
  {
    const CycleScene scene(0.01 * steps);
    GrowthParameters g;
    g.law = GrowthLawKind::pressure;
    SolverParameters s;
    s.time_step = 0.01;
    s.adaptive_time_step = false;
    s.reuse_factorisation = reuse;
    s.verbose = std::getenv("JOINTCAL_VERBOSE") != nullptr;
    Timer timer;
    BiphasicSolver<3> solver(scene, MaterialParameters{}, g, s);
    solver.run();
    return {solver.statistics(), timer.wall_time(), solver.solution(), solver.dof_handler().n_dofs()};
  }

  void print(const char *label, const Run &r)
  {
    const auto &s = r.stats;
    std::printf("%-16s %5u steps %5u iterations %5u factorisations  %7.1f s total | per iteration: assembly %.3f s, "
                "solve %.3f s | per factorisation %.3f s\n",
                label, s.steps, s.newton_iterations, s.factorisations, r.seconds,
                s.assembly_seconds / s.newton_iterations, s.solve_seconds / s.newton_iterations,
                s.factorisation_seconds / s.factorisations);
  }
} // namespace

int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, numbers::invalid_unsigned_int);
  const unsigned int full_steps = argc > 1 ? std::atoi(argv[1]) : 101;
  std::printf("threads: %u\n", MultithreadInfo::n_threads());

  const Run modified = cycle(true, 101);
  std::printf("Q2-Q1 on 512 hexahedra: %u dofs\n", unsigned(modified.dofs));
  const Run full = cycle(false, full_steps);
  print("full Newton", full);
  print("modified Newton", modified);

  const auto &f = full.stats;
  const double per_iteration = (f.assembly_seconds + f.factorisation_seconds + f.solve_seconds) / f.newton_iterations;
  std::printf("full Newton: one iteration / one factorisation = %.2f (target <= 1.2)\n",
              per_iteration / (f.factorisation_seconds / f.factorisations));
  std::printf("full Newton: assembly / factorisation = %.3f\n",
              (f.assembly_seconds / f.newton_iterations) / (f.factorisation_seconds / f.factorisations));
  if (full_steps == 101)
    {
      Vector<double> d = full.solution;
      d -= modified.solution;
      std::printf("101-step cycle: full / modified wall time = %.2f; max |difference| of the solutions = %.2e "
                  "(max |solution| %.2e)\n",
                  full.seconds / modified.seconds, d.linfty_norm(), full.solution.linfty_norm());
    }
  else
    std::printf("101-step cycle with modified Newton: %.1f s (full Newton measured over %u steps only)\n",
                modified.seconds, full_steps);
}
