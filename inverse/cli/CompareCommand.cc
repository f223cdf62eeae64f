// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/CompareCommand.h"

#include "forward/ParameterFile.h"
#include "forward/io/AtomicFile.h"
#include "forward/io/RunRecord.h"
#include "forward/morphometrics/SurfaceInput.h"
#include "inverse/EvaluationPool.h"
#include "inverse/ResultTree.h"
#include "inverse/RunOutputs.h"
#include "inverse/cli/FitGrowthCommand.h"
#include "inverse/cli/OptionChecks.h"
#include "inverse/humerus/HypothesisComparison.h"
#include "inverse/humerus/HypothesisFile.h"
#include "inverse/humerus/NestedBootstrap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <tuple>
#include <memory>
#include <numeric>
#include <optional>

namespace jointcal
{
  namespace
  {
    using nlohmann::json;

    std::string names(const std::vector<std::string> &list)
    {
      std::string text;
      for (const auto &n : list)
        text += (text.empty() ? "" : ",") + n;
      return text;
    }

    // Whether the hypothesis frees no load parameter (only the rates and α).
    bool frees_no_load_parameter(const Hypothesis &h)
    {
      return std::all_of(h.free.begin(), h.free.end(),
                         [](const std::string &p) { return p == "k_b" || p == "k_m" || p == "alpha"; });
    }

    // OUTPUT without its extension, then .NAME.EXTENSION: the files of one hypothesis.
    std::string hypothesis_file(const std::string &output, const std::string &name, const std::string &extension)
    {
      std::filesystem::path p(output);
      return (p.parent_path() / (p.stem().string() + "." + name + extension)).string();
    }

    // The fit's free parameters by name: value, unit and the ends of the 95 % profile interval.
    json free_parameters(const json &fit_summary)
    {
      json free = json::object();
      for (const auto &p : fit_summary.at("free_parameters"))
        {
          json q = {{"value", p.at("value")}, {"unit", p.at("unit")}};
          if (p.contains("interval95") && p.at("interval95").is_object())
            {
              const json &i = p.at("interval95");
              q["lower95"] = i.at("lower"), q["upper95"] = i.at("upper");
              q["open_below"] = i.value("open_below", false), q["open_above"] = i.value("open_above", false);
            }
          free[p.at("name").get<std::string>()] = q;
        }
      return free;
    }

    // The metrics of the measured mean maps beside the means of the limbs' metrics: a mean map is
    // not the map of a mean limb, and the fit aims at the limbs' means.
    json mean_map_gap(const std::string &mean_maps, const GrowthTargets &targets)
    {
      json gap = json::object();
      for (const auto &[group, dataset, limbs] : {std::tuple{"control", "/DMSO_HeatmapMean", &targets.control},
                                                  std::tuple{"gsk101", "/GSK_HeatmapMean", &targets.gsk101}})
        {
          const MetricValues m = fitted_metric_values(epicondyle_metrics(read_surface_map(mean_maps, dataset)));
          for (std::size_t k = 0; k < n_fitted_metrics; ++k)
            gap[group][fitted_metrics[k]] = {{"mean_map", m[k]}, {"limbs_mean", (*limbs)[k].mean},
                                             {"limbs_se", (*limbs)[k].se}};
        }
      return gap;
    }

