// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/GrowthFitOutput.h"

#include "forward/ParameterFile.h"
#include "forward/io/Hdf5Probe.h"
#include "forward/io/AtomicFile.h"
#include "forward/io/RunRecord.h"
#include "inverse/RunOutputs.h"
#include "inverse/humerus/LoadFitOutput.h"

#include <deal.II/base/hdf5.h>
#include <deal.II/lac/full_matrix.h>

#include <cmath>
#include <limits>

namespace jointcal
{
  namespace
  {
    const char *const stages[] = {"global", "local", "map", "profile k_b", "profile k_m", "profile combination",
                                  "profile alpha", "start"};

    unsigned int stage_code(const std::string &s)
    {
      for (unsigned int k = 0; k < 8; ++k)
        if (s == stages[k])
          return k;
      return 8;
    }

    const char *metric_unit(const std::string &metric) { return metric.find("area") != std::string::npos ? "R^2" : "R^3"; }
  } // namespace

  MapDifference map_difference(const MeanMaps &measured, const GroupPrediction &p)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (measured.empty())
      return {nan, nan, {}, {}};
    return {map_rms(p.control.map.h, measured.control), map_rms(p.gsk101.map.h, measured.gsk101), measured.control,
            measured.gsk101};
  }

  nlohmann::json feature_azimuths(const std::vector<double> &control, const std::vector<double> &gsk101)
  {
    nlohmann::json j;
    for (const auto &[group, map] : {std::pair{"control", &control}, std::pair{"gsk101", &gsk101}})
      for (const auto &[feature, azimuth] : centroid_azimuths(*map))
        j[group][feature]["centroid_azimuth_deg"] = finite_or_null(azimuth);
    return j;
  }

  void print_growth_fit(const GrowthFitInputs &in, const GrowthFitResult &r, const MapDifference &d, std::FILE *out)
  {
    const GrowthEvaluation &b = r.evaluations[r.best];
    std::fprintf(out, "\ngrowth fit (%s objective, fidelity %s, horizon S = %g cycles, SE per %s; targets: %s)\n",
                 word(growth_objectives(), r.objective).c_str(), word(growth_fidelities(), in.model.fidelity).c_str(),
                 in.model.horizon_cycles, word(sample_units(), in.targets.unit).c_str(),
                 in.targets.source.c_str());
    std::fprintf(out, "  k_b = %.4g 1/s   k_m = %.4g 1/(kPa s)   alpha = %.4g%s   chi2%s = %.4g with %u degrees of "
                      "freedom (p = %.3g)\n",
                 std::pow(10.0, b.log10_kb), std::pow(10.0, b.log10_km), b.alpha, r.free_alpha ? "" : " (fixed)",
                 in.targets.correlated ? " (with the metrics' covariance)" : "", b.chi2, r.degrees_of_freedom, r.p_value);
    std::fprintf(out, "  %zu evaluations (%u global, %u local, then map and profiles), %u from the journal, %u failed; "
                      "%.1f s\n",
                 r.evaluations.size(), r.global_evaluations, r.local_evaluations, r.resumed, r.failed, r.seconds);
    std::fprintf(out, "  stages: global %s; local %s\n", r.global_termination.empty() ? "(none)" : r.global_termination.c_str(),
                 r.local_termination.empty() ? "(none)" : r.local_termination.c_str());
    std::fprintf(out, "\n  %-38s %10s %10s %9s %9s\n", "chi2 term", "predicted", "measured", "SE", "chi2");
    for (const auto &t : r.terms)
      std::fprintf(out, "  %-38s %10.4f %10.4f %9.4f %9.3f\n", t.name.c_str(), t.predicted, t.measured, t.se, t.value());
    std::fprintf(out, "\n  predicted metrics (areas R^2, volumes R^3):\n  %-28s %10s %10s %10s %10s\n", "metric",
                 "control", "measured", "gsk101", "measured");
    for (std::size_t k = 0; k < n_fitted_metrics; ++k)
      std::fprintf(out, "  %-28s %10.4f %10.4f %10.4f %10.4f\n", fitted_metrics[k].c_str(), b.control[k],
                   in.targets.control[k].mean, b.gsk101[k], in.targets.gsk101[k].mean);
    if (std::isfinite(d.control))
      std::fprintf(out, "  RMS of predicted - measured mean map (h): control %.4f, gsk101 %.4f\n", d.control, d.gsk101);
    std::fprintf(out, "\n  what the data determine:\n");
    for (const auto &f : r.findings)
      std::fprintf(out, "  - %s\n", f.c_str());
  }

  namespace
  {
    using dealii::HDF5::Group;

    // What the fit was given: files with their hashes, the model, the bounds.
    void write_inputs(Group &h5, const GrowthFitInputs &in, const GrowthFitResult &r)
    {
      auto g = h5.create_group("inputs");
      g.set_attribute("command_line", in.command_line);
      g.set_attribute("resolved_parameters", in.resolved.dump());
      g.set_attribute("mesh", in.mesh.empty() ? std::string("(idealised humerus)") : in.mesh);
      write_file_hash(g, "mesh", in.mesh);
      write_file_hash(g, "targets", in.targets.source);
      write_file_hash(g, "mean_maps", in.mean_maps);
      write_file_hash(g, "permeability_source", in.permeability_source);
      g.set_attribute("supports", in.supports);
      g.set_attribute("drainage", in.drainage);
      g.set_attribute("configuration", in.configuration.empty() ? std::string("(embedded defaults)") : in.configuration);
      g.set_attribute("targets", in.targets.source);
      g.set_attribute("se_unit", word(sample_units(), in.targets.unit));
      g.set_attribute("objective", word(growth_objectives(), r.objective));
      g.set_attribute("fidelity", word(growth_fidelities(), in.model.fidelity));
      g.set_attribute("horizon_cycles", in.model.horizon_cycles);
      g.set_attribute("lattice", in.model.lattice);
      g.set_attribute("reference_kb_per_s", in.reference_kb);
      g.set_attribute("reference_km_per_kPa_s", in.reference_km);
      g.set_attribute("permeability_K0_um2", in.permeability_um2);
      g.set_attribute("permeability_source", in.permeability_source);
      g.set_attribute("mean_maps", in.mean_maps);
      g.set_attribute("log10_kb_lower", in.options.log10_kb_min), g.set_attribute("log10_kb_upper", in.options.log10_kb_max);
      g.set_attribute("log10_km_lower", in.options.log10_km_min), g.set_attribute("log10_km_upper", in.options.log10_km_max);
      g.set_attribute("units", std::string("k_b 1/s, k_m 1/(kPa s), areas R^2, volumes R^3, times s"));
    }

    // The group means and standard errors fitted.
    void write_targets(Group &h5, const GrowthFitInputs &in)
    {
      auto t = h5.create_group("targets");
      std::vector<double> cm, cs, gm, gs;
      std::string names;
      for (std::size_t k = 0; k < n_fitted_metrics; ++k)
        {
          cm.push_back(in.targets.control[k].mean), cs.push_back(in.targets.control[k].se);
          gm.push_back(in.targets.gsk101[k].mean), gs.push_back(in.targets.gsk101[k].se);
          names += (k ? "," : "") + fitted_metrics[k];
        }
      t.set_attribute("metrics", names);
      t.write_dataset("control_mean", cm), t.write_dataset("control_se", cs);
      t.write_dataset("gsk101_mean", gm), t.write_dataset("gsk101_se", gs);
    }

    // The response cycles behind the model, with their cost.
    void write_cycles(Group &h5, const GrowthFitInputs &in)
    {
      auto c = h5.create_group("cycles");
      for (const auto &cycle : in.cycles)
        {
          auto k = c.create_group(cycle.name);
          k.set_attribute("kb_per_s", cycle.kb), k.set_attribute("km_per_kPa_s", cycle.km);
          k.set_attribute("seconds", cycle.seconds), k.set_attribute("max_displacement_um", cycle.max_displacement_um);
          k.set_attribute("newton_iterations", cycle.newton_iterations);
          k.set_attribute("factorisations", cycle.factorisations);
          k.set_attribute("resumed_from_journal", cycle.resumed ? 1u : 0u);
        }
    }

    // Every evaluation: of the search, the map and the profiles.
    void write_evaluations(Group &h5, const GrowthFitResult &r)
    {
      auto e = h5.create_group("evaluations");
      std::vector<double> lkb, lkm, alpha, chi2, seconds, control, gsk101;
      std::vector<unsigned int> stage, resumed, failed;
      for (const auto &x : r.evaluations)
        {
          lkb.push_back(x.log10_kb), lkm.push_back(x.log10_km), alpha.push_back(x.alpha);
          chi2.push_back(x.chi2), seconds.push_back(x.seconds);
          control.insert(control.end(), x.control.begin(), x.control.end());
          gsk101.insert(gsk101.end(), x.gsk101.begin(), x.gsk101.end());
          stage.push_back(stage_code(x.stage)), resumed.push_back(x.resumed), failed.push_back(!x.error.empty());
          if (!x.error.empty())
            e.set_attribute("error_" + std::to_string(lkb.size() - 1), x.error);
        }
      e.set_attribute("stage_codes", std::string("0 global, 1 local, 2 map, 3 profile k_b, 4 profile k_m, 5 profile "
                                                 "combination, 6 profile alpha, 7 start"));
      e.set_attribute("metrics_layout", std::string("[evaluation * 4 + metric], metrics in /targets order"));
      e.write_dataset("log10_kb", lkb), e.write_dataset("log10_km", lkm), e.write_dataset("alpha", alpha);
      e.write_dataset("chi2", chi2);
      e.write_dataset("seconds", seconds), e.write_dataset("stage", stage);
      e.write_dataset("resumed", resumed), e.write_dataset("failed", failed);
      e.write_dataset("control_metrics", control), e.write_dataset("gsk101_metrics", gsk101);
    }

    // The estimate, its profile sets, the determined combination and the χ² terms.
    void write_estimates(Group &h5, const GrowthFitInputs &in, const GrowthFitResult &r)
    {
      const GrowthEvaluation &b = r.evaluations[r.best];
      auto s = h5.create_group("estimates");
      s.set_attribute("kb_per_s", std::pow(10.0, b.log10_kb));
      s.set_attribute("km_per_kPa_s", std::pow(10.0, b.log10_km));
      s.set_attribute("alpha", b.alpha);
      s.set_attribute("alpha_free", r.free_alpha ? 1u : 0u);
      s.set_attribute("chi2", b.chi2);
      s.set_attribute("chi2_correlated", in.targets.correlated ? 1u : 0u);
      s.set_attribute("degrees_of_freedom", r.degrees_of_freedom);
      s.set_attribute("p_value", r.p_value);
      s.set_attribute("combination_per_kPa_s", r.combination);
      s.set_attribute("combination_lower_per_kPa_s", r.combination_lower);
      s.set_attribute("combination_upper_per_kPa_s", r.combination_upper);
      s.set_attribute("floor", r.floor);
      for (const auto &[name, i] : {std::pair<std::string, ProfileLikelihood>{"kb", r.kb}, {"km", r.km},
                                    {"combination", r.combination_set}})
        {
          s.set_attribute("log10_" + name + "_lower95", i.lower()), s.set_attribute("log10_" + name + "_upper95", i.upper());
          s.set_attribute(name + "_open_below", i.open_below ? 1u : 0u);
          s.set_attribute(name + "_open_above", i.open_above ? 1u : 0u);
        }
      if (r.free_alpha)
        {
          s.set_attribute("alpha_lower95", r.alpha.lower()), s.set_attribute("alpha_upper95", r.alpha.upper());
          s.set_attribute("alpha_open_below", r.alpha.open_below ? 1u : 0u);
          s.set_attribute("alpha_open_above", r.alpha.open_above ? 1u : 0u);
        }
      std::string terms, findings;
      std::vector<double> predicted, measured, se;
      for (const auto &x : r.terms)
        {
          terms += (terms.empty() ? "" : ",") + x.name;
          predicted.push_back(x.predicted), measured.push_back(x.measured), se.push_back(x.se);
        }
      for (const auto &f : r.findings)
        findings += f + "\n";
      s.set_attribute("terms", terms);
      s.set_attribute("findings", findings);
      s.write_dataset("term_predicted", predicted), s.write_dataset("term_measured", measured);
      s.write_dataset("term_se", se);
    }

    // The χ² map over (k_b, k_m) and the profile of χ² along each.
    void write_map_and_profiles(Group &h5, const GrowthFitResult &r)
    {
      if (!r.map_chi2.empty())
        {
          auto m = h5.create_group("chi2_map");
          m.set_attribute("layout", std::string("chi2[i * n_km + j] at (log10_kb[i], log10_km[j])"));
          m.write_dataset("log10_kb", r.map_log10_kb), m.write_dataset("log10_km", r.map_log10_km);
          m.write_dataset("chi2", r.map_chi2);
        }
      auto p = h5.create_group("profiles");
      p.set_attribute("log10_other", std::string("kb: log10 k_m; km: log10 k_b; combination: log10 k_b; alpha: log10 k_b"));
      p.set_attribute("alpha", std::string("where alpha was, when it is free (kb, km, combination)"));
      for (const auto &[name, profile] : {std::pair{"kb", &r.profile_kb}, std::pair{"km", &r.profile_km},
                                          std::pair{"combination", &r.profile_combination},
                                          std::pair{"alpha", &r.profile_alpha}})
        {
          if (profile->empty())
            continue;
          const bool of_alpha = std::string(name) == "alpha";
          std::vector<double> x, y, other, alpha;
          const double nan = std::numeric_limits<double>::quiet_NaN(); // where every evaluation at a point failed
          for (const auto &q : *profile)
            {
              x.push_back(q.value), y.push_back(q.chi2), other.push_back(q.others.empty() ? nan : q.others[0]);
              if (r.free_alpha)
                alpha.push_back(q.others.size() > 1 ? q.others[1] : nan);
            }
          auto q = p.create_group(name);
          q.write_dataset(of_alpha ? "value" : "log10_value", x), q.write_dataset("chi2", y);
          q.write_dataset("log10_other", other);
          if (!alpha.empty())
            q.write_dataset(of_alpha ? "log10_km" : "alpha", alpha);
        }
    }

    // The predicted mean maps at the estimate and, when given, the measured ones.
    void write_maps(Group &h5, const GrowthFitResult &r, const MapDifference &d)
    {
      auto maps = h5.create_group("predicted_maps");
      maps.set_attribute("layout", std::string("h[i * 152 + j]: azimuth bin i (theta = -pi + (i + 1) 2pi/209), "
                                               "height bin j (Y = j 2pi/209); NaN = empty; at the estimate"));
      maps.write_dataset("control", r.best_prediction.control.map.h);
      maps.write_dataset("gsk101", r.best_prediction.gsk101.map.h);
      maps.set_attribute("rms_difference_control", d.control);
      maps.set_attribute("rms_difference_gsk101", d.gsk101);
      if (!d.measured_control.empty())
        {
          auto measured = h5.create_group("measured_maps");
          measured.set_attribute("layout", std::string("as /predicted_maps; DMSO_HeatmapMean and GSK_HeatmapMean of "
                                                       "/inputs/mean_maps"));
          measured.write_dataset("control", d.measured_control);
          measured.write_dataset("gsk101", d.measured_gsk101);
        }
    }
  } // namespace

  void write_growth_fit_result(const std::string &file, const GrowthFitInputs &in, const GrowthFitResult &r,
                               const MapDifference &d, const LoadFitResult *loads, const LoadFitOptions *load_options)
  {
    write_atomically(file, [&](const std::string &temporary) {
      dealii::HDF5::File h5(temporary, dealii::HDF5::File::FileAccessMode::create);
      write_run_record(h5, "fit-growth");
      write_inputs(h5, in, r);
      write_targets(h5, in);
      write_cycles(h5, in);
      write_evaluations(h5, r);
      write_estimates(h5, in, r);
      write_map_and_profiles(h5, r);
      write_maps(h5, r, d);
      if (loads)
        write_load_fit(h5, *loads, *load_options, in.targets);
    });
  }

  nlohmann::json growth_fit_summary(const GrowthFitInputs &in, const GrowthFitResult &r, const MapDifference &d,
                                    const LoadFitResult *loads, const LoadFitOptions *load_options)
  {
    using nlohmann::json;
    const GrowthEvaluation &b = r.evaluations[r.best];
    json terms = json::array(), metrics = json::array();
    for (const auto &t : r.terms)
      terms.push_back({{"name", t.name}, {"predicted", t.predicted}, {"measured", t.measured}, {"se", t.se},
                       {"chi2", t.value()}});
    for (std::size_t k = 0; k < n_fitted_metrics; ++k)
      metrics.push_back({{"metric", fitted_metrics[k]},
                         {"unit", metric_unit(fitted_metrics[k])},
                         {"control_predicted", b.control[k]},
                         {"control_measured", in.targets.control[k].mean},
                         {"gsk101_predicted", b.gsk101[k]},
                         {"gsk101_measured", in.targets.gsk101[k].mean}});
    // null without a profile, or when no profile point came within 3.84 of the least χ² (an empty set)
    const auto interval = [](const ProfileLikelihood &i, bool have) {
      return have && !i.empty() ? json{{"lower", std::pow(10.0, i.lower())}, {"upper", std::pow(10.0, i.upper())},
                                       {"open_below", i.open_below}, {"open_above", i.open_above}}
                                : json();
    };
    // Where each feature lies: predicted at the estimate and, with the mean maps, measured.
    const json predicted = feature_azimuths(r.best_prediction.control.map.h, r.best_prediction.gsk101.map.h);
    const json measured = d.measured_control.empty() ? json::object() : feature_azimuths(d.measured_control, d.measured_gsk101);
    json free = json::array({{{"name", "k_b"}, {"value", std::pow(10.0, b.log10_kb)}, {"unit", "1/s"},
                              {"interval95", interval(r.kb, !r.profile_kb.empty())}},
                             {{"name", "k_m"}, {"value", std::pow(10.0, b.log10_km)}, {"unit", "1/(kPa s)"},
                              {"interval95", interval(r.km, !r.profile_km.empty())}}});
    const json alpha_interval = r.profile_alpha.empty() || r.alpha.empty() ? json()
                                                        : json{{"lower", r.alpha.lower()}, {"upper", r.alpha.upper()},
                                                               {"open_below", r.alpha.open_below},
                                                               {"open_above", r.alpha.open_above}};
    if (r.free_alpha)
      free.push_back({{"name", "alpha"}, {"value", b.alpha}, {"unit", "1"}, {"interval95", alpha_interval}});
    if (loads)
      for (const auto &p : free_load_parameters_summary(*loads, *load_options))
        free.push_back(p);
    json summary = {{"command", "fit-growth"},
            {"command_line", in.command_line},
            {"resolved_parameters", in.resolved},
            {"status", r.failed < r.evaluations.size() ? "converged search" : "failed"},
            {"objective", word(growth_objectives(), r.objective)},
            {"fidelity", word(growth_fidelities(), in.model.fidelity)},
            {"horizon_cycles", in.model.horizon_cycles},
            {"se_unit", word(sample_units(), in.targets.unit)},
            {"targets", in.targets.source},
            {"estimates",
             {{"kb", {{"value", std::pow(10.0, b.log10_kb)}, {"unit", "1/s"}, {"interval95", interval(r.kb, !r.profile_kb.empty())}}},
              {"km", {{"value", std::pow(10.0, b.log10_km)}, {"unit", "1/(kPa s)"}, {"interval95", interval(r.km, !r.profile_km.empty())}}},
              {"combination", {{"name", "S km/(1 + S kb t_active)"}, {"value", r.combination}, {"unit", "1/(kPa s)"},
                               {"interval95", interval(r.combination_set, !r.profile_combination.empty())}}},
              {"alpha", {{"value", b.alpha}, {"unit", "1"}, {"free", r.free_alpha}, {"interval95", alpha_interval}}}}},
            {"chi2", b.chi2},
            {"chi2_weights", in.targets.correlated ? "covariance of the metrics" : "diagonal"},
            {"degrees_of_freedom", r.degrees_of_freedom},
            {"p_value", r.p_value},
            {"floor", r.objective == GrowthObjective::absolute ? finite_or_null(r.floor) : json()},
            {"terms", terms},
            {"metrics", metrics},
            {"map_rms_difference", {{"control", finite_or_null(d.control)}, {"gsk101", finite_or_null(d.gsk101)}}},
            {"findings", r.findings},
            {"evaluations", r.evaluations.size()},
            {"resumed_evaluations", r.resumed},
            {"failed_evaluations", r.failed},
            {"free_parameters", free},
            {"predicted", predicted},
            {"measured", measured},
            {"seconds", r.seconds}};
    if (loads)
      summary["loading"] = load_fit_summary(*loads, *load_options, in.targets);
    return summary;
  }
} // namespace jointcal
