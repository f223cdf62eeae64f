// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/morphometrics/SurfaceMap.h"

#include "forward/ParameterFile.h"
#include "forward/morphometrics/Smoothstep.h"

#include <ceres/ceres.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace jointcal
{
  using dealii::Point;

  namespace
  {
    // Distance to a free axis through (x0, y0, z_ref) along (a, b, 1), minus R (the tilt diagnostic).
    struct TiltedRadialResidual
    {
      double x, y, z;
      template <typename T>
      bool operator()(const T *axis, const T *radius, T *r) const
      {
        const T d[3] = {x - axis[0], y - axis[1], T(z)};
        const T n = ceres::sqrt(axis[2] * axis[2] + axis[3] * axis[3] + T(1));
        const T e[3] = {axis[2] / n, axis[3] / n, T(1) / n};
        const T along = d[0] * e[0] + d[1] * e[1] + d[2] * e[2];
        r[0] = ceres::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - along * along) - radius[0];
        return true;
      }
    };

    ceres::Solver::Summary solve(ceres::Problem &problem)
    {
      ceres::Solver::Options o;
      o.linear_solver_type = ceres::DENSE_QR;
      o.max_num_iterations = 100;
      o.function_tolerance = 1e-14;
      o.parameter_tolerance = 1e-12;
      o.logging_type = ceres::SILENT;
      ceres::Solver::Summary s;
      ceres::Solve(o, &problem, &s);
      return s;
    }


    // The weight of a point in the cylinder fit (step 3): the shaft more than one radius below the
    // distal end and above the trim, each bound a smoothstep over 0.1 R on the shaft's side of it (a
    // hard cut would make the frame jump as a point crosses it, and every h with it).
    double shaft_weight(const double z, const double z_max, const double z_cut, const double R)
    {
      const double band = 0.05 * R;
      return smoothstep((z_max - R - z) / band - 1) * smoothstep((z - z_cut) / band - 1);
    }

    // (x0, y0, R) of the shaft points below z_max − R_guess, each weighted by shaft_weight: the
    // least squares of the radial residuals r_i = √w_i (ρ_i − R), ρ_i the distance of point i from
    // the vertical axis through (x0, y0), or of Huber's loss of them at a = 0.05 R (step 3). Gauss–
    // Newton on the 3 × 3 normal equations, the loss by reweighting (each residual's weight
    // min(1, a/|r_i|)), each step halved until the cost does not rise, until a step is below 1e-12
    // of (x0, y0, R) or the cost falls by less than 1e-14 of itself. (Written out: at every evaluation
    // of a growth fit, Ceres' set-up took half of the shape metrics' time.)
    void fit_cylinder(const std::vector<Point<3>> &p, double z_max, double z_cut, const SurfaceMapOptions &o,
                      double axis[2], double &R)
    {
      std::vector<std::array<double, 3>> shaft; // x, y, √weight
      for (const auto &x : p)
        if (const double w = shaft_weight(x[2], z_max, z_cut, R); w > 0)
          shaft.push_back({{x[0], x[1], std::sqrt(w)}});
      if (shaft.size() < 3)
        throw InputError("morphometrics: fewer than 3 shaft points more than one radius below the distal end");
      const bool huber = o.cylinder_loss == CylinderLoss::huber;
      const double a = 0.05 * R;
      // At q: the cost Σ ρ(r_i²)/2 (ρ(s) = s, or Huber's), Σ ω_i ∇r_i ∇r_iᵀ and Σ ω_i r_i ∇r_i, ω_i
      // the loss's weight.
      struct Linearised
      {
        double cost = 0;
        dealii::Tensor<2, 3> JtJ;
        dealii::Tensor<1, 3> Jtr;
      };
      const auto linearise = [&](const dealii::Tensor<1, 3> &q) {
        Linearised l;
        for (const auto &[x, y, sw] : shaft)
          {
            const double dx = x - q[0], dy = y - q[1], rho = std::sqrt(dx * dx + dy * dy), r = sw * (rho - q[2]);
            const bool linear = huber && std::abs(r) > a;
            l.cost += linear ? 2 * a * std::abs(r) - a * a : r * r;
            const double omega = linear ? a / std::abs(r) : 1.0;
            const double g[3] = {rho > 0 ? -sw * dx / rho : 0.0, rho > 0 ? -sw * dy / rho : 0.0, -sw}; // ∇r_i
            for (unsigned int i = 0; i < 3; ++i)
              {
                l.Jtr[i] += omega * r * g[i];
                for (unsigned int j = 0; j <= i; ++j)
                  l.JtJ[i][j] += omega * g[i] * g[j];
              }
          }
        l.cost *= 0.5;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < i; ++j)
            l.JtJ[j][i] = l.JtJ[i][j];
        return l;
      };
      dealii::Tensor<1, 3> q;
      q[0] = axis[0], q[1] = axis[1], q[2] = R;
      Linearised at = linearise(q);
      for (unsigned int iteration = 0; iteration < 100; ++iteration)
        {
          dealii::Tensor<1, 3> step = -(dealii::invert(at.JtJ) * at.Jtr);
          if (!std::isfinite(step.norm())) // singular (too few azimuths): damped by 1e-10 of its trace
            step = -(dealii::invert(at.JtJ + 1e-10 * (dealii::trace(at.JtJ) + 1e-300) *
                                                 dealii::unit_symmetric_tensor<3>()) * at.Jtr);
          if (!std::isfinite(step.norm()))
            throw InputError("morphometrics: the shaft cylinder fit is singular (its points do not surround an axis)");
          double t = 1;
          Linearised trial;
          for (unsigned int halving = 0; halving < 40; ++halving, t *= 0.5)
            if ((trial = linearise(q + t * step)).cost <= at.cost)
              break;
          if (!(trial.cost <= at.cost))
            break; // no descent left along the step: the minimum to round-off
          const double decrease = at.cost - trial.cost, moved = t * step.norm(), size = q.norm();
          q += t * step, at = trial;
          if (moved <= 1e-12 * size || decrease <= 1e-14 * at.cost)
            break;
        }
      axis[0] = q[0], axis[1] = q[1], R = q[2];
    }

    // Step 4's cap top: the intercept a of z ≈ a + c d², fitted by least squares to the distal
    // points weighted by a Gaussian of their distance d from the axis, of width max(0.05 R, 2 d_min),
    // and by a smoothstep over 0.1 R above z_max − R (not the z of the point nearest the axis, which
    // jumps from one sample to the next as the shape changes). On a sphere of radius R the error is
    // that of the quartic term left out, below (3w)⁴/(8R³) for width w.
    double cap_top(const std::vector<Point<3>> &points, const double z_max, const double axis[2], const double R)
    {
      double nearest = std::numeric_limits<double>::max();
      for (const auto &x : points)
        if (x[2] > z_max - R)
          nearest = std::min(nearest, std::hypot(x[0] - axis[0], x[1] - axis[1]));
      const double width = std::max(0.05 * R, 2 * nearest);
      double S0 = 0, S2 = 0, S4 = 0, Z0 = 0, Z2 = 0; // Σ w dⁿ, Σ w z dⁿ
      for (const auto &x : points)
        if (x[2] > z_max - R)
          {
            const double d2 = std::pow(x[0] - axis[0], 2) + std::pow(x[1] - axis[1], 2);
            const double w = std::exp(-d2 / (width * width)) * smoothstep((x[2] - (z_max - R)) / (0.05 * R) - 1);
            S0 += w, S2 += w * d2, S4 += w * d2 * d2, Z0 += w * x[2], Z2 += w * x[2] * d2;
          }
      if (!(S0 > 0))
        return z_max;
      const double det = S0 * S4 - S2 * S2;
      return det > 1e-9 * S0 * S4 ? (S4 * Z0 - S2 * Z2) / det : Z0 / S0; // one ring of points: its mean
    }

    // Linear interpolation of a line of bins over its empty ones, between the nearest data on both
    // sides (around the line when it is periodic), with the number of bins between those data: the
    // gap it bridges (infinite where a side has none).
    struct LineInterpolant
    {
      std::vector<double> value, gap;
    };
    LineInterpolant interpolate_line(const std::vector<double> &line, const bool periodic)
    {
      const std::size_t n = line.size();
      LineInterpolant f{line, std::vector<double>(n, std::numeric_limits<double>::infinity())};
      std::vector<std::size_t> data;
      for (std::size_t k = 0; k < n; ++k)
        if (!std::isnan(line[k]))
          data.push_back(k);
      if (data.empty())
        return f;
      if (periodic)
        data.push_back(data.front() + n); // the first datum again, one turn on
      for (std::size_t d = 0; d + 1 < data.size(); ++d)
        {
          const std::size_t a = data[d], b = data[d + 1];
          for (std::size_t k = a + 1; k < b; ++k)
            {
              f.value[k % n] = line[a] + (line[b % n] - line[a]) * double(k - a) / double(b - a);
              f.gap[k % n] = double(b - a);
            }
        }
      return f;
    }

    // One pass of step 7 over the bins empty now; returns how many it filled.
    unsigned int fill_bracketed_bins(std::vector<double> &h)
    {
      const unsigned int n = SurfaceMap::n_azimuth, m = SurfaceMap::n_height;
      std::vector<LineInterpolant> rows, columns;
      for (unsigned int j = 0; j < m; ++j)
        {
          std::vector<double> row(n);
          for (unsigned int i = 0; i < n; ++i)
            row[i] = h[i * m + j];
          rows.push_back(interpolate_line(row, true));
        }
      for (unsigned int i = 0; i < n; ++i)
        columns.push_back(interpolate_line(std::vector<double>(h.begin() + i * m, h.begin() + (i + 1) * m), false));
      // Step 7 leaves open how the two directions combine where both have data on both sides; here
      // the one whose data are nearer (the shorter gap) fills the bin, and both equally near give
      // their mean. A row that holds data only in part is then filled from the rows above and below,
      // not across a feature from the far-off ends of its gap: after the cylinder refit, the row just
      // under the cap base of the control mean surface is empty from −98° to −35°, and filled along
      // it, it cut the medial epicondyle in two with a band of h ≈ 0.12.
      unsigned int filled = 0;
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < m; ++j)
          if (std::isnan(h[i * m + j]))
            {
              const double row_gap = rows[j].gap[i], column_gap = columns[i].gap[j];
              if (row_gap < column_gap)
                h[i * m + j] = rows[j].value[i];
              else if (column_gap < row_gap)
                h[i * m + j] = columns[i].value[j];
              else if (std::isfinite(row_gap))
                h[i * m + j] = 0.5 * (rows[j].value[i] + columns[i].value[j]);
              filled += !std::isnan(h[i * m + j]);
            }
      return filled;
    }

    // Steps 3–4: the shaft cylinder, started from the median radial distance about the centroid
    // axis, fitted, then refitted once on the shaft points the fitted radius selects; then the
    // hemisphere on the cap top.
    BulletFrame fit_bullet(const std::vector<Point<3>> &points, double z_max, double z_cut, const SurfaceMapOptions &o,
                           double &tilt_deg)
    {
      double axis[2] = {0, 0};
      for (const auto &x : points)
        axis[0] += x[0] / points.size(), axis[1] += x[1] / points.size();
      std::vector<double> rho;
      for (const auto &x : points)
        rho.push_back(std::hypot(x[0] - axis[0], x[1] - axis[1]));
      std::nth_element(rho.begin(), rho.begin() + rho.size() / 2, rho.end());
      double R = rho[rho.size() / 2];
      const auto require_radius = [&] { // a radius the surface's height can tell from zero
        if (!(R > 1e-9 * (z_max - z_cut)))
          throw InputError("morphometrics: the cylinder fit gave no positive radius");
      };
      require_radius();
      fit_cylinder(points, z_max, z_cut, o, axis, R);
      require_radius();
      fit_cylinder(points, z_max, z_cut, o, axis, R);
      require_radius();

      tilt_deg = 0;
      if (o.tilt_diagnostic)
        {
          double tilted[4] = {axis[0], axis[1], 0, 0}, r = R;
          ceres::Problem problem;
          for (const auto &x : points)
            if (x[2] < z_max - R)
              problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TiltedRadialResidual, 1, 4, 1>(
                                         new TiltedRadialResidual{x[0], x[1], x[2] - (z_max - R)}),
                                       nullptr, tilted, &r);
          solve(problem);
          tilt_deg = std::atan(std::hypot(tilted[2], tilted[3])) * 180 / M_PI;
        }
      return {R, axis[0], axis[1], cap_top(points, z_max, axis, R) - R};
    }
  } // namespace

  PreparedSurface prepare_surface(std::vector<Point<3>> points, const SurfaceMapOptions &o)
  {
    if (points.size() < 10)
      throw InputError("morphometrics: the surface has " + std::to_string(points.size()) + " points (at least 10)");
    for (const auto &x : points)
      if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
        throw InputError("morphometrics: the surface has a NaN or infinite coordinate");
    // Step 1: duplicated points (shared edges of sampled faces) are counted once.
    double z_min = std::numeric_limits<double>::max(), z_max = -z_min;
    for (const auto &x : points)
      z_min = std::min(z_min, x[2]), z_max = std::max(z_max, x[2]);
    const double quantum = 1e-9 * (z_max - z_min);
    // Each point kept at its first occurrence, in the order given: an open-addressing table of the
    // quantised coordinates finds the ones seen before.
    using Key = std::array<long long, 3>;
    std::vector<Key> keys;
    keys.reserve(points.size());
    for (const auto &x : points)
      keys.push_back({{std::llround(x[0] / quantum), std::llround(x[1] / quantum), std::llround(x[2] / quantum)}});
    std::size_t slots = 16;
    while (slots < 2 * points.size())
      slots *= 2;
    constexpr std::size_t empty = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> table(slots, empty); // indices into keys
    PreparedSurface p;
    p.points.reserve(points.size());
    for (std::size_t k = 0; k < keys.size(); ++k)
      {
        std::uint64_t h = 0;
        for (const long long c : keys[k])
          h = (h ^ std::uint64_t(c)) * 0x9e3779b97f4a7c15ULL, h ^= h >> 29;
        std::size_t i = h & (slots - 1);
        while (table[i] != empty && keys[table[i]] != keys[k])
          i = (i + 1) & (slots - 1);
        if (table[i] == empty)
          table[i] = k, p.points.push_back(points[k]);
      }

    // Step 2: trim the proximal end.
    p.trim_z = z_min + o.trim_fraction * (z_max - z_min);
    p.points.erase(std::remove_if(p.points.begin(), p.points.end(), [&](const Point<3> &x) { return x[2] < p.trim_z; }),
                   p.points.end());
    p.frame = o.frame.radius > 0 ? o.frame : fit_bullet(p.points, z_max, p.trim_z, o, p.tilt_deg);
    return p;
  }

  MapPoint map_point(const Point<3> &x, const BulletFrame &frame, const double shaft_height)
  {
    const double R = frame.radius, dx = x[0] - frame.axis_x, dy = x[1] - frame.axis_y, dz = x[2] - frame.cap_centre_z;
    MapPoint q;
    q.X = std::atan2(dy, dx);
    if (dz <= 0)
      {
        q.h = (std::hypot(dx, dy) - R) / R;
        q.Y = shaft_height + dz / R;
      }
    else
      {
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        q.h = (d - R) / R;
        q.Y = shaft_height + std::asin(std::min(1.0, dz / d));
      }
    return q;
  }

  SurfaceMap surface_map(std::vector<Point<3>> points, const SurfaceMapOptions &o)
  {
    PreparedSurface prepared = prepare_surface(std::move(points), o);
    SurfaceMap map;
    map.frame = prepared.frame;
    map.tilt_deg = prepared.tilt_deg;

    // Steps 5–7: signed normalised distance, unwrapped, binned (mean per bin), empty bins filled.
    const double s = SurfaceMap::bin_width();
    const unsigned int n = SurfaceMap::n_azimuth, m = SurfaceMap::n_height;
    std::vector<double> sum(n * m, 0.0);
    std::vector<unsigned int> count(n * m, 0);
    for (const auto &x : prepared.points)
      {
        const MapPoint q = map_point(x, map.frame, o.shaft_height);
        if (q.Y < 0)
          continue;
        const long i = (std::lround((q.X + M_PI) / s) - 1 + long(n)) % long(n);
        const unsigned int j = std::min<unsigned int>(unsigned(std::lround(q.Y / s)), m - 1);
        sum[i * m + j] += q.h;
        ++count[i * m + j];
        ++map.points_used;
      }
    map.h.assign(n * m, std::numeric_limits<double>::quiet_NaN());
    for (unsigned int k = 0; k < n * m; ++k)
      if (count[k] > 0)
        map.h[k] = sum[k] / count[k];
    fill_empty_bins(map.h);
    return map;
  }

  void fill_empty_bins(std::vector<double> &h)
  {
    // Repeated until it fills nothing more, so that where an empty row crosses an empty column the
    // bin is filled too, from the bins filled around it.
    while (fill_bracketed_bins(h) > 0)
      ;
  }
} // namespace jointcal