    void print_comparison(const HypothesisRanking &r, const json &table, std::FILE *out)
    {
      std::fprintf(out, "\nhypotheses ranked by %s (%u observations; chi2 %s)\n", r.criterion.c_str(),
                   r.scores.front().observations, table.at("chi2_weights").get<std::string>().c_str());
      std::fprintf(out, "  %-18s %2s %9s %3s %9s %9s %8s %7s %9s %8s %8s %9s %9s\n", "hypothesis", "k", "chi2", "dof",
                   "p", "AICc", "delta", "weight", "BIC", "rms c", "rms g", "GSK lat", "lat az c");
      for (const std::size_t i : r.order)
        {
          const HypothesisScore &s = r.scores[i];
          const json &h = table.at("hypotheses").at(s.name);
          const auto number = [](const json &v) { return v.is_number() ? v.get<double>() : std::nan(""); };
          std::fprintf(out, "  %-18s %2u %9.4g %3d %9.3g %9.4g %8.3g %7.3f %9.4g %8.4f %8.4f %9.4f %9.1f\n",
                       s.name.c_str(), s.parameters(), s.chi2, s.degrees_of_freedom(), s.p_value(), s.aicc(),
                       r.delta[i], r.weight[i], s.bic(), number(h["map_rms"]["control"]),
                       number(h["map_rms"]["gsk101"]), number(h["gsk101_lateral_area"]),
                       number(h["predicted"]["control"]["lateral_epicondyle"]["centroid_azimuth_deg"]));
        }
      std::fprintf(out, "  (k free parameters; rms c, rms g: map RMS [R]; GSK lat: predicted GSK101 lateral area "
                        "[R^2]; lat az c: predicted control lateral centroid azimuth [deg])\n");
      for (const auto &t : r.nested)
        {
          std::fprintf(out, "  nested: %s within %s (+%zu): delta chi2 = %.4g, LR p = %.3g%s, scaled F p = %.3g; %s\n",
                       t.null.c_str(), t.alternative.c_str(), t.added.size(), t.delta_chi2, t.likelihood_ratio_p,
                       t.boundary ? " (boundary mixture)" : "", t.scaled_f_p, t.reading.c_str());
          const json &test = table.at("nested").at(t.null + " within " + t.alternative);
          if (test.contains("bootstrap"))
            {
              const json &b = test["bootstrap"];
              double largest = 0;
              for (const auto &d : b.at("delta_chi2"))
                largest = std::max(largest, d.get<double>());
              std::fprintf(out, "    parametric bootstrap: p = %.3g (%d of %zu replicates drawn under '%s' reach delta chi2 "
                                "%.4g; their largest %.4g)\n",
                           b.at("p_value").get<double>(), b.at("exceed").get<int>(), b.at("delta_chi2").size(),
                           t.null.c_str(), t.delta_chi2, largest);
            }
          else if (test.contains("bootstrap_not_run"))
            std::fprintf(out, "    no bootstrap: %s\n", test["bootstrap_not_run"].get<std::string>().c_str());
        }
    }

  } // namespace

