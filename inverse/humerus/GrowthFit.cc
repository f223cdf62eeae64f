// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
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
#include <optional>
#include <sstream>
#include <stdexcept>

namespace jointcal
{
  namespace
  {
    using nlohmann::json;

    // Every point x = (log10 k_b, log10 k_m[, α]) the fit asks for (α the configured one when it
    // is not free): from the journal when an interrupted run did it already, else from the model,
    // then journaled. A failing forward model is reported and scored with a penalty, so the search
    // can go round it.
    class Evaluator
    {
    public:
      Evaluator(const GrowthModel &model, const GrowthTargets &targets, const GrowthObjective objective,
                const bool free_alpha, EvaluationJournal *journal, const json &key, bool progress,
                std::vector<GrowthEvaluation> &out)
        : model_(model), targets_(targets), objective_(objective), free_alpha_(free_alpha), key_(key),
          cache_(journal, key_fields(key)), progress_(progress), out_(out)
      {}

      double operator()(const std::vector<double> &x, const std::string &stage)
      {
        const double lkb = x[0], lkm = x[1], alpha = free_alpha_ ? x[2] : model_.treated_mechanosensitivity();
        json key = key_;
        key["x"] = x; // (log10 k_b, log10 k_m) as before α could be free: their journals stay valid
        const JournaledCache::Entry &done = cache_.get(key, [&] { return evaluate(lkb, lkm, alpha); });
        GrowthEvaluation e;
        e.log10_kb = lkb, e.log10_km = lkm, e.alpha = alpha, e.stage = stage;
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
            e.chi2 = chi_square(objective_, e.control, e.gsk101, targets_, e.map);
            if (!std::isfinite(e.chi2))
              e.error = "chi2 is not a finite number (a map term without bins in common with the measured maps?)";
            else
              worst_ = std::max(worst_, e.chi2);
          }
        if (!e.error.empty())
          e.chi2 = std::numeric_limits<double>::quiet_NaN();
        if (!e.error.empty())
          std::fprintf(stderr, "evaluation %zu (%s) at k_b = %.4g 1/s, k_m = %.4g 1/(kPa s), alpha = %.4g failed: %s\n",
                       out_.size() + 1, stage.c_str(), std::pow(10.0, lkb), std::pow(10.0, lkm), alpha, e.error.c_str());
        if (progress_ && e.seconds > 2)
          std::printf("  %s evaluation %zu: k_b = %.4g 1/s, k_m = %.4g 1/(kPa s), alpha = %.4g: chi2 = %.5g (%.1f s)\n",
                      stage.c_str(), out_.size() + 1, std::pow(10.0, lkb), std::pow(10.0, lkm), alpha, e.chi2, e.seconds),
            std::fflush(stdout);
        out_.push_back(e);
        return e.error.empty() ? e.chi2 : 10 * std::max(worst_, 1e3); // a penalty the search avoids
      }

