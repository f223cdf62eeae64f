// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/PermeabilityFit.h"

#include "forward/ParameterFile.h"
#include "forward/indentation/SphericalIndentation.h"
#include "inverse/indentation/ContactPointEffect.h"
#include "inverse/indentation/CorrelatedNoise.h"
#include "inverse/indentation/PermeabilityProblem.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <optional>

namespace jointcal
{
  namespace
  {
    const char *const *const parameter_names = permeability_parameter_names;
    const char *const parameter_units[3] = {"um^2", "kPa", "kPa"};
    constexpr double water_viscosity = 8.9e-7; // [kPa·s] at 25 °C
    const double ln10 = std::log(10.0);

    // A refitted point of the profile: the blocks and the residual sum of squares.
    struct ProfileState
    {
      PermeabilityState point;
      double rss = 0;
    };

    ProfileState state_of(const PermeabilityProblem &p, double rss) { return {p.state(), rss}; }

    // Point i of n evenly spaced over [lo, hi] (the start scan and the profile grid).
    double grid_point(double lo, double hi, unsigned int n, unsigned int i) { return lo + (hi - lo) * i / (n - 1); }

    // Measured relaxation over the hold: 1 − (mean of its last tenth) / (mean around the peak).
    double hold_relaxation(const IndentationCurve &c)
    {
      const std::size_t n = c.time_s.size(), tail = std::max<std::size_t>(3, c.hold_samples() / 10);
      const std::size_t from = c.peak >= 2 ? c.peak - 2 : 0, to = std::min(n, c.peak + 3);
      const double peak = std::accumulate(c.force_nN.begin() + from, c.force_nN.begin() + to, 0.0) / (to - from);
      const double end = std::accumulate(c.force_nN.end() - tail, c.force_nN.end(), 0.0) / tail;
      return 1 - end / peak;
    }

    class Progress : public ceres::IterationCallback
    {
    public:
      Progress(const PermeabilityProblem &p, bool print, std::vector<IterationRecord> &log) : p_(p), print_(print), log_(log) {}
      ceres::CallbackReturnType operator()(const ceres::IterationSummary &s) override
      {
        log_.push_back({unsigned(s.iteration), s.cost, s.cumulative_time_in_seconds, {p_.theta[0], p_.theta[1], p_.theta[2]}});
        if (print_)
          std::fprintf(stderr, "  iteration %2d: objective %.6e, log10 K0 = %.4f, log10 mu = %.4f, log10 lambda = %.4f\n",
                       s.iteration, 2 * s.cost, p_.theta[0], p_.theta[1], p_.theta[2]);
        return ceres::SOLVER_CONTINUE;
      }

    private:
      const PermeabilityProblem &p_;
      bool print_;
      std::vector<IterationRecord> &log_;
    };

    std::string pieces_text(const std::vector<std::pair<double, double>> &pieces)
    {
      if (pieces.size() < 2)
        return "";
      std::string text = " in " + std::to_string(pieces.size()) + " pieces:";
      char piece[64];
      for (const auto &[a, b] : pieces)
        {
          std::snprintf(piece, sizeof piece, " [%.2f, %.2f]", a, b);
          text += piece;
        }
      return text;
    }

    // Delta-method interval of a derived quantity f with gradient g (in the free log10 parameters).
    ParameterEstimate derived(const std::string &name, const std::string &unit, double value, const Eigen::VectorXd &g,
                              const FitStatistics &s, bool log_scale)
    {
      ParameterEstimate e{name, unit, value, value, value, true, false, "covariance (delta method)"};
      for (Eigen::Index k = s.rank; k < s.directions.cols(); ++k)
        if (std::abs(g.dot(s.directions.col(k))) > 1e-6 * std::max(1.0, g.norm()))
          e.determined = false;
      if (!e.determined)
        {
          e.interval = "not determined";
          e.lower = -INFINITY, e.upper = INFINITY;
          return e;
        }
      const double h = s.t_quantile * std::sqrt(std::max(0.0, g.dot(s.covariance * g)));
      e.lower = log_scale ? value * std::pow(10.0, -h) : value - h;
      e.upper = log_scale ? value * std::pow(10.0, h) : value + h;
      return e;
    }
  } // namespace

