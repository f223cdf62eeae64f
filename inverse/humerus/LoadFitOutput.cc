// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/LoadFitOutput.h"

#include "inverse/RunOutputs.h"
#include "inverse/humerus/GrowthFitOutput.h"

#include <cmath>
#include <limits>

namespace jointcal
{
  namespace
  {
    using nlohmann::json;

    const GrowthEvaluation &best(const GrowthFitResult &f) { return f.evaluations[f.best]; }

    // The map misfits [R] of a rate fit's best prediction over all bins; NaN without measured maps.
    MapMisfit misfit(const GrowthFitResult &f, const GrowthTargets &t, const double from_height = 0)
    {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      if (t.maps.empty())
        return {nan, nan, nan};
      return map_misfit(t.maps, f.best_prediction.control.map.h, f.best_prediction.gsk101.map.h, from_height);
    }

    // Centroid azimuths [deg] per group and feature: configured, fitted and (with maps) measured.
    struct Azimuths
    {
      std::vector<std::pair<std::string, double>> control, gsk101;
    };
    Azimuths azimuths(const GroupPrediction &p)
    {
      return {centroid_azimuths(p.control.map.h), centroid_azimuths(p.gsk101.map.h)};
    }
    Azimuths measured_azimuths(const GrowthTargets &t)
    {
      if (t.maps.empty())
        return {};
      return {centroid_azimuths(t.maps.control), centroid_azimuths(t.maps.gsk101)};
    }

    json interval(const ProfileLikelihood &set, const bool have)
    {
      if (!have)
        return json();
      return {{"lower", set.lower()}, {"upper", set.upper()}, {"open_below", set.open_below},
              {"open_above", set.open_above}};
    }

    unsigned int stage_code(const std::string &stage, const LoadFitOptions &o)
    {
      if (stage == "configured")
        return 0;
      if (stage == "global")
        return 1;
      if (stage == "local")
        return 2;
      for (std::size_t k = 0; k < o.free.size(); ++k)
        if (stage == "profile " + o.free[k].parameter->name)
          return 3 + unsigned(k);
      return 99;
    }

    std::string names(const LoadFitOptions &o)
    {
      std::string s;
      for (const auto &f : o.free)
        s += (s.empty() ? "" : ",") + f.parameter->name;
      return s;
    }
  } // namespace

