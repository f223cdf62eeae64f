// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Uncertainty of a least-squares estimate from the Jacobian of its residuals: covariance scaled by
// the residual variance, 95 % intervals, correlations, and the rank deficiency when the data do not
// determine every free parameter (the combinations they do determine are the right singular vectors
// with non-zero singular values).

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace jointcal
{
  struct FitStatistics
  {
    std::vector<std::string> names;
    Eigen::VectorXd estimate;
    Eigen::MatrixXd covariance;   // s² (JᵀJ)⁺ on the determined subspace
    Eigen::MatrixXd correlation;
    Eigen::VectorXd half_width;   // t(0.975, N − rank) × standard error; inf if not determined
    std::vector<bool> determined; // false: the parameter moves along an undetermined direction
    Eigen::VectorXd singular_values;
    Eigen::MatrixXd directions;   // right singular vectors (columns), strongest first
    unsigned int rank = 0, observations = 0;
    double residual_variance = 0; // s² = RSS / (N − rank)
    double rss = 0;
    double t_quantile = 0;

    // Scales the residual variance, the covariance and the half-widths for noise whose variance the
    // independent estimate s² understates by `factor` (correlated noise, CorrelatedNoise.h).
    void scale_variance(double factor);

    // Describes a direction as a linear combination "0.71 log10_mu + 0.71 log10_lambda".
    std::string combination(unsigned int column) const;
  };

  // J: N × p (residual derivatives), r: N residuals. A singular value below
  // relative_rank_tolerance × the largest counts as zero. known_variance > 0: the residuals' variance
  // is known (J already divided by the noise: known_variance = 1) and the intervals use the normal
  // quantile; 0: s² is estimated from r.
  FitStatistics fit_statistics(const Eigen::MatrixXd &J, const Eigen::VectorXd &r, const Eigen::VectorXd &estimate,
                               const std::vector<std::string> &names, double relative_rank_tolerance = 1e-8,
                               double known_variance = 0);

  // Two-sided 95 % quantiles used by the reports.
  double student_t_975(unsigned int degrees_of_freedom);
  double chi_squared_95(unsigned int degrees_of_freedom);
} // namespace jointcal