  void PermeabilityFitOptions::validate() const
  {
    if (!(fd_step_log10 > 0 && fd_step_log10 < 1))
      throw InputError("option --fd-step: must lie in (0, 1) (log10 units)");
    if (free.empty() && !relaxes(solid))
      throw InputError("option --free: no parameter to fit (choose from K0, mu, lambda)");
    if (prony_terms < 1 || prony_terms > max_prony_terms)
      throw InputError("option --prony: 1 to " + std::to_string(max_prony_terms) + " terms");
    if (relaxes(solid) && model == IndentationModelKind::fe)
      throw InputError("option --model: the FE level has a poroelastic solid only; fit a viscous solid with "
                       "--fidelity closed-form");
    if (fit_contact && model == IndentationModelKind::fe)
      throw InputError("option --fit-contact: the FE level takes the contact point as prepared; fit it with "
                       "--fidelity closed-form");
    if (!drains(solid) && std::find(free.begin(), free.end(), "K0") != free.end())
      throw InputError("option --free: the viscoelastic model has no fluid, so no permeability K0 to fit");
    for (const auto &f : free)
      if (f != "K0" && f != "mu" && f != "lambda")
        throw InputError("option --free: unknown parameter '" + f + "' (known: K0, mu, lambda)");
    require_positive("option --loss-scale", loss_scale);
    for (unsigned int k = 0; k < 3; ++k)
      if (!(log10_bounds[k][0] < log10_bounds[k][1]))
        throw InputError(std::string("bounds of log10 ") + parameter_names[k] + ": lower must be below upper");
    if (profile_points == 1 || profile_points == 2)
      throw InputError("option --profile-points: 0 (no profile) or at least 3");
  }


  namespace
  {
    // The stages of fit_permeability, in order.

    void check_start(const std::vector<IndentationCurve> &curves, const MaterialParameters &start,
                     const PermeabilityFitOptions &o)
    {
      o.validate();
      start.validate();
      if (curves.empty())
        throw InputError("fit-permeability: no curves to fit");
      for (unsigned int k = 0; k < 3; ++k)
        {
          const double v = std::log10(k == 0 ? start.initial_permeability : k == 1 ? start.shear_modulus : start.lame_lambda);
          if (v < o.log10_bounds[k][0] || v > o.log10_bounds[k][1])
            throw InputError(std::string("start value of ") + parameter_names[k] + " lies outside its bounds");
        }
    }

    // Start from the best point of a coarse scan over log10 K0: the objective is not convex in it.
    void start_from_scan(PermeabilityProblem &p, const PermeabilityFitOptions &o)
    {
      const PermeabilityState initial = p.state();
      double best = INFINITY, best_value = initial.theta[0];
      for (unsigned int i = 0; i < o.scan_points; ++i)
        {
          const double v = grid_point(o.log10_bounds[0][0], o.log10_bounds[0][1], o.scan_points, i);
          const double rss = p.rss_at_log10_K0(v, initial, o);
          if (rss < best)
            best = rss, best_value = v;
        }
      p.set(initial);
      p.theta[0] = best_value;
      if (o.progress)
        std::fprintf(stderr, "  start scan over log10 K0 in [%g, %g]: best %.2f\n", o.log10_bounds[0][0],
                     o.log10_bounds[0][1], best_value);
    }

    // A viscous solid's start: the objective is not convex in its times either (a term started a
    // decade from its time fades to zero weight). The problem is solved from first times half a
    // decade apart across their bounds (further terms a decade apart, the last within the record),
    // each weight from 0.5, and the best is kept.
    void start_viscous_terms_from_scan(PermeabilityProblem &p, const PermeabilityFitOptions &o)
    {
      const std::size_t n = p.prony.size() / 2;
      if (n == 0)
        return;
      const PermeabilityState initial = p.state();
      const double lo = p.problem.GetParameterLowerBound(&p.prony[n], 0);
      const double hi = p.problem.GetParameterUpperBound(&p.prony[n], 0) - 1; // the record's length
      PermeabilityState best = initial;
      double best_rss = INFINITY;
      for (double first = lo + 0.5; first <= hi - double(n - 1) + 1e-9; first += 0.5)
        {
          PermeabilityState start = initial;
          for (std::size_t i = 0; i < n; ++i)
            start.prony[i] = 0.5, start.prony[n + i] = first + double(i);
          p.set(start);
          p.solve(o);
          Eigen::VectorXd r;
          p.evaluate(r, nullptr);
          if (r.squaredNorm() < best_rss)
            best_rss = r.squaredNorm(), best = p.state();
        }
      p.set(best);
      if (o.progress)
        std::fprintf(stderr, "  start scan over log10 tau_1 in [%.2f, %.2f]: best %.2f\n", lo + 0.5, hi - double(n - 1),
                     best.prony[n]);
    }

