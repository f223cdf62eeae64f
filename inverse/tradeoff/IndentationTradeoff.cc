// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/tradeoff/IndentationTradeoff.h"

#include "inverse/EvaluationPool.h"

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace jointcal
{
  std::vector<IndentationLevel> indentation_levels()
  {
    auto fe = [](const std::string &name, const std::string &what, double element, double penalty, double step) {
      IndentationLevel l{name, what, true, {}};
      l.options.geometry.contact_element_um = element;
      l.options.contact_penalty = penalty;
      l.options.time_step = step;
      return l;
    };
    return {{"closed-form", "linear poroelastic master curve, ramp superposed", false, {}},
            fe("fe-coarse", "FE, 4 um contact elements, penalty 30, first step 0.5 s", 4, 30, 0.5),
            fe("fe-default", "FE, 2 um, penalty 30, first step 0.5 s (fit-permeability --fidelity fe)", 2, 30, 0.5),
            fe("fe-fine", "FE, 1 um, penalty 100, first step 0.25 s (generator of data/indentation)", 1, 100, 0.25),
            fe("fe-reference", "FE, 0.5 um, penalty 100, first step 0.125 s", 0.5, 100, 0.125)};
  }

  const IndentationLevelResult &IndentationTradeoff::cheapest_within(const double tolerance) const
  {
    const IndentationLevelResult *best = &levels.back();
    for (const auto &l : levels)
      if (l.shape_error <= tolerance && l.seconds < best->seconds)
        best = &l;
    return *best;
  }

  namespace
  {
    struct Curve
    {
      std::vector<double> force_nN;
      double seconds = 0;
      unsigned int dofs = 0;
    };

    Curve curve_at(const IndentationLevel &l, const MaterialParameters &m, const RampHoldHistory &h, double hold_s,
                   const std::vector<double> &times)
    {
      Curve c;
      if (!l.fe)
        {
          const auto start = std::chrono::steady_clock::now();
          const UnitInterval rule(24);
          for (const double t : times)
            c.force_nN.push_back(spherical_ramp_hold_force(t, h, m.shear_modulus, m.poisson_ratio(),
                                                           m.consolidation_coefficient(), rule));
          c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          return c;
        }
      const IndentationForceCurve f = fe_indentation_curve(m, h, hold_s, l.options);
      for (const double t : times)
        c.force_nN.push_back(f.force_at(t));
      c.seconds = f.seconds;
      c.dofs = f.dofs;
      return c;
    }

    std::vector<double> shape(const std::vector<double> &force, std::size_t peak)
    {
      std::vector<double> g(force);
      for (auto &v : g)
        v /= force[peak];
      return g;
    }
  } // namespace

  IndentationTradeoff indentation_tradeoff(const MaterialParameters &m, const RampHoldHistory &history,
                                           const double hold_s, const std::vector<IndentationLevel> &levels,
                                           const bool progress)
  {
    IndentationTradeoff study{m, history, hold_s, {}, {}};
    study.history.contact_time_s = 0;
    const double end = study.history.ramp_end_s() + hold_s;
    for (double t = 0.5; t <= end + 1e-9; t += 0.5)
      study.time_s.push_back(t);
    const std::size_t peak = std::size_t(std::lround(study.history.ramp_end_s() / 0.5)) - 1;

    // Each level at K0 and at K0 × 10^0.02, for its shape's sensitivity to log10 K0.
    constexpr double step = 0.02;
    MaterialParameters shifted = m;
    shifted.initial_permeability *= std::pow(10.0, step);
    // The curves are independent: every level at K0, every level but the reference at the shifted
    // K0, spread over the MPI ranks.
    std::vector<std::pair<std::size_t, bool>> curves; // (level, shifted)
    for (std::size_t k = 0; k < levels.size(); ++k)
      for (const bool s : {false, true})
        if (!s || k + 1 < levels.size())
          curves.emplace_back(k, s);
    const std::vector<nlohmann::json> done = spread_over_ranks(curves.size(), [&](const std::size_t i) {
      const auto [k, s] = curves[i];
      const Curve c = curve_at(levels[k], s ? shifted : m, study.history, hold_s, study.time_s);
      if (progress && !s)
        std::fprintf(stderr, "  %-13s %8.2f s, %6u dofs\n", levels[k].name.c_str(), c.seconds, c.dofs);
      return nlohmann::json{{"force_nN", c.force_nN}, {"seconds", c.seconds}, {"dofs", c.dofs}};
    });
    std::vector<std::vector<double>> sensitivity;
    for (std::size_t i = 0; i < curves.size(); ++i)
      {
        const auto [k, s] = curves[i];
        const std::vector<double> force = done[i].at("force_nN").get<std::vector<double>>();
        if (!s)
          study.levels.push_back({levels[k], force, done[i].at("seconds").get<double>(),
                                  done[i].at("dofs").get<unsigned int>(), 0, 0, 0});
        else
          {
            const std::vector<double> g = shape(study.levels[k].force_nN, peak), g_shifted = shape(force, peak);
            sensitivity.emplace_back(g.size());
            for (std::size_t j = 0; j < g.size(); ++j)
              sensitivity.back()[j] = (g_shifted[j] - g[j]) / step;
          }
      }

    const auto &reference = study.levels.back().force_nN;
    const std::vector<double> g_ref = shape(reference, peak);
    for (std::size_t k = 0; k + 1 < study.levels.size(); ++k)
      {
        auto &l = study.levels[k];
        const std::vector<double> g = shape(l.force_nN, peak);
        const Eigen::Index n = Eigen::Index(g.size());
        Eigen::MatrixXd J(n, 2);
        Eigen::VectorXd r(n);
        // The shape as a peak-normalised fit sees it: scaled by the least-squares peak factor, so that
        // the discretisation error of the one peak sample does not count as an error of every sample.
        const double scale = std::inner_product(g.begin(), g.end(), g_ref.begin(), 0.0) /
                             std::inner_product(g.begin(), g.end(), g.begin(), 0.0);
        for (Eigen::Index i = 0; i < n; ++i)
          {
            l.force_error = std::max(l.force_error, std::abs(l.force_nN[i] - reference[i]) / reference[peak]);
            l.shape_error = std::max(l.shape_error, std::abs(scale * g[i] - g_ref[i]));
            J(i, 0) = sensitivity[k][i]; // ∂g/∂log10 K0
            J(i, 1) = g[i];              // ∂(s g)/∂s: the fit's peak factor
            r(i) = g_ref[i] - g[i];
          }
        // One Gauss–Newton step of the fit of this level to the reference curve: the K0 bias.
        l.log10_K0_bias = J.colPivHouseholderQr().solve(r)(0);
      }
    return study;
  }
} // namespace jointcal
