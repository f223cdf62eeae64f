// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/humerus/GrownEquilibrium.h"

#include "forward/ParameterFile.h"

#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace jointcal
{
  namespace
  {
    // The humerus's mesh, supports and drainage, without load or growth window: each increment of
    // the imposed ϑ is one step long enough to drain.
    class UnloadedHumerus : public Scene<3>
    {
    public:
      explicit UnloadedHumerus(const HumerusCycleParameters &p) : cycle_(p) {}
      std::string name() const override { return "grown humerus"; }
      void make_mesh(dealii::Triangulation<3> &tria) const override { cycle_.make_mesh(tria); }
      void constrain(const dealii::DoFHandler<3> &dof, double t, dealii::AffineConstraints<double> &c) const override
      {
        cycle_.constrain(dof, t, c);
      }
      double end_time() const override { return 1; }
      bool growth_active(double, double) const override { return false; }

    private:
      HumerusCycleScene cycle_;
    };

    constexpr double drained_step_s = 1e7; // ≫ the drainage time L²/c ≈ 535 s (docs/model.md (M9))
    constexpr double smallest_fraction = 1.0 / 64; // a shape beyond this is reported, not chased further
  } // namespace

  GrownEquilibriumResult grown_equilibrium(const HumerusCycleParameters &p, const MaterialParameters &m,
                                           const GrowthParameters &g, const SolverParameters &sp,
                                           const std::vector<double> &increment, const double S,
                                           const std::vector<double> &predictor)
  {
    dealii::Timer timer;
    const UnloadedHumerus scene(p);
    GrowthParameters imposed = g;
    imposed.law = GrowthLawKind::none; // ϑ is set here, not grown by a law
    SolverParameters own = sp;
    own.extrapolate = false; // each increment starts from the caller's predictor
    BiphasicSolver<3> solver(scene, m, imposed, own);
    auto &history = solver.mutable_history();
    if (history.size() != increment.size())
      throw InputError("grown equilibrium: the growth increment has " + std::to_string(increment.size()) +
                       " quadrature-point values for " + std::to_string(history.size()) + " (another mesh or degree)");

    auto &u = solver.mutable_solution();
    if (!predictor.empty() && predictor.size() != u.size())
      throw InputError("grown equilibrium: the predictor has " + std::to_string(predictor.size()) + " values for " +
                       std::to_string(u.size()) + " dofs");

    GrownEquilibriumResult r;
    const auto impose = [&](double fraction) {
      for (std::size_t k = 0; k < history.size(); ++k)
        history[k].theta = 1 + fraction * S * increment[k]; // ϑ = 1 + S·Δϑ, a fraction of it at a time
    };
    // The residual scale: the term sizes of the growth left unaccommodated (u = 0), at a fraction
    // that keeps every point admissible. Without it a nearly stress-free growth (uniform ϑ) would
    // be judged against its own round-off.
    double largest = 0;
    for (const double d : increment)
      largest = std::max(largest, std::abs(S * d));
    if (largest > 0)
      {
        impose(std::min(1.0, 0.2 / largest));
        solver.assemble(dealii::Vector<double>(u.size()), false);
      }

    double done = 0, fraction = 1;
    dealii::Vector<double> converged = u;
    while (done < 1)
      {
        const double next = std::min(1.0, done + fraction);
        impose(next);
        for (std::size_t i = 0; i < predictor.size() && i < solver.n_displacement_dofs(); ++i)
          u[i] = converged[i] + (next - done) * predictor[i]; // pressure: drained, 0
        unsigned int iterations = 0;
        if (solver.step(drained_step_s, false, iterations))
          {
            done = next;
            converged = u;
            ++r.increments;
            fraction = std::min(1.0, 2 * fraction);
            continue;
          }
        impose(done);
        u = converged;
        fraction /= 2;
        ++r.halvings;
        if (fraction < smallest_fraction)
          {
            std::ostringstream msg;
            msg << "grown equilibrium: Newton fails beyond " << 100 * done << " % of the growth over S = " << S
                << " cycles even in steps of " << 100 * smallest_fraction << " %: the grown shape is beyond what the solver can follow";
            throw SolverFailure(msg.str());
          }
      }
    r.surface = sample_surface(solver);
    for (const auto &h : history)
      r.max_theta = std::max(r.max_theta, h.theta);
    r.statistics = solver.statistics();
    r.seconds = timer.wall_time();
    return r;
  }
} // namespace jointcal