    // The profile of the residual sum of squares over log10 K0 across its bounds, the other free
    // blocks refitted at each point, and its 95 % confidence set, where it stays below
    // RSS_min + s² χ²₁(0.95), each end located by bisection between grid points. The set may have
    // several pieces: a normalised curve cannot tell a tissue that stays undrained from one that
    // drains early in the ramp. The problem is left at the optimum.
    struct K0Profile
    {
      std::vector<double> grid_log10_K0, grid_rss; // the grid alone
      ProfileLikelihood set;                       // the grid and the optimum
      double low = 0, high = 0;                    // the set's ends, the optimum included
      bool open_low = false, open_high = false;    // the set reaches a bound
    };

    K0Profile profile_log10_K0(PermeabilityProblem &p, const FitStatistics &s, const PermeabilityFitOptions &o)
    {
      const ProfileState best = state_of(p, s.rss);
      // Smooth by construction: the grid is swept outwards from the optimum, each point refitted
      // from its neighbour's optimum and from the global one, the better kept (the inner refit
      // has other minima when mu or lambda is free; with only peak factors it is convex).
      const bool two_starts = is_free(o, 1) || is_free(o, 2) || !p.prony.empty();
      auto profile_at = [&](double v, const ProfileState &neighbour) {
        ProfileState a = state_of(p, p.rss_at_log10_K0(v, neighbour.point, o));
        if (two_starts)
          {
            const ProfileState b = state_of(p, p.rss_at_log10_K0(v, best.point, o));
            if (b.rss < a.rss)
              a = b;
          }
        return a;
      };
      const double lo = o.log10_bounds[0][0], hi = o.log10_bounds[0][1];
      K0Profile r;
      std::vector<ProfileState> grid(o.profile_points);
      std::vector<double> &x = r.grid_log10_K0;
      unsigned int nearest = 0;
      for (unsigned int i = 0; i < o.profile_points; ++i)
        {
          x.push_back(grid_point(lo, hi, o.profile_points, i));
          if (std::abs(x[i] - best.point.theta[0]) < std::abs(x[nearest] - best.point.theta[0]))
            nearest = i;
        }
      for (unsigned int i = nearest; i < o.profile_points; ++i)
        grid[i] = profile_at(x[i], i == nearest ? best : grid[i - 1]);
      for (unsigned int i = nearest; i-- > 0;)
        grid[i] = profile_at(x[i], grid[i + 1]);
      for (const auto &g : grid)
        r.grid_rss.push_back(g.rss);

      // The optimum joins the grid, so that a valley narrower than the grid spacing is not missed.
      const std::size_t after = std::upper_bound(x.begin(), x.end(), best.point.theta[0]) - x.begin();
      std::vector<ProfileState> states = grid;
      states.insert(states.begin() + long(after), best);
      std::vector<double> xs = x, y = r.grid_rss;
      xs.insert(xs.begin() + long(after), best.point.theta[0]);
      y.insert(y.begin() + long(after), best.rss);
      auto bisect = [&](std::size_t inside, std::size_t outside, double threshold) {
        double in = xs[inside], out = xs[outside];
        for (unsigned int i = 0; i < 30 && std::abs(out - in) > 1e-4; ++i)
          {
            const double mid = 0.5 * (in + out);
            (profile_at(mid, states[inside]).rss > threshold ? out : in) = mid;
          }
        return 0.5 * (in + out);
      };
      r.set = profile_likelihood(xs, y, s.rss, s.residual_variance * chi_squared_95(1), bisect);
      r.low = std::min(r.set.lower(), best.point.theta[0]);
      r.high = std::max(r.set.upper(), best.point.theta[0]);
      r.open_low = r.low <= lo, r.open_high = r.high >= hi;
      p.set(best.point);
      return r;
    }

