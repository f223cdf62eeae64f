// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/sensitivity/SensitivityAnalysis.h"

#include "forward/ParameterFile.h"
#include "inverse/RunOutputs.h"
#include "inverse/sensitivity/LocalSensitivity.h"
#include "inverse/sensitivity/MorrisScreening.h"
#include "inverse/sensitivity/OneAtATime.h"
#include "inverse/sensitivity/SobolIndices.h"

#include <deal.II/base/multithread_info.h>
#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace jointcal
{
  namespace
  {
    using nlohmann::json;
    const double nan = std::numeric_limits<double>::quiet_NaN();

    // The main index of each method: what its ranking sorts by.
    const char *main_index(const SensitivityMethod method)
    {
      switch (method)
        {
          case SensitivityMethod::sobol: return "total";
          case SensitivityMethod::morris: return "mu_star";
          case SensitivityMethod::local: return "elasticity";
          case SensitivityMethod::oat: break;
        }
      return "swing";
    }

    json estimate_json(const IndexEstimate &e)
    {
      return {{"value", finite_or_null(e.value)}, {"lower95", finite_or_null(e.lower95)},
              {"upper95", finite_or_null(e.upper95)}};
    }

    std::vector<std::vector<double>> to_values(const std::vector<ParameterRange> &ranges,
                                               std::vector<std::vector<double>> unit)
    {
      for (auto &point : unit)
        for (std::size_t i = 0; i < ranges.size(); ++i)
          point[i] = ranges[i].value(point[i]);
      return unit;
    }

    json matrix_json(const Eigen::MatrixXd &m)
    {
      json rows = json::array();
      for (Eigen::Index i = 0; i < m.rows(); ++i)
        {
          json row = json::array();
          for (Eigen::Index j = 0; j < m.cols(); ++j)
            row.push_back(finite_or_null(m(i, j)));
          rows.push_back(row);
        }
      return rows;
    }

    // Indices of every reported observable by the method, from the design's outputs.
    struct MethodRun
    {
      const SensitivityOptions &o;
      const std::vector<ParameterRange> &ranges;
      MorrisDesign morris;
      std::vector<std::vector<double>> points;

      std::vector<ParameterIndices> indices(const DesignOutputs &d, const std::vector<ReportedObservable> &observables,
                                            std::size_t rows = 0) const
      {
        const unsigned int p = ranges.size();
        if (o.method == SensitivityMethod::sobol)
          return sobol_indices(d, p, o.base_samples(), rows ? rows : o.base_samples(), observables, o.bootstrap, o.seed);
        if (o.method == SensitivityMethod::morris)
          return morris_indices(morris, d, p, observables, o.bootstrap, o.seed);
        return oat_swings(d, p, o.base_samples(), observables);
      }
    };
  } // namespace

  void SensitivityOptions::validate() const
  {
    if (samples && method != SensitivityMethod::sobol && method != SensitivityMethod::oat)
      throw InputError("option --samples: applies to the sobol and oat methods only, not " +
                       word(sensitivity_methods(), method));
    if (method == SensitivityMethod::sobol && base_samples() < 16)
      throw InputError("option --samples: Sobol' indices need at least 16 base samples");
    if (method == SensitivityMethod::oat && base_samples() < 2)
      throw InputError("option --samples: a one-at-a-time sweep needs at least 2 points per parameter");
    if (bootstrap < 100)
      throw InputError("option --bootstrap: the 95 % intervals need at least 100 resamples");
    if (trajectories < 2)
      throw InputError("option --trajectories: Morris screening needs at least 2 trajectories");
    if (levels < 2 || levels % 2 != 0)
      throw InputError("option --levels: the Morris grid needs an even number of levels, at least 2");
    if (!(step > 0 && step <= 0.5))
      throw InputError("option --step: the relative step must lie in (0, 0.5]");
    if (!(noise > 0) || !std::isfinite(noise))
      throw InputError("option --noise: the relative noise must be positive");
    if (!(max_seconds > 0))
      throw InputError("option --max-time: must be a positive number of seconds");
  }

  unsigned int SensitivityOptions::base_samples() const
  {
    return samples.value_or(method == SensitivityMethod::sobol ? 1024 : method == SensitivityMethod::oat ? 9 : 0);
  }

  namespace
  {
    // The stages of run_sensitivity, in order.

    // The design: the method's points in parameter values.
    MethodRun design(const std::vector<ParameterRange> &ranges, const SensitivityOptions &o)
    {
      const unsigned int p = ranges.size();
      MethodRun run{o, ranges, {}, {}};
      if (o.method == SensitivityMethod::local)
        run.points = local_points(ranges, o.step);
      else if (o.method == SensitivityMethod::oat)
        run.points = oat_points(ranges, o.base_samples());
      else if (o.method == SensitivityMethod::morris)
        run.morris = morris_design(p, o.trajectories, o.levels, o.seed), run.points = to_values(ranges, run.morris.points);
      else
        run.points = to_values(ranges, saltelli_points(p, o.base_samples()));
      return run;
    }

    // Every design point's evaluation, over the ranks and through the journal.
    std::vector<PooledEvaluation> evaluate_design(const SensitivityScene &scene, const MethodRun &run,
                                                  EvaluationPool &pool, std::string &plan)
    {
      const SensitivityOptions &o = run.o;
      const std::vector<ParameterRange> &ranges = run.ranges;
      std::vector<ParameterValues> values(run.points.size());
      std::vector<json> keys;
      std::vector<std::string> groups;
      for (std::size_t k = 0; k < run.points.size(); ++k)
        {
          for (unsigned int i = 0; i < ranges.size(); ++i)
            values[k][ranges[i].name] = run.points[k][i];
          keys.push_back(json(values[k]));
          groups.push_back(scene.shared_work(values[k]));
        }
      if (o.progress && pool.root())
        std::printf("sensitivity of the %s scene (%s level) by %s: %zu evaluations on %u rank(s), %u thread(s) each; "
                    "%zu journaled\n",
                    scene.name().c_str(), scene.level().c_str(), word(sensitivity_methods(), o.method).c_str(), run.points.size(), pool.ranks(),
                    dealii::MultithreadInfo::n_threads(), pool.journaled()), std::fflush(stdout);
      plan = scene.plan(values);
      if (o.progress && pool.root() && !plan.empty())
        std::printf("  cost: %s\n", plan.c_str()), std::fflush(stdout);
      return pool.evaluate(keys, groups, [&](std::size_t k) { return scene.evaluate(values[k]); }, o.max_seconds,
                           o.progress);
    }

    // The design's outputs, failed rows marked (NaN, not valid), with warnings for the failures.
    struct Outcome
    {
      DesignOutputs d;
      std::size_t failed = 0, resumed = 0, reached = 0;
    };

    Outcome outcome(const std::vector<PooledEvaluation> &results, const std::size_t m, json &warnings)
    {
      Outcome r;
      for (const auto &e : results)
        {
          r.reached += e.done, r.resumed += e.resumed;
          const bool ok = e.done && e.error.empty() && e.values.size() == m;
          if (e.done && !e.error.empty() && r.failed++ < 3)
            warnings.push_back("an evaluation failed: " + e.error);
          r.d.outputs.push_back(ok ? e.values : std::vector<double>(m, nan));
          r.d.valid.push_back(ok);
        }
      if (r.failed > 3)
        warnings.push_back(std::to_string(r.failed) + " evaluations failed in all; their rows are left out");
      return r;
    }

    // What the result describes: the method, the scene's inputs and the parameter ranges.
    json describe_run(const SensitivityScene &scene, const std::vector<ParameterRange> &ranges,
                      const SensitivityOptions &o, const bool complete)
    {
      json tree = {{"result_type", "sensitivity"}, {"scene", scene.name()},  {"method", word(sensitivity_methods(), o.method)},
                   {"level", scene.level()},       {"samples", o.base_samples()}, {"trajectories", o.trajectories},
                   {"levels", o.levels},           {"seed", o.seed},        {"bootstrap", o.bootstrap},
                   {"complete", complete}};
      const json identity = scene.inputs();
      tree["inputs"] = {{"identity", identity.dump()}};
      for (const auto &[key, v] : identity.items()) // its plain values as attributes too
        if (v.is_primitive() && !v.is_null())
          tree["inputs"][key] = v;
      json &P = tree["parameters"];
      for (const auto &r : ranges)
        {
          P["names"].push_back(r.name), P["unit"].push_back(r.unit), P["nominal"].push_back(r.nominal);
          P["lower"].push_back(r.lower), P["upper"].push_back(r.upper);
          P["scale"].push_back(r.log_scale ? "log" : "linear"), P["reason"].push_back(r.reason);
        }
      return tree;
    }

    // Reported observables: the scalars, then the curve integrated over its times; per_time, the
    // curve's values one time each; column_names, every output column.
    struct Reported
    {
      std::vector<ReportedObservable> observables, per_time;
      std::vector<std::string> column_names;
    };

    Reported reported_observables(const std::vector<Observable> &scalars, const FunctionalObservable &curve, json &tree)
    {
      Reported r;
      for (std::size_t k = 0; k < scalars.size(); ++k)
        {
          r.observables.push_back({scalars[k].name, {k}}), r.column_names.push_back(scalars[k].name);
          tree["observables"]["names"].push_back(scalars[k].name), tree["observables"]["unit"].push_back(scalars[k].unit);
        }
      if (curve.empty())
        return r;
      ReportedObservable integrated{curve.name, {}};
      for (std::size_t t = 0; t < curve.times_s.size(); ++t)
        {
          integrated.columns.push_back(scalars.size() + t);
          r.per_time.push_back({curve.name, {scalars.size() + t}});
          char name[64];
          std::snprintf(name, sizeof name, "%s(t=%.4g s)", curve.name.c_str(), curve.times_s[t]);
          r.column_names.push_back(name);
        }
      r.observables.push_back(integrated);
      tree["observables"]["names"].push_back(curve.name), tree["observables"]["unit"].push_back(curve.unit);
      return r;
    }

    // Each reported observable's indices, and the parameters ranked by the method's main index.
    void add_indices(json &tree, const std::vector<ParameterIndices> &indices, const Reported &reported,
                     const std::vector<ParameterRange> &ranges, const SensitivityMethod method)
    {
      const unsigned int p = ranges.size();
      const std::string rank_by = main_index(method);
      for (std::size_t k = 0; k < reported.observables.size(); ++k)
        {
          json &obs = tree["indices"][reported.observables[k].name];
          for (const auto &[index, estimates] : indices[k])
            for (unsigned int i = 0; i < p; ++i)
              obs[ranges[i].name][index] = estimate_json(estimates[i]);
          std::vector<unsigned int> order(p);
          std::iota(order.begin(), order.end(), 0u);
          const auto &main = indices[k].at(rank_by);
          const auto size = [&](unsigned int i) { return std::isfinite(main[i].value) ? std::abs(main[i].value) : -1.0; };
          std::stable_sort(order.begin(), order.end(), [&](unsigned int a, unsigned int b) { return size(a) > size(b); });
          for (const unsigned int i : order)
            tree["ranking"][reported.observables[k].name].push_back(ranges[i].name);
        }
    }

    // The curve's indices at each of its times.
    void add_functional(json &tree, const FunctionalObservable &curve, const std::vector<ParameterIndices> &curve_indices,
                        const unsigned int p)
    {
      json &f = tree["functional"][curve.name];
      f["times_s"] = curve.times_s;
      for (const auto &[index, unused] : curve_indices[0])
        for (std::size_t t = 0; t < curve_indices.size(); ++t)
          {
            json row = json::array();
            for (unsigned int i = 0; i < p; ++i)
              row.push_back(finite_or_null(curve_indices[t].at(index)[i].value));
            f[index].push_back(row);
          }
    }

    // Sobol': the same estimators on the first N/4 and N/2 rows.
    void add_sobol_convergence(json &tree, const MethodRun &run, const DesignOutputs &d,
                               const std::vector<ParameterIndices> &indices, const Reported &reported)
    {
      const std::size_t N = run.o.base_samples();
      tree["convergence"]["samples"] = {N / 4, N / 2, N};
      std::vector<std::vector<ParameterIndices>> at;
      for (const std::size_t rows : {N / 4, N / 2})
        at.push_back(run.indices(d, reported.observables, rows));
      at.push_back(indices);
      for (std::size_t k = 0; k < reported.observables.size(); ++k)
        for (unsigned int i = 0; i < run.ranges.size(); ++i)
          for (const char *index : {"first_order", "total"})
            {
              json &c = tree["convergence"][reported.observables[k].name][run.ranges[i].name][index];
              for (const auto &level : at)
                {
                  const IndexEstimate &e = level[k].at(index)[i];
                  c["value"].push_back(finite_or_null(e.value));
                  c["lower95"].push_back(finite_or_null(e.lower95));
                  c["upper95"].push_back(finite_or_null(e.upper95));
                }
            }
    }

    // One-at-a-time: each parameter's sweep and the scalars along it.
    void add_oat_sweeps(json &tree, const MethodRun &run, const DesignOutputs &d, const std::vector<Observable> &scalars)
    {
      const unsigned int K = run.o.base_samples();
      for (unsigned int i = 0; i < run.ranges.size(); ++i)
        {
          json &sweep = tree["oat"][run.ranges[i].name];
          for (unsigned int k = 0; k < K; ++k)
            {
              sweep["values"].push_back(run.points[i * K + k][i]);
              for (std::size_t c = 0; c < scalars.size(); ++c)
                sweep[scalars[c].name].push_back(finite_or_null(d.outputs[i * K + k][c]));
            }
        }
    }

    // Local: the Fisher information of the stated noise, its eigen-directions and what it determines.
    void add_fisher(json &tree, const LocalResult &local, const std::vector<ParameterRange> &ranges, const double noise)
    {
      const unsigned int p = ranges.size();
      const FitStatistics &F = local.fisher;
      json &f = tree["fisher"];
      f["noise_relative"] = noise;
      f["observations"] = local.fisher_columns.size();
      f["parameters"] = F.names;
      f["correlation"] = matrix_json(F.correlation);
      f["eigenvalues"] = json::array();
      for (Eigen::Index k = 0; k < F.singular_values.size(); ++k)
        f["eigenvalues"].push_back(F.singular_values(k) * F.singular_values(k));
      f["eigenvectors"] = matrix_json(F.directions);
      f["half_width95_decades"] = json::array();
      for (unsigned int i = 0; i < p; ++i)
        {
          f["determined"].push_back(F.determined[i] ? 1 : 0);
          f["half_width95_decades"].push_back(finite_or_null(F.half_width(i) / std::log(10.0)));
          if (local.practically_unidentifiable[i])
            f["unidentifiable"].push_back(ranges[i].name);
        }
      for (unsigned int k = 0; k < F.rank; ++k)
        {
          char text[512];
          std::snprintf(text, sizeof text, "%s (95 %% half-width %.3g in ln units)", F.combination(k).c_str(),
                        F.t_quantile / F.singular_values(k));
          f["combinations"].push_back(text);
        }
      for (unsigned int k = F.rank; k < p; ++k)
        f["undetermined_combinations"].push_back(F.combination(k));
      if (!f.contains("unidentifiable"))
        f["unidentifiable"] = json::array();
    }
  } // namespace

  json run_sensitivity(const SensitivityScene &scene, const std::vector<ParameterRange> &ranges,
                       const SensitivityOptions &o, EvaluationPool &pool, json &evaluations)
  {
    o.validate();
    dealii::Timer timer;
    const MethodRun run = design(ranges, o);
    std::string plan;
    const std::vector<PooledEvaluation> results = evaluate_design(scene, run, pool, plan);

    const std::vector<Observable> scalars = scene.observables();
    const FunctionalObservable curve = scene.functional();
    json warnings = json::array();
    const Outcome done = outcome(results, scalars.size() + curve.times_s.size(), warnings);
    const DesignOutputs &d = done.d;
    json tree = describe_run(scene, ranges, o, done.reached == results.size());
    const Reported reported = reported_observables(scalars, curve, tree);
    for (const auto &u : scene.unseen())
      for (const auto &r : ranges)
        if (r.name == u)
          warnings.push_back("the " + scene.level() + " level does not depend on " + u + ": its indices are 0");
    if (o.method == SensitivityMethod::sobol && (o.base_samples() & (o.base_samples() - 1)) != 0)
      warnings.push_back("N = " + std::to_string(o.base_samples()) +
                         " is not a power of 2, where the Sobol' sequence is balanced");

    tree["cost"] = {{"evaluations", results.size()}, {"resumed", done.resumed}, {"failed", done.failed},
                    {"ranks", pool.ranks()}, {"threads_per_rank", dealii::MultithreadInfo::n_threads()},
                    {"seconds", timer.wall_time()}, {"plan", plan}};
    evaluations = {{"points", run.points}, {"outputs", d.outputs}, {"valid", std::vector<int>(d.valid.begin(), d.valid.end())}};
    if (!scene.exact_indices().is_null())
      tree["exact"] = scene.exact_indices();
    if (done.reached < results.size())
      {
        tree["warnings"] = warnings;
        return tree;
      }

    // One analysis of the reported observables and the curve's times together, then split.
    std::vector<ReportedObservable> all = reported.observables;
    all.insert(all.end(), reported.per_time.begin(), reported.per_time.end());
    std::vector<ParameterIndices> indices;
    LocalResult local;
    if (o.method == SensitivityMethod::local)
      {
        local = local_sensitivities(ranges, o.step, d, all, reported.column_names, o.noise);
        indices = local.elasticity;
        for (const auto &w : local.step_warnings)
          warnings.push_back(w);
      }
    else
      indices = run.indices(d, all);
    const std::vector<ParameterIndices> curve_indices(indices.begin() + long(reported.observables.size()), indices.end());
    indices.resize(reported.observables.size());
    add_indices(tree, indices, reported, ranges, o.method);
    if (!curve.empty())
      add_functional(tree, curve, curve_indices, ranges.size());
    if (o.method == SensitivityMethod::sobol)
      add_sobol_convergence(tree, run, d, indices, reported);
    if (o.method == SensitivityMethod::oat)
      add_oat_sweeps(tree, run, d, scalars);
    if (o.method == SensitivityMethod::local)
      add_fisher(tree, local, ranges, o.noise);
    tree["warnings"] = warnings;
    return tree;
  }
} // namespace jointcal
