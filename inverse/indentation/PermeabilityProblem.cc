// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/PermeabilityProblem.h"

#include <algorithm>
#include <cmath>

namespace jointcal
{
  const char *const permeability_parameter_names[3] = {"K0", "mu", "lambda"};

  bool is_free(const PermeabilityFitOptions &o, const unsigned int k)
  {
    return std::find(o.free.begin(), o.free.end(), permeability_parameter_names[k]) != o.free.end();
  }

  namespace
  {
    // A viscous solid's start: weights 0.5, times spread geometrically between a few sample
    // intervals and the longest hold; the bounds of log10 τ: one sample interval to ten records.
    struct PronyRange
    {
      double log10_tau_min = 0, log10_tau_max = 0;
    };
    PronyRange prony_range(const std::vector<IndentationCurve> &curves)
    {
      double dt = INFINITY, record = 0;
      for (const auto &c : curves)
        {
          for (std::size_t i = c.contact + 1; i < c.time_s.size(); ++i)
            dt = std::min(dt, c.time_s[i] - c.time_s[i - 1]);
          record = std::max(record, c.time_s.back() - c.contact_time_s);
        }
      return {std::log10(std::max(dt, 1e-6)), std::log10(10 * std::max(record, 1e-6))};
    }

    ceres::Problem::Options problem_options(ceres::EvaluationCallback *callback)
    {
      ceres::Problem::Options options;
      options.evaluation_callback = callback;
      return options;
    }
  } // namespace

  PermeabilityProblem::PermeabilityProblem(const std::vector<IndentationCurve> &curves, const MaterialParameters &m,
                                           const PermeabilityFitOptions &o)
    : theta{std::log10(m.initial_permeability), std::log10(m.shear_modulus), std::log10(m.lame_lambda)}
    , scales(curves.size(), 1.0), contact_shifts(o.fit_contact ? curves.size() : 0, 0.0)
    , baseline_offsets(contact_shifts.size(), 0.0), problem(problem_options(o.model == IndentationModelKind::fe ? nullptr : &peaks)), rule(o.quadrature_points)
  {
    const bool fe = o.model == IndentationModelKind::fe;
    const unsigned int terms = relaxes(o.solid) ? o.prony_terms : 0;
    const PronyRange range = prony_range(curves);
    for (unsigned int i = 0; i < terms; ++i)
      prony.push_back(0.5);
    for (unsigned int i = 0; i < terms; ++i)
      prony.push_back(range.log10_tau_min + 1 + (range.log10_tau_max - 2 - range.log10_tau_min) * (i + 1) / (terms + 1));
    if (fe && !o.journal.empty())
      journal = std::make_unique<EvaluationJournal>(o.journal, fe_journal_inputs(curves, m, o.fe), o.resume);
    if (fe)
      fe_solves = std::make_unique<JournaledCache>(journal.get(), FeCurveCache::record_key());
    for (std::size_t c = 0; c < curves.size(); ++c)
      {
        if (fe)
          caches.push_back(std::make_unique<FeCurveCache>(curves[c], m, o.fe, o.progress, *fe_solves, c));
        const ClosedFormPeaks::Peak *peak = fe ? nullptr : &peaks.add(curves[c], m.fluid_viscosity, o.solid, rule);
        for (std::size_t i = curves[c].contact; i < curves[c].time_s.size(); ++i)
          {
            ceres::CostFunction *cost =
              fe ? static_cast<ceres::CostFunction *>(
                     new FeSampleResidual(curves[c], i, *caches.back(), o.absolute_force, o.fd_step_log10))
                 : new ClosedFormResidual(curves[c], i, m.fluid_viscosity, o.absolute_force, o.solid, rule, *peak);
            ceres::LossFunction *loss = nullptr;
            if (o.loss == RobustLoss::huber)
              loss = new ceres::HuberLoss(o.loss_scale);
            else if (o.loss == RobustLoss::cauchy)
              loss = new ceres::CauchyLoss(o.loss_scale);
            std::vector<double *> blocks = {&theta[0], &theta[1], &theta[2], &scales[c]};
            for (double &x : prony)
              blocks.push_back(&x);
            if (o.fit_contact)
              blocks.push_back(&contact_shifts[c]), blocks.push_back(&baseline_offsets[c]);
            problem.AddResidualBlock(cost, loss, blocks);
          }
      }
    for (unsigned int k = 0; k < 3; ++k)
      {
        problem.SetParameterLowerBound(&theta[k], 0, o.log10_bounds[k][0]);
        problem.SetParameterUpperBound(&theta[k], 0, o.log10_bounds[k][1]);
        if (!is_free(o, k))
          problem.SetParameterBlockConstant(&theta[k]);
        else
          {
            free.push_back(&theta[k]);
            free_names.push_back(std::string("log10_") + permeability_parameter_names[k]);
          }
      }
    for (unsigned int i = 0; i < 2 * terms; ++i)
      {
        const bool weight = i < terms;
        problem.SetParameterLowerBound(&prony[i], 0, weight ? 0.0 : range.log10_tau_min);
        problem.SetParameterUpperBound(&prony[i], 0, weight ? 1e3 : range.log10_tau_max);
        free.push_back(&prony[i]);
        free_names.push_back((weight ? "w_" : "log10_tau_") + std::to_string(i % terms + 1));
      }
    // A fitted contact moves within a fifth of the hold depth of the prepared one, its baseline
    // within a twentieth of the peak force of the subtracted one.
    for (std::size_t c = 0; c < contact_shifts.size(); ++c)
      {
        problem.SetParameterLowerBound(&contact_shifts[c], 0, -0.2 * curves[c].peak_depth_um);
        problem.SetParameterUpperBound(&contact_shifts[c], 0, 0.2 * curves[c].peak_depth_um);
        free.push_back(&contact_shifts[c]);
        free_names.push_back("contact_shift_um[" + curves[c].name + "]");
      }
    for (std::size_t c = 0; c < baseline_offsets.size(); ++c)
      {
        problem.SetParameterLowerBound(&baseline_offsets[c], 0, -0.05);
        problem.SetParameterUpperBound(&baseline_offsets[c], 0, 0.05);
        free.push_back(&baseline_offsets[c]);
        free_names.push_back("baseline_offset[" + curves[c].name + "]");
      }
    scales_fixed = o.absolute_force;
    for (std::size_t c = 0; c < curves.size(); ++c)
      if (o.absolute_force)
        problem.SetParameterBlockConstant(&scales[c]);
      else
        {
          problem.SetParameterLowerBound(&scales[c], 0, 0.5);
          problem.SetParameterUpperBound(&scales[c], 0, 2.0);
          free.push_back(&scales[c]);
          free_names.push_back("peak_factor[" + curves[c].name + "]");
        }
  }

