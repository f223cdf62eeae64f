#pragma once
// Sampled indentation curves made from a model at known parameters, with Gaussian force noise,
// as an instrument would record them: for the bundled data and the tests of the fit.

#include "inverse/indentation/IndentationCurve.h"

#include <functional>
#include <string>
#include <vector>

namespace jointcal
{
  struct Sampling
  {
    double rate_hz = 10;            // samples per second
    double approach_s = 5;          // samples before contact (depth 0)
    double ramp_rate_um_per_s = 0.1; // 100 nm/s
    double hold_depth_um = 5;
    double hold_s = 180;
    double noise = 0.002;           // force noise SD / peak force
    unsigned int seed = 1;
  };

  // model(t) → force [nN] at t [s] after contact at t = approach_s; depth follows the sampling.
  IndentationCurve synthetic_curve(const std::string &name, const Sampling &s, double indenter_radius_um,
                                   const std::function<double(double)> &model);

  // Writes curves as CSV (time_s, depth_um, force_uN, curve), after comment lines.
  void write_indentation_csv(const std::string &file, const std::vector<IndentationCurve> &curves,
                             const std::vector<std::string> &comments);
} // namespace jointcal