    // The free parameters' estimates: covariance intervals, or K0's profile set where the
    // linearised interval is not honest (an optimum at a bound, or not near-quadratic).
    std::vector<ParameterEstimate> free_estimates(const PermeabilityProblem &p, const FitStatistics &s,
                                                  const K0Profile *profile, const PermeabilityFitOptions &o)
    {
      std::vector<ParameterEstimate> estimates;
      unsigned int column = 0;
      for (unsigned int k = 0; k < 3; ++k)
        {
          if (!is_free(o, k))
            continue;
          const double v = p.theta[k], h = s.half_width(column);
          ParameterEstimate e{parameter_names[k], parameter_units[k], std::pow(10.0, v), std::pow(10.0, v - h),
                              std::pow(10.0, v + h), s.determined[column], false, "covariance"};
          e.at_bound = std::abs(v - o.log10_bounds[k][0]) < 1e-6 || std::abs(v - o.log10_bounds[k][1]) < 1e-6;
          if (!e.determined)
            e.interval = "not determined", e.lower = 0, e.upper = INFINITY;
          if (k == 0 && e.determined && profile)
            {
              const K0Profile &q = *profile;
              const double width_ratio = (q.high - q.low) / (2 * h);
              const bool pieces = q.set.pieces.size() > 1;
              if (e.at_bound || q.open_low || q.open_high || pieces || width_ratio < 0.5 || width_ratio > 2.0 ||
                  !std::isfinite(h))
                {
                  e.interval = std::string("profile") + (q.open_low ? ", reaches the lower bound" : "") +
                               (q.open_high ? ", reaches the upper bound" : "") + (pieces ? ", not connected" : "");
                  e.lower = std::pow(10.0, q.low);
                  e.upper = std::pow(10.0, q.high);
                }
            }
          estimates.push_back(e);
          ++column;
        }
      // The Prony terms: weights on the linear scale, times on the log scale; a time whose weight
      // sits at zero is not determined, whatever its covariance says.
      const unsigned int n = unsigned(p.prony.size() / 2);
      for (unsigned int j = 0; j < 2 * n; ++j, ++column)
        {
          const bool weight = j < n;
          const double v = p.prony[j], h = s.half_width(column);
          const std::string term = std::to_string(j % n + 1);
          ParameterEstimate e = weight ? ParameterEstimate{"w_" + term, "-", v, v - h, v + h, s.determined[column], false, "covariance"}
                                       : ParameterEstimate{"tau_" + term, "s", std::pow(10.0, v), std::pow(10.0, v - h),
                                                           std::pow(10.0, v + h), s.determined[column], false, "covariance"};
          e.at_bound = weight ? v <= 1e-9 : false;
          if (!weight && p.prony[j - n] <= 1e-9)
            e.determined = false;
          if (!e.determined)
            e.interval = "not determined", e.lower = weight ? -INFINITY : 0, e.upper = INFINITY;
          estimates.push_back(e);
        }
      return estimates;
    }

    // The gradient of a derived quantity in the free columns, from its derivatives by log10 K0, μ, λ
    // and by each Prony weight.
    Eigen::VectorXd free_gradient(const FitStatistics &s, const PermeabilityFitOptions &o, const double dK0,
                                  const double dmu, const double dlambda, const std::vector<double> &dw = {})
    {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(s.estimate.size());
      const double d[3] = {dK0, dmu, dlambda};
      Eigen::Index column = 0;
      for (unsigned int k = 0; k < 3; ++k)
        if (is_free(o, k))
          g(column++) = d[k];
      for (std::size_t i = 0; i < dw.size(); ++i)
        g(column + Eigen::Index(i)) = dw[i];
      return g;
    }

    // A viscous solid's G0 = μ (1 + Σ w_i) and g∞ = G∞/G0 = 1/(1 + Σ w_i) (M48), delta-method intervals.
    void add_viscous_estimates(std::vector<ParameterEstimate> &estimates, const MaterialParameters &m,
                               const PronySeries &prony, const FitStatistics &s, const PermeabilityFitOptions &o)
    {
      const std::size_t terms = prony.terms();
      if (terms == 0)
        return;
      const double sum = prony.instantaneous(), mu = m.shear_modulus;
      estimates.push_back(derived("G0", "kPa", mu * sum, free_gradient(s, o, 0, 1, 0, std::vector<double>(terms, 1 / (sum * ln10))), s, true));
      estimates.push_back(derived("g_inf = G_inf/G0", "-", 1 / sum, free_gradient(s, o, 0, 0, 0, std::vector<double>(terms, -1 / (sum * sum))), s, false));
    }