    private:
      // The record of one forward evaluation: the metrics of both groups, or the model's message.
      json evaluate(const double lkb, const double lkm, const double alpha) const
      {
        dealii::Timer timer;
        json r;
        try
          {
            const GroupPrediction p = model_.predict(std::pow(10.0, lkb), std::pow(10.0, lkm), alpha);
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
      bool free_alpha_;
      json key_;
      JournaledCache cache_; // by "x": (log10 k_b, log10 k_m[, α]), and the fields of key_
      bool progress_;
      std::vector<GrowthEvaluation> &out_;
      double worst_ = 0;
    };

    using Point = std::vector<double>; // (log10 k_b, log10 k_m[, α])

    // A search stage: over the whole point, or over coordinates y of a line through the points.
    struct Stage
    {
      Evaluator *evaluate;
      std::string name;
      std::function<Point(const std::vector<double> &)> line = {}; // y → point; empty: y is the point
    };

    double objective(unsigned n, const double *x, double *, void *data)
    {
      const Stage &s = *static_cast<Stage *>(data);
      const std::vector<double> y(x, x + n);
      return (*s.evaluate)(s.line ? s.line(y) : y, s.name);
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
        x.push_back(p.value), chi2.push_back(p.chi2);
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
    for (const auto &start : starts)
      if (start.size() != (free_alpha ? 3u : 2u))
        throw std::logic_error("growth fit: a start point has " + std::to_string(start.size()) + " coordinates");
  }

  std::vector<double> search_point(const GrowthEvaluation &e, const bool free_alpha)
  {
    std::vector<double> x{e.log10_kb, e.log10_km};
    if (free_alpha)
      x.push_back(e.alpha);
    return x;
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
      Point lower, upper; // log10 k_b, log10 k_m[, α]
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
      Point best_point() const { return search_point(r.evaluations[best()], o.free_alpha); }
    };

    // DIRECT-L over the whole box.
    void global_stage(Search &search, Point &x)
    {
      const GrowthFitOptions &o = search.o;
      GrowthFitResult &r = search.r;
      nlopt::opt direct(nlopt::GN_DIRECT_L, unsigned(x.size()));
      direct.set_lower_bounds(search.lower), direct.set_upper_bounds(search.upper);
      direct.set_maxeval(int(o.global_evaluations));
      direct.set_maxtime(search.remaining());
      Stage stage{&search.evaluate, "global"};
      r.global_termination = run_stage(direct, x, stage, o.tolerance_decades);
      r.global_evaluations = unsigned(r.evaluations.size()) - r.start_evaluations;
      if (o.progress)
        std::printf("global stage (DIRECT-L): %u evaluations, %s; best chi2 = %.5g\n", r.global_evaluations,
                    r.global_termination.c_str(), r.evaluations[search.best()].chi2);
    }

    // BOBYQA from the best point so far.
    void local_stage(Search &search, Point &x)
    {
      const GrowthFitOptions &o = search.o;
      GrowthFitResult &r = search.r;
      const Point &lower = search.lower, &upper = search.upper;
      if (!r.evaluations.empty())
        x = search.best_point();
      nlopt::opt bobyqa(nlopt::LN_BOBYQA, unsigned(x.size()));
      bobyqa.set_lower_bounds(lower), bobyqa.set_upper_bounds(upper);
      std::vector<double> step;
      for (std::size_t k = 0; k < x.size(); ++k)
        step.push_back(0.05 * (upper[k] - lower[k]));
      bobyqa.set_initial_step(step);
      bobyqa.set_maxeval(int(o.local_evaluations));
      bobyqa.set_maxtime(search.remaining());
      Stage stage{&search.evaluate, "local"};
      r.local_termination = run_stage(bobyqa, x, stage, o.tolerance_decades);
      r.local_evaluations = unsigned(r.evaluations.size()) - r.start_evaluations - r.global_evaluations;
      if (o.progress)
        std::printf("local stage (BOBYQA): %u evaluations, %s; best chi2 = %.5g\n", r.local_evaluations,
                    r.local_termination.c_str(), r.evaluations[search.best()].chi2);
    }

    // χ² on a grid over the rates' box (at the best α when it is free).
    void chi2_map(Search &search)
    {
      GrowthFitResult &r = search.r;
      const unsigned int n = search.o.map_points;
      r.map_log10_kb = even_grid(search.lower[0], search.upper[0], n);
      r.map_log10_km = even_grid(search.lower[1], search.upper[1], n);
      Point x = search.best_point();
      for (const double a : r.map_log10_kb)
        for (const double b : r.map_log10_km)
          x[0] = a, x[1] = b, r.map_chi2.push_back(search.evaluate(x, "map"));
      if (search.o.progress)
        std::printf("chi2 map: %u x %u points\n", n, n);
    }

    // A profiled quantity: at each held value, the line of points along which the profile
    // minimises, with coordinates y in a box [lower, upper] (empty when some lower > upper).
    struct ProfileLine
    {
      const char *name;                                                 // its stage: "profile NAME"
      std::function<Point(double held, const std::vector<double> &y)> point;
      std::function<double(const GrowthEvaluation &)> held;            // of an evaluation
      std::function<std::vector<double>(const GrowthEvaluation &)> y;  // of an evaluation
      std::function<std::array<std::vector<double>, 2>(double held)> range; // of y at a held value
    };

    bool empty_box(const std::array<std::vector<double>, 2> &box)
    {
      for (std::size_t k = 0; k < box[0].size(); ++k)
        if (box[0][k] > box[1][k])
          return true;
      return false;
    }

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
          if (!empty_box(line_.range(held)))
            {
              const ProfilePoint known = best_on(held);
              points.push_back(search_from(held, known.others.empty() ? line_.y(b) : known.others));
            }
        const std::size_t n = points.size();
        for (const int direction : {+1, -1})
          for (std::size_t k = 1; k < n; ++k)
            {
              const std::size_t i = direction > 0 ? k : n - 1 - k;
              const ProfilePoint &neighbour = points[i - direction];
              if (neighbour.chi2 < points[i].chi2)
                points[i] = search_from(points[i].value, neighbour.others);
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
          for (unsigned int k = 0; k < 8 && std::abs(out.value - in.value) > resolution; ++k)
            {
              const ProfilePoint mid = search_from(0.5 * (in.value + out.value), in.others);
              added.push_back(mid);
              (mid.chi2 <= threshold ? in : out) = mid;
            }
          return in.value + (threshold - in.chi2) / (out.chi2 - in.chi2) * (out.value - in.value);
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

      // The least χ² evaluated on the line at `held` (none: the largest double and no coordinates).
      ProfilePoint best_on(const double held) const
      {
        const GrowthEvaluation *b = nullptr;
        for (const auto &e : search_.r.evaluations)
          if (on_line(e, held) && (!b || e.chi2 < b->chi2))
            b = &e;
        return b ? ProfilePoint{held, b->chi2, line_.y(*b)} : ProfilePoint{held, std::numeric_limits<double>::max(), {}};
      }

      // COBYLA along the line at `held` from y0 (clamped to the line's box) over the coordinates the
      // box does not fix; the line's best point after.
      ProfilePoint search_from(const double held, const std::vector<double> &y0)
      {
        const auto [lower, upper] = line_.range(held);
        std::vector<double> y = y0;
        std::vector<std::size_t> open; // the coordinates with room to move
        for (std::size_t k = 0; k < y.size(); ++k)
          {
            y[k] = std::clamp(y[k], lower[k], upper[k]);
            if (upper[k] - lower[k] > 1e-9)
              open.push_back(k);
          }
        const auto along = [&, y](const std::vector<double> &z) { // the open coordinates → the line's point
          std::vector<double> full = y;
          for (std::size_t k = 0; k < open.size(); ++k)
            full[open[k]] = z[k];
          return line_.point(held, full);
        };
        Stage stage{&search_.evaluate, stage_, along};
        std::vector<double> z, lo, hi, step;
        for (const std::size_t k : open)
          z.push_back(y[k]), lo.push_back(lower[k]), hi.push_back(upper[k]), step.push_back(0.05 * (upper[k] - lower[k]));
        if (open.empty()) // a line of one point
          search_.evaluate(along(z), stage_);
        else
          {
            nlopt::opt cobyla(nlopt::LN_COBYLA, unsigned(open.size()));
            cobyla.set_lower_bounds(lo), cobyla.set_upper_bounds(hi);
            cobyla.set_initial_step(step);
            cobyla.set_maxeval(int(25 * open.size()));
            run_stage(cobyla, z, stage, 10 * search_.o.tolerance_decades);
          }
        return best_on(held);
      }

      static void sort(std::vector<ProfilePoint> &points)
      {
        std::sort(points.begin(), points.end(), [](const ProfilePoint &x, const ProfilePoint &y) { return x.value < y.value; });
      }

      Search &search_;
      ProfileLine line_;
      std::string stage_;
    };

    // The profiled quantities: log10 k_b (along k_m), log10 k_m (along k_b), log10 of the
    // combination c = S k_m/(1 + S k_b t_active) (along k_b, with k_m = c/S + c t_active k_b), each
    // along α too when it is free; and α (along both rates). `rates` makes the line's rates from
    // the held value and its first coordinate; α, when free, is its last.
    ProfileLine rate_line(const Search &search, const char *name,
                          std::function<std::array<double, 2>(double held, double y)> rates,
                          std::function<double(const GrowthEvaluation &)> held,
                          std::function<double(const GrowthEvaluation &)> first,
                          std::function<std::array<double, 2>(double held)> first_range)
    {
      const bool free_alpha = search.o.free_alpha;
      const double alpha_lower = free_alpha ? search.lower[2] : 0, alpha_upper = free_alpha ? search.upper[2] : 0;
      return {name,
              [rates, free_alpha](double h, const std::vector<double> &y) {
                const auto [kb, km] = rates(h, y[0]);
                return free_alpha ? Point{kb, km, y[1]} : Point{kb, km};
              },
              held,
              [first, free_alpha](const GrowthEvaluation &e) {
                return free_alpha ? std::vector<double>{first(e), e.alpha} : std::vector<double>{first(e)};
              },
              [first_range, free_alpha, alpha_lower, alpha_upper](double h) {
                const auto [from, to] = first_range(h);
                return free_alpha ? std::array<std::vector<double>, 2>{{{from, alpha_lower}, {to, alpha_upper}}}
                                  : std::array<std::vector<double>, 2>{{{from}, {to}}};
              }};
    }
    ProfileLine kb_line(const Search &search)
    {
      const double lo = search.lower[1], hi = search.upper[1];
      return rate_line(search, "k_b", [](double held, double y) { return std::array<double, 2>{{held, y}}; },
                       [](const GrowthEvaluation &e) { return e.log10_kb; },
                       [](const GrowthEvaluation &e) { return e.log10_km; },
                       [lo, hi](double) { return std::array<double, 2>{{lo, hi}}; });
    }
    ProfileLine km_line(const Search &search)
    {
      const double lo = search.lower[0], hi = search.upper[0];
      return rate_line(search, "k_m", [](double held, double y) { return std::array<double, 2>{{y, held}}; },
                       [](const GrowthEvaluation &e) { return e.log10_km; },
                       [](const GrowthEvaluation &e) { return e.log10_kb; },
                       [lo, hi](double) { return std::array<double, 2>{{lo, hi}}; });
    }
    ProfileLine combination_line(const Search &search, const GrowthModel &model)
    {
      const double S = model.settings().horizon_cycles, t = model.response().growth_window_s;
      const Point lo = search.lower, hi = search.upper;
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
      return rate_line(search, "combination",
                       [log10_km](double held, double y) { return std::array<double, 2>{{y, log10_km(held, y)}}; },
                       [&model](const GrowthEvaluation &e) {
                         return std::log10(growth_combination(model, power_of_ten(e.log10_kb), power_of_ten(e.log10_km)));
                       },
                       [](const GrowthEvaluation &e) { return e.log10_kb; }, range);
    }
    ProfileLine alpha_line(const Search &search)
    {
      const std::vector<double> lo{search.lower[0], search.lower[1]}, hi{search.upper[0], search.upper[1]};
      return {"alpha", [](double held, const std::vector<double> &y) { return Point{y[0], y[1], held}; },
              [](const GrowthEvaluation &e) { return e.alpha; },
              [](const GrowthEvaluation &e) { return std::vector<double>{e.log10_kb, e.log10_km}; },
              [lo, hi](double) { return std::array<std::vector<double>, 2>{{lo, hi}}; }};
    }

    // The estimate, its χ² terms and p-value, the profile sets, the range of the determined
    // combination, the floor of the absolute objective, and what the data determine.
    void summarise(GrowthFitResult &r, const GrowthModel &model, const GrowthTargets &targets, const GrowthFitOptions &o)
    {
      const GrowthEvaluation &b = r.evaluations[r.best];
      if (!b.error.empty())
        throw SolverFailure("growth fit: every evaluation failed; the first: " + r.evaluations.front().error);
      r.terms = chi_square_terms(o.objective, b.control, b.gsk101, targets, b.map);
      r.degrees_of_freedom = unsigned(r.terms.size()) - r.free_parameters();
      r.p_value = boost::math::cdf(boost::math::complement(boost::math::chi_squared(r.degrees_of_freedom), b.chi2));
      r.kb = profile_set(r.profile_kb, b.chi2);
      r.km = profile_set(r.profile_km, b.chi2);
      r.combination = growth_combination(model, std::pow(10.0, b.log10_kb), std::pow(10.0, b.log10_km));
      r.combination_set = profile_set(r.profile_combination, b.chi2);
      r.alpha = profile_set(r.profile_alpha, b.chi2);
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
            << " at every evaluated " << (o.free_alpha ? "(k_b, k_m, alpha)" : "(k_b, k_m)") << " (predicted GSK101 lateral area at most " << r.gsk101_lateral_area_max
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
          f.str("");
        }
      if (!r.profile_alpha.empty())
        {
          f << "alpha = k_m(GSK101)/k_m is " << b.alpha << " at the estimate; "
            << describe_profile_set("alpha", "", r.alpha);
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
    r.free_alpha = o.free_alpha;
    Evaluator evaluate(model, targets, o.objective, o.free_alpha, journal, key, o.progress, r.evaluations);
    Search search{o, r, evaluate, {o.log10_kb_min, o.log10_km_min}, {o.log10_kb_max, o.log10_km_max}, {}};
    if (o.free_alpha)
      search.lower.push_back(0), search.upper.push_back(1);
    Point x;
    for (std::size_t k = 0; k < search.lower.size(); ++k)
      x.push_back(0.5 * (search.lower[k] + search.upper[k]));
    for (Point start : o.starts)
      {
        for (std::size_t k = 0; k < start.size(); ++k)
          start[k] = std::clamp(start[k], search.lower[k], search.upper[k]);
        evaluate(start, "start");
      }
    r.start_evaluations = unsigned(o.starts.size());
    if (o.global_evaluations > 0)
      global_stage(search, x);
    if (o.local_evaluations > 0 && search.timer.wall_time() < o.max_seconds)
      local_stage(search, x);
    if (r.evaluations.empty()) // the time limit ended the search before its first evaluation
      evaluate(x, "global");
    if (o.map_points > 0)
      chi2_map(search);
    if (o.profile_points > 0)
      {
        ProfileSearch kb(search, kb_line(search)), km(search, km_line(search));
        ProfileSearch c(search, combination_line(search, model));
        std::optional<ProfileSearch> alpha;
        if (o.free_alpha)
          alpha.emplace(search, alpha_line(search));
        // The combination over the range the box spans: from (k_b max, k_m min) to (k_b min, k_m max).
        const double c_low = growth_combination(model, power_of_ten(search.upper[0]), power_of_ten(search.lower[1]));
        const double c_high = growth_combination(model, power_of_ten(search.lower[0]), power_of_ten(search.upper[1]));
        // A profile's inner searches, or the bisection of a set's ends, may find a lower χ² than the
        // search did (e.g. in three dimensions, where BOBYQA can stop in a side valley): the
        // profiles are then searched again about the new optimum (at most three passes in all), so
        // that every profile reaches the least χ² (to 0.01).
        for (unsigned int pass = 0; pass < 3; ++pass)
          {
            const double before = r.evaluations[search.best()].chi2;
            r.profile_kb = kb.profile(even_grid(search.lower[0], search.upper[0], o.profile_points));
            r.profile_km = km.profile(even_grid(search.lower[1], search.upper[1], o.profile_points));
            r.profile_combination = c.profile(even_grid(std::log10(c_low), std::log10(c_high), o.profile_points));
            if (alpha)
              r.profile_alpha = alpha->profile(even_grid(0, 1, o.profile_points));
            const double chi2_min = r.evaluations[search.best()].chi2;
            kb.refine_set_ends(r.profile_kb, chi2_min);
            km.refine_set_ends(r.profile_km, chi2_min);
            c.refine_set_ends(r.profile_combination, chi2_min);
            if (alpha)
              alpha->refine_set_ends(r.profile_alpha, chi2_min);
            const double after = r.evaluations[search.best()].chi2;
            if (!(after < before - 0.01)) // a drop that moves the 95 % threshold by less than 0.01 changes no set
              break;
            if (o.progress)
              std::printf("the profiles found chi2 = %.5g below the %.5g they started from%s\n", after, before,
                          pass < 2 ? ": profiles again from there" : "");
          }
      }
    r.best = search.best();
    summarise(r, model, targets, o);
    const GrowthEvaluation &b = r.evaluations[r.best];
    r.best_prediction = model.predict(std::pow(10.0, b.log10_kb), std::pow(10.0, b.log10_km), b.alpha);
    r.seconds = search.timer.wall_time();
    return r;
  }
} // namespace jointcal
