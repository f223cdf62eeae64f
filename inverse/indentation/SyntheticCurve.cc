// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/SyntheticCurve.h"

#include "forward/ParameterFile.h"
#include "forward/io/AtomicFile.h"
#include "inverse/indentation/CurveColumns.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

namespace jointcal
{
  void Sampling::validate() const
  {
    require_positive("option --rate-hz", rate_hz);
    require_nonnegative("option --approach [s]", approach_s);
    require_positive("option --ramp-rate [um/s]", ramp_rate_um_per_s);
    require_positive("option --depth [um]", hold_depth_um);
    require_positive("option --hold [s]", hold_s);
    require_nonnegative("option --unload [s]", unload_s);
    require_nonnegative("option --noise", noise);
    require_nonnegative("option --depth-noise [um]", depth_noise_um);
    if (!(approach_start_depth_um <= 0))
      throw InputError("option --approach-from [um]: must be 0 or negative (a depth before contact)");
    for (const double v : {baseline_nN, drift_nN_per_s, depth_offset_um})
      if (!std::isfinite(v))
        throw InputError("options --baseline, --drift, --depth-offset: must be finite");
    require_nonnegative("option --preload-depth [um]", preload_depth_um);
    if (!(preload_depth_um < hold_depth_um))
      throw InputError("option --preload-depth [um]: must be less than --depth");
    require_nonnegative("option --precondition-depth [um]", precondition_depth_um);
    if (precondition_cycles > 0 && !(precondition_depth_um > 0))
      throw InputError("option --precondition-depth [um]: must be positive with --precondition-cycles");
  }

  IndentationCurve synthetic_curve(const std::string &name, const Sampling &s, const double radius,
                                   const std::function<double(double)> &model)
  {
    s.validate();
    IndentationCurve c;
    c.name = name;
    c.source = "synthetic";
    c.format = "synthetic";
    c.metadata.indenter_radius_um = radius;
    const double ramp_end = s.approach_s + s.hold_depth_um / s.ramp_rate_um_per_s, hold_end = ramp_end + s.hold_s;
    const double end = hold_end + s.unload_s;
    const std::size_t n = std::size_t(std::floor(end * s.rate_hz + 1e-9)) + 1;
    // The true depth: the approach (from approach_start_depth_um to 0), the ramp, the hold, the unloading.
    auto depth = [&](double t) {
      if (t < s.approach_s)
        return s.approach_s > 0 ? s.approach_start_depth_um * (1 - t / s.approach_s) : 0.0;
      if (t <= hold_end)
        return std::min((t - s.approach_s) * s.ramp_rate_um_per_s, s.hold_depth_um);
      return std::max(0.0, s.hold_depth_um - (t - hold_end) * s.ramp_rate_um_per_s);
    };
    const double end_of_hold_force = model(hold_end);
    auto elastic = [&](double d) { return end_of_hold_force * std::pow(std::max(0.0, d) / s.hold_depth_um, 1.5); };
    std::vector<double> force;
    for (std::size_t i = 0; i < n; ++i)
      {
        const double t = i / s.rate_hz;
        if (s.preload_depth_um > 0 && t < s.approach_s + s.preload_depth_um / s.ramp_rate_um_per_s)
          continue; // before the preload: not recorded
        c.time_s.push_back(t);
        c.depth_um.push_back(depth(t));
        force.push_back(t <= hold_end ? model(t) : elastic(depth(t)));
      }
    // Preconditioning: triangular cycles up from the first depth and back, at the ramp rate.
    const double period = 2 * s.precondition_depth_um / s.ramp_rate_um_per_s;
    const std::size_t cycle_samples = std::size_t(std::floor(s.precondition_cycles * period * s.rate_hz + 1e-9));
    const double start = c.time_s.front(), first_depth = c.depth_um.front();
    for (double &t : c.time_s)
      t += cycle_samples / s.rate_hz - start;
    for (std::size_t j = cycle_samples; j-- > 0;)
      {
        const double t = j / s.rate_hz, phase = std::fmod(t, period) / period;
        const double d = first_depth + s.precondition_depth_um * (1 - std::abs(1 - 2 * phase));
        c.time_s.insert(c.time_s.begin(), t);
        c.depth_um.insert(c.depth_um.begin(), d);
        force.insert(force.begin(), elastic(d));
      }
    const std::size_t recorded = c.time_s.size();
    for (std::size_t i = 0; i < recorded; ++i)
      c.line.push_back(i + 2);
    const double peak = *std::max_element(force.begin(), force.end());
    std::mt19937_64 random(s.seed);
    std::normal_distribution<double> force_noise(0.0, s.noise * peak), depth_noise(0.0, s.depth_noise_um);
    for (std::size_t i = 0; i < recorded; ++i)
      {
        c.force_nN.push_back(force[i] + s.baseline_nN + s.drift_nN_per_s * c.time_s[i] + force_noise(random));
        c.depth_um[i] += s.depth_offset_um + (s.depth_noise_um > 0 ? depth_noise(random) : 0.0);
      }
    return c;
  }

  void write_indentation_csv(const std::string &file, const std::vector<IndentationCurve> &curves,
                             const std::vector<std::string> &comments)
  {
    write_text_atomically(file, [&](std::ostream &out) {
      for (const auto &c : comments)
        out << "# " << c << '\n';
      out << "time_s,depth_um,force_uN,curve\n";
      out.precision(10);
      for (const auto &c : curves)
        for (std::size_t i = 0; i < c.time_s.size(); ++i)
          out << c.time_s[i] << ',' << c.depth_um[i] << ',' << 1e-3 * c.force_nN[i] << ',' << c.name << '\n';
    });
  }

  void write_testing_machine_table(const std::string &file, const IndentationCurve &c, const bool second_channel)
  {
    write_text_atomically(file, [&](std::ostream &out) {
      out << "\"Specimen\",\"" << c.name << "\",,\n"
          << "\"Elapsed Time\",\"Disp\",\"Load 1\",\"Load 2\"\n\"Sec\",\"mm\",\"N\",\"g\"\n";
      out.precision(10);
      for (std::size_t i = 0; i < c.time_s.size(); ++i)
        out << c.time_s[i] << ',' << -1e-3 * c.depth_um[i] << ',' << -1e-9 * c.force_nN[i] << ','
            << (second_channel ? -c.force_nN[i] / gram_force_nN : 0.0) << '\n';
    });
  }

  void write_triboscan_export(const std::string &file, const IndentationCurve &c)
  {
    write_text_atomically(
      file,
      [&](std::ostream &out) {
        out << "12/15/2026 10:00:00 AM\r\n\r\nNumber of Points = " << c.time_s.size() << "\r\n"
            << "Depth (nm)\tLoad (\xB5N)\tTime (s)\r\n";
        out.precision(8);
        for (std::size_t i = 0; i < c.time_s.size(); ++i)
          out << "\r\n" << 1e3 * c.depth_um[i] << '\t' << 1e-3 * c.force_nN[i] << '\t' << c.time_s[i] << "\r\n";
      },
      true);
  }
} // namespace jointcal
