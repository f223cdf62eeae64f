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

    // The indentation's plateau: it starts at the first sample within 1 % of the depth range of the
    // largest depth and ends at the last within 5 %; its level is its median depth, and the depth
    // noise the robust SD about that level.
    struct Plateau
    {
      std::size_t first = 0, end = 0; // [first, end)
      double level = 0, noise = 0, range = 0;
    };

    Plateau find_plateau(const IndentationCurve &c)
    {
      const std::vector<double> &d = c.depth_um;
      const std::size_t n = d.size();
      const double d_max = *std::max_element(d.begin(), d.end()), range = d_max - *std::min_element(d.begin(), d.end());
      if (!(range > 0))
        throw InputError(at(c, n - 1) + "the depth never changes: no ramp");
      Plateau p;
      p.range = range;
      p.end = n;
      while (d[p.end - 1] < d_max - 0.05 * range)
        --p.end;
      p.first = std::find_if(d.begin(), d.end(), [&](double x) { return x >= d_max - 0.01 * range; }) - d.begin();
      p.level = median(std::vector<double>(d.begin() + p.first, d.begin() + p.end));
      std::vector<double> deviation;
      for (std::size_t i = p.first; i < p.end; ++i)
        deviation.push_back(std::abs(d[i] - p.level));
      p.noise = 1.4826 * median(deviation);
      return p;
    }

    // The unloading: where the depth, after reaching its hold, falls below the hold level for good:
    // the hold ends at the plateau's last sample within 5 robust SDs of the depth noise (at least
    // 0.1 % of the range) of its level, so that a glitch inside the hold does not end it. Returns
    // the first sample of the unloading (the size when there is none).
    std::size_t unloading_start(const IndentationCurve &c, const Plateau &p)
    {
      if (p.end == c.depth_um.size())
        return p.end;
      const double tolerance = std::max(5 * p.noise, 1e-3 * p.range);
      std::size_t end = p.end;
      while (end > p.first + 1 && c.depth_um[end - 1] < p.level - tolerance)
        --end;
      return end;
    }

    // Preconditioning: cycles or dwells before the indentation (below its depth), where the depth
    // rose above the foot of the indentation's ramp by more than 10 depth-noise SDs and 2 % of the
    // range for at least 5 samples in a row (a shorter spike is a glitch). Walking back from the
    // plateau, the least depth so far is the foot; the latest sample of such a run ends the
    // preconditioning, and the record starts where the depth is back within half of that margin.
    // Returns that first sample (0: no preconditioning).
    std::size_t preconditioning_end(const IndentationCurve &c, const Plateau &p)
    {
      constexpr std::size_t min_run = 5;
      const std::vector<double> &d = c.depth_um;
      const double tolerance = std::max(10 * p.noise, 0.02 * p.range);
      double foot = d[p.first];
      std::size_t run = 0, latest = 0;
      bool found = false;
      for (std::size_t i = p.first; i-- > 0 && !found;)
        if (d[i] > foot + tolerance)
          {
            latest = run == 0 ? i : latest;
            found = ++run >= min_run;
          }
        else
          run = 0, foot = std::min(foot, d[i]);
      if (!found)
        return 0;
      std::size_t start = latest + 1;
      while (start < p.first && d[start] > foot + 0.5 * tolerance)
        ++start;
      return start;
    }

    void cut_from(IndentationCurve &c, std::size_t from)
    {
      for (auto *v : {&c.time_s, &c.depth_um, &c.force_nN})
        v->resize(from);
      c.line.resize(from);
    }

    void cut_before(IndentationCurve &c, std::size_t first)
    {
      for (auto *v : {&c.time_s, &c.depth_um, &c.force_nN})
        v->erase(v->begin(), v->begin() + first);
      c.line.erase(c.line.begin(), c.line.begin() + first);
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
    // 0. Compression positive: the depth and force at the sample of the largest force excursion
    // from the first sample, against the first, give their signs (or the corrections set them).
    void orient_compression(IndentationCurve &c, const CompressionSign sign)
    {
      CurvePreparation &p = c.prepared;
      if (sign == CompressionSign::negative)
        p.depth_sign = p.force_sign = -1;
      else if (sign == CompressionSign::detect)
        {
          const std::vector<double> &F = c.force_nN;
          std::size_t k = 0;
          for (std::size_t i = 1; i < F.size(); ++i)
            if (std::abs(F[i] - F[0]) > std::abs(F[k] - F[0]))
              k = i;
          p.force_sign = F[k] < F[0] ? -1 : 1;
          p.depth_sign = c.depth_um[k] < c.depth_um[0] ? -1 : 1;
        }
      for (double &d : c.depth_um)
        d *= p.depth_sign;
      for (double &f : c.force_nN)
        f *= p.force_sign;
      const char *how = sign == CompressionSign::negative ? " (--compression negative)" : " (detected)";
      if (p.depth_sign < 0 && p.force_sign < 0)
        p.notes.push_back(std::string("compression recorded as negative depth and force") + how + ": both reversed");
      else if (p.depth_sign < 0)
        p.notes.push_back(std::string("depth recorded as negative into the sample") + how + ": reversed");
      else if (p.force_sign < 0)
        p.notes.push_back(std::string("compressive force recorded as negative") + how + ": reversed");
    }

    // 1. Preconditioning before the indentation is cut.
    void cut_preconditioning(IndentationCurve &c)
    {
      const Plateau plateau = find_plateau(c);
      const std::size_t start = preconditioning_end(c, plateau);
      c.prepared.segments.preconditioning = segment(c, 0, start);
      if (start == 0)
        return;
      const double highest = *std::max_element(c.depth_um.begin(), c.depth_um.begin() + start);
      c.prepared.notes.push_back(format("preconditioning before t = %.4g s cut (%zu samples; the depth rose to %.4g "
                                        "um above the ramp's foot, %.0f %% of the depth range)",
                                        c.time_s[start], start, highest - c.depth_um[start],
                                        100 * (highest - c.depth_um[start]) / plateau.range));
      cut_before(c, start);
    }

    // 2. The unloading and anything after it are cut; returns the plateau's first sample.
    std::size_t cut_unloading(IndentationCurve &c)
    {
      const Plateau found = find_plateau(c);
      const std::size_t plateau = found.first;
      const std::size_t unload = unloading_start(c, found);
      c.prepared.segments.unloading = segment(c, unload, c.time_s.size());
      if (unload < c.time_s.size())
        {
          c.prepared.notes.push_back(format("unloading from t = %.4g s (%zu samples to t = %.4g s) cut",
                                            c.time_s[unload], c.time_s.size() - unload, c.time_s.back()));
          cut_from(c, unload);
        }
      return plateau;
    }

    // 3. The contact point: the metadata's, else detected from the force on samples [0, ramp_end),
    // else the recorded depth's zero.
    void set_contact_point(IndentationCurve &c, const ContactPointMethod method, const std::size_t ramp_end)
    {
      CurvePreparation &p = c.prepared;
      if (c.metadata.contact_point_um)
        {
          p.contact_shift_um = p.depth_sign * *c.metadata.contact_point_um; // given as recorded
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
      p.starts_in_contact = e.starts_in_contact;
      if (e.starts_in_contact)
        {
          p.notes.push_back(format("the record starts in contact under a preload of %.4g uN (no approach): contact "
                                   "point extrapolated to recorded depth %.4g +- %.2g um (95 %%, with the shift when the fit's window is "
                                   "halved; Hertzian onset with the force as recorded, whose zero is the baseline), %.4g um before the first "
                                   "sample; the loading before the record is taken to be the ramp's",
                                   1e-3 * c.force_nN[0], e.depth_um, e.uncertainty_um, c.depth_um[0] - e.depth_um));
          return;
        }
      p.notes.push_back(format("contact point detected at recorded depth %.4g +- %.2g um (95 %%; Hertzian onset, "
                               "force departs from the baseline at %.4g um)",
                               e.depth_um, e.uncertainty_um, e.departure_depth_um));
      if (e.approach_samples == 0)
        p.notes.push_back("fewer than 10 approach samples before contact: the baseline is the onset fit's offset "
                          "alone, and no noise or drift is estimated from an approach");
    }

    // 4. The baseline force: the metadata's, else the onset fit's at contact (a detected contact
    // point; none for a record that starts in contact), else the mean force before the contact
    // point, else none.
    void set_baseline(IndentationCurve &c, const BaselineMethod method)
    {
      CurvePreparation &p = c.prepared;
      if (c.metadata.baseline_force_nN)
        {
          p.baseline_nN = p.force_sign * *c.metadata.baseline_force_nN; // given as recorded
          p.baseline_source = BaselineSource::metadata;
          return;
        }
      if (method != BaselineMethod::approach || p.starts_in_contact)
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
    orient_compression(c, corrections.compression);
    p.recorded_time_s = c.time_s, p.recorded_depth_um = c.depth_um, p.recorded_force_nN = c.force_nN;
    cut_preconditioning(c);
    const std::size_t plateau = cut_unloading(c);
    set_contact_point(c, corrections.contact_point, plateau + 1);
    set_baseline(c, corrections.baseline);
    for (double &d : c.depth_um)
      d -= p.contact_shift_um;
    for (double &f : c.force_nN)
      f -= p.baseline_nN;
    derive_ramp_history(c, min_hold_samples); // 5. the ramp-hold history the models see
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
