// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/NestedBootstrap.h"

#include "forward/io/InputError.h"

#include <deal.II/base/timer.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <cstdio>

namespace jointcal
{
  namespace
  {
    // L with L Lᵀ = C (the covariance when the χ² uses it, else diag SE²).
    Eigen::Matrix4d error_factor(const std::array<MetricTarget, n_fitted_metrics> &group, const MetricCovariance &C,
                                 const bool correlated)
    {
      static_assert(n_fitted_metrics == 4);
      Eigen::Matrix4d c = Eigen::Matrix4d::Zero();
      for (std::size_t i = 0; i < n_fitted_metrics; ++i)
        for (std::size_t j = 0; j < n_fitted_metrics; ++j)
          c(i, j) = correlated ? C[i][j] : (i == j ? group[i].se * group[i].se : 0.0);
      const Eigen::LLT<Eigen::Matrix4d> llt(c);
      if (llt.info() != Eigen::Success)
        throw InputError("bootstrap: a group's covariance of its metrics is not positive definite");
      return llt.matrixL();
    }

    void draw_group(std::array<MetricTarget, n_fitted_metrics> &group, const MetricValues &predicted,
                    const Eigen::Matrix4d &L, std::mt19937_64 &random)
    {
      std::normal_distribution<double> normal;
      Eigen::Vector4d z;
      for (int k = 0; k < 4; ++k)
        z[k] = normal(random);
      const Eigen::Vector4d noise = L * z; // y* = m₀ + L z
      for (std::size_t k = 0; k < n_fitted_metrics; ++k)
        group[k].mean = predicted[k] + noise[int(k)];
    }

    // A replicate's local search: no global stage, map or profiles, no journal.
    GrowthFitOptions replicate_options(GrowthFitOptions o, const unsigned int evaluations)
    {
      o.global_evaluations = 0, o.local_evaluations = evaluations;
      o.map_points = 0, o.profile_points = 0, o.progress = false;
      o.max_seconds = std::numeric_limits<double>::infinity();
      o.starts.clear();
      return o;
    }
  } // namespace

  GrowthTargets draw_targets(const GrowthTargets &t, const MetricValues &control, const MetricValues &gsk101,
                             std::mt19937_64 &random)
  {
    GrowthTargets y = t;
    y.maps = MeanMaps{}, y.map_noise = 0;
    const bool correlated = t.correlated && t.has_covariance;
    draw_group(y.control, control, error_factor(t.control, t.control_covariance, correlated), random);
    draw_group(y.gsk101, gsk101, error_factor(t.gsk101, t.gsk101_covariance, correlated), random);
    y.source = t.source + " (a parametric bootstrap replicate)";
    return y;
  }

  BootstrapTest bootstrap_nested_test(const GrowthModel &model, const GrowthTargets &targets,
                                      const GrowthFitOptions &null, const GrowthEvaluation &null_optimum,
                                      const GrowthFitOptions &alternative, const GrowthEvaluation &alternative_optimum,
                                      const double observed, const BootstrapOptions &o)
  {
    if (targets.map_term())
      throw std::logic_error("bootstrap: a replicate cannot draw a measured map (no map term)");
    if (null.free_alpha || !alternative.free_alpha)
      throw std::logic_error("bootstrap: the alternative adds α to the null");
    dealii::Timer timer;
    BootstrapTest b;
    std::mt19937_64 random(o.seed);
    GrowthFitOptions n = replicate_options(null, o.local_evaluations),
                     a = replicate_options(alternative, o.local_evaluations);
    for (unsigned int k = 0; k < o.replicates; ++k)
      {
        const GrowthTargets y = draw_targets(targets, null_optimum.control, null_optimum.gsk101, random);
        n.starts = {search_point(null_optimum, false)};
        const GrowthFitResult fn = fit_growth(model, y, n, nullptr);
        const GrowthEvaluation &bn = fn.evaluations[fn.best];
        GrowthEvaluation from_null = bn;
        from_null.alpha = model.treated_mechanosensitivity();
        a.starts = {search_point(from_null, true), search_point(alternative_optimum, true)};
        const GrowthFitResult fa = fit_growth(model, y, a, nullptr);
        const double delta = bn.chi2 - fa.evaluations[fa.best].chi2;
        b.delta_chi2.push_back(delta);
        b.exceed += delta >= observed ? 1 : 0;
      }
    b.p_value = (1.0 + b.exceed) / (o.replicates + 1.0);
    b.seconds = timer.wall_time();
    return b;
  }
} // namespace jointcal
