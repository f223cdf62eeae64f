// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/LoadFit.h"

#include "forward/ParameterFile.h"
#include "inverse/FitStatistics.h"
#include "inverse/NloptStage.h"

#include <deal.II/base/timer.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

namespace jointcal
{
  std::vector<FreeLoadParameter> free_load_parameters(const std::vector<std::string> &names,
                                                      const HumerusLoading &configured)
  {
    std::vector<FreeLoadParameter> free;
    bool kb = false, km = false;
    for (const std::string &name : names)
      {
        if (name == "alpha") // the growth fit's own (GrowthFitOptions::free_alpha)
          continue;
        if (name == "k_b" || name == "k_m")
          {
            bool &seen = name == "k_b" ? kb : km;
            if (seen)
              throw InputError("option --free: '" + name + "' is named twice");
            seen = true;
            continue;
          }
        try
          {
            const LoadParameter &p = load_parameter(name);
            for (const auto &f : free)
              if (f.parameter == &p)
                throw InputError("'" + name + "' is named twice");
            const auto [lower, upper] = p.range(configured);
            free.push_back({&p, lower, upper});
          }
        catch (const InputError &e)
          {
            throw InputError(std::string("option --free: ") + e.what());
          }
      }
    if (!kb || !km)
      throw InputError("option --free: the growth rates k_b and k_m are always free; name them first, then alpha "
                       "and load parameters (e.g. --free k_b,k_m,alpha,radius_azimuth)");
    for (const auto &f : free) // the search starts there, and the test of the added parameters needs it inside
      check_within_anatomy(*f.parameter, f.parameter->of(configured), configured);
    return free;
  }

  void LoadFitOptions::validate() const
  {
    if (free.empty())
      throw InputError("option --free: no load parameter is free");
    if (global_evaluations + local_evaluations == 0)
      throw InputError("option --load-evaluations: the load search needs at least one evaluation");
    if (profile_points == 1)
      throw InputError("option --load-profile-points: 0 (none) or at least 2");
  }

  unsigned int LoadFitOptions::budget() const
  {
    const unsigned int per_point = free.size() == 1 ? 1 : profile_evaluations;
    return 1 + global_evaluations + local_evaluations + unsigned(free.size()) * profile_points * per_point;
  }

  namespace
  {
    // The step below which a search stops, in the parameter's unit.
    double resolution(const LoadParameter &p)
    {
      switch (p.kind)
        {
          case LoadParameter::Kind::angle: return 0.5;           // deg
          case LoadParameter::Kind::angular_radius: return 0.005; // rad
          case LoadParameter::Kind::ratio: return 0.01;          // -
          case LoadParameter::Kind::height:
          case LoadParameter::Kind::size: return 1;               // µm
          case LoadParameter::Kind::pressure:
          case LoadParameter::Kind::traction: break;
        }
      return 0.1; // kPa
    }

    // Every loading the fit asks for, scored by the least χ² over the rates at it. A loading seen
    // before is not scored again; one that cannot be scored (a cycle fails at an extreme load) is
    // reported and given a penalty the search avoids.
    class LoadSearch
    {
    public:
      LoadSearch(const HumerusLoading &configured, const ModelAtLoading &model_at, const GrowthTargets &targets,
                 const GrowthFitOptions &rates, const LoadFitOptions &o, EvaluationJournal *journal, LoadFitResult &r)
        : configured_(configured), model_at_(model_at), targets_(targets), rates_(rates), o_(o), journal_(journal), r_(r)
      {
        rates_.map_points = 0, rates_.profile_points = 0, rates_.progress = false;
      }

      HumerusLoading loading(const std::vector<double> &values) const
      {
        HumerusLoading l = configured_;
        for (std::size_t k = 0; k < values.size(); ++k)
          o_.free[k].parameter->set(l, values[k]);
        return l;
      }

      double operator()(std::vector<double> values, const std::string &stage)
      {
        for (std::size_t k = 0; k < values.size(); ++k)
          values[k] = on_grid(k, values[k]);
        const auto seen = seen_.find(values);
        if (seen != seen_.end())
          return score(r_.evaluations[seen->second]);
        LoadEvaluation e;
        e.values = values, e.stage = stage;
        dealii::Timer timer;
        try
          {
            const HumerusLoading l = loading(values);
            GrowthModel model = model_at_(l, e.cycles_run);
            const GrowthFitResult f = fit_growth(model, targets_, rates_, journal_, key(l));
            const GrowthEvaluation &b = f.evaluations[f.best];
            e.chi2 = b.chi2, e.log10_kb = b.log10_kb, e.log10_km = b.log10_km, e.map = b.map;
            if (r_.evaluations.empty())
              configured_model_.emplace(std::move(model));
            else if (!best_chi2_ || e.chi2 < *best_chi2_)
              best_model_.emplace(std::move(model)), best_values_ = values;
            if (!best_chi2_ || e.chi2 < *best_chi2_)
              best_chi2_ = e.chi2;
          }
        catch (const std::exception &x) // InputError, SolverFailure: the cycles or every shape failed
          {
            e.error = x.what();
            std::fprintf(stderr, "loading %zu (%s) failed: %s\n", r_.evaluations.size() + 1, stage.c_str(), x.what());
          }
        e.seconds = timer.wall_time();
        if (o_.progress)
          print(e);
        seen_[values] = r_.evaluations.size();
        r_.evaluations.push_back(e);
        return score(e);
      }