    // Derived quantities k = K0/μ_f, ν and D, with delta-method intervals in the free log10 parameters;
    // a solid that does not drain has ν alone.
    void add_derived_estimates(std::vector<ParameterEstimate> &estimates, const MaterialParameters &m,
                               const FitStatistics &s, const PermeabilityFitOptions &o)
    {
      auto gradient = [&](const double dK0, const double dmu, const double dlambda) {
        return free_gradient(s, o, dK0, dmu, dlambda);
      };
      const double mu = m.shear_modulus, lambda = m.lame_lambda, H = lambda + 2 * mu;
      const double dnu = ln10 * lambda * mu / (2 * std::pow(lambda + mu, 2));
      if (!drains(o.solid))
        {
          if (is_free(o, 1) || is_free(o, 2))
            estimates.push_back(derived("nu", "-", m.poisson_ratio(), gradient(0, -dnu, dnu), s, false));
          return;
        }
      ParameterEstimate k = estimates.front().name == "K0" ? estimates.front()
                                                           : derived("K0", "um^2", m.initial_permeability, gradient(1, 0, 0), s, true);
      k.name = "k = K0/mu_f", k.unit = "um^4/(nN s)";
      k.value /= m.fluid_viscosity, k.lower /= m.fluid_viscosity, k.upper /= m.fluid_viscosity;
      estimates.push_back(k);
      if (is_free(o, 0) && !is_free(o, 1) && !is_free(o, 2))
        {
          // D ∝ K0 when μ and λ are fixed: D has K0's interval, however that was found.
          ParameterEstimate d = estimates.front();
          const double f = m.consolidation_coefficient() / m.initial_permeability;
          d.name = "D = (lambda + 2 mu) K0/mu_f", d.unit = "um^2/s";
          d.value *= f, d.lower *= f, d.upper *= f;
          estimates.push_back(d);
          return;
        }
      estimates.push_back(derived("nu", "-", m.poisson_ratio(), gradient(0, -dnu, dnu), s, false));
      estimates.push_back(derived("D = (lambda + 2 mu) K0/mu_f", "um^2/s", m.consolidation_coefficient(),
                                  gradient(1, 2 * mu / H, lambda / H), s, true));
    }

    // Fitted curves with their measured relaxation; the largest |∂r/∂log10 K0| of any sample.
    std::vector<CurveFit> fitted_curves(const std::vector<IndentationCurve> &curves, const PermeabilityProblem &p,
                                        const Eigen::VectorXd &r, const Eigen::MatrixXd &J, bool K0_free,
                                        double &max_sensitivity)
    {
      std::vector<CurveFit> fits;
      std::size_t row = 0;
      for (std::size_t c = 0; c < curves.size(); ++c)
        {
          const IndentationCurve &curve = curves[c];
          CurveFit f{curve.name, {}, {}, {}, p.scales[c], hold_relaxation(curve), 0, NAN, NAN, NAN, NAN, curve.source, curve.format, curve.prepared, {}};
          for (std::size_t i = curve.contact; i < curve.time_s.size(); ++i, ++row)
            {
              const double data = curve.force_nN[i] / curve.peak_force_nN;
              f.time_s.push_back(curve.time_s[i]);
              f.data.push_back(data);
              f.model.push_back(data + r(Eigen::Index(row)));
              if (K0_free)
                max_sensitivity = std::max(max_sensitivity, std::abs(J(Eigen::Index(row), 0)));
            }
          fits.push_back(f);
        }
      return fits;
    }

    // What the detected contact points add to the uncertainty: per curve, and a warning where it
    // exceeds the statistical half-width.
    void add_contact_point_effect(PermeabilityFitResult &result, const std::vector<IndentationCurve> &curves,
                                  const PermeabilityProblem &p, const Eigen::VectorXd &r, const Eigen::MatrixXd &J,
                                  const PermeabilityFitOptions &o)
    {
      if (o.fit_contact) // the contact's uncertainty is in the covariance
        return;
      const FitStatistics &s = result.statistics;
      const std::vector<std::vector<double>> effect = contact_point_effect(curves, p, r, J, result.material, o);
      for (std::size_t c = 0; c < curves.size(); ++c)
        {
          result.curves[c].contact_effect_log10 = effect[c];
          for (std::size_t k = 0; k < effect[c].size(); ++k)
            if (std::abs(effect[c][k]) > s.half_width(Eigen::Index(k)))
              {
                char w[400];
                std::snprintf(w, sizeof w,
                              "curve %s: the contact point's uncertainty (+-%.2g um, baseline +-%.2g uN, 95 %%) moves %s by "
                              "+-%.2g%s, more than its statistical 95 %% half-width (%.2g%s), which covers the force noise only",
                              curves[c].name.c_str(), curves[c].prepared.contact_estimate->uncertainty_um,
                              1e-3 * curves[c].prepared.contact_estimate->baseline_uncertainty_nN, p.free_names[k].c_str(),
                              effect[c][k], column_unit(p.free_names[k]).c_str(), s.half_width(Eigen::Index(k)),
                              column_unit(p.free_names[k]).c_str());
                result.warnings.push_back(w);
              }
        }
    }

