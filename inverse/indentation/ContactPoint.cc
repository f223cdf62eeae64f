// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/ContactPoint.h"

#include "forward/ParameterFile.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace jointcal
{
  namespace
  {
    double median(std::vector<double> v)
    {
      const auto mid = v.begin() + v.size() / 2;
      std::nth_element(v.begin(), mid, v.end());
      return *mid;
    }

    // The approach's baseline: its mean level, its drift (the slope of a line fitted to it; a
    // diagnostic, since a slope from a short approach is mostly noise and would tilt the onset) and
    // the robust SD of the force about that line.
    struct Baseline
    {
      double level = 0, slope = 0, slope_sd = 0, noise = 0;
      std::size_t samples = 0;
    };

    constexpr std::size_t min_approach_samples = 10;

    Baseline fit_baseline(const std::vector<double> &t, const std::vector<double> &F, std::size_t n)
    {
      Baseline line;
      if (n < min_approach_samples)
        return line;
      double st = 0, sf = 0, stt = 0, stf = 0;
      for (std::size_t i = 0; i < n; ++i)
        st += t[i], sf += F[i], stt += t[i] * t[i], stf += t[i] * F[i];
      const double denominator = n * stt - st * st;
      line.slope = denominator > 0 ? (n * stf - st * sf) / denominator : 0;
      line.level = sf / n;
      std::vector<double> deviation(n);
      for (std::size_t i = 0; i < n; ++i)
        deviation[i] = std::abs(F[i] - line.level - line.slope * (t[i] - st / n));
      line.noise = 1.4826 * median(deviation);
      line.slope_sd = denominator > 0 ? line.noise * std::sqrt(n / denominator) : INFINITY;
      line.samples = n;
      return line;
    }

    // The first sample after which the force stays above `threshold` until the end of the ramp (0
    // when it is above at every sample).
    std::size_t departure(const std::vector<double> &F, std::size_t n, double threshold)
    {
      for (std::size_t i = n; i-- > 0;)
        if (F[i] <= threshold)
          return i + 1;
      return 0;
    }

    // Least-squares fit of y = b + A ⟨d − d0⟩^{3/2} on samples [lo, hi] (b: what the approach's
    // baseline misses there; held at 0 when !free_offset): for each d0 the best (b, A) is linear,
    // so the fit is a search over d0 from `lowest` (the samples' least depth when NaN) to their
    // largest (a grid, then golden sections around its best point). The covariance of (b, A, d0)
    // gives the uncertainty of d0 with that of the baseline included.
    struct Onset
    {
      double d0 = 0, b = 0, A = 0, rss = 0, sd_d0 = 0, sd_b = 0, correlation = 0; // of d0 and b
    };

    Onset fit_onset(const std::vector<double> &d, const std::vector<double> &y, std::size_t lo, std::size_t hi,
                    const bool free_offset = true, const double lowest = NAN)
    {
      const double m = double(hi - lo + 1);
      auto solve = [&](double d0) {
        double sg = 0, sgg = 0, sy = 0, sgy = 0;
        for (std::size_t i = lo; i <= hi; ++i)
          {
            const double g = std::pow(std::max(0.0, d[i] - d0), 1.5);
            sg += g, sgg += g * g, sy += y[i], sgy += g * y[i];
          }
        const double det = m * sgg - sg * sg;
        Onset o{d0, 0, 0, 0, 0};
        if (!free_offset)
          o.A = sgg > 0 ? sgy / sgg : 0;
        else if (det > 0)
          o.A = (m * sgy - sg * sy) / det, o.b = (sy - o.A * sg) / m;
        else
          o.b = sy / m;
        for (std::size_t i = lo; i <= hi; ++i)
          o.rss += std::pow(y[i] - o.b - o.A * std::pow(std::max(0.0, d[i] - d0), 1.5), 2);
        return o;
      };
      double a = std::isnan(lowest) ? *std::min_element(d.begin() + lo, d.begin() + hi + 1) : lowest;
      double b = *std::max_element(d.begin() + lo, d.begin() + hi + 1);
      const unsigned int grid = 200;
      Onset best = solve(a);
      for (unsigned int k = 1; k < grid; ++k)
        {
          const Onset o = solve(a + (b - a) * k / grid);
          if (o.rss < best.rss)
            best = o;
        }
      const double h = (b - a) / grid;
      a = best.d0 - h, b = best.d0 + h;
      const double g = (std::sqrt(5.0) - 1) / 2;
      double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = solve(x1).rss, f2 = solve(x2).rss;
      for (unsigned int k = 0; k < 60; ++k)
        if (f1 < f2)
          b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = solve(x1).rss;
        else
          a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = solve(x2).rss;
      best = solve(0.5 * (a + b));
      // Covariance s² (JᵀJ)⁻¹ with J = [∂/∂b, ∂/∂A, ∂/∂d0] of the model (without ∂/∂b for a held offset).
      const int p = free_offset ? 3 : 2, b_ = 0, d0_ = p - 1;
      Eigen::MatrixXd JtJ = Eigen::MatrixXd::Zero(p, p);
      for (std::size_t i = lo; i <= hi; ++i)
        {
          const double x = std::max(0.0, d[i] - best.d0);
          Eigen::VectorXd row(p);
          row.tail(2) << std::pow(x, 1.5), -1.5 * best.A * std::sqrt(x);
          if (free_offset)
            row(b_) = 1.0;
          JtJ += row * row.transpose();
        }
      const double s2 = m > p ? best.rss / (m - p) : 0;
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
      if (lu.isInvertible())
        {
          const Eigen::MatrixXd C = s2 * lu.inverse();
          best.sd_d0 = std::sqrt(C(d0_, d0_));
          best.sd_b = free_offset ? std::sqrt(C(b_, b_)) : 0.0;
          best.correlation = free_offset ? C(b_, d0_) / std::sqrt(C(b_, b_) * C(d0_, d0_)) : 0.0;
        }
      else
        best.sd_d0 = best.sd_b = INFINITY;
      return best;
    }

    // A record that starts in contact under a preload: the force rises with the depth from its
    // first samples (the slope of a line through the first max(10, n/20) samples above 5 of its
    // standard errors and a tenth of the ramp's mean slope), and the Hertzian onset with the force
    // as recorded (b = 0: the load cell's zero is the baseline) puts d0 before the first depth.
    std::optional<ContactPointEstimate> contact_before_record(const std::vector<double> &d,
                                                              const std::vector<double> &F, const std::size_t n)
    {
      const std::size_t m = std::min(n, std::max<std::size_t>(10, n / 20));
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (std::size_t i = 0; i < m; ++i)
        sx += i, sy += F[i], sxx += double(i) * i, sxy += i * F[i];
      const double denominator = m * sxx - sx * sx;
      const double slope = (m * sxy - sx * sy) / denominator, intercept = (sy - slope * sx) / m;
      double rss = 0;
      for (std::size_t i = 0; i < m; ++i)
        rss += std::pow(F[i] - intercept - slope * i, 2);
      const double slope_se = std::sqrt(rss / double(m - 2) * m / denominator);
      if (!(slope > 5 * slope_se && slope > 0.1 * (F[n - 1] - F[0]) / double(n - 1) && F[0] > 0))
        return std::nullopt;
      // The onset fitted up to 80 % of the ramp's force rise, and up to 40 %: a poroelastic ramp is
      // not quite Hertzian, and the shift of d0 when the window is halved bounds the bias of its
      // shape, added to the statistical half-width (the extrapolation runs beyond the data).
      auto onset_up_to = [&](double fraction) {
        const std::size_t hi = std::min(n - 1, std::max(m, departure(F, n, F[0] + fraction * (F[n - 1] - F[0]))));
        return std::pair<Onset, std::size_t>{fit_onset(d, F, 0, hi, false, d[0] - 10 * (d[hi] - d[0])), hi};
      };
      const auto [onset, hi] = onset_up_to(0.8);
      const Onset half = onset_up_to(0.4).first;
      const double uncertainty = 1.96 * onset.sd_d0 + std::abs(onset.d0 - half.d0);
      if (!(onset.A > 0) || !std::isfinite(uncertainty) || !(onset.d0 < d[0] - uncertainty))
        return std::nullopt;
      ContactPointEstimate e;
      e.depth_um = onset.d0;
      e.uncertainty_um = uncertainty;
      e.departure_depth_um = d[0];
      e.onset_coefficient = onset.A;
      e.onset_rms_nN = std::sqrt(onset.rss / double(hi + 1));
      e.noise_nN = e.onset_rms_nN;
      e.onset_samples = hi + 1;
      e.starts_in_contact = true;
      return e;
    }

    // The contact after an approach (steps 1-3 of ContactPoint.h).
    ContactPointEstimate contact_after_approach(const std::vector<double> &t, const std::vector<double> &d,
                                                const std::vector<double> &F, const std::size_t n, const std::string &at)
    {
      // A first estimate from the Hertzian shape alone: F ∝ (d − d0)^{3/2} puts the depths at 10 %
      // and 40 % of the force rise in the ratio (d10 − d0)/(d40 − d0) = (1/4)^{2/3}.
      Baseline base;
      base.level = median(std::vector<double>(F.begin(), F.begin() + std::max<std::size_t>(3, n / 20)));
      auto rise = [&]() { return F[n - 1] - base.level; };
      auto above = [&](double fraction) { return departure(F, n, base.level + fraction * rise()); };
      if (!(rise() > 0))
        throw InputError(at + "contact point: the force does not rise along the ramp");
      const double r = std::pow(0.25, 2.0 / 3.0);
      double d0 = (d[above(0.1)] - r * d[above(0.4)]) / (1 - r);

      // Baseline of the approach before that estimate, then the onset fit; repeated, since each
      // depends on the other's contact point.
      ContactPointEstimate e;
      double local_offset = 0;
      for (unsigned int pass = 0; pass < 3; ++pass)
        {
          // The approach: before the contact estimate, by a margin that covers its error (a tenth of
          // the onset window for the first, Hertzian estimate; then the onset fit's 95 % uncertainty).
          const std::size_t top = std::min(n - 1, above(0.3));
          const double window = std::max(d[top] - d0, 1e-9);
          const double margin = pass == 0 ? 0.1 * window : std::min(0.1 * window, e.uncertainty_um);
          std::size_t approach = 0;
          while (approach < n && d[approach] < d0 - margin)
            ++approach;
          const Baseline fitted = fit_baseline(t, F, approach);
          if (fitted.samples > 0)
            base = fitted;
          else if (pass == 0)
            base = Baseline{}; // no approach: the force as recorded
          if (!(rise() > 0))
            throw InputError(at + "contact point: the force does not rise above the approach baseline");
          std::vector<double> y(n);
          for (std::size_t i = 0; i < n; ++i)
            y[i] = F[i] - base.level;
          const std::size_t hi = std::min(n - 1, above(0.3));
          std::size_t lo = 0;
          while (lo < hi && d[lo] < d0 - window)
            ++lo;
          if (hi < lo + 3)
            throw InputError(at + "contact point: too few samples (" + std::to_string(hi - lo + 1) +
                             ") in the onset of the ramp to fit the Hertzian onset");
          const Onset onset = fit_onset(d, y, lo, hi);
          if (!(onset.A > 0) || !std::isfinite(onset.sd_d0) || !std::isfinite(onset.sd_b))
            throw InputError(at + "contact point: the ramp's onset does not fit F = b + A (d - d0)^1.5 (no rising force "
                                  "to locate d0 by); give contact_point_um in --metadata or use --contact-point depth");
          d0 = onset.d0;
          local_offset = onset.b;
          e.depth_um = onset.d0;
          e.uncertainty_um = 1.96 * onset.sd_d0;
          e.baseline_uncertainty_nN = 1.96 * onset.sd_b;
          e.correlation = onset.correlation;
          e.onset_coefficient = onset.A;
          e.onset_rms_nN = std::sqrt(onset.rss / double(hi - lo + 1));
          e.onset_samples = hi - lo + 1;
          e.approach_samples = base.samples;
          e.noise_nN = base.noise;
          e.baseline_slope_nN_per_s = base.slope;
          e.baseline_slope_uncertainty_nN_per_s = 1.96 * base.slope_sd;
        }
      // The baseline at contact, and where the force departs from it for good.
      e.baseline_nN = base.level + local_offset;
      const double noise = base.noise > 0 ? base.noise : e.onset_rms_nN;
      e.departure_depth_um = d[std::min(n - 1, departure(F, n, e.baseline_nN + 3 * noise))];
      return e;
    }
  } // namespace

  ContactPointEstimate detect_contact_point(const std::vector<double> &t, const std::vector<double> &d,
                                            const std::vector<double> &F, const std::size_t n, const std::string &at)
  {
    if (n < 4)
      throw InputError(at + "contact point: the ramp has " + std::to_string(n) + " samples");
    // The record starts in contact when the detection after an approach fails or puts the contact
    // no later than the first sample, and the preload's signs hold (contact_before_record).
    std::optional<ContactPointEstimate> after;
    std::string failure;
    try
      {
        after = contact_after_approach(t, d, F, n, at);
      }
    catch (const InputError &e)
      {
        failure = e.what();
      }
    if (!after || after->depth_um <= d[0] + after->uncertainty_um)
      if (const std::optional<ContactPointEstimate> preload = contact_before_record(d, F, n))
        return *preload;
    if (!after)
      throw InputError(failure);
    return *after;
  }
} // namespace jointcal
