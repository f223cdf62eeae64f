// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/IndentationCurve.h"

#include "forward/ParameterFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace jointcal
{
  namespace
  {
    std::string at(const IndentationCurve &c, std::size_t i)
    {
      const std::size_t line = c.line.empty() ? 0 : c.line[std::min(i, c.line.size() - 1)];
      return c.source + ":" + std::to_string(line) + ": curve '" + c.name + "': ";
    }

    double median(std::vector<double> v)
    {
      const auto mid = v.begin() + v.size() / 2;
      std::nth_element(v.begin(), mid, v.end());
      return *mid;
    }

    template <typename... Values>
    std::string format(const char *f, Values... values)
    {
      char text[400];
      std::snprintf(text, sizeof text, f, values...);
      return text;
    }

    Segment segment(const IndentationCurve &c, std::size_t begin, std::size_t end)
    {
      Segment s{begin, end, 0, 0};
      if (end > begin)
        s.start_s = c.time_s[begin], s.end_s = c.time_s[end - 1];
      return s;
    }

    // The unloading: where the depth, after reaching its hold, falls below the hold level for good.
    // The plateau starts at the first sample within 1 % of the depth range of the largest depth and
    // ends at the last within 5 %; the hold level is its median depth, and the hold ends at its last
    // sample within 5 robust SDs of the depth noise (at least 0.1 % of the range) of that level, so
    // that a glitch inside the hold does not end it. Returns the first sample of the unloading (the
    // size when there is none).
    std::size_t unloading_start(const IndentationCurve &c, std::size_t &plateau)
    {
      const std::vector<double> &d = c.depth_um;
      const std::size_t n = d.size();
      const double d_max = *std::max_element(d.begin(), d.end()), range = d_max - *std::min_element(d.begin(), d.end());
      if (!(range > 0))
        throw InputError(at(c, n - 1) + "the depth never changes: no ramp");
      plateau = std::find_if(d.begin(), d.end(), [&](double x) { return x >= d_max - 0.01 * range; }) - d.begin();
      std::size_t end = n; // one past the plateau's last sample
      while (d[end - 1] < d_max - 0.05 * range)
        --end;
      if (end == n)
        return n;
      const double level = median(std::vector<double>(d.begin() + plateau, d.begin() + end));
      std::vector<double> deviation;
      for (std::size_t i = plateau; i < end; ++i)
        deviation.push_back(std::abs(d[i] - level));
      const double tolerance = std::max(5 * 1.4826 * median(deviation), 1e-3 * range);
      while (end > plateau + 1 && d[end - 1] < level - tolerance)
        --end;
      return end;
    }

    void cut_from(IndentationCurve &c, std::size_t from)
    {
      for (auto *v : {&c.time_s, &c.depth_um, &c.force_nN})
        v->resize(from);
      c.line.resize(from);
    }

    // Contact index, ramp end, and the idealised history (a linear ramp fitted to the ramp samples,
    // then the hold depth), from the corrected depth.
    void derive_ramp_history(IndentationCurve &c, const std::size_t min_hold_samples)
    {
      const std::size_t n = c.time_s.size();
      const double h_max = *std::max_element(c.depth_um.begin(), c.depth_um.end());
      if (!(h_max > 0))
        throw InputError(at(c, n - 1) + "the depth never exceeds the contact point: no contact");
      // The ramp ends at the first sample within 1 % of the largest depth; the hold follows.
      c.peak = std::find_if(c.depth_um.begin(), c.depth_um.end(), [&](double d) { return d >= 0.99 * h_max; }) -
               c.depth_um.begin();
      // Contact: the first sample after the last one at or above the surface before the ramp's end
      // (a noisy depth resting at the surface crosses zero many times).
      c.contact = c.peak;
      while (c.contact > 0 && c.depth_um[c.contact - 1] > 0)
        --c.contact;
      if (c.peak + 1 >= n)
        throw InputError(at(c, n - 1) + "no hold: the depth rises until the last sample");
      if (c.peak <= c.contact)
        throw InputError(at(c, c.peak) + "no ramp: the depth jumps to its maximum at the first contact sample");
      double hold = 0;
      for (std::size_t i = c.peak; i < n; ++i)
        hold += c.depth_um[i];
      c.peak_depth_um = hold / (n - c.peak);
      // The ramp: a line fitted to the samples from contact to peak; its zero is the contact time.
      double zero = 0;
      auto fit_ramp = [&] {
        double st = 0, sd = 0, stt = 0, std_ = 0;
        const double m = double(c.peak - c.contact + 1);
        for (std::size_t i = c.contact; i <= c.peak; ++i)
          st += c.time_s[i], sd += c.depth_um[i], stt += c.time_s[i] * c.time_s[i], std_ += c.time_s[i] * c.depth_um[i];
        const double denominator = m * stt - st * st;
        c.ramp_rate_um_per_s = denominator > 0 ? (m * std_ - st * sd) / denominator : 0;
        if (!(c.ramp_rate_um_per_s > 0))
          throw InputError(at(c, c.peak) + "the ramp's depth does not increase with time");
        zero = st / m - sd / m / c.ramp_rate_um_per_s;
      };
      fit_ramp();
      // A depth resting just above zero before the ramp (a contact point a little below the resting
      // depth) is no part of the ramp: when a whole sample lies before the line's zero, the contact
      // moves to the first sample after it and the line is refitted, until the contact stays.
      if (c.contact + 1 < c.peak && c.time_s[c.contact + 1] <= zero)
        for (std::size_t before = n; before != c.contact;)
          {
            before = c.contact;
            while (c.contact + 1 < c.peak && c.time_s[c.contact] < zero)
              ++c.contact;
            fit_ramp();
          }
      c.contact_time_s = std::min(zero, c.time_s[c.contact]);
      c.peak_time_s = c.contact_time_s + c.peak_depth_um / c.ramp_rate_um_per_s;
      // The peak sample: the one nearest the end of the idealised ramp.
      while (c.peak + 2 < n && std::abs(c.time_s[c.peak + 1] - c.peak_time_s) < std::abs(c.time_s[c.peak] - c.peak_time_s))
        ++c.peak;
      if (c.hold_samples() < min_hold_samples)
        throw InputError(at(c, n - 1) + std::to_string(c.hold_samples()) + " hold samples; the fit needs at least " +
                         std::to_string(min_hold_samples));
      c.peak_force_nN = c.force_nN[c.peak];
      if (!(c.peak_force_nN > 0))
        throw InputError(at(c, c.peak) + "the force at the end of the ramp is not positive");
      c.prepared.segments.approach = segment(c, 0, c.contact);
      c.prepared.segments.ramp = segment(c, c.contact, c.peak + 1);
      c.prepared.segments.hold = segment(c, c.peak + 1, n);
    }

    constexpr std::size_t min_hold_for_moved_contact = 1;
  } // namespace

  std::string to_string(const ContactSource s)
  {
    return s == ContactSource::detected ? "detected" : s == ContactSource::metadata ? "metadata" : "recorded depth zero";
  }

  std::string to_string(const BaselineSource s)
  {
    return s == BaselineSource::detected        ? "detected"
           : s == BaselineSource::approach_mean ? "approach mean"
           : s == BaselineSource::metadata      ? "metadata"
                                                : "none";
  }

  namespace
  {
    // 1. The unloading and anything after it are cut; returns the plateau's first sample.
    std::size_t cut_unloading(IndentationCurve &c)
    {
      std::size_t plateau = 0;
      const std::size_t unload = unloading_start(c, plateau);
      c.prepared.segments.unloading = segment(c, unload, c.time_s.size());
      if (unload < c.time_s.size())
        {
          c.prepared.notes.push_back(format("unloading from t = %.4g s (%zu samples to t = %.4g s) cut",
                                            c.time_s[unload], c.time_s.size() - unload, c.time_s.back()));
          cut_from(c, unload);
        }
      return plateau;
    }

    // 2. The contact point: the metadata's, else detected from the force on samples [0, ramp_end),
    // else the recorded depth's zero.
    void set_contact_point(IndentationCurve &c, const ContactPointMethod method, const std::size_t ramp_end)
    {
      CurvePreparation &p = c.prepared;
      if (c.metadata.contact_point_um)
        {
          p.contact_shift_um = *c.metadata.contact_point_um;
          p.contact_source = ContactSource::metadata;
          p.notes.push_back(format("contact point from the metadata: recorded depth %.4g um", p.contact_shift_um));
          return;
        }
      if (method != ContactPointMethod::detect)
        return;
      const ContactPointEstimate e = detect_contact_point(c.time_s, c.depth_um, c.force_nN, ramp_end, at(c, 0));
      p.contact_estimate = e;
      p.contact_shift_um = e.depth_um;
      p.contact_source = ContactSource::detected;
      p.notes.push_back(format("contact point detected at recorded depth %.4g +- %.2g um (95 %%; Hertzian onset, "
                               "force departs from the baseline at %.4g um)",
                               e.depth_um, e.uncertainty_um, e.departure_depth_um));
      if (e.approach_samples == 0)
        p.notes.push_back("fewer than 10 approach samples before contact: the baseline is the onset fit's offset "
                          "alone, and no noise or drift is estimated from an approach");
    }

    // 3. The baseline force: the metadata's, else the onset fit's at contact (a detected contact
    // point), else the mean force before the contact point, else none.
    void set_baseline(IndentationCurve &c, const BaselineMethod method)
    {
      CurvePreparation &p = c.prepared;
      if (c.metadata.baseline_force_nN)
        {
          p.baseline_nN = *c.metadata.baseline_force_nN;
          p.baseline_source = BaselineSource::metadata;
          return;
        }
      if (method != BaselineMethod::approach)
        return;
      if (p.contact_estimate)
        {
          const ContactPointEstimate &e = *p.contact_estimate;
          p.baseline_nN = e.baseline_nN;
          p.baseline_source = BaselineSource::detected;
          if (e.approach_samples > 0)
            p.notes.push_back(format("baseline %.4g +- %.2g uN at contact subtracted (approach: %zu samples, noise "
                                     "SD %.3g uN, drift %.2g +- %.2g uN/s, not corrected)",
                                     1e-3 * p.baseline_nN, 1e-3 * e.baseline_uncertainty_nN, e.approach_samples,
                                     1e-3 * e.noise_nN, 1e-3 * e.baseline_slope_nN_per_s,
                                     1e-3 * e.baseline_slope_uncertainty_nN_per_s));
          else
            p.notes.push_back(format("baseline %.4g +- %.2g uN at contact subtracted", 1e-3 * p.baseline_nN,
                                     1e-3 * e.baseline_uncertainty_nN));
          return;
        }
      double sum = 0;
      std::size_t before = 0;
      for (std::size_t i = 0; i < c.time_s.size() && c.depth_um[i] - p.contact_shift_um <= 0; ++i)
        sum += c.force_nN[i], ++before;
      if (before < 2)
        return;
      p.baseline_nN = sum / before;
      p.baseline_source = BaselineSource::approach_mean;
      p.notes.push_back(
        format("baseline %.4g uN (mean of the %zu samples before contact) subtracted", 1e-3 * p.baseline_nN, before));
    }
  } // namespace

  void prepare_curve(IndentationCurve &c, const CurveCorrections &corrections, const std::size_t min_hold_samples)
  {
    if (c.time_s.size() < 3)
      throw InputError(at(c, c.time_s.size()) + std::to_string(c.time_s.size()) + " samples: no ramp and hold");
    CurvePreparation &p = c.prepared;
    p.recorded_time_s = c.time_s, p.recorded_depth_um = c.depth_um, p.recorded_force_nN = c.force_nN;
    const std::size_t plateau = cut_unloading(c);
    set_contact_point(c, corrections.contact_point, plateau + 1);
    set_baseline(c, corrections.baseline);
    for (double &d : c.depth_um)
      d -= p.contact_shift_um;
    for (double &f : c.force_nN)
      f -= p.baseline_nN;
    derive_ramp_history(c, min_hold_samples); // 4. the ramp-hold history the models see
  }

  IndentationCurve with_contact_moved(const IndentationCurve &curve, const double depth_um, const double force_nN)
  {
    IndentationCurve c = curve;
    for (double &d : c.depth_um)
      d -= depth_um;
    for (double &f : c.force_nN)
      f -= force_nN;
    c.prepared.contact_shift_um += depth_um;
    c.prepared.baseline_nN += force_nN;
    derive_ramp_history(c, min_hold_for_moved_contact);
    return c;
  }
} // namespace jointcal