  ceres::Solver::Summary PermeabilityProblem::solve(const PermeabilityFitOptions &o, ceres::IterationCallback *callback)
  {
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = int(o.max_iterations);
    // FE: forward-difference Jacobians make the last iterations converge only linearly, in steps
    // far below any interval. Stop at steps under 1e-4 of |x| (≈ 3e-4 decades, 0.07 % of K0) or
    // relative cost changes under 1e-6, so that FE solves are not spent on them.
    const bool fe = !caches.empty();
    options.function_tolerance = fe ? 1e-6 : 1e-12;
    options.gradient_tolerance = fe ? 1e-10 : 1e-14;
    options.parameter_tolerance = fe ? 1e-4 : 1e-10;
    options.num_threads = int(o.threads);
    options.logging_type = ceres::SILENT;
    if (callback)
      {
        options.callbacks.push_back(callback);
        options.update_state_every_iteration = true;
      }
    ceres::Solver::Summary summary;
    if (problem.NumParameterBlocks() > 0 && !free.empty())
      ceres::Solve(options, &problem, &summary);
    return summary;
  }

  PermeabilityState PermeabilityProblem::state() const
  {
    return {{{theta[0], theta[1], theta[2]}}, prony, scales, contact_shifts, baseline_offsets};
  }

  void PermeabilityProblem::set(const PermeabilityState &s)
  {
    std::copy(s.theta.begin(), s.theta.end(), theta);
    std::copy(s.prony.begin(), s.prony.end(), prony.begin()); // in place: Ceres holds the addresses
    std::copy(s.scales.begin(), s.scales.end(), scales.begin());
    std::copy(s.contact_shifts.begin(), s.contact_shifts.end(), contact_shifts.begin());
    std::copy(s.baseline_offsets.begin(), s.baseline_offsets.end(), baseline_offsets.begin());
  }

  PronySeries PermeabilityProblem::prony_series() const
  {
    PronySeries p;
    const std::size_t n = prony.size() / 2;
    for (std::size_t i = 0; i < n; ++i)
      p.weight.push_back(prony[i]), p.tau_s.push_back(std::pow(10.0, prony[n + i]));
    return p;
  }

  double PermeabilityProblem::rss_at_log10_K0(const double value, const PermeabilityState &start,
                                              const PermeabilityFitOptions &o)
  {
    set(start);
    theta[0] = value;
    const bool was_free = !problem.IsParameterBlockConstant(&theta[0]);
    problem.SetParameterBlockConstant(&theta[0]);
    std::vector<double *> others;
    for (double *b : free)
      if (b != &theta[0])
        others.push_back(b);
    std::swap(free, others);
    solve(o);
    Eigen::VectorXd r;
    evaluate(r, nullptr);
    std::swap(free, others);
    if (was_free)
      problem.SetParameterBlockVariable(&theta[0]);
    return r.squaredNorm();
  }

  void PermeabilityProblem::evaluate(Eigen::VectorXd &r, Eigen::MatrixXd *J)
  {
    ceres::Problem::EvaluateOptions e;
    e.apply_loss_function = false;
    e.parameter_blocks = free;
    std::vector<double> residuals;
    ceres::CRSMatrix crs;
    problem.Evaluate(e, nullptr, &residuals, nullptr, J ? &crs : nullptr);
    r = Eigen::Map<Eigen::VectorXd>(residuals.data(), Eigen::Index(residuals.size()));
    if (J)
      {
        *J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
        for (int row = 0; row < crs.num_rows; ++row)
          for (int k = crs.rows[row]; k < crs.rows[row + 1]; ++k)
            (*J)(row, crs.cols[k]) = crs.values[k];
      }
  }
} // namespace jointcal
