#include "forward/morphometrics/SurfaceMap.h"

#include "forward/ParameterFile.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace jointcal
{
  using dealii::Point;

  namespace
  {
    // Radial residuals ρ_i − R of points about a vertical axis through (x0, y0) (step 3), with the
    // analytic Jacobian: one block holds every point (plain least squares) or one point (a robust
    // loss acts per point).
    class RadialResiduals : public ceres::CostFunction
    {
    public:
      explicit RadialResiduals(std::vector<std::array<double, 2>> xy) : xy_(std::move(xy))
      {
        set_num_residuals(int(xy_.size()));
        mutable_parameter_block_sizes()->assign({2, 1});
      }
      bool Evaluate(double const *const *p, double *r, double **J) const override
      {
        for (std::size_t i = 0; i < xy_.size(); ++i)
          {
            const double dx = xy_[i][0] - p[0][0], dy = xy_[i][1] - p[0][1], rho = std::hypot(dx, dy);
            r[i] = rho - p[1][0];
            if (J && J[0])
              J[0][2 * i] = -dx / rho, J[0][2 * i + 1] = -dy / rho;
            if (J && J[1])
              J[1][i] = -1;
          }
        return true;
      }

    private:
      std::vector<std::array<double, 2>> xy_;
    };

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


    // (x0, y0, R) of the shaft points below z_max − R_guess.
    void fit_cylinder(const std::vector<Point<3>> &p, double z_max, const SurfaceMapOptions &o, double axis[2],
                      double &R)
    {
      std::vector<std::array<double, 2>> shaft;
      for (const auto &x : p)
        if (x[2] < z_max - R)
          shaft.push_back({{x[0], x[1]}});
      if (shaft.size() < 3)
        throw InputError("morphometrics: fewer than 3 shaft points more than one radius below the distal end");
      ceres::Problem problem;
      if (o.cylinder_loss == CylinderLoss::none)
        problem.AddResidualBlock(new RadialResiduals(std::move(shaft)), nullptr, axis, &R);
      else
        for (const auto &xy : shaft)
          problem.AddResidualBlock(new RadialResiduals({xy}), new ceres::HuberLoss(0.05 * R), axis, &R);
      solve(problem);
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
    // hemisphere on the point of the distal end nearest the axis.
    BulletFrame fit_bullet(const std::vector<Point<3>> &points, double z_max, const SurfaceMapOptions &o, double &tilt_deg)
    {
      double axis[2] = {0, 0};
      for (const auto &x : points)
        axis[0] += x[0] / points.size(), axis[1] += x[1] / points.size();
      std::vector<double> rho;
      for (const auto &x : points)
        rho.push_back(std::hypot(x[0] - axis[0], x[1] - axis[1]));
      std::nth_element(rho.begin(), rho.begin() + rho.size() / 2, rho.end());
      double R = rho[rho.size() / 2];
      fit_cylinder(points, z_max, o, axis, R);
      fit_cylinder(points, z_max, o, axis, R);
      if (!(R > 0))
        throw InputError("morphometrics: the cylinder fit gave no positive radius");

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

      double nearest = std::numeric_limits<double>::max(), z_top = z_max;
      for (const auto &x : points)
        if (x[2] > z_max - R)
          {
            const double d = std::hypot(x[0] - axis[0], x[1] - axis[1]);
            if (d < nearest)
              nearest = d, z_top = x[2];
          }
      return {R, axis[0], axis[1], z_top - R};
    }
  } // namespace

  SurfaceMap surface_map(std::vector<Point<3>> points, const SurfaceMapOptions &o)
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
    using Key = std::array<long long, 3>;
    std::vector<std::pair<Key, Point<3>>> keyed;
    keyed.reserve(points.size());
    for (const auto &x : points)
      keyed.push_back({{{std::llround(x[0] / quantum), std::llround(x[1] / quantum), std::llround(x[2] / quantum)}}, x});
    std::sort(keyed.begin(), keyed.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    points.clear();
    for (std::size_t k = 0; k < keyed.size(); ++k)
      if (k == 0 || keyed[k].first != keyed[k - 1].first)
        points.push_back(keyed[k].second);

    // Step 2: trim the proximal end.
    const double cut = z_min + o.trim_fraction * (z_max - z_min);
    points.erase(std::remove_if(points.begin(), points.end(), [&](const Point<3> &x) { return x[2] < cut; }), points.end());

    SurfaceMap map;
    map.frame = o.frame.radius > 0 ? o.frame : fit_bullet(points, z_max, o, map.tilt_deg);
    const double R = map.frame.radius, axis[2] = {map.frame.axis_x, map.frame.axis_y};

    // Steps 5–7: signed normalised distance, unwrapped, binned (mean per bin), empty bins filled.
    const double s = SurfaceMap::bin_width(), H = o.shaft_height;
    const unsigned int n = SurfaceMap::n_azimuth, m = SurfaceMap::n_height;
    std::vector<double> sum(n * m, 0.0);
    std::vector<unsigned int> count(n * m, 0);
    for (const auto &x : points)
      {
        const double dx = x[0] - axis[0], dy = x[1] - axis[1], dz = x[2] - map.frame.cap_centre_z;
        double h, Y;
        if (dz <= 0)
          {
            h = (std::hypot(dx, dy) - R) / R;
            Y = H + dz / R;
            if (Y < 0)
              continue;
          }
        else
          {
            const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
            h = (d - R) / R;
            Y = H + std::asin(std::min(1.0, dz / d));
          }
        const long i = (std::lround((std::atan2(dy, dx) + M_PI) / s) - 1 + long(n)) % long(n);
        const unsigned int j = std::min<unsigned int>(unsigned(std::lround(Y / s)), m - 1);
        sum[i * m + j] += h;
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