  int run_compare(CompareSettings s)
  {
    require_writable({{"--output", s.output}, {"--summary", s.summary}, {"--figure", s.figure}});
    if (s.bootstrap.local_evaluations == 0)
      throw InputError("option --bootstrap-evaluations: a replicate's fit needs at least one evaluation");
    const std::vector<Hypothesis> hypotheses = read_hypotheses(s.hypotheses);
    const GrowthTargets targets = growth_fit_targets(s.fit);
    if (s.bootstrap.replicates > 0 && targets.map_term())
      throw InputError("option --bootstrap: not with a map term (--map-noise): a replicate cannot draw a measured map");
    // Fewest free parameters first: a hypothesis's search then starts also from the optimum of
    // each fitted one it nests (the same configuration, fewer free parameters), so its χ² is at
    // most theirs, as it must be.
    std::vector<std::size_t> order(hypotheses.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return hypotheses[a].free.size() < hypotheses[b].free.size(); });
    std::vector<GrowthFitRequest> requests(hypotheses.size());
    std::map<std::string, std::string> shared; // configuration → the journal of its rate-only hypotheses
    if (!s.journal.empty())
      {
        if (!std::filesystem::is_regular_file(s.journal))
          throw InputError("option --journal: no such file " + s.journal + " (fit-growth writes OUTPUT.journal)");
        shared.emplace("", s.journal); // read back by the base configuration's first rate-only hypothesis too
      }
    for (const std::size_t i : order) // every request checked before the first cycle, in the order they run
      {
        const Hypothesis &h = hypotheses[i];
        FitGrowthSettings f = s.fit;
        f.free = h.free, f.config.clear();
        if (!h.km_range.empty())
          f.km_range = h.km_range;
        // Hypotheses of one configuration that free no load parameter share their cycles: one
        // journal, which the later ones read back.
        std::string journal = hypothesis_file(s.output, h.name, ".journal");
        if (frees_no_load_parameter(h))
          {
            const auto [it, first] = shared.emplace(h.configuration, journal);
            journal = it->second, f.resume = f.resume || !first;
          }
        GrowthFitRequest q = growth_fit_request(f, journal);
        if (!s.fit.config.empty())
          q.configs.push_back(s.fit.config);
        if (!h.configuration.empty())
          q.configs.push_back(h.configuration);
        require_writable({{"--output (" + h.name + ")", hypothesis_file(s.output, h.name, ".h5")},
                          {"--output (" + h.name + " journal)", q.journal}});
        requests[i] = q;
      }
    const GrowthFitOptions &o = requests.front().fit;
    if (!s.fit.quiet)
      std::printf("compare: %zu hypotheses from %s. Budget: 3 response cycles per configuration (shared by its "
                  "hypotheses that free no load parameter; read back when a journal has them), 2 more per loading "
                  "of a load search; per hypothesis at most %u + %u search, %u map and "
                  "about %u profile evaluations of about 0.1-1 s each at level a\n",
                  hypotheses.size(), s.hypotheses.c_str(), o.global_evaluations, o.local_evaluations,
                  o.map_points * o.map_points, 4 * o.profile_points * 3 * 25);
    if (!s.fit.quiet && s.bootstrap.replicates > 0)
      std::printf("  and a parametric bootstrap per nested test of alpha = 0: %u replicates x 2 fits x at most %u "
                  "evaluations (seed %llu)\n",
                  s.bootstrap.replicates, s.bootstrap.local_evaluations,
                  static_cast<unsigned long long>(s.bootstrap.seed));