    // The residuals (model − data) of each curve, in time order.
    std::vector<std::vector<double>> residuals_by_curve(const std::vector<IndentationCurve> &curves, const Eigen::VectorXd &r)
    {
      std::vector<std::vector<double>> e;
      Eigen::Index row = 0;
      for (const auto &c : curves)
        {
          e.emplace_back(r.data() + row, r.data() + row + Eigen::Index(c.fitted_samples()));
          row += Eigen::Index(c.fitted_samples());
        }
      return e;
    }

    // Lag-1 autocorrelation of each curve's residuals: near 0 for noise, near 1 when the model misses the shape.
    void warn_of_correlated_residuals(PermeabilityFitResult &result, const std::vector<std::vector<double>> &residuals)
    {
      for (std::size_t c = 0; c < result.curves.size(); ++c)
        {
          CurveFit &f = result.curves[c];
          f.lag1_autocorrelation = ar1_noise({residuals[c]}).rho;
          if (f.lag1_autocorrelation > 0.5)
            {
              char w[400];
              std::snprintf(w, sizeof w,
                            "curve %s: the residuals are correlated (lag-1 autocorrelation %.2f): the model misses the "
                            "curve's shape; the intervals admit it as AR(1) noise (widened x%.3g against independent "
                            "noise), which a model error need not be",
                            f.name.c_str(), f.lag1_autocorrelation, std::sqrt(result.noise.variance_factor()));
              result.warnings.push_back(w);
            }
        }
    }

    void warn_of_rank_deficiency(PermeabilityFitResult &result, const PermeabilityFitOptions &o)
    {
      const FitStatistics &s = result.statistics;
      if (s.rank == s.estimate.size())
        return;
      std::string w = "rank-deficient fit: the curves determine " + std::to_string(s.rank) + " of " +
                      std::to_string(s.estimate.size()) + " free parameters; undetermined direction:";
      for (const auto &u : result.undetermined)
        w += " [" + u + "]";
      if (!o.absolute_force)
        w += "; peak-normalised curves determine only nu and D = (lambda + 2 mu) K0/mu_f, fit absolute forces "
             "(--absolute) to determine mu";
      result.warnings.push_back(w);
    }

    // How well the curves identify K0, against the noise and against the model's own accuracy; K0's
    // interval widened by the shift a model error would cause.
    void assess_K0(PermeabilityFitResult &result, const K0Profile *profile, const PermeabilityFitOptions &o)
    {
      ParameterEstimate &k = result.estimates.front();
      const double decades = std::log10(k.upper / k.lower);
      // Weak: a set wider than a decade, open at a bound or in pieces (a profile interval alone, as where
      // a Prony weight sits at its bound, is not).
      const bool open_low = profile && profile->open_low, open_high = profile && profile->open_high;
      if (decades > 1.0 || open_low || open_high || (profile && profile->set.pieces.size() > 1))
        {
          double relaxation = 0;
          for (const auto &f : result.curves)
            relaxation = std::max(relaxation, f.hold_relaxation);
          char w[512];
          std::snprintf(w, sizeof w,
                        "K0 is weakly identified by these curves: the 95 %% confidence set of log10 K0 spans [%.2f, %.2f]%s%s "
                        "(%.1f decades)%s; the measured hold relaxes by %.2g %% of the peak and the model curve moves by "
                        "at most %.2g %% of the peak per decade of K0, against an RMS residual of %.2g %%",
                        std::log10(k.lower), std::log10(k.upper), open_low ? ", reaching the lower bound" : "",
                        open_high ? ", reaching the upper bound" : "", decades,
                        pieces_text(profile ? profile->set.pieces : std::vector<std::pair<double, double>>{}).c_str(),
                        100 * relaxation, 100 * result.max_sensitivity, 100 * result.rms_residual);
          result.warnings.push_back(w);
        }
      if (k.at_bound)
        result.warnings.push_back("the K0 estimate lies at its bound: the reported interval is the profile's");
      // The interval covers the noise only; a model error shifts K0 by (error)/(sensitivity).
      const double accuracy = o.model_accuracy > 0 ? o.model_accuracy : (o.model == IndentationModelKind::fe ? 0.005 : 0.02);
      const double shift = result.max_sensitivity > 0 ? accuracy / result.max_sensitivity : INFINITY;
      k.lower_with_model = k.lower * std::pow(10.0, -shift);
      k.upper_with_model = k.upper * std::pow(10.0, shift);
      if (shift > std::max(0.3, 0.5 * decades))
        {
          char w[480];
          std::snprintf(w, sizeof w,
                        "K0 is weakly identified: the curve moves by at most %.2g %% of the peak per decade of K0, so a "
                        "model error of %.2g %% of the peak (the %s model's accuracy) moves log10 K0 by about %.2g "
                        "decades, more than its statistical interval (%.2g decades)",
                        100 * result.max_sensitivity, 100 * accuracy, word(indentation_models(), o.model).c_str(), shift, decades);
          result.warnings.push_back(w);
        }
    }