      // The full rate fit (with the map and profiles asked for) at the configured or the best loading.
      GrowthFitResult rate_fit(const bool configured) const
      {
        GrowthFitOptions full = rates_full_;
        full.progress = false;
        const HumerusLoading l = configured ? configured_ : loading(best_values_);
        return fit_growth(configured || !best_model_ ? *configured_model_ : *best_model_, targets_, full, journal_, key(l));
      }
      void set_full_options(const GrowthFitOptions &o) { rates_full_ = o; }

      // Free parameter k's value v on a grid of 1e-9 of its range through its configured value: a
      // local search's start, which NLopt rescales, is then the point the global stage scored (and
      // its cycles are found in the journal by their loading). The grid point nearest v within the
      // range: a bound that is no grid point is not stepped over.
      double on_grid(const std::size_t k, const double v) const
      {
        const FreeLoadParameter &f = o_.free[k];
        const double step = 1e-9 * (f.upper - f.lower), origin = f.parameter->of(configured_);
        const double n = std::clamp(std::round((v - origin) / step), std::ceil((f.lower - origin) / step),
                                    std::floor((f.upper - origin) / step));
        return std::clamp(origin + n * step, f.lower, f.upper); // the product's last bit may overstep
      }
      bool configured_scored() const { return configured_model_.has_value(); }

    private:
      static nlohmann::json key(const HumerusLoading &l) { return {{"loading", loading_values(l)}}; }

      double score(const LoadEvaluation &e)
      {
        if (e.error.empty())
          {
            worst_ = std::max(worst_, e.chi2);
            return e.chi2;
          }
        return 10 * std::max(worst_, 1e3);
      }

      void print(const LoadEvaluation &e) const
      {
        std::printf("  loading %zu (%s):", r_.evaluations.size() + 1, e.stage.c_str());
        for (std::size_t k = 0; k < e.values.size(); ++k)
          std::printf(" %s = %.4g %s", o_.free[k].parameter->name.c_str(), e.values[k], o_.free[k].parameter->unit());
        if (e.error.empty())
          std::printf(": chi2 = %.5g at k_b = %.4g 1/s, k_m = %.4g 1/(kPa s) (%u cycles, %.1f s)\n", e.chi2,
                      std::pow(10.0, e.log10_kb), std::pow(10.0, e.log10_km), e.cycles_run, e.seconds);
        else
          std::printf(": failed (%.1f s)\n", e.seconds);
        std::fflush(stdout);
      }

      const HumerusLoading &configured_;
      const ModelAtLoading &model_at_;
      const GrowthTargets &targets_;
      GrowthFitOptions rates_, rates_full_;
      const LoadFitOptions &o_;
      EvaluationJournal *journal_;
      LoadFitResult &r_;
      std::map<std::vector<double>, std::size_t> seen_;
      std::optional<GrowthModel> configured_model_, best_model_; // kept for the full rate fits
      std::optional<double> best_chi2_;
      std::vector<double> best_values_;
      double worst_ = 0;
    };

    struct Stage
    {
      LoadSearch *search;
      std::string name;
      int held = -1;      // a profile: the index of the parameter held at `value`; the others move
      double value = 0;
    };

    double objective(unsigned n, const double *x, double *, void *data)
    {
      const Stage &s = *static_cast<Stage *>(data);
      std::vector<double> values(x, x + n);
      if (s.held >= 0)
        values.insert(values.begin() + s.held, s.value);
      return (*s.search)(values, s.name);
    }

    std::string run(nlopt::opt &opt, std::vector<double> &x, Stage &stage, const std::vector<double> &tolerance)
    {
      return run_nlopt_stage(opt, x, objective, &stage, tolerance);
    }

    std::size_t best_of(const std::vector<LoadEvaluation> &e)
    {
      std::size_t b = 0;
      for (std::size_t k = 0; k < e.size(); ++k)
        if (e[k].error.empty() && (!e[b].error.empty() || e[k].chi2 < e[b].chi2))
          b = k;
      return b;
    }

