// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Benchmark (not a test): the humerus growth levels on a mesh (default: the idealised humerus).
//   1. the three response cycles of levels (a) and (b) (one cycle each: time, Newton, factorisations);
//   2. one grown-equilibrium solve (level b) at (k_b, k_m): increments, Newton, time;
//   3. one fit per level (a, b) with the embedded targets, absolute objective, no map or profiles;
//   4. the metrics of each level at each optimum and their differences in units of the SE.
// Usage: jointcal_bench_growth_levels [MESH.inp|''] [level-b evaluations, default 16 + 16] [time step, default 0.01 s]
#include "forward/humerus/GrownEquilibrium.h"
#include "inverse/humerus/GrowthFit.h"
#include "forward/humerus/HumerusConfiguration.h"
#include "inverse/humerus/ResponseCycles.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace jointcal;

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // each result line as it comes, also into a file
  HumerusCycleParameters scene;
  if (argc > 1)
    scene.mesh = argv[1]; // '' for the idealised humerus
  const unsigned int level_b_evaluations = argc > 2 ? unsigned(std::atoi(argv[2])) : 16;
  if (argc > 3)
    scene.time_step_s = std::atof(argv[3]);
  HumerusConfiguration c = read_humerus_configuration("");
  c.solver.time_step = scene.time_step_s;
  std::printf("mesh: %s\n", scene.mesh.empty() ? "idealised humerus" : scene.mesh.c_str());

  std::vector<CycleSummary> cycles;
  const GrowthResponse response = response_cycles(scene, c.material, c.growth, c.solver, 2e-5, 1e-5, nullptr, true, cycles);

  SolverParameters verbose = c.solver;
  verbose.verbose = std::getenv("JOINTCAL_VERBOSE") != nullptr;
  const GrownEquilibriumResult e = grown_equilibrium(scene, c.material, c.growth, verbose,
                                                     growth_increment(response, 2e-5, 1e-5), 3600,
                                                     extrapolated_dofs(response, 2e-5, 1e-5, 3600));
  std::printf("grown equilibrium at (2e-5, 1e-5), S = 3600: max theta %.4f, %u increments, %u halvings, %u Newton "
              "iterations, %u factorisations, %u Krylov steps; %.2f s (assembly %.2f s, factorisation %.2f s, solve %.2f s)\n",
              e.max_theta, e.increments, e.halvings, e.statistics.newton_iterations, e.statistics.factorisations,
              e.statistics.krylov_iterations, e.seconds, e.statistics.assembly_seconds,
              e.statistics.factorisation_seconds, e.statistics.solve_seconds);

  const GrowthTargets targets = embedded_growth_targets(SampleUnit::limb);
  std::vector<GrowthFitResult> fits;
  std::vector<GrowthModel> models;
  for (const GrowthFidelity level : {GrowthFidelity::extrapolated, GrowthFidelity::equilibrium})
    {
      GrowthModelSettings s;
      s.fidelity = level;
      models.emplace_back(response, s, scene, c.material, c.growth, c.solver);
    }
  for (std::size_t l = 0; l < models.size(); ++l)
    {
      GrowthFitOptions o;
      o.map_points = o.profile_points = 0;
      o.progress = false;
      if (l == 1)
        o.global_evaluations = o.local_evaluations = level_b_evaluations;
      dealii::Timer timer;
      fits.push_back(fit_growth(models[l], targets, o, nullptr));
      const GrowthFitResult &r = fits.back();
      const GrowthEvaluation &b = r.evaluations[r.best];
      std::printf("fit at level %s: k_b = %.4g 1/s, k_m = %.4g 1/(kPa s), chi2 = %.5g; %zu evaluations (%u + %u), "
                  "%.1f s (%.3f s per evaluation)\n",
                  word(growth_fidelities(), models[l].settings().fidelity).c_str(), std::pow(10.0, b.log10_kb), std::pow(10.0, b.log10_km), b.chi2,
                  r.evaluations.size(), r.global_evaluations, r.local_evaluations, timer.wall_time(),
                  timer.wall_time() / r.evaluations.size());
    }
  for (const auto &r : fits)
    {
      const GrowthEvaluation &b = r.evaluations[r.best];
      const double kb = std::pow(10.0, b.log10_kb), km = std::pow(10.0, b.log10_km);
      std::printf("at (%.4g, %.4g):", kb, km);
      std::vector<GroupPrediction> p;
      for (const auto &m : models)
        p.push_back(m.predict(kb, km));
      double largest = 0;
      for (std::size_t k = 0; k < n_fitted_metrics; ++k)
        {
          std::printf(" %s control %.4f/%.4f gsk101 %.4f/%.4f;", fitted_metrics[k].c_str(), p[0].control.metrics[k],
                      p[1].control.metrics[k], p[0].gsk101.metrics[k], p[1].gsk101.metrics[k]);
          largest = std::max({largest, std::abs(p[0].control.metrics[k] - p[1].control.metrics[k]) / targets.control[k].se,
                              std::abs(p[0].gsk101.metrics[k] - p[1].gsk101.metrics[k]) / targets.gsk101[k].se});
        }
      std::printf(" largest level (a) - (b) difference %.3f SE\n", largest);
    }
  return 0;
}