    // What the curves can tell of each viscous term, and where the separable approximation fails:
    // a time beyond the longest hold, a weight at zero, and (poroviscoelastic) a time within a decade
    // of the poroelastic time a²/D of the deepest contact.
    void assess_viscous_terms(PermeabilityFitResult &result, const std::vector<IndentationCurve> &curves)
    {
      const PronySeries &g = result.prony;
      double hold = 0, contact_area = 0; // the longest hold [s] and the largest a² = R h [µm²]
      for (const auto &c : curves)
        {
          hold = std::max(hold, c.time_s.back() - c.peak_time_s);
          contact_area = std::max(contact_area, c.metadata.indenter_radius_um * c.peak_depth_um);
        }
      const double poroelastic_time = contact_area / result.material.consolidation_coefficient();
      char w[480];
      for (unsigned int i = 0; i < g.terms(); ++i)
        {
          if (g.weight[i] <= 1e-9)
            {
              std::snprintf(w, sizeof w,
                            "viscous term %u: its weight is zero (at its bound): the curves show no relaxation of the "
                            "solid that this term would carry, and its time tau_%u is not determined", i + 1, i + 1);
              result.warnings.push_back(w);
              continue;
            }
          if (g.tau_s[i] > hold)
            {
              std::snprintf(w, sizeof w,
                            "viscous term %u: tau_%u = %.3g s exceeds the longest hold (%.3g s): a hold shorter than a "
                            "relaxation time cannot determine it; its interval and G_inf rest on the curve's start of "
                            "that decay only", i + 1, i + 1, g.tau_s[i], hold);
              result.warnings.push_back(w);
            }
          if (drains(result.solid) && std::abs(std::log10(g.tau_s[i] / poroelastic_time)) < 1)
            {
              std::snprintf(w, sizeof w,
                            "viscous term %u: tau_%u = %.3g s lies within a decade of the poroelastic time a^2/D = %.3g s: "
                            "the separable poroviscoelastic form assumes the two apart, and K0 and tau_%u trade off here "
                            "(a finite-element poroviscoelastic model, exact there, is not yet built)",
                            i + 1, i + 1, g.tau_s[i], poroelastic_time, i + 1);
              result.warnings.push_back(w);
            }
        }
    }

    void warn_of_viscosity(PermeabilityFitResult &result)
    {
      const MaterialParameters &m = result.material;
      const double ratio = m.fluid_viscosity / water_viscosity;
      if (ratio <= 10 && ratio >= 0.1)
        return;
      char w[384];
      std::snprintf(w, sizeof w,
                    "assumed fluid viscosity mu_f = %.3g kPa s is %.2g x water's at 25 C (8.9e-7 kPa s): the data "
                    "determine only k = K0/mu_f, and K0 is reported for that mu_f",
                    m.fluid_viscosity, ratio);
      result.warnings.push_back(w);
    }
  } // namespace

  ModelEvidence model_evidence(const PermeabilityFitResult &r, const std::string &model)
  {
    ModelEvidence e = model_evidence(model, unsigned(r.statistics.names.size()), r.rms_residual, r.noise);
    for (const auto &k : r.estimates)
      if (k.name == "K0")
        e.K0 = k.value, e.K0_lower = k.lower, e.K0_upper = k.upper;
    return e;
  }

