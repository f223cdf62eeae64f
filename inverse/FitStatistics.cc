// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/FitStatistics.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

namespace jointcal
{
  double student_t_975(const unsigned int dof)
  {
    return boost::math::quantile(boost::math::students_t(std::max(1u, dof)), 0.975);
  }

  double chi_squared_95(const unsigned int dof)
  {
    return boost::math::quantile(boost::math::chi_squared(dof), 0.95);
  }

  FitStatistics fit_statistics(const Eigen::MatrixXd &J, const Eigen::VectorXd &r, const Eigen::VectorXd &estimate,
                               const std::vector<std::string> &names, const double relative_rank_tolerance,
                               const double known_variance)
  {
    FitStatistics s;
    const Eigen::Index p = J.cols();
    s.names = names;
    s.estimate = estimate;
    s.observations = unsigned(J.rows());
    s.rss = r.squaredNorm();

    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
    s.singular_values = svd.singularValues();
    s.directions = svd.matrixV();
    const double cut = relative_rank_tolerance * (p > 0 ? s.singular_values(0) : 0.0);
    for (Eigen::Index k = 0; k < p; ++k)
      if (s.singular_values(k) > cut)
        ++s.rank;

    const unsigned int dof = s.observations > s.rank ? s.observations - s.rank : 1;
    s.residual_variance = known_variance > 0 ? known_variance : s.rss / dof;
    s.t_quantile = known_variance > 0 ? boost::math::quantile(boost::math::normal(), 0.975) : student_t_975(dof);

    // Pseudo-inverse on the determined subspace.
    s.covariance = Eigen::MatrixXd::Zero(p, p);
    for (unsigned int k = 0; k < s.rank; ++k)
      s.covariance += s.directions.col(k) * s.directions.col(k).transpose() / std::pow(s.singular_values(k), 2);
    s.covariance *= s.residual_variance;

    s.determined.assign(p, true);
    for (Eigen::Index k = s.rank; k < p; ++k)
      for (Eigen::Index j = 0; j < p; ++j)
        if (std::abs(s.directions(j, k)) > 1e-6)
          s.determined[j] = false;

    s.half_width.resize(p);
    s.correlation = Eigen::MatrixXd::Zero(p, p);
    for (Eigen::Index i = 0; i < p; ++i)
      {
        s.half_width(i) = s.determined[i] ? s.t_quantile * std::sqrt(s.covariance(i, i))
                                          : std::numeric_limits<double>::infinity();
        for (Eigen::Index j = 0; j < p; ++j)
          s.correlation(i, j) = s.covariance(i, j) / std::sqrt(s.covariance(i, i) * s.covariance(j, j));
      }
    return s;
  }

  std::string FitStatistics::combination(const unsigned int column) const
  {
    std::string text;
    const Eigen::VectorXd v = directions.col(column) / directions.col(column).cwiseAbs().maxCoeff();
    for (Eigen::Index j = 0; j < v.size(); ++j)
      if (std::abs(v(j)) > 1e-3)
        {
          char term[128];
          std::snprintf(term, sizeof term, "%s%.3g %s", text.empty() ? "" : (v(j) < 0 ? " - " : " + "),
                        text.empty() ? v(j) : std::abs(v(j)), names[j].c_str());
          text += term;
        }
    return text;
  }
  void FitStatistics::scale_variance(const double factor)
  {
    residual_variance *= factor;
    covariance *= factor;
    half_width *= std::sqrt(factor);
  }
} // namespace jointcal
