#include "inverse/indentation/IndentationCurve.h"

#include "forward/ParameterFile.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace jointcal
{
  namespace
  {
    std::string at(const IndentationCurve &c, std::size_t i)
    {
      return c.source + ":" + std::to_string(c.line[std::min(i, c.line.size() - 1)]) + ": curve '" + c.name + "': ";
    }

    double median(std::vector<double> v)
    {
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    }

    // Moves depth 0 to the last sample before the force leaves its initial baseline
    // (5 robust standard deviations of the first tenth of the samples, for 3 samples in a row).
    void locate_contact_point(IndentationCurve &c)
    {
      const std::size_t n0 = std::max<std::size_t>(5, c.time_s.size() / 10);
      std::vector<double> start(c.force_nN.begin(), c.force_nN.begin() + std::min(n0, c.force_nN.size()));
      const double base = median(start);
      for (double &f : start)
        f = std::abs(f - base);
      const double sigma = 1.4826 * median(start);
      for (std::size_t i = 1; i + 3 < c.time_s.size(); ++i)
        if (c.force_nN[i] - base > 5 * sigma && c.force_nN[i + 1] - base > 5 * sigma && c.force_nN[i + 2] - base > 5 * sigma)
          {
            const double zero = c.depth_um[i - 1];
            for (double &d : c.depth_um)
              d -= zero;
            return;
          }
      throw InputError(at(c, 0) + "contact-point correction found no rise of the force above its baseline");
    }
  } // namespace

  void find_ramp_and_hold(IndentationCurve &c, const CurveCorrections &corrections, const std::size_t min_hold_samples)
  {
    for (double &d : c.depth_um)
      d -= c.metadata.contact_point_um;
    for (double &f : c.force_nN)
      f -= c.metadata.baseline_force_nN;
    if (corrections.contact_point)
      locate_contact_point(c);

    const std::size_t n = c.time_s.size();
    c.contact = std::find_if(c.depth_um.begin(), c.depth_um.end(), [](double d) { return d > 0; }) - c.depth_um.begin();
    if (c.contact == n)
      throw InputError(at(c, n - 1) + "the depth never exceeds the contact point: no contact");

    if (corrections.baseline_offset)
      {
        if (c.contact < 2)
          throw InputError(at(c, 0) + "baseline-offset correction needs at least 2 samples before contact");
        const double base = std::accumulate(c.force_nN.begin(), c.force_nN.begin() + c.contact, 0.0) / c.contact;
        for (double &f : c.force_nN)
          f -= base;
      }

    // The ramp ends at the first sample within 1 % of the largest depth; the hold follows.
    const double h_max = *std::max_element(c.depth_um.begin(), c.depth_um.end());
    c.peak = std::find_if(c.depth_um.begin(), c.depth_um.end(), [&](double d) { return d >= 0.99 * h_max; }) - c.depth_um.begin();
    if (c.peak + 1 >= n)
      throw InputError(at(c, n - 1) + "no hold: the depth rises until the last sample");
    if (c.peak <= c.contact)
      throw InputError(at(c, c.peak) + "no ramp: the depth jumps to its maximum at the first contact sample");
    if (c.hold_samples() < min_hold_samples)
      throw InputError(at(c, n - 1) + std::to_string(c.hold_samples()) + " hold samples; the fit needs at least " +
                       std::to_string(min_hold_samples));
    for (std::size_t i = c.peak; i < n; ++i)
      if (c.depth_um[i] < 0.95 * h_max)
        throw InputError(at(c, i) + "the depth leaves the hold (" + std::to_string(c.depth_um[i]) + " um of " +
                         std::to_string(h_max) + " um): trim the unloading part");

    // Idealised history for the models: a linear ramp fitted to the ramp samples, then the hold depth.
    double hold = 0;
    for (std::size_t i = c.peak; i < n; ++i)
      hold += c.depth_um[i];
    c.peak_depth_um = hold / (n - c.peak);
    double st = 0, sd = 0, stt = 0, std_ = 0;
    const double m = double(c.peak - c.contact + 1);
    for (std::size_t i = c.contact; i <= c.peak; ++i)
      {
        st += c.time_s[i], sd += c.depth_um[i], stt += c.time_s[i] * c.time_s[i], std_ += c.time_s[i] * c.depth_um[i];
      }
    const double denominator = m * stt - st * st;
    c.ramp_rate_um_per_s = denominator > 0 ? (m * std_ - st * sd) / denominator : 0;
    if (!(c.ramp_rate_um_per_s > 0))
      throw InputError(at(c, c.peak) + "the ramp's depth does not increase with time");
    c.contact_time_s = std::min(st / m - sd / m / c.ramp_rate_um_per_s, c.time_s[c.contact]);
    c.peak_time_s = c.contact_time_s + c.peak_depth_um / c.ramp_rate_um_per_s;
    // The peak sample: the one nearest the end of the idealised ramp.
    while (c.peak + 2 < n && std::abs(c.time_s[c.peak + 1] - c.peak_time_s) < std::abs(c.time_s[c.peak] - c.peak_time_s))
      ++c.peak;
    c.peak_force_nN = c.force_nN[c.peak];
    if (!(c.peak_force_nN > 0))
      throw InputError(at(c, c.peak) + "the force at the end of the ramp is not positive");
  }
} // namespace jointcal
