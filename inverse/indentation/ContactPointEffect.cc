// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/ContactPointEffect.h"

#include "forward/ParameterFile.h"

#include <algorithm>
#include <cmath>

namespace jointcal
{
  namespace
  {
    // The rows of curve c in the full problem: [first, first + count).
    struct CurveRows
    {
      std::size_t curve;
      Eigen::Index first, count;
    };

    // One Gauss–Newton step (parameters only) from the optimum with curve c replaced by `moved`:
    // the other curves' residual rows as they were, this curve's evaluated again.
    Eigen::VectorXd step_with(const IndentationCurve &moved, const CurveRows &c, const PermeabilityProblem &p,
                              const Eigen::VectorXd &r, const Eigen::MatrixXd &J, const MaterialParameters &fitted,
                              const PermeabilityFitOptions &single, const Eigen::Index parameters)
    {
      const std::vector<IndentationCurve> one = {moved};
      PermeabilityProblem q(one, fitted, single);
      q.scales[0] = p.scales[c.curve];
      std::copy(p.prony.begin(), p.prony.end(), q.prony.begin());
      Eigen::VectorXd rc;
      Eigen::MatrixXd Jc;
      q.evaluate(rc, &Jc);
      const Eigen::Index after = r.size() - c.first - c.count, n = c.first + rc.size() + after;
      Eigen::VectorXd r2(n);
      r2 << r.head(c.first), rc, r.tail(after);
      Eigen::MatrixXd J2 = Eigen::MatrixXd::Zero(n, J.cols());
      J2.topRows(c.first) = J.topRows(c.first);
      J2.bottomRows(after) = J.bottomRows(after);
      J2.block(c.first, 0, rc.size(), parameters) = Jc.leftCols(parameters);
      if (Jc.cols() > parameters) // the curve's peak factor
        J2.block(c.first, parameters + Eigen::Index(c.curve), rc.size(), 1) = Jc.col(parameters);
      return -J2.completeOrthogonalDecomposition().solve(r2).head(parameters);
    }
  } // namespace

  std::vector<std::vector<double>> contact_point_effect(const std::vector<IndentationCurve> &curves,
                                                        const PermeabilityProblem &p, const Eigen::VectorXd &r,
                                                        const Eigen::MatrixXd &J, const MaterialParameters &fitted,
                                                        const PermeabilityFitOptions &o)
  {
    const Eigen::Index parameters = p.parameter_columns();
    PermeabilityFitOptions single = o;
    single.journal.clear(), single.resume = false, single.progress = false;

    std::vector<std::vector<double>> effect(curves.size());
    Eigen::Index first = 0;
    for (std::size_t c = 0; c < curves.size(); first += Eigen::Index(curves[c].fitted_samples()), ++c)
      {
        const auto &e = curves[c].prepared.contact_estimate;
        if (!e || !std::isfinite(e->uncertainty_um) || !std::isfinite(e->baseline_uncertainty_nN) ||
            !(e->uncertainty_um > 0))
          continue;
        const CurveRows rows{c, first, Eigen::Index(curves[c].fitted_samples())};
        // The baseline is uncertain only when the onset fit gave it (not from --metadata or none).
        const bool baseline_detected = curves[c].prepared.baseline_source == BaselineSource::detected;
        // Derivatives of the estimates by the contact depth and by the baseline force, each a
        // central difference over its 95 % half-width u: g = (step(+u) − step(−u)) / 2 per u.
        Eigen::VectorXd g[2];
        try
          {
            g[1] = Eigen::VectorXd::Zero(parameters);
            for (unsigned int which = 0; which < (baseline_detected ? 2u : 1u); ++which)
              {
                const double u = which == 0 ? e->uncertainty_um : e->baseline_uncertainty_nN;
                auto moved = [&](double sign) {
                  return with_contact_moved(curves[c], which == 0 ? sign * u : 0.0, which == 1 ? sign * u : 0.0);
                };
                g[which] = 0.5 * (step_with(moved(1), rows, p, r, J, fitted, single, parameters) -
                                  step_with(moved(-1), rows, p, r, J, fitted, single, parameters));
              }
          }
        catch (const InputError &)
          {
            continue; // a moved contact leaves no ramp: no linear effect to report
          }
        // 95 % half-width of θ_k = g_d δd + g_b δb with (δd, δb) of 95 % half-widths u_d, u_b and correlation ρ.
        for (Eigen::Index k = 0; k < parameters; ++k)
          effect[c].push_back(std::sqrt(std::max(0.0, g[0](k) * g[0](k) + 2 * e->correlation * g[0](k) * g[1](k) +
                                                          g[1](k) * g[1](k))));
      }
    return effect;
  }
} // namespace jointcal
