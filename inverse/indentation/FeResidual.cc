#include "inverse/indentation/FeResidual.h"

#include <cmath>
#include <cstdio>

namespace jointcal
{
  FeCurveCache::FeCurveCache(const IndentationCurve &curve, const MaterialParameters &base,
                             const IndentationFeOptions &options, const bool progress)
    : curve_(curve), base_(base), options_(options)
    , history_{0.0, curve.ramp_rate_um_per_s, curve.peak_depth_um, curve.metadata.indenter_radius_um}
    , hold_s_(curve.time_s.back() - curve.peak_time_s), progress_(progress)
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
    MaterialParameters m = base_;
    m.initial_permeability = std::pow(10.0, x[0]);
    m.shear_modulus = std::pow(10.0, x[1]);
    m.lame_lambda = std::pow(10.0, x[2]);
    const IndentationForceCurve &f = solved_.emplace(x, fe_indentation_curve(m, history_, hold_s_, options_)).first->second;
    evaluations_.push_back({x, f.seconds, f.statistics.newton_iterations, f.statistics.cutbacks});
    if (progress_)
      std::fprintf(stderr, "    FE solve %zu of curve %s: log10 K0 = %.4f, log10 mu = %.4f, log10 lambda = %.4f: %.1f s\n",
                   evaluations_.size(), curve_.name.c_str(), x[0], x[1], x[2], f.seconds);
    return f;
  }
} // namespace jointcal
