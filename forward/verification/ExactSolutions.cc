// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/verification/ExactSolutions.h"

#include <cmath>

namespace jointcal::exact
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;
    constexpr unsigned int series_terms = 4000;
  } // namespace

  // p = (4σ0/π) Σ sin((2m+1)πz/(2L)) e^(−(2m+1)²π²ct/(4L²)) / (2m+1)
  double terzaghi_pressure(const double z, const double t, const double sigma0, const double L, const double c)
  {
    double sum = 0;
    for (unsigned int m = 0; m < series_terms; ++m)
      {
        const double k = 2.0 * m + 1.0;
        sum += std::sin(k * pi * z / (2 * L)) * std::exp(-k * k * pi * pi * c * t / (4 * L * L)) / k;
      }
    return 4.0 * sigma0 / pi * sum;
  }

  // s = (σ0 L/H_A)[1 − Σ 8 e^(−(2m+1)²π²ct/(4L²)) / ((2m+1)²π²)]
  double terzaghi_settlement(const double t, const double sigma0, const double L, const double c, const double HA)
  {
    double sum = 0;
    for (unsigned int m = 0; m < series_terms; ++m)
      {
        const double k = 2.0 * m + 1.0;
        sum += 8.0 * std::exp(-k * k * pi * pi * c * t / (4 * L * L)) / (k * k * pi * pi);
      }
    return sigma0 * L / HA * (1.0 - sum);
  }

  // σ = −H_A V0 t/h − (2V0h/(π²k)) Σ (1 − e^(−n²π²ct/h²))/n²                      (t ≤ t0)
  // σ = −H_A ε0 − (2V0h/(π²k)) Σ (e^(−n²π²c(t−t0)/h²) − e^(−n²π²ct/h²))/n²      (t > t0)
  double ramp_hold_stress(const double t, const double V0, const double t0, const double h, const double HA,
                          const double k)
  {
    const double c = k * HA, tau = pi * pi * c / (h * h);
    double sum = 0;
    for (unsigned int n = 1; n <= series_terms; ++n)
      {
        const double n2 = double(n) * n;
        sum += (t <= t0 ? 1.0 - std::exp(-n2 * tau * t) : std::exp(-n2 * tau * (t - t0)) - std::exp(-n2 * tau * t)) / n2;
      }
    const double elastic = t <= t0 ? -HA * V0 * t / h : -HA * V0 * t0 / h;
    return elastic - 2.0 * V0 * h / (pi * pi * k) * sum;
  }

  MandelSolution::MandelSolution(const double nu, const double c, const double a, const unsigned int terms)
    : c_(c), a_(a)
  {
    // Roots of f(α) = tan α − βα, β = (1 − ν)/(½ − ν) > 1: one in each ((n−1)π, (n−½)π).
    const double beta = (1.0 - nu) / (0.5 - nu);
    for (unsigned int n = 1; n <= terms; ++n)
      {
        double lo = (n - 1) * pi + 1e-12, hi = (n - 0.5) * pi - 1e-12;
        const auto f = [&](double x) { return std::sin(x) - beta * x * std::cos(x); }; // cos α · (tan α − βα)
        double flo = f(lo);
        for (int it = 0; it < 200; ++it)
          {
            const double mid = 0.5 * (lo + hi), fm = f(mid);
            if ((fm > 0) == (flo > 0))
              lo = mid, flo = fm;
            else
              hi = mid;
          }
        roots_.push_back(0.5 * (lo + hi));
      }
  }

  // p/p0 = 2 Σ sin α_n (cos(α_n x/a) − cos α_n) / (α_n − sin α_n cos α_n) e^(−α_n² c t/a²)
  double MandelSolution::normalised_pressure(const double x, const double t) const
  {
    double sum = 0;
    for (const double al : roots_)
      sum += std::sin(al) * (std::cos(al * x / a_) - std::cos(al)) / (al - std::sin(al) * std::cos(al)) *
             std::exp(-al * al * c_ * t / (a_ * a_));
    return 2.0 * sum;
  }
} // namespace jointcal::exact
