// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/sensitivity/IndentationSensitivity.h"

#include "forward/ParameterFile.h"
#include "forward/io/InputIdentity.h"
#include "EmbeddedSensitivityRanges.h"

#include <cmath>
#include <functional>

namespace jointcal
{
  namespace
  {
    const std::map<std::string, double> defaults = {{"K0", 1e-2},  {"mu", 100},    {"lambda", 100},
                                                    {"n0S", 0.17}, {"kappa", 1},   {"mu_f", 0.89},
                                                    {"radius", 239}, {"depth", 4.4}, {"ramp_time", 20}};
    const double nominal_ramp_s = 20;

    double value(const ParameterValues &p, const std::string &name)
    {
      const auto it = p.find(name);
      return it == p.end() ? defaults.at(name) : it->second;
    }

    // The time after the peak at which a decreasing force has relaxed half-way to its end value.
    double half_relaxation_time(const std::function<double(double)> &force, const double peak_s, const double end_s)
    {
      const double half = 0.5 * (force(peak_s) + force(end_s));
      double low = peak_s, high = end_s;
      for (int k = 0; k < 60; ++k)
        (force(0.5 * (low + high)) > half ? low : high) = 0.5 * (low + high);
      return 0.5 * (low + high) - peak_s;
    }
  } // namespace

  IndentationSensitivity::IndentationSensitivity(const IndentationModelKind level, const double hold_s,
                                                 const IndentationFeOptions &fe)
    : level_(level), hold_s_(hold_s), fe_(fe)
  {
    if (!(hold_s > 0) || !std::isfinite(hold_s))
      throw InputError("option --hold: the hold must last a positive number of seconds");
    if (level == IndentationModelKind::fe)
      fe_.validate();
    // 8 times on the nominal ramp, 24 on the hold, geometrically spaced from its start.
    for (int k = 1; k <= 8; ++k)
      times_s_.push_back(nominal_ramp_s * k / 8.0);
    for (int k = 1; k <= 24; ++k)
      times_s_.push_back(nominal_ramp_s + hold_s * std::pow(1000.0, (k - 24) / 23.0));
  }

  std::vector<std::string> IndentationSensitivity::parameters() const
  {
    return {"K0", "mu", "lambda", "n0S", "kappa", "mu_f", "radius", "depth", "ramp_time"};
  }

  std::vector<std::string> IndentationSensitivity::unseen() const
  {
    if (level_ == IndentationModelKind::closed_form) // linear, small-strain: no solid fraction, constant permeability
      return {"n0S", "kappa"};
    return {};
  }

  std::vector<Observable> IndentationSensitivity::observables() const
  {
    return {{"peak_force", "nN"}, {"fraction_relaxed", "1"}, {"half_relaxation_time", "s"}};
  }

  FunctionalObservable IndentationSensitivity::functional() const
  {
    return {"normalised_curve", "1", times_s_};
  }

  std::vector<double> IndentationSensitivity::evaluate(const ParameterValues &p) const
  {
    for (const auto &[name, v] : p)
      if (!std::isfinite(v) || (name != "kappa" && !(v > 0)))
        throw InputError("parameter " + name + " = " + std::to_string(v) + " must be positive");
    MaterialParameters m;
    m.initial_permeability = value(p, "K0"), m.shear_modulus = value(p, "mu"), m.lame_lambda = value(p, "lambda");
    m.initial_solid_fraction = value(p, "n0S"), m.permeability_exponent = value(p, "kappa");
    m.fluid_viscosity = value(p, "mu_f");
    const double depth = value(p, "depth"), ramp = value(p, "ramp_time");
    const RampHoldHistory h{0.0, depth / ramp, depth, value(p, "radius")};
    const double end = ramp + hold_s_;

    std::function<double(double)> force;
    IndentationForceCurve fe_curve;
    const UnitInterval rule(48);
    if (level_ == IndentationModelKind::fe)
      {
        m.validate();
        fe_curve = fe_indentation_curve(m, h, hold_s_, fe_);
        force = [&](double t) { return fe_curve.force_at(t); };
      }
    else
      force = [&](double t) {
        return spherical_ramp_hold_force(t, h, m.shear_modulus, m.poisson_ratio(), m.consolidation_coefficient(), rule);
      };
    const double peak = force(ramp), last = force(end);
    std::vector<double> y = {peak, 1 - last / peak, half_relaxation_time(force, ramp, end)};
    for (const double t : times_s_)
      y.push_back(force(std::min(t, end)) / peak);
    return y;
  }

  nlohmann::json IndentationSensitivity::inputs() const
  {
    nlohmann::json j = {{"scene", "indentation"}, {"level", level()}, {"hold_s", hold_s_}, {"times_s", times_s_},
                        {"quadrature_points", 48}};
    if (level_ == IndentationModelKind::fe)
      j["fe"] = identity(fe_);
    return j;
  }

  std::string IndentationSensitivity::default_ranges() const { return embedded_sensitivity_indentation_csv; }
} // namespace jointcal
