// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/FeResidual.h"
#include "forward/io/InputIdentity.h"

#include <cmath>
#include <cstdio>

namespace jointcal
{
  nlohmann::json fe_journal_inputs(const std::vector<IndentationCurve> &curves, const MaterialParameters &m,
                                   const IndentationFeOptions &o)
  {
    nlohmann::json c = nlohmann::json::array();
    for (const auto &curve : curves)
      c.push_back({{"name", curve.name},
                   {"ramp_rate_um_per_s", curve.ramp_rate_um_per_s},
                   {"peak_depth_um", curve.peak_depth_um},
                   {"hold_s", curve.time_s.back() - curve.peak_time_s},
                   {"indenter_radius_um", curve.metadata.indenter_radius_um},
                   {"sample_thickness_um", curve.metadata.sample_thickness_um}});
    return {{"model", "fe-indentation"}, {"curves", c}, {"material", identity(m)}, {"discretisation", identity(o)}};
  }

  FeCurveCache::FeCurveCache(const IndentationCurve &curve, const MaterialParameters &base,
                             const IndentationFeOptions &options, const bool progress, JournaledCache &records,
                             const std::size_t index)
    : curve_(curve), base_(base), options_(options)
    , history_{0.0, curve.ramp_rate_um_per_s, curve.peak_depth_um, curve.metadata.indenter_radius_um}
    , hold_s_(curve.time_s.back() - curve.peak_time_s), progress_(progress), records_(records), index_(index)
  {
    if (curve.metadata.sample_thickness_um > 0)
      options_.geometry.sample_thickness_um = curve.metadata.sample_thickness_um;
  }

  const IndentationForceCurve &FeCurveCache::at(const std::array<double, 3> &x)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto found = solved_.find(x);
    if (found != solved_.end())
      return found->second;
    const JournaledCache::Entry &e = records_.get({{"curve", index_}, {"log10_K0_mu_lambda", x}}, [&] {
      MaterialParameters m = base_;
      m.initial_permeability = std::pow(10.0, x[0]);
      m.shear_modulus = std::pow(10.0, x[1]);
      m.lame_lambda = std::pow(10.0, x[2]);
      const IndentationForceCurve f = fe_indentation_curve(m, history_, hold_s_, options_);
      if (progress_)
        std::fprintf(stderr, "    FE solve %zu of curve %s: log10 K0 = %.4f, log10 mu = %.4f, log10 lambda = %.4f: %.1f s\n",
                     evaluations_.size() + 1, curve_.name.c_str(), x[0], x[1], x[2], f.seconds);
      return nlohmann::json{{"seconds", f.seconds},
                            {"newton_iterations", f.statistics.newton_iterations},
                            {"cutbacks", f.statistics.cutbacks},
                            {"time_s", f.time_s},
                            {"force_nN", f.force_nN}};
    });
    const nlohmann::json &r = e.record;
    IndentationForceCurve f;
    f.time_s = r.at("time_s").get<std::vector<double>>();
    f.force_nN = r.at("force_nN").get<std::vector<double>>();
    f.seconds = r.at("seconds").get<double>();
    f.statistics.newton_iterations = r.at("newton_iterations").get<unsigned int>();
    f.statistics.cutbacks = r.at("cutbacks").get<unsigned int>();
    evaluations_.push_back({x, f.seconds, f.statistics.newton_iterations, f.statistics.cutbacks, e.resumed});
    return solved_.emplace(x, std::move(f)).first->second;
  }
} // namespace jointcal