  PermeabilityFitResult fit_permeability(const std::vector<IndentationCurve> &curves, const MaterialParameters &start,
                                         const PermeabilityFitOptions &o)
  {
    check_start(curves, start, o);
    const auto clock = std::chrono::steady_clock::now();
    PermeabilityFitResult result;
    PermeabilityProblem p(curves, start, o);
    const bool K0_free = is_free(o, 0);
    if (K0_free && o.scan_points > 1)
      start_from_scan(p, o);
    start_viscous_terms_from_scan(p, o);

    Progress progress(p, o.progress, result.iterations);
    const ceres::Solver::Summary summary = p.solve(o, &progress);
    result.termination = summary.message;
    result.converged = summary.termination_type == ceres::CONVERGENCE;
    result.evaluations = unsigned(summary.num_residual_evaluations);

    // The uncertainty at the optimum, and what the curves determine.
    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    p.evaluate(r, &J);
    Eigen::VectorXd estimate(Eigen::Index(p.free.size()));
    for (std::size_t k = 0; k < p.free.size(); ++k)
      estimate(Eigen::Index(k)) = *p.free[k];
    FitStatistics &s = result.statistics = fit_statistics(J, r, estimate, p.free_names);
    result.rms_residual = std::sqrt(s.rss / s.observations);
    // Residuals a model leaves along a curve are correlated: the intervals and the profile's
    // threshold take the AR(1) noise's long-run variance (M52), not the independent s².
    const std::vector<std::vector<double>> residuals = residuals_by_curve(curves, r);
    result.noise = ar1_noise(residuals);
    s.scale_variance(result.noise.variance_factor());
    for (unsigned int k = 0; k < s.rank; ++k)
      result.determined.push_back(s.combination(k));
    for (Eigen::Index k = s.rank; k < estimate.size(); ++k)
      result.undetermined.push_back(s.combination(unsigned(k)));
    MaterialParameters &m = result.material = start;
    m.initial_permeability = std::pow(10.0, p.theta[0]);
    m.shear_modulus = std::pow(10.0, p.theta[1]);
    m.lame_lambda = std::pow(10.0, p.theta[2]);

    std::optional<K0Profile> profile;
    if (K0_free && o.profile_points > 0)
      {
        profile = profile_log10_K0(p, s, o);
        result.profile_log10_K0 = profile->grid_log10_K0, result.profile_rss = profile->grid_rss;
        result.profile = profile->set;
        result.profile_shape = profile->set.shape("log10 K0", s.residual_variance, "residual variances");
      }
    result.estimates = free_estimates(p, s, profile ? &*profile : nullptr, o);
    result.solid = o.solid;
    result.prony = p.prony_series();
    add_derived_estimates(result.estimates, m, s, o);
    add_viscous_estimates(result.estimates, m, result.prony, s, o);
    result.curves = fitted_curves(curves, p, r, J, K0_free, result.max_sensitivity);
    for (std::size_t c = 0; c < p.contact_shifts.size(); ++c)
      {
        const Eigen::Index column = Eigen::Index(p.parameter_columns() + c);
        result.curves[c].fitted_contact_um = curves[c].prepared.contact_shift_um + p.contact_shifts[c];
        result.curves[c].fitted_contact_half_width_um = s.half_width(column);
        const double uN = 1e-3 * curves[c].peak_force_nN; // the offset's unit, the measured peak, in µN
        const Eigen::Index offset = column + Eigen::Index(p.contact_shifts.size());
        result.curves[c].fitted_baseline_offset_uN = uN * p.baseline_offsets[c];
        result.curves[c].fitted_baseline_half_width_uN = uN * s.half_width(offset);
      }

    // What the user must know.
    add_contact_point_effect(result, curves, p, r, J, o);
    warn_of_correlated_residuals(result, residuals);
    if (!result.converged)
      result.warnings.push_back("the optimizer did not converge: " + summary.message);
    warn_of_rank_deficiency(result, o);
    if (K0_free)
      assess_K0(result, profile ? &*profile : nullptr, o);
    assess_viscous_terms(result, curves);
    if (drains(o.solid))
      warn_of_viscosity(result);

    for (const auto &cache : p.caches)
      for (const auto &e : cache->evaluations())
        {
          result.fe_solves.push_back({{e.log10_parameters[0], e.log10_parameters[1], e.log10_parameters[2], e.seconds}});
          result.resumed_solves += e.resumed;
        }
    if (!p.caches.empty())
      result.evaluations = unsigned(result.fe_solves.size());
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
    return result;
  }

  std::string solid_model_name(const PermeabilityFitOptions &o)
  {
    return word(solid_models(), o.solid) + (relaxes(o.solid) ? " (" + std::to_string(o.prony_terms) + " Prony term" +
                                                                  (o.prony_terms == 1 ? ")" : "s)")
                                                            : std::string());
  }

  ComparedFits fit_and_compare(const std::vector<IndentationCurve> &curves, const MaterialParameters &start,
                               const std::vector<PermeabilityFitOptions> &options,
                               const std::function<void(std::size_t, const PermeabilityFitResult &)> &fitted)
  {
    ComparedFits c;
    for (std::size_t i = 0; i < options.size(); ++i)
      {
        c.fits.push_back(fit_permeability(curves, start, options[i]));
        c.evidence.push_back(model_evidence(c.fits.back(), solid_model_name(options[i])));
        if (fitted)
          fitted(i, c.fits.back());
      }
    if (options.size() > 1)
      {
        c.chosen = choose_model(c.evidence);
        c.fits[c.chosen].comparison = c.evidence;
      }
    return c;
  }
} // namespace jointcal
