// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/PermeabilityFitOutput.h"

#include "forward/ParameterFile.h"
#include "forward/io/AtomicFile.h"
#include "forward/io/RunRecord.h"
#include "inverse/RunOutputs.h"

#include <deal.II/base/hdf5.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace jointcal
{
  namespace
  {
    constexpr unsigned int segment_kinds = 5;
    const char *const segment_names[segment_kinds] = {"preconditioning", "approach", "ramp", "hold", "unloading"};
    const Segment &segment(const CurveSegments &s, unsigned int k)
    {
      return k == 0 ? s.preconditioning : k == 1 ? s.approach : k == 2 ? s.ramp : k == 3 ? s.hold : s.unloading;
    }
    bool is_cut(unsigned int k) { return k == 0 || k == 4; }

  } // namespace

  std::string estimate_key(std::string name)
  {
    std::replace(name.begin(), name.end(), '/', '|');
    return name;
  }

  std::string estimate_name(std::string key)
  {
    std::replace(key.begin(), key.end(), '|', '/');
    return key;
  }

  void print_curve_preparation(const IndentationCurve &c, std::FILE *out)
  {
    std::fprintf(out, "curve %s (%s, %s):", c.name.c_str(), c.source.c_str(), c.format.c_str());
    const char *separator = "";
    for (unsigned int k = 0; k < segment_kinds; ++k)
      {
        const Segment &s = segment(c.prepared.segments, k);
        if (s.samples() > 0)
          std::fprintf(out, "%s %s %.4g-%.4g s (%zu samples%s)", separator, segment_names[k], s.start_s, s.end_s,
                       s.samples(), is_cut(k) ? ", cut" : "");
        separator = s.samples() > 0 ? "," : separator;
      }
    std::fprintf(out, "\n");
    for (const auto &n : c.prepared.notes)
      std::fprintf(out, "  %s\n", n.c_str());
  }

  void print_permeability_fit(const PermeabilityFitResult &r, const PermeabilityFitOptions &o, std::FILE *out)
  {
    std::fprintf(out, "permeability fit (%s %s model, %s force, %zu curve%s, %u samples): %s after %zu iterations, %.2f s\n",
                 word(indentation_models(), o.model).c_str(), word(solid_models(), o.solid).c_str(), o.absolute_force ? "absolute" : "peak-normalised", r.curves.size(),
                 r.curves.size() == 1 ? "" : "s", r.statistics.observations, r.converged ? "converged" : "NOT converged",
                 r.iterations.empty() ? 0 : r.iterations.size() - 1, r.seconds);
    for (const auto &e : r.estimates)
      if (e.determined)
        std::fprintf(out, "  %-28s = %-11.4g %-12s 95 %% interval [%.4g, %.4g] (%s)%s\n", e.name.c_str(), e.value,
                     e.unit.c_str(), e.lower, e.upper, e.interval.c_str(), e.at_bound ? " AT BOUND" : "");
      else
        std::fprintf(out, "  %-28s = %-11.4g %-12s not determined by these data\n", e.name.c_str(), e.value, e.unit.c_str());
    if (!r.estimates.empty() && r.estimates.front().name == "K0" && r.estimates.front().upper_with_model > 0)
      std::fprintf(out, "  %-28s   with the model's accuracy (%s): [%.4g, %.4g]\n", "K0", word(indentation_models(), o.model).c_str(),
                   r.estimates.front().lower_with_model, r.estimates.front().upper_with_model);
    std::fprintf(out, "  assumed fluid viscosity mu_f = %.4g kPa s\n", r.material.fluid_viscosity);
    std::fprintf(out, "  RMS residual %.3g %% of the peak force; as AR(1) noise: lag-1 autocorrelation %.3f, innovation "
                 "SD %.3g %%, intervals x%.3g of independent noise's\n", 100 * r.rms_residual, r.noise.rho,
                 100 * r.noise.innovation_sd, std::sqrt(r.noise.variance_factor()));
    for (const auto &c : r.curves)
      {
        std::fprintf(out, "  curve %s: measured hold relaxation %.3g %% of the peak, fitted peak factor %.4f, residual "
                     "lag-1 autocorrelation %.3f\n", c.name.c_str(), 100 * c.hold_relaxation, c.peak_factor,
                     c.lag1_autocorrelation);
        if (std::isfinite(c.fitted_contact_um))
          std::fprintf(out, "    contact point fitted at recorded depth %.4g +- %.2g um (95 %%; prepared at %.4g um), "
                       "baseline %+.3g +- %.2g uN beyond the one subtracted\n", c.fitted_contact_um,
                       c.fitted_contact_half_width_um, c.prepared.contact_shift_um, c.fitted_baseline_offset_uN,
                       c.fitted_baseline_half_width_uN);
        if (c.prepared.contact_estimate && !c.contact_effect_log10.empty())
          {
            std::fprintf(out, "    contact point +-%.2g um, baseline +-%.2g uN (95 %%): uncertainty of",
                         c.prepared.contact_estimate->uncertainty_um,
                         1e-3 * c.prepared.contact_estimate->baseline_uncertainty_nN);
            for (std::size_t k = 0; k < c.contact_effect_log10.size(); ++k)
              std::fprintf(out, "%s %s +-%.2g%s", k == 0 ? "" : ",", r.statistics.names[k].c_str(), c.contact_effect_log10[k],
                           column_unit(r.statistics.names[k]).c_str());
            std::fprintf(out, "\n");
          }
      }
    if (!r.profile_shape.empty())
      std::fprintf(out, "  profile of log10 K0: %s\n", r.profile_shape.c_str());
    const FitStatistics &s = r.statistics;
    if (s.names.size() > 1)
      {
        std::fprintf(out, "  correlation of the free parameters:\n");
        for (std::size_t i = 0; i < s.names.size(); ++i)
          {
            std::fprintf(out, "    %-22s", s.names[i].c_str());
            for (std::size_t j = 0; j < s.names.size(); ++j) // an undetermined column has none: "-"
              {
                const double rho = s.correlation(Eigen::Index(i), Eigen::Index(j));
                std::isfinite(rho) ? std::fprintf(out, " %6.3f", rho) : std::fprintf(out, " %6s", "-");
              }
            std::fprintf(out, "\n");
          }
        std::fprintf(out, "  determined combinations (strongest first):\n");
        for (std::size_t k = 0; k < r.determined.size(); ++k)
          std::fprintf(out, "    %s  (singular value %.3g)\n", r.determined[k].c_str(), s.singular_values(Eigen::Index(k)));
      }
    for (const auto &w : r.warnings)
      std::fprintf(out, "warning: %s\n", w.c_str());
  }

  void print_model_comparison(const std::vector<ModelEvidence> &models, std::FILE *out)
  {
    std::fprintf(out, "model comparison on the same curves (AR(1) noise likelihood; smaller AIC/BIC is better):\n");
    std::fprintf(out, "  %-36s %5s %9s %7s %12s %12s %12s %12s  %s\n", "model", "param", "RMS [%]", "rho", "AIC",
                 "BIC", "AIC indep.", "K0 [um^2]", "95 % interval");
    double best_bic = INFINITY;
    for (const auto &m : models)
      best_bic = std::min(best_bic, m.bic);
    for (const auto &m : models)
      std::fprintf(out, "  %-36s %5u %9.4f %7.4f %12.2f %12.2f %12.2f %12.4g  [%.4g, %.4g]%s\n", m.model.c_str(),
                   m.parameters, 100 * m.rms, m.noise.rho, m.aic, m.bic, m.independent_aic, m.K0, m.K0_lower,
                   m.K0_upper, m.preferred ? "  <- preferred" : "");
    for (const auto &m : models)
      if (m.preferred)
        std::fprintf(out, "  the data support the %s model%s; its fit is the result written\n", m.model.c_str(),
                     m.bic > best_bic ? " (within 2 of the lowest BIC with fewer parameters)" : "");
  }

  namespace
  {
    using dealii::HDF5::Group;

    // The result file's groups, one function each.

    void write_inputs(Group &h5, const FitInputs &inputs, const PermeabilityFitOptions &o)
    {
      auto in = h5.create_group("inputs");
      in.set_attribute("command_line", inputs.command_line);
      in.set_attribute("resolved_parameters", inputs.resolved.dump());
      in.set_attribute("configuration", inputs.configuration.empty() ? std::string("(embedded defaults)") : inputs.configuration);
      if (!inputs.configuration_file.empty())
        {
          in.set_attribute("configuration_file", inputs.configuration_file);
          write_file_hash(in, "configuration_file", inputs.configuration_file);
        }
      in.set_attribute("model", word(indentation_models(), o.model));
      in.set_attribute("solid", word(solid_models(), o.solid));
      in.set_attribute("normalisation", std::string(o.absolute_force ? "absolute" : "peak"));
      in.set_attribute("loss", word(robust_losses(), o.loss));
      in.set_attribute("units", std::string("um, s, kPa, nN; curves in units of the measured peak force"));
      for (std::size_t i = 0; i < inputs.files.size(); ++i)
        {
          auto f = in.create_group("file" + std::to_string(i));
          f.set_attribute("path", inputs.files[i]);
          f.set_attribute("fnv1a64", file_hash(inputs.files[i]));
        }
    }

    // The optimizer's iterations and, for the FE model, every solve: log10 K0, log10 μ, log10 λ and
    // its wall time [s] (row-major, 4 per solve).
    void write_iterations(Group &h5, const PermeabilityFitResult &r)
    {
      auto it = h5.create_group("iterations");
      std::vector<double> cost, seconds, K0, mu, lambda;
      for (const auto &i : r.iterations)
        {
          cost.push_back(2 * i.cost), seconds.push_back(i.seconds);
          K0.push_back(i.log10_parameters[0]), mu.push_back(i.log10_parameters[1]), lambda.push_back(i.log10_parameters[2]);
        }
      it.write_dataset("objective", cost);
      it.write_dataset("seconds", seconds);
      it.write_dataset("log10_K0_um2", K0);
      it.write_dataset("log10_mu_kPa", mu);
      it.write_dataset("log10_lambda_kPa", lambda);
      if (r.fe_solves.empty())
        return;
      std::vector<double> rows;
      for (const auto &e : r.fe_solves)
        rows.insert(rows.end(), e.begin(), e.end());
      auto ev = h5.create_group("fe_solves");
      ev.write_dataset("log10_K0_mu_lambda_seconds", rows);
      ev.set_attribute("count", static_cast<unsigned int>(r.fe_solves.size()));
      ev.set_attribute("resumed_from_journal", r.resumed_solves);
    }

    void write_estimates(Group &h5, const PermeabilityFitResult &r)
    {
      auto est = h5.create_group("estimates");
      est.set_attribute("converged", r.converged ? 1u : 0u);
      est.set_attribute("termination", r.termination);
      est.set_attribute("rms_residual", r.rms_residual);
      est.set_attribute("residual_variance", r.statistics.residual_variance);
      est.set_attribute("residual_lag1_autocorrelation", r.noise.rho);
      est.set_attribute("residual_innovation_sd", r.noise.innovation_sd);
      est.set_attribute("interval_variance_factor", r.noise.variance_factor());
      est.set_attribute("rank", r.statistics.rank);
      est.set_attribute("fluid_viscosity_kPa_s", r.material.fluid_viscosity);
      for (const auto &e : r.estimates)
        {
          auto g = est.create_group(estimate_key(e.name));
          g.set_attribute("unit", e.unit);
          g.set_attribute("value", e.value);
          g.set_attribute("lower95", e.lower);
          g.set_attribute("upper95", e.upper);
          g.set_attribute("interval", e.interval);
          if (e.upper_with_model > 0)
            {
              g.set_attribute("lower95_with_model_accuracy", e.lower_with_model);
              g.set_attribute("upper95_with_model_accuracy", e.upper_with_model);
            }
          g.set_attribute("determined", e.determined ? 1u : 0u);
        }
      const auto &s = r.statistics;
      if (!s.names.empty())
        {
          std::vector<double> cov(s.covariance.data(), s.covariance.data() + s.covariance.size());
          est.write_dataset("covariance_log10", cov);
          est.write_dataset("estimate_log10", std::vector<double>(s.estimate.data(), s.estimate.data() + s.estimate.size()));
          std::string names;
          for (const auto &n : s.names)
            names += (names.empty() ? "" : ",") + n;
          est.set_attribute("parameters", names);
        }
      std::string warnings;
      for (const auto &w : r.warnings)
        warnings += w + "\n";
      est.set_attribute("warnings", warnings);
    }

    // One curve: its source, segments, contact point and baseline, the recorded samples, and the
    // fitted samples with the model.
    void write_curve(Group &g, const CurveFit &f)
    {
      g.set_attribute("name", f.name);
      g.set_attribute("hold_relaxation", f.hold_relaxation);
      g.set_attribute("residual_lag1_autocorrelation", f.lag1_autocorrelation);
      g.set_attribute("source", f.source);
      g.set_attribute("format", f.format);
      g.set_attribute("depth_sign_as_recorded", f.prepared.depth_sign); // −1: compression recorded negative
      g.set_attribute("force_sign_as_recorded", f.prepared.force_sign);
      g.set_attribute("starts_in_contact", int(f.prepared.starts_in_contact));
      for (unsigned int k = 0; k < segment_kinds; ++k)
        {
          const Segment &s = segment(f.prepared.segments, k);
          g.set_attribute(std::string(segment_names[k]) + "_start_s", s.start_s);
          g.set_attribute(std::string(segment_names[k]) + "_end_s", s.end_s);
          g.set_attribute(std::string(segment_names[k]) + "_samples", unsigned(s.samples()));
        }
      g.set_attribute("contact_point_method", to_string(f.prepared.contact_source));
      g.set_attribute("contact_point_recorded_depth_um", f.prepared.contact_shift_um);
      if (std::isfinite(f.fitted_contact_um))
        {
          g.set_attribute("contact_point_fitted_recorded_depth_um", f.fitted_contact_um);
          g.set_attribute("contact_point_fitted_half_width95_um", f.fitted_contact_half_width_um);
          g.set_attribute("baseline_fitted_offset_uN", f.fitted_baseline_offset_uN);
          g.set_attribute("baseline_fitted_half_width95_uN", f.fitted_baseline_half_width_uN);
        }
      if (f.prepared.contact_estimate)
        g.set_attribute("contact_point_uncertainty95_um", f.prepared.contact_estimate->uncertainty_um);
      g.set_attribute("baseline_uN", 1e-3 * f.prepared.baseline_nN);
      g.set_attribute("baseline_source", to_string(f.prepared.baseline_source));
      std::string notes;
      for (const auto &n : f.prepared.notes)
        notes += n + "\n";
      g.set_attribute("notes", notes);
      if (!f.contact_effect_log10.empty())
        g.write_dataset("contact_point_uncertainty95_of_log10_parameters", f.contact_effect_log10);
      if (!f.prepared.recorded_time_s.empty())
        {
          auto recorded = g.create_group("recorded");
          recorded.write_dataset("time_s", f.prepared.recorded_time_s);
          recorded.write_dataset("depth_um", f.prepared.recorded_depth_um);
          std::vector<double> force(f.prepared.recorded_force_nN);
          for (double &v : force)
            v *= 1e-3;
          recorded.write_dataset("force_uN", force);
        }
      g.write_dataset("time_s", f.time_s);
      g.write_dataset("data", f.data);
      g.write_dataset("model", f.model);
    }

    // The models fitted to the same curves: one row each, in the order fitted.
    void write_comparison(Group &h5, const std::vector<ModelEvidence> &models)
    {
      auto g = h5.create_group("model_comparison");
      std::string names;
      std::vector<double> columns[10];
      unsigned int preferred = 0;
      for (std::size_t i = 0; i < models.size(); ++i)
        {
          const ModelEvidence &m = models[i];
          names += (i ? "," : "") + m.model;
          const double row[10] = {double(m.parameters), m.rms, m.noise.rho, m.noise.innovation_sd, m.noise.log_likelihood,
                                  m.aic, m.bic, m.independent_aic, m.K0, m.K0_upper};
          for (unsigned int k = 0; k < 10; ++k)
            columns[k].push_back(row[k]);
          preferred = m.preferred ? unsigned(i) : preferred;
        }
      const char *const keys[10] = {"parameters", "rms_residual", "lag1_autocorrelation", "innovation_sd",
                                    "ar1_log_likelihood", "aic", "bic", "independent_noise_aic", "K0_um2", "K0_upper95_um2"};
      for (unsigned int k = 0; k < 10; ++k)
        g.write_dataset(keys[k], columns[k]);
      std::vector<double> lower;
      for (const auto &m : models)
        lower.push_back(m.K0_lower);
      g.write_dataset("K0_lower95_um2", lower);
      g.set_attribute("models", names);
      g.set_attribute("preferred", preferred);
      g.set_attribute("noise_model", std::string("AR(1) Gaussian, exact likelihood at the least-squares fit; rho and the "
                                                 "innovation SD counted as parameters"));
    }

    void write_profile(Group &h5, const PermeabilityFitResult &r)
    {
      auto p = h5.create_group("profile");
      p.write_dataset("log10_K0_um2", r.profile_log10_K0);
      p.write_dataset("rss", r.profile_rss);
      p.set_attribute("threshold", r.profile.threshold);
      std::vector<double> pieces;
      for (const auto &[a, b] : r.profile.pieces)
        pieces.push_back(a), pieces.push_back(b);
      p.write_dataset("confidence_set", pieces);
      p.set_attribute("shape", r.profile_shape);
    }
  } // namespace

  void write_permeability_fit_result(const std::string &file, const FitInputs &inputs, const PermeabilityFitOptions &o,
                                     const PermeabilityFitResult &r)
  {
    write_atomically(file, [&](const std::string &temporary) {
      dealii::HDF5::File h5(temporary, dealii::HDF5::File::FileAccessMode::create);
      write_run_record(h5, "fit-permeability");
      write_inputs(h5, inputs, o);
      write_iterations(h5, r);
      write_estimates(h5, r);
      auto curves = h5.create_group("curves");
      for (std::size_t c = 0; c < r.curves.size(); ++c)
        {
          auto g = curves.create_group(std::to_string(c));
          write_curve(g, r.curves[c]);
        }
      if (!r.profile_rss.empty())
        write_profile(h5, r);
      if (!r.comparison.empty())
        write_comparison(h5, r.comparison);
    });
  }

  nlohmann::json permeability_fit_summary(const PermeabilityFitResult &r)
  {
    nlohmann::json j;
    j["command"] = "fit-permeability";
    j["status"] = r.converged ? "converged" : "not converged";
    j["objective"] = r.statistics.rss;
    j["rms_residual_fraction_of_peak"] = r.rms_residual;
    j["residual_lag1_autocorrelation"] = r.noise.rho;
    j["solid"] = word(solid_models(), r.solid);
    for (const auto &m : r.comparison)
      j["model_comparison"].push_back({{"model", m.model}, {"parameters", m.parameters}, {"rms", m.rms},
                                       {"lag1_autocorrelation", m.noise.rho}, {"aic", m.aic}, {"bic", m.bic},
                                       {"K0_um2", finite_or_null(m.K0)}, {"preferred", m.preferred}});
    j["fluid_viscosity_kPa_s"] = r.material.fluid_viscosity;
    for (const auto &e : r.estimates)
      {
        j["estimates"][e.name] = {{"value", e.value}, {"unit", e.unit}, {"lower95", finite_or_null(e.lower)},
                                  {"upper95", finite_or_null(e.upper)}, {"interval", e.interval}, {"determined", e.determined}};
        if (e.upper_with_model > 0)
          {
            j["estimates"][e.name]["lower95_with_model_accuracy"] = finite_or_null(e.lower_with_model);
            j["estimates"][e.name]["upper95_with_model_accuracy"] = finite_or_null(e.upper_with_model);
          }
      }
    for (const auto &f : r.curves)
      {
        nlohmann::json curve = {{"name", f.name}, {"source", f.source}, {"format", f.format},
                                {"baseline_uN", 1e-3 * f.prepared.baseline_nN},
                                {"baseline_source", to_string(f.prepared.baseline_source)}, {"notes", f.prepared.notes},
                                {"hold_relaxation", f.hold_relaxation}, {"peak_factor", f.peak_factor},
                                {"residual_lag1_autocorrelation", f.lag1_autocorrelation}};
        for (unsigned int k = 0; k < segment_kinds; ++k)
          {
            const Segment &s = segment(f.prepared.segments, k);
            curve["segments"][segment_names[k]] = {{"start_s", s.start_s}, {"end_s", s.end_s}, {"samples", s.samples()}};
          }
        curve["contact_point"] = {{"method", to_string(f.prepared.contact_source)},
                                  {"recorded_depth_um", f.prepared.contact_shift_um}};
        if (f.prepared.contact_estimate)
          {
            curve["contact_point"]["uncertainty95_um"] = finite_or_null(f.prepared.contact_estimate->uncertainty_um);
            curve["contact_point"]["baseline_uncertainty95_uN"] =
              finite_or_null(1e-3 * f.prepared.contact_estimate->baseline_uncertainty_nN);
          }
        for (std::size_t k = 0; k < f.contact_effect_log10.size(); ++k)
          curve["contact_point"]["uncertainty95_of_log10"][r.statistics.names[k]] = f.contact_effect_log10[k];
        if (std::isfinite(f.fitted_contact_um))
          {
            curve["contact_point"]["fitted_recorded_depth_um"] = f.fitted_contact_um;
            curve["contact_point"]["fitted_half_width95_um"] = finite_or_null(f.fitted_contact_half_width_um);
            curve["contact_point"]["fitted_baseline_offset_uN"] = f.fitted_baseline_offset_uN;
            curve["contact_point"]["fitted_baseline_half_width95_uN"] = finite_or_null(f.fitted_baseline_half_width_uN);
          }
        j["curves"].push_back(curve);
      }
    if (!r.profile_shape.empty())
      j["profile_log10_K0_shape"] = r.profile_shape;
    j["warnings"] = r.warnings;
    return j;
  }
} // namespace jointcal
