#include "inverse/indentation/ContactPointEffect.h"

#include "forward/ParameterFile.h"

#include <cmath>

namespace jointcal
{
  std::vector<std::vector<double>> contact_point_effect(const std::vector<IndentationCurve> &curves,
                                                        const PermeabilityProblem &p, const Eigen::VectorXd &r,
                                                        const Eigen::MatrixXd &J, const MaterialParameters &fitted,
                                                        const PermeabilityFitOptions &o)
  {
    Eigen::Index parameters = 0;
    for (unsigned int k = 0; k < 3; ++k)
      parameters += is_free(o, k);
    PermeabilityFitOptions single = o;
    single.journal.clear(), single.resume = false, single.progress = false;

    std::vector<std::vector<double>> effect(curves.size());
    Eigen::Index first_row = 0;
    for (std::size_t c = 0; c < curves.size(); first_row += Eigen::Index(curves[c].fitted_samples()), ++c)
      {
        const auto &estimate = curves[c].prepared.contact_estimate;
        if (!estimate || !(estimate->uncertainty_um > 0) || !std::isfinite(estimate->uncertainty_um))
          continue;
        const Eigen::Index rows_c = Eigen::Index(curves[c].fitted_samples());
        Eigen::VectorXd steps[2];
        bool moved_ok = true;
        for (unsigned int side = 0; side < 2 && moved_ok; ++side)
          {
            std::vector<IndentationCurve> moved;
            try
              {
                moved.push_back(with_contact_moved(curves[c], side == 0 ? estimate->uncertainty_um : -estimate->uncertainty_um));
              }
            catch (const InputError &)
              {
                moved_ok = false; // the moved contact leaves no ramp: no linear effect to report
                break;
              }
            PermeabilityProblem q(moved, fitted, single);
            q.scales[0] = p.scales[c];
            Eigen::VectorXd rc;
            Eigen::MatrixXd Jc;
            q.evaluate(rc, &Jc);
            // The other curves' rows as they were, this curve's evaluated again.
            const Eigen::Index n = r.size() - rows_c + rc.size();
            Eigen::VectorXd r2(n);
            Eigen::MatrixXd J2 = Eigen::MatrixXd::Zero(n, J.cols());
            r2 << r.head(first_row), rc, r.tail(r.size() - first_row - rows_c);
            J2.topRows(first_row) = J.topRows(first_row);
            J2.bottomRows(r.size() - first_row - rows_c) = J.bottomRows(r.size() - first_row - rows_c);
            J2.block(first_row, 0, rc.size(), parameters) = Jc.leftCols(parameters);
            if (Jc.cols() > parameters) // the curve's peak factor
              J2.block(first_row, parameters + Eigen::Index(c), rc.size(), 1) = Jc.col(parameters);
            steps[side] = -J2.completeOrthogonalDecomposition().solve(r2);
          }
        if (!moved_ok)
          continue;
        for (Eigen::Index k = 0; k < parameters; ++k)
          effect[c].push_back(0.5 * (steps[0](k) - steps[1](k)));
      }
    return effect;
  }
} // namespace jointcal
