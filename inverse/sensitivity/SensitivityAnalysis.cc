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
    const char *main_index(const std::string &method)
    {
      return method == "sobol" ? "total" : method == "morris" ? "mu_star" : method == "local" ? "elasticity" : "swing";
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
        if (o.method == "sobol")
          return sobol_indices(d, p, o.base_samples(), rows ? rows : o.base_samples(), observables, o.bootstrap, o.seed);
        if (o.method == "morris")
          return morris_indices(morris, d, p, observables, o.bootstrap, o.seed);
        return oat_swings(d, p, o.base_samples(), observables);
      }
    };
  } // namespace

  void SensitivityOptions::validate() const
  {
    if (method != "local" && method != "oat" && method != "morris" && method != "sobol")
      throw InputError("option --method: '" + method + "' is not one of local, oat, morris, sobol");
    if (samples && method != "sobol" && method != "oat")
      throw InputError("option --samples: applies to the sobol and oat methods only, not " + method);
    if (method == "sobol" && base_samples() < 16)
      throw InputError("option --samples: Sobol' indices need at least 16 base samples");
    if (method == "oat" && base_samples() < 2)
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
    return samples.value_or(method == "sobol" ? 1024 : method == "oat" ? 9 : 0);
  }

  json run_sensitivity(const SensitivityScene &scene, const std::vector<ParameterRange> &ranges,
                       const SensitivityOptions &o, EvaluationPool &pool, json &evaluations)
  {
    o.validate();
    dealii::Timer timer;
    const unsigned int p = ranges.size();
    MethodRun run{o, ranges, {}, {}};
    if (o.method == "local")
      run.points = local_points(ranges, o.step);
    else if (o.method == "oat")
      run.points = oat_points(ranges, o.base_samples());
    else if (o.method == "morris")
      run.morris = morris_design(p, o.trajectories, o.levels, o.seed), run.points = to_values(ranges, run.morris.points);
    else
      run.points = to_values(ranges, saltelli_points(p, o.base_samples()));

    std::vector<ParameterValues> values(run.points.size());
    std::vector<json> keys;
    std::vector<std::string> groups;
    for (std::size_t k = 0; k < run.points.size(); ++k)
      {
        for (unsigned int i = 0; i < p; ++i)
          values[k][ranges[i].name] = run.points[k][i];
        keys.push_back(json(values[k]));
        groups.push_back(scene.shared_work(values[k]));
      }
    if (o.progress && pool.root())
      std::printf("sensitivity of the %s scene (%s level) by %s: %zu evaluations on %u rank(s), %u thread(s) each; "
                  "%zu journaled\n",
                  scene.name().c_str(), scene.level().c_str(), o.method.c_str(), run.points.size(), pool.ranks(),
                  dealii::MultithreadInfo::n_threads(), pool.journaled()), std::fflush(stdout);
    const std::string plan = scene.plan(values);
    if (o.progress && pool.root() && !plan.empty())
      std::printf("  cost: %s\n", plan.c_str()), std::fflush(stdout);
    const auto results = pool.evaluate(keys, groups, [&](std::size_t k) { return scene.evaluate(values[k]); },
                                       o.max_seconds, o.progress);

    // The design's outputs, failed rows marked.
    const std::vector<Observable> scalars = scene.observables();
    const FunctionalObservable curve = scene.functional();
    const std::size_t m = scalars.size() + curve.times_s.size();
    DesignOutputs d;
    std::size_t failed = 0, resumed = 0, reached = 0;
    json warnings = json::array();
    for (const auto &r : results)
      {
        reached += r.done, resumed += r.resumed;
        const bool ok = r.done && r.error.empty() && r.values.size() == m;
        if (r.done && !r.error.empty() && failed++ < 3)
          warnings.push_back("an evaluation failed: " + r.error);
        d.outputs.push_back(ok ? r.values : std::vector<double>(m, nan));
        d.valid.push_back(ok);
      }
    if (failed > 3)
      warnings.push_back(std::to_string(failed) + " evaluations failed in all; their rows are left out");

    json tree = {{"result_type", "sensitivity"}, {"scene", scene.name()},  {"method", o.method},
                 {"level", scene.level()},       {"samples", o.base_samples()}, {"trajectories", o.trajectories},
                 {"levels", o.levels},           {"seed", o.seed},        {"bootstrap", o.bootstrap},
                 {"complete", reached == results.size()}};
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
    // Reported observables: the scalars, then the curve integrated over its times.
    std::vector<ReportedObservable> reported;
    std::vector<std::string> column_names;
    for (std::size_t k = 0; k < scalars.size(); ++k)
      {
        reported.push_back({scalars[k].name, {k}}), column_names.push_back(scalars[k].name);
        tree["observables"]["names"].push_back(scalars[k].name), tree["observables"]["unit"].push_back(scalars[k].unit);
      }
    std::vector<ReportedObservable> per_time;
    if (!curve.empty())
      {
        ReportedObservable integrated{curve.name, {}};
        for (std::size_t t = 0; t < curve.times_s.size(); ++t)
          {
            integrated.columns.push_back(scalars.size() + t);
            per_time.push_back({curve.name, {scalars.size() + t}});
            char name[64];
            std::snprintf(name, sizeof name, "%s(t=%.4g s)", curve.name.c_str(), curve.times_s[t]);
            column_names.push_back(name);
          }
        reported.push_back(integrated);
        tree["observables"]["names"].push_back(curve.name), tree["observables"]["unit"].push_back(curve.unit);
      }
    for (const auto &u : scene.unseen())
      for (const auto &r : ranges)
        if (r.name == u)
          warnings.push_back("the " + scene.level() + " level does not depend on " + u + ": its indices are 0");
    if (o.method == "sobol" && (o.base_samples() & (o.base_samples() - 1)) != 0)
      warnings.push_back("N = " + std::to_string(o.base_samples()) +
                         " is not a power of 2, where the Sobol' sequence is balanced");

    const double seconds = timer.wall_time();
    tree["cost"] = {{"evaluations", results.size()}, {"resumed", resumed}, {"failed", failed},
                    {"ranks", pool.ranks()}, {"threads_per_rank", dealii::MultithreadInfo::n_threads()},
                    {"seconds", seconds}, {"plan", plan}};
    evaluations = {{"points", run.points}, {"outputs", d.outputs}, {"valid", std::vector<int>(d.valid.begin(), d.valid.end())}};
    if (!scene.exact_indices().is_null())
      tree["exact"] = scene.exact_indices();
    if (reached < results.size())
      {
        tree["warnings"] = warnings;
        return tree;
      }

    // The indices.
    std::vector<ParameterIndices> indices, curve_indices;
    LocalResult local;
    // One analysis of the reported observables and the curve's times together, then split.
    std::vector<ReportedObservable> all = reported;
    all.insert(all.end(), per_time.begin(), per_time.end());
    if (o.method == "local")
      {
        local = local_sensitivities(ranges, o.step, d, all, column_names, o.noise);
        indices = local.elasticity;
        for (const auto &w : local.step_warnings)
          warnings.push_back(w);
      }
    else
      indices = run.indices(d, all);
    curve_indices.assign(indices.begin() + reported.size(), indices.end());
    indices.resize(reported.size());
    const std::string rank_by = main_index(o.method);
    for (std::size_t k = 0; k < reported.size(); ++k)
      {
        json &obs = tree["indices"][reported[k].name];
        for (const auto &[index, estimates] : indices[k])
          for (unsigned int i = 0; i < p; ++i)
            obs[ranges[i].name][index] = estimate_json(estimates[i]);
        std::vector<unsigned int> order(p);
        std::iota(order.begin(), order.end(), 0u);
        const auto &main = indices[k].at(rank_by);
        const auto size = [&](unsigned int i) { return std::isfinite(main[i].value) ? std::abs(main[i].value) : -1.0; };
        std::stable_sort(order.begin(), order.end(), [&](unsigned int a, unsigned int b) { return size(a) > size(b); });
        for (const unsigned int i : order)
          tree["ranking"][reported[k].name].push_back(ranges[i].name);
      }
    if (!curve.empty())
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
    if (o.method == "sobol") // the same estimators on the first N/4 and N/2 rows
      {
        const std::size_t N = o.base_samples();
        tree["convergence"]["samples"] = {N / 4, N / 2, N};
        std::vector<std::vector<ParameterIndices>> at;
        for (const std::size_t rows : {N / 4, N / 2})
          at.push_back(run.indices(d, reported, rows));
        at.push_back(indices);
        for (std::size_t k = 0; k < reported.size(); ++k)
          for (unsigned int i = 0; i < p; ++i)
            for (const char *index : {"first_order", "total"})
              {
                json &c = tree["convergence"][reported[k].name][ranges[i].name][index];
                for (const auto &level : at)
                  {
                    const IndexEstimate &e = level[k].at(index)[i];
                    c["value"].push_back(finite_or_null(e.value));
                    c["lower95"].push_back(finite_or_null(e.lower95));
                    c["upper95"].push_back(finite_or_null(e.upper95));
                  }
              }
      }
    if (o.method == "oat")
      for (unsigned int i = 0; i < p; ++i)
        {
          json &sweep = tree["oat"][ranges[i].name];
          const unsigned int K = o.base_samples();
          for (unsigned int k = 0; k < K; ++k)
            {
              sweep["values"].push_back(run.points[i * K + k][i]);
              for (std::size_t c = 0; c < scalars.size(); ++c)
                sweep[scalars[c].name].push_back(finite_or_null(d.outputs[i * K + k][c]));
            }
        }
    if (o.method == "local")
      {
        const FitStatistics &F = local.fisher;
        json &f = tree["fisher"];
        f["noise_relative"] = o.noise;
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
    tree["warnings"] = warnings;
    return tree;
  }
} // namespace jointcal