  void print_load_fit(const LoadFitResult &r, const LoadFitOptions &o, const GrowthTargets &t, std::FILE *out)
  {
    const unsigned int cycles = r.cycles_solved();
    std::fprintf(out, "\nload fit: %zu free load parameter%s, %zu loadings (budget %u), %u cycles solved, %u failed; "
                      "%.1f s\n",
                 o.free.size(), o.free.size() > 1 ? "s" : "", r.evaluations.size(), o.budget(), cycles, r.failed,
                 r.seconds);
    std::fprintf(out, "  search: global %s; local %s\n", r.global_termination.empty() ? "(none)" : r.global_termination.c_str(),
                 r.local_termination.empty() ? "(none)" : r.local_termination.c_str());
    std::fprintf(out, "\n  %-22s %12s %12s %24s %16s\n", "load parameter", "configured", "fitted", "95 % profile interval",
                 "anatomical range");
    for (std::size_t k = 0; k < o.free.size(); ++k)
      {
        const LoadParameter &p = *o.free[k].parameter;
        char set[64] = "(no profile)";
        if (!r.profiles.empty())
          std::snprintf(set, sizeof set, "[%.4g, %.4g]%s", r.profiles[k].set.lower(), r.profiles[k].set.upper(),
                        r.profiles[k].set.open_below || r.profiles[k].set.open_above ? " open" : "");
        std::fprintf(out, "  %-22s %8.4g %-3s %8.4g %-3s %24s   [%g, %g] %s\n", p.name.c_str(), p.of(r.configured),
                     p.unit(), p.of(r.fitted), p.unit(), set, p.lower, p.upper, p.unit());
      }
    const GrowthEvaluation &c = best(r.configured_fit), &f = best(r.fitted_fit);
    std::fprintf(out, "\n  %-36s %12s %12s\n", "", "configured", "fitted");
    std::fprintf(out, "  %-36s %12.4g %12.4g\n", "chi2", c.chi2, f.chi2);
    std::fprintf(out, "  %-36s %12.4g %12.4g\n", "k_b [1/s]", std::pow(10.0, c.log10_kb), std::pow(10.0, f.log10_kb));
    std::fprintf(out, "  %-36s %12.4g %12.4g\n", "k_m [1/(kPa s)]", std::pow(10.0, c.log10_km), std::pow(10.0, f.log10_km));
    if (!t.maps.empty())
      {
        const MapMisfit mc = misfit(r.configured_fit, t), mf = misfit(r.fitted_fit, t);
        std::fprintf(out, "  %-36s %12.4f %12.4f\n", "map RMS, control [R]", mc.control, mf.control);
        std::fprintf(out, "  %-36s %12.4f %12.4f\n", "map RMS, gsk101 [R]", mc.gsk101, mf.gsk101);
        if (t.map_from_height > 0)
          {
            const MapMisfit dc = misfit(r.configured_fit, t, t.map_from_height), df = misfit(r.fitted_fit, t, t.map_from_height);
            std::fprintf(out, "  map RMS from Y = %-19g %12.4f %12.4f   (control)\n", t.map_from_height, dc.control, df.control);
          }
      }
    std::fprintf(out, "  likelihood ratio %.4g with %zu degree%s of freedom: p = %.3g; chi2 = %.4g with %u degrees of "
                      "freedom (p = %.3g)\n",
                 r.likelihood_ratio, o.free.size(), o.free.size() > 1 ? "s" : "", r.likelihood_ratio_p, f.chi2,
                 r.degrees_of_freedom, r.p_value);
    const Azimuths ac = azimuths(r.configured_fit.best_prediction), af = azimuths(r.fitted_fit.best_prediction),
                   am = measured_azimuths(t);
    std::fprintf(out, "\n  centroid azimuth [deg, map frame]    configured     fitted   measured\n");
    for (int g = 0; g < 2; ++g)
      for (std::size_t k = 0; k < ac.control.size(); ++k)
        {
          const auto &a = g == 0 ? ac.control : ac.gsk101, &b = g == 0 ? af.control : af.gsk101,
                     &m = g == 0 ? am.control : am.gsk101;
          std::fprintf(out, "  %-7s %-28s %10.1f %10.1f %10.1f\n", g == 0 ? "control" : "gsk101", a[k].first.c_str(),
                       a[k].second, b[k].second, m.empty() ? std::nan("") : m[k].second);
        }
    std::fprintf(out, "\n  what the data say of the loading:\n");
    for (const auto &s : r.findings)
      std::fprintf(out, "  - %s\n", s.c_str());
  }

