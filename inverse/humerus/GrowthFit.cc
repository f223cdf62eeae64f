#include "inverse/humerus/GrowthFit.h"

#include "forward/ParameterFile.h"
#include "forward/humerus/HumerusCycle.h"
#include "inverse/FitStatistics.h"
#include "inverse/JournaledCache.h"
#include "inverse/NloptStage.h"

#include <deal.II/base/timer.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace jointcal
{
  namespace
  {
    using nlohmann::json;

    // Every (k_b, k_m) the fit asks for: from the journal when an interrupted run did it already,
    // else from the model, then journaled. A failing forward model is reported and scored with a
    // penalty, so the search can go round it.
    class Evaluator
    {
    public:
      Evaluator(const GrowthModel &model, const GrowthTargets &targets, const GrowthObjective objective,
                EvaluationJournal *journal, const json &key, bool progress, std::vector<GrowthEvaluation> &out)
        : model_(model), targets_(targets), objective_(objective), key_(key), cache_(journal, key_fields(key)),
          progress_(progress), out_(out)
      {}

      double operator()(const double lkb, const double lkm, const std::string &stage)
      {
        json key = key_;
        key["x"] = {lkb, lkm};
        const JournaledCache::Entry &done = cache_.get(key, [&] { return evaluate(lkb, lkm); });
        GrowthEvaluation e;
        e.log10_kb = lkb, e.log10_km = lkm, e.stage = stage;
        e.error = done.record.value("error", "");
        if (e.error.empty())
          {
            e.control = done.record.at("control").get<MetricValues>();
            e.gsk101 = done.record.at("gsk101").get<MetricValues>();
            if (done.record.contains("map_rms")) // JSON writes a NaN as null
              {
                const auto &m = done.record.at("map_rms");
                const auto at = [&](int k) { return m[k].is_number() ? m[k].get<double>() : e.map.control; };
                e.map = {at(0), at(1), at(2)};
              }
          }
        e.seconds = done.record.at("seconds").get<double>();
        e.resumed = done.resumed;
        if (e.error.empty())
          {
            e.chi2 = chi_square(chi_square_terms(objective_, e.control, e.gsk101, targets_, e.map));
            if (!std::isfinite(e.chi2))
              e.error = "chi2 is not a finite number (a map term without bins in common with the measured maps?)";
            else
              worst_ = std::max(worst_, e.chi2);
          }
        if (!e.error.empty())
          e.chi2 = std::numeric_limits<double>::quiet_NaN();
        if (!e.error.empty())
          std::fprintf(stderr, "evaluation %zu (%s) at k_b = %.4g 1/s, k_m = %.4g 1/(kPa s) failed: %s\n",
                       out_.size() + 1, stage.c_str(), std::pow(10.0, lkb), std::pow(10.0, lkm), e.error.c_str());
        if (progress_ && e.seconds > 2)
          std::printf("  %s evaluation %zu: k_b = %.4g 1/s, k_m = %.4g 1/(kPa s): chi2 = %.5g (%.1f s)\n", stage.c_str(),
                      out_.size() + 1, std::pow(10.0, lkb), std::pow(10.0, lkm), e.chi2, e.seconds), std::fflush(stdout);
        out_.push_back(e);
        return e.error.empty() ? e.chi2 : 10 * std::max(worst_, 1e3); // a penalty the search avoids
      }

    private:
      // The record of one forward evaluation: the metrics of both groups, or the model's message.
      json evaluate(const double lkb, const double lkm) const
      {
        dealii::Timer timer;
        json r;
        try
          {
            const GroupPrediction p = model_.predict(std::pow(10.0, lkb), std::pow(10.0, lkm));
            r["control"] = p.control.metrics, r["gsk101"] = p.gsk101.metrics;
            if (!targets_.maps.empty())
              {
                const MapMisfit m = map_misfit(targets_.maps, p.control.map.h, p.gsk101.map.h, targets_.map_from_height);
                r["map_rms"] = {m.control, m.gsk101, m.effect};
              }
          }
        catch (const std::exception &x) // InputError, SolverFailure: the shape cannot be made or measured
          {
            r["error"] = x.what();
          }
        r["seconds"] = timer.wall_time();
        return r;
      }

      static std::vector<std::string> key_fields(const json &key)
      {
        std::vector<std::string> fields{"x"};
        for (const auto &[name, value] : key.items())
          fields.push_back(name);
        return fields;
      }

      const GrowthModel &model_;
      const GrowthTargets &targets_;
      GrowthObjective objective_;
      json key_;
      JournaledCache cache_; // by "x": (log10 k_b, log10 k_m), and the fields of key_
      bool progress_;
      std::vector<GrowthEvaluation> &out_;
      double worst_ = 0;
    };

    // A search stage: over (log10 k_b, log10 k_m), or over one coordinate y along a line of them.
    struct Stage
    {
      Evaluator *evaluate;
      std::string name;
      std::function<std::array<double, 2>(double)> line = {}; // y → (log10 k_b, log10 k_m); empty: 2-D
    };

    double objective(unsigned n, const double *x, double *, void *data)
    {
      const Stage &s = *static_cast<Stage *>(data);
      if (n == 2)
        return (*s.evaluate)(x[0], x[1], s.name);
      const std::array<double, 2> p = s.line(x[0]);
      return (*s.evaluate)(p[0], p[1], s.name);
    }

    std::string run_stage(nlopt::opt &opt, std::vector<double> &x, Stage &stage, double tolerance)
    {
      return run_nlopt_stage(opt, x, objective, &stage, std::vector<double>(x.size(), tolerance));
    }

    // The 95 % profile set of a parameter: χ² within χ²₁(0.95) of its least value χ²_min (each end
    // where `crossing` puts it, by default linearly between the profile points that bracket it).
    ProfileLikelihood profile_set(const std::vector<ProfilePoint> &profile, double chi2_min,
                                  const ProfileCrossing &crossing = {})
    {
      std::vector<double> x, chi2;
      for (const auto &p : profile)
        x.push_back(p.log10_value), chi2.push_back(p.chi2);
      return profile_likelihood(x, chi2, chi2_min, chi_squared_95(1), crossing);
    }
  } // namespace

  void GrowthFitOptions::validate() const
  {
    if (!(log10_kb_min < log10_kb_max) || !(log10_km_min < log10_km_max))
      throw InputError("options --kb-range/--km-range: each range needs lower < upper (positive rates)");
    if (global_evaluations + local_evaluations == 0)
      throw InputError("options --global-evaluations/--local-evaluations: the search needs at least one evaluation");
    if (!(tolerance_decades > 0))
      throw InputError("option --tolerance: must be positive (decades of k_b and k_m)");
    if (!(max_seconds > 0))
      throw InputError("option --max-time: must be a positive number of seconds");
    if (map_points == 1 || profile_points == 1)
      throw InputError("options --map-points/--profile-points: 0 (none) or at least 2");
  }

  double growth_combination(const GrowthModel &model, const double kb, const double km)
  {
    const double S = model.settings().horizon_cycles, t = model.response().growth_window_s;
    return S * km / (1 + S * kb * t);
  }

  namespace
  {
    double power_of_ten(const double x) { return std::pow(10.0, x); }

    // The stages of fit_growth share the evaluations made so far, the bounds and the clock.
    struct Search
    {
      const GrowthFitOptions &o;
      GrowthFitResult &r;
      Evaluator &evaluate;
      std::vector<double> lower, upper; // log10 k_b, log10 k_m
      dealii::Timer timer;

      std::size_t best() const // the least χ² of the evaluations that did not fail
      {
        std::size_t b = 0;
        for (std::size_t k = 0; k < r.evaluations.size(); ++k)
          if (r.evaluations[k].error.empty() &&
              (!r.evaluations[b].error.empty() || r.evaluations[k].chi2 < r.evaluations[b].chi2))
            b = k;
        return b;
      }
      double remaining() const // NLopt's time limit of a stage (0: none)
      {
        return std::isfinite(o.max_seconds) ? std::max(1e-3, o.max_seconds - timer.wall_time()) : 0.0;
      }
    };

    // DIRECT-L over the whole box.
    void global_stage(Search &search, std::vector<double> &x)
    {
      const GrowthFitOptions &o = search.o;
      GrowthFitResult &r = search.r;
      nlopt::opt direct(nlopt::GN_DIRECT_L, 2);
      direct.set_lower_bounds(search.lower), direct.set_upper_bounds(search.upper);
      direct.set_maxeval(int(o.global_evaluations));
      direct.set_maxtime(search.remaining());
      Stage stage{&search.evaluate, "global"};
      r.global_termination = run_stage(direct, x, stage, o.tolerance_decades);
      r.global_evaluations = unsigned(r.evaluations.size());
      if (o.progress)
        std::printf("global stage (DIRECT-L): %u evaluations, %s; best chi2 = %.5g\n", r.global_evaluations,
                    r.global_termination.c_str(), r.evaluations[search.best()].chi2);
    }

    // BOBYQA from the best point so far.
    void local_stage(Search &search, std::vector<double> &x)
    {
      const GrowthFitOptions &o = search.o;
      GrowthFitResult &r = search.r;
      const std::vector<double> &lower = search.lower, &upper = search.upper;
      if (!r.evaluations.empty())
        x = {r.evaluations[search.best()].log10_kb, r.evaluations[search.best()].log10_km};
      nlopt::opt bobyqa(nlopt::LN_BOBYQA, 2);
      bobyqa.set_lower_bounds(lower), bobyqa.set_upper_bounds(upper);
      bobyqa.set_initial_step(std::vector<double>{0.05 * (upper[0] - lower[0]), 0.05 * (upper[1] - lower[1])});
      bobyqa.set_maxeval(int(o.local_evaluations));
      bobyqa.set_maxtime(search.remaining());
      Stage stage{&search.evaluate, "local"};
      r.local_termination = run_stage(bobyqa, x, stage, o.tolerance_decades);
      r.local_evaluations = unsigned(r.evaluations.size()) - r.global_evaluations;
      if (o.progress)
        std::printf("local stage (BOBYQA): %u evaluations, %s; best chi2 = %.5g\n", r.local_evaluations,
                    r.local_termination.c_str(), r.evaluations[search.best()].chi2);
    }

    // χ² on a grid over the box.
    void chi2_map(Search &search)
    {
      GrowthFitResult &r = search.r;
      const unsigned int n = search.o.map_points;
      r.map_log10_kb = even_grid(search.lower[0], search.upper[0], n);
      r.map_log10_km = even_grid(search.lower[1], search.upper[1], n);
      for (const double a : r.map_log10_kb)
        for (const double b : r.map_log10_km)
          r.map_chi2.push_back(search.evaluate(a, b, "map"));
      if (search.o.progress)
        std::printf("chi2 map: %u x %u points\n", n, n);
    }

    // A profiled quantity: at each held value, the line of (log10 k_b, log10 k_m) along which the
    // profile minimises, parametrised by y over [lower, upper] (empty when lower > upper).
    struct ProfileLine
    {
      const char *name;                                                   // its stage: "profile NAME"
      std::function<std::array<double, 2>(double held, double y)> point; // (log10 k_b, log10 k_m)
      std::function<double(const GrowthEvaluation &)> held, y;            // of an evaluation
      std::function<std::array<double, 2>(double held)> range;            // of y at a held value
    };

    // The profile of χ² along one line family: at each held value, COBYLA along its line.
    class ProfileSearch
    {
    public:
      ProfileSearch(Search &search, ProfileLine line)
        : search_(search), line_(std::move(line)), stage_(std::string("profile ") + line_.name)
      {}

      // At each grid value (and at the best point, which brackets a minimum narrower than the grid),
      // the search from the best evaluation on its line (the map's, when there is one) or else the
      // best of all. Then the lower envelope: each point is searched again from the optimum of a
      // neighbour that lies lower, sweeping up the grid and back down, so that no inner search
      // stranded in a far valley leaves a spike.
      std::vector<ProfilePoint> profile(const std::vector<double> &grid)
      {
        const GrowthEvaluation b = best(); // a copy: the searches below add evaluations
        std::vector<ProfilePoint> points;
        for (const double held : grid)
          if (const auto range = line_.range(held); range[0] <= range[1])
            {
              const ProfilePoint known = best_on(held);
              points.push_back(search_from(held, std::isnan(known.log10_other) ? line_.y(b) : known.log10_other));
            }
        const std::size_t n = points.size();
        for (const int direction : {+1, -1})
          for (std::size_t k = 1; k < n; ++k)
            {
              const std::size_t i = direction > 0 ? k : n - 1 - k;
              const ProfilePoint &neighbour = points[i - direction];
              if (neighbour.chi2 < points[i].chi2)
                points[i] = search_from(points[i].log10_value, neighbour.log10_other);
            }
        points.push_back({line_.held(b), b.chi2, line_.y(b)});
        sort(points);
        if (search_.o.progress)
          std::printf("profile of chi2 along %s: %zu points\n", line_.name, n);
        return points;
      }

      // Each end of the 95 % set bisected between the grid points that bracket it, by further inner
      // searches, down to 10 times the search tolerance (at most 8 halvings); the points they add
      // join the profile. The set is then that of the refined profile.
      void refine_set_ends(std::vector<ProfilePoint> &points, const double chi2_min)
      {
        const double resolution = 10 * search_.o.tolerance_decades;
        std::vector<ProfilePoint> added;
        const auto bisect = [&](std::size_t inside, std::size_t outside, double threshold) {
          ProfilePoint in = points[inside], out = points[outside];
          for (unsigned int k = 0; k < 8 && std::abs(out.log10_value - in.log10_value) > resolution; ++k)
            {
              const ProfilePoint mid = search_from(0.5 * (in.log10_value + out.log10_value), in.log10_other);
              added.push_back(mid);
              (mid.chi2 <= threshold ? in : out) = mid;
            }
          return in.log10_value +
                 (threshold - in.chi2) / (out.chi2 - in.chi2) * (out.log10_value - in.log10_value);
        };
        profile_set(points, chi2_min, bisect);
        points.insert(points.end(), added.begin(), added.end());
        sort(points);
      }

    private:
      const GrowthEvaluation &best() const { return search_.r.evaluations[search_.best()]; }

      bool on_line(const GrowthEvaluation &e, const double held) const
      {
        return e.error.empty() && std::abs(line_.held(e) - held) <= 1e-9 * std::max(1.0, std::abs(held));
      }

      // The least χ² evaluated on the line at `held` (none: the largest double and a NaN coordinate).
      ProfilePoint best_on(const double held) const
      {
        const GrowthEvaluation *b = nullptr;
        for (const auto &e : search_.r.evaluations)
          if (on_line(e, held) && (!b || e.chi2 < b->chi2))
            b = &e;
        return b ? ProfilePoint{held, b->chi2, line_.y(*b)}
                 : ProfilePoint{held, std::numeric_limits<double>::max(), std::numeric_limits<double>::quiet_NaN()};
      }

      // COBYLA along the line at `held` from y0 (clamped to the line); the line's best point after.
      ProfilePoint search_from(const double held, const double y0)
      {
        const std::array<double, 2> range = line_.range(held);
        Stage stage{&search_.evaluate, stage_, [&](double y) { return line_.point(held, y); }};
        std::vector<double> y{std::clamp(y0, range[0], range[1])};
        if (range[1] - range[0] <= 1e-9) // a line of one point
          objective(1, y.data(), nullptr, &stage);
        else
          {
            nlopt::opt cobyla(nlopt::LN_COBYLA, 1);
            cobyla.set_lower_bounds(range[0]), cobyla.set_upper_bounds(range[1]);
            cobyla.set_initial_step(0.05 * (range[1] - range[0]));
            cobyla.set_maxeval(25);
            run_stage(cobyla, y, stage, 10 * search_.o.tolerance_decades);
          }
        return best_on(held);
      }

      static void sort(std::vector<ProfilePoint> &points)
      {
        std::sort(points.begin(), points.end(),
                  [](const ProfilePoint &x, const ProfilePoint &y) { return x.log10_value < y.log10_value; });
      }

      Search &search_;
      ProfileLine line_;
      std::string stage_;
    };

    // The three profiled quantities: log10 k_b (along k_m), log10 k_m (along k_b), and log10 of the
    // combination c = S k_m/(1 + S k_b t_active) (along k_b, with k_m = c/S + c t_active k_b).
    ProfileLine kb_line(const Search &search)
    {
      const auto &lo = search.lower, &hi = search.upper;
      return {"k_b", [](double held, double y) { return std::array<double, 2>{{held, y}}; },
              [](const GrowthEvaluation &e) { return e.log10_kb; }, [](const GrowthEvaluation &e) { return e.log10_km; },
              [lo, hi](double) { return std::array<double, 2>{{lo[1], hi[1]}}; }};
    }
    ProfileLine km_line(const Search &search)
    {
      const auto &lo = search.lower, &hi = search.upper;
      return {"k_m", [](double held, double y) { return std::array<double, 2>{{y, held}}; },
              [](const GrowthEvaluation &e) { return e.log10_km; }, [](const GrowthEvaluation &e) { return e.log10_kb; },
              [lo, hi](double) { return std::array<double, 2>{{lo[0], hi[0]}}; }};
    }
    ProfileLine combination_line(const Search &search, const GrowthModel &model)
    {
      const double S = model.settings().horizon_cycles, t = model.response().growth_window_s;
      const auto &lo = search.lower, &hi = search.upper;
      const auto log10_km = [S, t](double log10_c, double log10_kb) {
        const double c = std::pow(10.0, log10_c);
        return std::log10(c / S + c * t * std::pow(10.0, log10_kb));
      };
      // k_m within its bounds: k_b between (10^lo_m − c/S)/(c t) and (10^hi_m − c/S)/(c t).
      const auto range = [S, t, lo, hi](double log10_c) {
        const double c = std::pow(10.0, log10_c);
        const auto bound = [&](double log10_km) { return (std::pow(10.0, log10_km) - c / S) / (c * t); };
        const double from = bound(lo[1]) > 0 ? std::max(lo[0], std::log10(bound(lo[1]))) : lo[0];
        const double to = bound(hi[1]) > 0 ? std::min(hi[0], std::log10(bound(hi[1]))) : lo[0] - 1;
        return std::array<double, 2>{{from, to}};
      };
      return {"combination",
              [log10_km](double held, double y) { return std::array<double, 2>{{y, log10_km(held, y)}}; },
              [&model](const GrowthEvaluation &e) {
                return std::log10(growth_combination(model, std::pow(10.0, e.log10_kb), std::pow(10.0, e.log10_km)));
              },
              [](const GrowthEvaluation &e) { return e.log10_kb; }, range};
    }

    // The estimate, its χ² terms and p-value, the profile sets, the range of the determined
    // combination, the floor of the absolute objective, and what the data determine.
    void summarise(GrowthFitResult &r, const GrowthModel &model, const GrowthTargets &targets, const GrowthFitOptions &o)
    {
      const GrowthEvaluation &b = r.evaluations[r.best];
      if (!b.error.empty())
        throw SolverFailure("growth fit: every evaluation failed; the first: " + r.evaluations.front().error);
      r.terms = chi_square_terms(o.objective, b.control, b.gsk101, targets, b.map);
      r.degrees_of_freedom = unsigned(r.terms.size()) - 2;
      r.p_value = boost::math::cdf(boost::math::complement(boost::math::chi_squared(r.degrees_of_freedom), b.chi2));
      r.kb = profile_set(r.profile_kb, b.chi2);
      r.km = profile_set(r.profile_km, b.chi2);
      r.combination = growth_combination(model, std::pow(10.0, b.log10_kb), std::pow(10.0, b.log10_km));
      r.combination_set = profile_set(r.profile_combination, b.chi2);
      r.combination_lower = r.combination_set.empty() ? r.combination : std::pow(10.0, r.combination_set.lower());
      r.combination_upper = r.combination_set.empty() ? r.combination : std::pow(10.0, r.combination_set.upper());
      r.floor = std::numeric_limits<double>::max();
      for (const auto &e : r.evaluations)
        {
          if (!e.error.empty())
            {
              ++r.failed;
              continue;
            }
          r.resumed += e.resumed ? 1 : 0;
          r.gsk101_lateral_area_max = std::max(r.gsk101_lateral_area_max, e.gsk101[0]);
          double lateral = 0;
          for (const auto &t : chi_square_terms(GrowthObjective::absolute, e.control, e.gsk101, targets))
            if (t.name.rfind("gsk101 lateral", 0) == 0)
              lateral += t.value();
          r.floor = std::min(r.floor, lateral);
        }

      std::ostringstream f;
      f.precision(3);
      if (o.objective == GrowthObjective::absolute)
        {
          f << "chi2 floor: the GSK101 lateral epicondyle terms add at least " << r.floor
            << " at every evaluated (k_b, k_m) (predicted GSK101 lateral area at most " << r.gsk101_lateral_area_max
            << " R^2 against " << targets.gsk101[0].mean << " +- " << targets.gsk101[0].se
            << " measured): no growth rate removes it; the treatment-effect objective does not have it";
          r.findings.push_back(f.str());
          f.str("");
        }
      if (!r.profile_kb.empty())
        r.findings.push_back(describe_profile_set("k_b", "1/s", r.kb, power_of_ten, "decades"));
      if (!r.profile_km.empty())
        r.findings.push_back(describe_profile_set("k_m", "1/(kPa s)", r.km, power_of_ten, "decades"));
      if (!r.profile_combination.empty())
        {
          f << "c = S k_m/(1 + S k_b t_active) (S = " << model.settings().horizon_cycles << " cycles, t_active = "
            << model.response().growth_window_s << " s) is " << r.combination << " 1/(kPa s) at the estimate; "
            << describe_profile_set("c", "1/(kPa s)", r.combination_set, power_of_ten, "decades");
          r.findings.push_back(f.str());
        }
    }
  } // namespace

  GrowthFitResult fit_growth(const GrowthModel &model, const GrowthTargets &targets, const GrowthFitOptions &o,
                             EvaluationJournal *journal, const nlohmann::json &key)
  {
    o.validate();
    GrowthFitResult r;
    r.objective = o.objective;
    Evaluator evaluate(model, targets, o.objective, journal, key, o.progress, r.evaluations);
    Search search{o, r, evaluate, {o.log10_kb_min, o.log10_km_min}, {o.log10_kb_max, o.log10_km_max}, {}};
    std::vector<double> x{0.5 * (search.lower[0] + search.upper[0]), 0.5 * (search.lower[1] + search.upper[1])};
    if (o.global_evaluations > 0)
      global_stage(search, x);
    if (o.local_evaluations > 0 && search.timer.wall_time() < o.max_seconds)
      local_stage(search, x);
    if (o.map_points > 0)
      chi2_map(search);
    if (o.profile_points > 0)
      {
        ProfileSearch kb(search, kb_line(search)), km(search, km_line(search));
        ProfileSearch c(search, combination_line(search, model));
        r.profile_kb = kb.profile(even_grid(search.lower[0], search.upper[0], o.profile_points));
        r.profile_km = km.profile(even_grid(search.lower[1], search.upper[1], o.profile_points));
        // The combination over the range the box spans: from (k_b max, k_m min) to (k_b min, k_m max).
        const double c_low = growth_combination(model, power_of_ten(search.upper[0]), power_of_ten(search.lower[1]));
        const double c_high = growth_combination(model, power_of_ten(search.lower[0]), power_of_ten(search.upper[1]));
        r.profile_combination = c.profile(even_grid(std::log10(c_low), std::log10(c_high), o.profile_points));
        const double chi2_min = r.evaluations[search.best()].chi2;
        kb.refine_set_ends(r.profile_kb, chi2_min);
        km.refine_set_ends(r.profile_km, chi2_min);
        c.refine_set_ends(r.profile_combination, chi2_min);
      }
    r.best = search.best();
    summarise(r, model, targets, o);
    const GrowthEvaluation &b = r.evaluations[r.best];
    r.best_prediction = model.predict(std::pow(10.0, b.log10_kb), std::pow(10.0, b.log10_km));
    r.seconds = search.timer.wall_time();
    return r;
  }
} // namespace jointcal