    json table = {{"command", "compare"}, {"command_line", invocation()}, {"hypotheses_file", s.hypotheses},
                  {"targets", targets.source}, {"objective", word(growth_objectives(), o.objective)},
                  {"chi2_weights", targets.correlated ? "covariance of the metrics" : "diagonal"},
                  {"hypotheses", json::object()}};
    std::vector<std::string> outputs;
    std::vector<std::optional<GrowthEvaluation>> optimum(hypotheses.size());
    std::vector<std::shared_ptr<const GrowthModel>> models(hypotheses.size()); // of the rate-only fits
    std::vector<HypothesisScore> scores(hypotheses.size());
    for (std::size_t n = 0; n < order.size(); ++n)
      {
        const std::size_t i = order[n];
        const Hypothesis &h = hypotheses[i];
        if (!s.fit.quiet)
          std::printf("\nhypothesis %zu of %zu: %s (%s; free %s)\n", n + 1, hypotheses.size(), h.name.c_str(),
                      h.configuration.empty() ? "base configuration" : h.configuration.c_str(),
                      names(h.free).c_str());
        GrowthFitRequest &q = requests[i];
        const bool alpha = std::count(h.free.begin(), h.free.end(), "alpha") > 0;
        for (std::size_t j = 0; j < hypotheses.size(); ++j)
          if (optimum[j] && nests(hypotheses[j].configuration, hypotheses[j].free, h.configuration, h.free))
            q.fit.starts.push_back(search_point(*optimum[j], alpha));
        GrowthFitRun run = run_growth_fit(q, targets);
        optimum[i] = run.fit.evaluations[run.fit.best];
        if (s.bootstrap.replicates > 0 && alpha) // an alternative of a test of α = 0
          models[i] = run.model;
        run.in.command_line = invocation();
        const LoadFitResult *loads = run.loads ? &*run.loads : nullptr;
        const json fit = growth_fit_summary(run.in, run.fit, run.maps, loads, &run.load_options);
        if (mpi_rank() == 0)
          {
            const std::string file = hypothesis_file(s.output, h.name, ".h5");
            write_growth_fit_result(file, run.in, run.fit, run.maps, loads, &run.load_options);
            outputs.push_back(file);
            if (std::find(outputs.begin(), outputs.end(), requests[i].journal) == outputs.end())
              outputs.push_back(requests[i].journal);
          }
        HypothesisScore score;
        score.name = h.name, score.free = h.free, score.chi2 = run.fit.evaluations[run.fit.best].chi2;
        score.observations = unsigned(run.fit.terms.size());
        score.configuration = h.configuration; // on the same base: the same model up to its free parameters
        // A parameter whose configured value (its value under a nested null) is an end of its range.
        const double configured_alpha = run.configuration.growth.treated_mechanosensitivity;
        if (configured_alpha == 0 || configured_alpha == 1)
          score.on_bound.push_back("alpha");
        for (const FreeLoadParameter &p : run.load_options.free)
          {
            const auto [lower, upper] = p.parameter->range(run.configuration.loading);
            const double v = p.parameter->of(run.configuration.loading);
            if (v == lower || v == upper)
              score.on_bound.push_back(p.parameter->name);
          }
        scores[i] = score;
        table["hypotheses"][h.name] = {
          {"configuration", h.configuration.empty() ? "(base)" : h.configuration},
          {"free_parameters", free_parameters(fit)},
          {"chi2", score.chi2},
          {"dof", score.degrees_of_freedom()},
          {"aic", score.aic()},
          {"aicc", finite_or_null(score.aicc())},
          {"bic", score.bic()},
          {"p_value", finite_or_null(score.p_value())},
          {"map_rms", fit.at("map_rms_difference")},
          {"floor", fit.at("floor")},
          {"gsk101_lateral_area", run.fit.evaluations[run.fit.best].gsk101[0]},
          {"predicted", fit.at("predicted")},
          {"findings", run.fit.findings}};
      }
    const HypothesisRanking r = rank_hypotheses(scores);
    json ranking = json::array(), nested = json::object();
    for (const std::size_t i : r.order)
      {
        ranking.push_back(r.scores[i].name);
        table["hypotheses"][r.scores[i].name]["delta"] = r.delta[i];
        table["hypotheses"][r.scores[i].name]["weight"] = r.weight[i];
      }
    const auto index = [&](const std::string &name) {
      return std::size_t(std::find_if(hypotheses.begin(), hypotheses.end(), [&](auto &h) { return h.name == name; }) -
                         hypotheses.begin());
    };
    for (const auto &t : r.nested)
      {
        json &test = nested[t.null + " within " + t.alternative] = {
          {"added", t.added}, {"delta_chi2", t.delta_chi2}, {"likelihood_ratio_p", t.likelihood_ratio_p},
          {"boundary_mixture", t.boundary}, {"scaled_f", finite_or_null(t.scaled_f)},
          {"scaled_f_p", finite_or_null(t.scaled_f_p)}, {"dispersion", finite_or_null(t.dispersion)},
          {"reading", t.reading}};
        if (!t.boundary || s.bootstrap.replicates == 0)
          continue;
        const std::size_t n0 = index(t.null), n1 = index(t.alternative);
        GrowthFitOptions null_fit = requests[n0].fit, alternative_fit = requests[n1].fit;
        null_fit.free_alpha = false, alternative_fit.free_alpha = true; // as run_growth_fit set them from `free`
        if (t.added != std::vector<std::string>{"alpha"})
          test["bootstrap_not_run"] = "the added load parameter '" + t.added[0] +
                                      "' would need its own cycles in every replicate";
        else if (!models[n1])
          test["bootstrap_not_run"] = "the hypotheses free load parameters: one model per loading";
        else if (null_fit.log10_kb_min != alternative_fit.log10_kb_min ||
                 null_fit.log10_kb_max != alternative_fit.log10_kb_max ||
                 null_fit.log10_km_min != alternative_fit.log10_km_min ||
                 null_fit.log10_km_max != alternative_fit.log10_km_max)
          test["bootstrap_not_run"] = "the two hypotheses search different rate ranges (km-range)";
        if (test.contains("bootstrap_not_run"))
          continue;
        if (!s.fit.quiet)
          std::printf("parametric bootstrap of %s within %s: %u replicates ...\n", t.null.c_str(),
                      t.alternative.c_str(), s.bootstrap.replicates);
        const BootstrapTest b = bootstrap_nested_test(*models[n1], targets, null_fit, *optimum[n0], alternative_fit,
                                                      *optimum[n1], t.delta_chi2, s.bootstrap);
        test["bootstrap"] = {{"replicates", b.delta_chi2.size()}, {"exceed", b.exceed}, {"p_value", b.p_value},
                             {"delta_chi2", b.delta_chi2}, {"local_evaluations", s.bootstrap.local_evaluations},
                             {"seed", s.bootstrap.seed}, {"seconds", b.seconds}};
      }
    table["criterion"] = r.criterion, table["observations"] = r.scores.front().observations;
    table["ranking"] = ranking, table["nested"] = nested;
    if (!s.fit.mean_maps.empty())
      table["mean_map_gap"] = mean_map_gap(s.fit.mean_maps, targets);
    if (mpi_rank() != 0)
      return 0;
    print_comparison(r, table, stdout);
    if (table.contains("mean_map_gap"))
      {
        const json &g = table["mean_map_gap"]["control"]["lateral_epicondyle_area"];
        std::printf("  the control mean map's lateral area is %.4g R^2, the mean of the limbs' %.4g +- %.2g: a "
                    "mean map is not the map of a mean limb\n",
                    g["mean_map"].get<double>(), g["limbs_mean"].get<double>(), g["limbs_se"].get<double>());
      }
    write_result_tree(s.output, table);
    outputs.insert(outputs.begin(), s.output);
    draw_report_figure("hypothesis_comparison.py", s.output, s.figure, outputs);
    if (!s.summary.empty())
      write_json_summary(s.summary, table, outputs);
    print_outputs(outputs);
    return 0;
  }

  void add_compare_command(CLI::App &app, int &status)
  {
    auto s = std::make_shared<CompareSettings>();
    auto *cmd = app.add_subcommand("compare", "fit each growth hypothesis of a list on the same targets and rank "
                                              "them (AICc, Akaike weights, nested tests); the fits' options as "
                                              "fit-growth's, but --map-points 0 and --profile-points 9 by default");
    cmd->add_option("--hypotheses", s->hypotheses, "the list: one hypothesis per line, NAME CONFIGURATION(.prm or -) "
                                                   "FREE(k_b,k_m,...)")->required()->check(CLI::ExistingFile);
    add_growth_fit_options(*cmd, s->fit);
    s->fit.fit.map_points = 0, s->fit.fit.profile_points = 9; // the ranking needs the minima; profiles give intervals
    cmd->add_option("--bootstrap", s->bootstrap.replicates,
                    "replicates of a parametric bootstrap of each nested test of alpha = 0 (the null on its bound): "
                    "targets drawn about the null's fitted metrics with their errors, both hypotheses refitted "
                    "(default 0: none; 99 gives p to 0.01)");
    cmd->add_option("--bootstrap-evaluations", s->bootstrap.local_evaluations,
                    "local evaluations per replicate and hypothesis (default 40)");
    cmd->add_option("--output", s->output, "HDF5 result (default compare.h5; each hypothesis's fit is "
                                           "OUTPUT-STEM.NAME.h5, its journal OUTPUT-STEM.NAME.journal)");
    cmd->add_option("--journal", s->journal, "journal of the base configuration's hypotheses that free no load "
                                             "parameter, read back and extended, e.g. a fit-growth's OUTPUT.journal "
                                             "with the same options (default OUTPUT-STEM.NAME.journal of the first)");
    cmd->add_option("--summary", s->summary, "JSON summary file");
    cmd->add_option("--figure", s->figure, "figure: the predicted maps of the best three beside the measured ones "
                                           "(PNG; empty: none)");
    cmd->callback([s, &status]() { status = run_compare(*s); });
  }
} // namespace jointcal