  void write_load_fit(dealii::HDF5::Group &h5, const LoadFitResult &r, const LoadFitOptions &o, const GrowthTargets &t)
  {
    auto g = h5.create_group("loading");
    const std::size_t n = o.free.size();
    g.set_attribute("free", names(o));
    std::string units, stored;
    for (const auto &f : o.free)
      units += (units.empty() ? "" : ",") + std::string(f.parameter->unit());
    for (const auto &p : load_parameters())
      if (p.in_file())
        stored += (stored.empty() ? "" : ",") + p.name;
    g.set_attribute("units", units);
    g.set_attribute("budget_loadings", o.budget());
    g.set_attribute("global_termination", r.global_termination), g.set_attribute("local_termination", r.local_termination);
    g.set_attribute("likelihood_ratio", r.likelihood_ratio), g.set_attribute("likelihood_ratio_p", r.likelihood_ratio_p);
    g.set_attribute("degrees_of_freedom", r.degrees_of_freedom), g.set_attribute("p_value", r.p_value);
    g.set_attribute("configured_chi2", best(r.configured_fit).chi2);
    g.set_attribute("fitted_chi2", best(r.fitted_fit).chi2);
    g.set_attribute("seconds", r.seconds);
    std::string findings;
    for (const auto &f : r.findings)
      findings += f + "\n";
    g.set_attribute("findings", findings);
    // Both loadings whole, for the patch paths of the figure.
    g.set_attribute("loading_names", stored);
    g.write_dataset("configured_loading", loading_values(r.configured));
    g.write_dataset("fitted_loading", loading_values(r.fitted));

    std::vector<double> values, chi2, lkb, lkm, seconds;
    std::vector<unsigned int> stage, cycles, failed;
    for (const auto &e : r.evaluations)
      {
        values.insert(values.end(), e.values.begin(), e.values.end());
        chi2.push_back(e.chi2), lkb.push_back(e.log10_kb), lkm.push_back(e.log10_km), seconds.push_back(e.seconds);
        stage.push_back(stage_code(e.stage, o)), cycles.push_back(e.cycles_run), failed.push_back(!e.error.empty());
      }
    auto e = g.create_group("evaluations");
    e.set_attribute("layout", std::string("values[evaluation * n_free + parameter], parameters in /loading free order"));
    e.set_attribute("stage_codes", std::string("0 configured, 1 global, 2 local, 3 + p profile of free parameter p"));
    e.write_dataset("values", values), e.write_dataset("chi2", chi2);
    e.write_dataset("log10_kb", lkb), e.write_dataset("log10_km", lkm), e.write_dataset("seconds", seconds);
    e.write_dataset("stage", stage), e.write_dataset("cycles_run", cycles), e.write_dataset("failed", failed);
    for (std::size_t k = 0; k < r.profiles.size(); ++k)
      {
        auto p = g.create_group("profile_" + o.free[k].parameter->name);
        p.write_dataset("values", r.profiles[k].values), p.write_dataset("chi2", r.profiles[k].chi2);
        if (n > 1)
          p.write_dataset("others", r.profiles[k].others);
        p.set_attribute("lower95", r.profiles[k].set.lower()), p.set_attribute("upper95", r.profiles[k].set.upper());
        p.set_attribute("open_below", r.profiles[k].set.open_below ? 1u : 0u);
        p.set_attribute("open_above", r.profiles[k].set.open_above ? 1u : 0u);
      }
    auto m = g.create_group("configured_maps");
    m.set_attribute("layout", std::string("as /predicted_maps, at the rate fit of the configured loading"));
    m.write_dataset("control", r.configured_fit.best_prediction.control.map.h);
    m.write_dataset("gsk101", r.configured_fit.best_prediction.gsk101.map.h);
    const MapMisfit mc = misfit(r.configured_fit, t), mf = misfit(r.fitted_fit, t);
    m.set_attribute("rms_difference_control", mc.control), m.set_attribute("rms_difference_gsk101", mc.gsk101);
    g.set_attribute("fitted_rms_difference_control", mf.control);
    g.set_attribute("fitted_rms_difference_gsk101", mf.gsk101);
  }

  nlohmann::json free_load_parameters_summary(const LoadFitResult &r, const LoadFitOptions &o)
  {
    json list = json::array();
    for (std::size_t k = 0; k < o.free.size(); ++k)
      {
        const LoadParameter &p = *o.free[k].parameter;
        list.push_back({{"name", p.name},
                        {"value", p.of(r.fitted)},
                        {"configured", p.of(r.configured)},
                        {"unit", p.unit()},
                        {"anatomical_range", {p.lower, p.upper}},
                        {"search_range", {o.free[k].lower, o.free[k].upper}},
                        {"interval95", r.profiles.empty() ? json() : interval(r.profiles[k].set, true)}});
      }
    return list;
  }

  nlohmann::json load_fit_summary(const LoadFitResult &r, const LoadFitOptions &o, const GrowthTargets &t)
  {
    const MapMisfit mc = misfit(r.configured_fit, t), mf = misfit(r.fitted_fit, t);
    const GroupPrediction &configured = r.configured_fit.best_prediction;
    return {{"free", names(o)},
            {"loadings", r.evaluations.size()},
            {"budget_loadings", o.budget()},
            {"cycles_solved", r.cycles_solved()},
            {"failed_loadings", r.failed},
            {"configured_chi2", best(r.configured_fit).chi2},
            {"fitted_chi2", best(r.fitted_fit).chi2},
            {"likelihood_ratio", r.likelihood_ratio},
            {"likelihood_ratio_degrees_of_freedom", o.free.size()},
            {"likelihood_ratio_p", r.likelihood_ratio_p},
            {"degrees_of_freedom", r.degrees_of_freedom},
            {"p_value", finite_or_null(r.p_value)},
            {"map_rms_difference",
             {{"configured", {{"control", finite_or_null(mc.control)}, {"gsk101", finite_or_null(mc.gsk101)}}},
              {"fitted", {{"control", finite_or_null(mf.control)}, {"gsk101", finite_or_null(mf.gsk101)}}}}},
            {"configured_predicted", feature_azimuths(configured.control.map.h, configured.gsk101.map.h)},
            {"findings", r.findings},
            {"seconds", r.seconds}};
  }
} // namespace jointcal
