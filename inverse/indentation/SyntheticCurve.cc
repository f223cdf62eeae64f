#include "inverse/indentation/SyntheticCurve.h"

#include "forward/ParameterFile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

namespace jointcal
{
  IndentationCurve synthetic_curve(const std::string &name, const Sampling &s, const double radius,
                                   const std::function<double(double)> &model)
  {
    IndentationCurve c;
    c.name = name;
    c.source = "synthetic";
    c.metadata.indenter_radius_um = radius;
    const double ramp_end = s.approach_s + s.hold_depth_um / s.ramp_rate_um_per_s, end = ramp_end + s.hold_s;
    const std::size_t n = std::size_t(std::floor(end * s.rate_hz + 1e-9)) + 1;
    std::vector<double> force(n);
    double peak = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        const double t = i / s.rate_hz;
        c.time_s.push_back(t);
        c.depth_um.push_back(std::clamp((t - s.approach_s) * s.ramp_rate_um_per_s, 0.0, s.hold_depth_um));
        force[i] = model(t);
        peak = std::max(peak, force[i]);
        c.line.push_back(i + 2);
      }
    std::mt19937_64 random(s.seed);
    std::normal_distribution<double> noise(0.0, s.noise * peak);
    for (std::size_t i = 0; i < n; ++i)
      c.force_nN.push_back(force[i] + noise(random));
    return c;
  }

  void write_indentation_csv(const std::string &file, const std::vector<IndentationCurve> &curves,
                             const std::vector<std::string> &comments)
  {
    std::ofstream out(file);
    if (!out)
      throw InputError(file + ": cannot write the file");
    for (const auto &c : comments)
      out << "# " << c << '\n';
    out << "time_s,depth_um,force_uN,curve\n";
    out.precision(10);
    for (const auto &c : curves)
      for (std::size_t i = 0; i < c.time_s.size(); ++i)
        out << c.time_s[i] << ',' << c.depth_um[i] << ',' << 1e-3 * c.force_nN[i] << ',' << c.name << '\n';
  }
} // namespace jointcal