    // The profile of χ² along free load parameter p: at each grid value the least χ² over the other
    // load parameters (COBYLA from the best loading; each grid value is one loading when p is alone).
    LoadProfile profile(LoadSearch &search, const LoadFitOptions &o, LoadFitResult &r, const std::size_t p,
                        const std::vector<double> &lower, const std::vector<double> &upper,
                        const std::vector<double> &tolerance)
    {
      const std::size_t n = o.free.size();
      const std::string stage = "profile " + o.free[p].parameter->name;
      const auto others = [&](const std::vector<double> &v) {
        std::vector<double> y = v;
        y.erase(y.begin() + long(p));
        return y;
      };
      std::vector<std::pair<double, std::size_t>> points; // value, the evaluation of least χ² there
      for (const double value : even_grid(o.free[p].lower, o.free[p].upper, o.profile_points))
        {
          const double held = search.on_grid(p, value);
          if (n > 1)
            {
              std::vector<double> x = r.evaluations[best_of(r.evaluations)].values, step;
              for (std::size_t k = 0; k < n; ++k)
                x[k] = std::clamp(x[k], lower[k], upper[k]), step.push_back(0.05 * (upper[k] - lower[k]));
              std::vector<double> y = others(x);
              nlopt::opt cobyla(nlopt::LN_COBYLA, unsigned(n - 1));
              cobyla.set_lower_bounds(others(lower)), cobyla.set_upper_bounds(others(upper));
              cobyla.set_initial_step(others(step));
              cobyla.set_maxeval(int(o.profile_evaluations));
              Stage s{&search, stage, int(p), held};
              run(cobyla, y, s, others(tolerance));
            }
          else
            search({held}, stage);
          std::size_t least = r.evaluations.size();
          for (std::size_t k = 0; k < r.evaluations.size(); ++k)
            if (r.evaluations[k].error.empty() && r.evaluations[k].values[p] == held &&
                (least == r.evaluations.size() || r.evaluations[k].chi2 < r.evaluations[least].chi2))
              least = k;
          if (least < r.evaluations.size())
            points.emplace_back(held, least);
        }
      points.emplace_back(r.evaluations[best_of(r.evaluations)].values[p], best_of(r.evaluations));
      std::sort(points.begin(), points.end());
      LoadProfile q;
      for (const auto &[value, k] : points)
        {
          q.values.push_back(value), q.chi2.push_back(r.evaluations[k].chi2);
          const std::vector<double> y = others(r.evaluations[k].values);
          q.others.insert(q.others.end(), y.begin(), y.end());
        }
      if (o.progress)
        std::printf("profile of chi2 along %s: %zu points\n", o.free[p].parameter->name.c_str(), q.values.size());
      return q;
    }

    // The likelihood-ratio test, the χ² of the fitted loading, and what the data determine.
    void summarise(LoadFitResult &r, const LoadFitOptions &o)
    {
      const double configured = r.configured_fit.evaluations[r.configured_fit.best].chi2;
      const double fitted = r.fitted_fit.evaluations[r.fitted_fit.best].chi2;
      const unsigned int n = unsigned(o.free.size());
      r.likelihood_ratio = configured - fitted; // < 0 only if the search's quick rate fits misjudged a loading
      r.likelihood_ratio_p =
        boost::math::cdf(boost::math::complement(boost::math::chi_squared(n), std::max(0.0, r.likelihood_ratio)));
      const unsigned int terms = unsigned(r.fitted_fit.terms.size());
      const unsigned int rates = r.fitted_fit.free_parameters(); // k_b, k_m[, alpha]
      r.degrees_of_freedom = terms > rates + n ? terms - rates - n : 0;
      r.p_value = r.degrees_of_freedom > 0
                    ? boost::math::cdf(boost::math::complement(boost::math::chi_squared(r.degrees_of_freedom), fitted))
                    : std::numeric_limits<double>::quiet_NaN();
      for (const auto &e : r.evaluations)
        r.failed += e.error.empty() ? 0 : 1;
      std::ostringstream f;
      f.precision(4);
      f << "the free load parameters lower chi2 from " << configured << " (configured loading) to " << fitted
        << ": likelihood ratio " << r.likelihood_ratio << " with " << n << " degree" << (n > 1 ? "s" : "")
        << " of freedom, p = " << r.likelihood_ratio_p;
      r.findings.push_back(f.str());
      for (std::size_t k = 0; k < n; ++k)
        {
          const LoadParameter &p = *o.free[k].parameter;
          const double v = r.evaluations[r.best].values[k];
          if (!r.profiles.empty())
            r.findings.push_back(describe_profile_set(p.name, p.unit(), r.profiles[k].set, {}, p.unit()));
          if (v - o.free[k].lower < resolution(p) || o.free[k].upper - v < resolution(p))
            {
              std::ostringstream s;
              s << p.name << " = " << v << " " << p.unit() << " is at the end of its anatomical range [" << o.free[k].lower
                << ", " << o.free[k].upper << "]: the data pull it beyond what anatomy allows (" << p.reason << ")";
              r.findings.push_back(s.str());
            }
        }
    }
  } // namespace

