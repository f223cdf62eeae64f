// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/GrowthObjective.h"

#include "forward/io/InputError.h"

#include <Eigen/Dense>

#include <cmath>

namespace jointcal
{
  namespace
  {
    // The map terms of the objective (none without a map noise).
    std::vector<ChiSquareTerm> map_terms(const GrowthObjective objective, const GrowthTargets &t, const MapMisfit &maps)
    {
      if (!t.map_term())
        return {};
      if (objective == GrowthObjective::absolute)
        return {{"control map", maps.control, 0, t.map_noise}, {"gsk101 map", maps.gsk101, 0, t.map_noise}};
      return {{"effect map", maps.effect, 0, std::sqrt(2.0) * t.map_noise}};
    }
  } // namespace

  std::vector<ChiSquareTerm> chi_square_terms(const GrowthObjective objective, const MetricValues &control,
                                              const MetricValues &gsk101, const GrowthTargets &t,
                                              const MapMisfit &maps)
  {
    std::vector<ChiSquareTerm> terms;
    for (std::size_t k = 0; k < n_fitted_metrics; ++k)
      {
        const std::string &metric = fitted_metrics[k];
        const MetricTarget &c = t.control[k], &g = t.gsk101[k];
        if (objective == GrowthObjective::absolute)
          {
            terms.push_back({"control " + metric, control[k], c.mean, c.se});
            terms.push_back({"gsk101 " + metric, gsk101[k], g.mean, g.se});
          }
        else
          terms.push_back({"effect " + metric, control[k] - gsk101[k], c.mean - g.mean, std::hypot(c.se, g.se)});
      }
    for (const auto &m : map_terms(objective, t, maps))
      terms.push_back(m);
    return terms;
  }

  double chi_square(const std::vector<ChiSquareTerm> &terms)
  {
    double sum = 0;
    for (const auto &t : terms)
      sum += t.value();
    return sum;
  }

  namespace
  {
    // rᵀC⁻¹r; InputError when C is not positive definite (e.g. fewer limbs than metrics).
    double mahalanobis(const MetricValues &residual, const MetricCovariance &covariance)
    {
      Eigen::Matrix<double, n_fitted_metrics, n_fitted_metrics> C;
      Eigen::Matrix<double, n_fitted_metrics, 1> r;
      for (std::size_t i = 0; i < n_fitted_metrics; ++i)
        {
          r(Eigen::Index(i)) = residual[i];
          for (std::size_t j = 0; j < n_fitted_metrics; ++j)
            C(Eigen::Index(i), Eigen::Index(j)) = covariance[i][j];
        }
      const Eigen::LLT<decltype(C)> llt(C);
      if (llt.info() != Eigen::Success)
        throw InputError("the covariance of the four epicondyle metrics is singular (a group needs more limbs than "
                         "metrics); use the diagonal chi2");
      return r.dot(llt.solve(r));
    }
  } // namespace

  double chi_square(const GrowthObjective objective, const MetricValues &control, const MetricValues &gsk101,
                    const GrowthTargets &t, const MapMisfit &maps)
  {
    if (!t.correlated)
      return chi_square(chi_square_terms(objective, control, gsk101, t, maps));
    const double sum = chi_square(map_terms(objective, t, maps));
    MetricValues rc{}, rg{};
    for (std::size_t k = 0; k < n_fitted_metrics; ++k)
      rc[k] = control[k] - t.control[k].mean, rg[k] = gsk101[k] - t.gsk101[k].mean;
    if (objective == GrowthObjective::absolute)
      return sum + mahalanobis(rc, t.control_covariance) + mahalanobis(rg, t.gsk101_covariance);
    MetricCovariance c{};
    for (std::size_t i = 0; i < n_fitted_metrics; ++i)
      for (std::size_t j = 0; j < n_fitted_metrics; ++j)
        c[i][j] = t.control_covariance[i][j] + t.gsk101_covariance[i][j];
    MetricValues effect{};
    for (std::size_t k = 0; k < n_fitted_metrics; ++k)
      effect[k] = rc[k] - rg[k];
    return sum + mahalanobis(effect, c);
  }
} // namespace jointcal