  LoadFitResult fit_loading(const HumerusLoading &configured, const ModelAtLoading &model_at,
                            const GrowthTargets &targets, const GrowthFitOptions &rates, const LoadFitOptions &o,
                            const double seconds_per_loading, EvaluationJournal *journal)
  {
    o.validate();
    rates.validate();
    dealii::Timer timer;
    LoadFitResult r;
    r.configured = configured;
    std::vector<double> start, lower, upper, tolerance;
    for (const auto &f : o.free)
      {
        const double v = f.parameter->of(configured);
        if (!(v >= f.lower && v <= f.upper)) // the test of the added parameters is nested
          throw InputError("load fit: the configured " + f.parameter->name + " lies outside its search range");
        start.push_back(v);
        lower.push_back(f.lower), upper.push_back(f.upper), tolerance.push_back(resolution(*f.parameter));
      }
    LoadSearch search(configured, model_at, targets, rates, o, journal, r);
    search.set_full_options(rates);
    search(start, "configured");
    if (!search.configured_scored())
      throw SolverFailure("load fit: the configured loading cannot be scored: " + r.evaluations.front().error);
    if (o.progress)
      {
        const double per_loading = seconds_per_loading + r.evaluations.front().seconds;
        std::printf("load search over %zu free load parameter%s; budget: at most %u loadings (1 configured, %u "
                    "DIRECT-L, %u local, %u profile), 2 cycles each, about %.0f min (2 cycles %.0f s, a rate fit "
                    "%.0f s, measured here; journaled loadings are read back; no surrogate: each a true pair of cycles)\n",
                    o.free.size(), o.free.size() > 1 ? "s" : "", o.budget(), o.global_evaluations,
                    o.local_evaluations, o.budget() - 1 - o.global_evaluations - o.local_evaluations,
                    o.budget() * per_loading / 60, seconds_per_loading, r.evaluations.front().seconds);
        std::fflush(stdout);
      }
    const unsigned int n = unsigned(o.free.size());
    std::vector<double> x = start;
    if (o.global_evaluations > 0)
      {
        nlopt::opt direct(nlopt::GN_DIRECT_L, n);
        direct.set_lower_bounds(lower), direct.set_upper_bounds(upper);
        direct.set_maxeval(int(o.global_evaluations));
        Stage stage{&search, "global"};
        r.global_termination = run(direct, x, stage, tolerance);
      }
    if (o.local_evaluations > 0)
      {
        x = r.evaluations[best_of(r.evaluations)].values;
        nlopt::opt local(n > 1 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, n);
        local.set_lower_bounds(lower), local.set_upper_bounds(upper);
        std::vector<double> step;
        for (unsigned int k = 0; k < n; ++k)
          step.push_back(0.05 * (upper[k] - lower[k]));
        local.set_initial_step(step);
        local.set_maxeval(int(o.local_evaluations));
        Stage stage{&search, "local"};
        r.local_termination = run(local, x, stage, tolerance);
      }
    if (o.progress)
      std::printf("load search: %zu loadings, best chi2 = %.5g\n", r.evaluations.size(),
                  r.evaluations[best_of(r.evaluations)].chi2);
    if (o.profile_points > 0)
      for (std::size_t p = 0; p < n; ++p)
        r.profiles.push_back(profile(search, o, r, p, lower, upper, tolerance));
    r.best = best_of(r.evaluations);
    for (auto &q : r.profiles) // against the least χ² of all, which a later profile may have found
      q.set = profile_likelihood(q.values, q.chi2, r.evaluations[r.best].chi2, chi_squared_95(1));
    r.fitted = search.loading(r.evaluations[r.best].values);
    if (o.progress)
      std::printf("rate fits (with the map and profiles asked for) at the configured and the fitted loading ...\n"),
        std::fflush(stdout);
    r.configured_fit = search.rate_fit(true);
    r.fitted_fit = r.best == 0 ? r.configured_fit : search.rate_fit(false);
    summarise(r, o);
    r.seconds = timer.wall_time();
    return r;
  }
} // namespace jointcal
