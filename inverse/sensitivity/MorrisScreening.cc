// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/sensitivity/MorrisScreening.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace jointcal
{
  MorrisDesign morris_design(const unsigned int p, const unsigned int R, const unsigned int L, const std::uint64_t seed)
  {
    MorrisDesign d;
    std::mt19937_64 random(seed);
    const double step = 1.0 / (L - 1), Delta = L / (2.0 * (L - 1));
    for (unsigned int t = 0; t < R; ++t)
      {
        std::vector<double> x(p);
        for (auto &xi : x)
          xi = step * double(random() % L);
        std::vector<unsigned int> order(p);
        std::iota(order.begin(), order.end(), 0u);
        for (unsigned int k = p; k > 1; --k) // Fisher–Yates with the engine's own integers
          std::swap(order[k - 1], order[random() % k]);
        d.points.push_back(x);
        for (const unsigned int i : order)
          {
            const double change = x[i] + Delta <= 1 + 1e-12 ? Delta : -Delta;
            x[i] += change;
            d.points.push_back(x);
            d.moved.push_back(i), d.delta.push_back(change);
          }
      }
    return d;
  }

  std::vector<ParameterIndices> morris_indices(const MorrisDesign &design, const DesignOutputs &d, const unsigned int p,
                                               const std::vector<ReportedObservable> &observables,
                                               const unsigned int bootstrap, const std::uint64_t seed)
  {
    const std::size_t R = design.points.size() / (p + 1);
    std::vector<std::size_t> used; // trajectories whose every evaluation succeeded
    for (std::size_t t = 0; t < R; ++t)
      {
        bool ok = true;
        for (unsigned int k = 0; k <= p; ++k)
          ok = ok && d.valid[t * (p + 1) + k];
        if (ok)
          used.push_back(t);
      }
    std::vector<ParameterIndices> result;
    for (const auto &o : observables)
      {
        // EE[t][i][column]
        std::vector<std::vector<std::vector<double>>> EE(R, std::vector<std::vector<double>>(p));
        for (const std::size_t t : used)
          for (unsigned int k = 0; k < p; ++k)
            {
              const std::size_t row = t * (p + 1) + k, s = t * p + k;
              for (const std::size_t c : o.columns)
                EE[t][design.moved[s]].push_back((d.outputs[row + 1][c] - d.outputs[row][c]) / design.delta[s]);
            }
        // μ*, μ, σ of parameter i over the trajectories `sample`, averaged over the columns.
        const auto statistics = [&](const std::vector<std::size_t> &sample, const unsigned int i, double &mu_star,
                                    double &mu, double &sigma) {
          mu_star = mu = sigma = 0;
          const double n = sample.size();
          for (std::size_t c = 0; c < o.columns.size(); ++c)
            {
              double sum = 0, absolute = 0, square = 0;
              for (const std::size_t t : sample)
                {
                  const double e = EE[t][i][c];
                  sum += e, absolute += std::abs(e), square += e * e;
                }
              mu_star += absolute / n, mu += sum / n;
              sigma += n > 1 ? std::sqrt(std::max(0.0, (square - sum * sum / n) / (n - 1))) : 0.0;
            }
          const double m = o.columns.size();
          mu_star /= m, mu /= m, sigma /= m;
        };
        ParameterIndices indices;
        std::mt19937_64 random(seed);
        std::vector<std::vector<double>> rep_star(p), rep_mu(p), rep_sigma(p);
        std::vector<std::size_t> sample(used.size());
        for (unsigned int b = 0; b < bootstrap && !used.empty(); ++b)
          {
            for (auto &t : sample)
              t = used[random() % used.size()];
            for (unsigned int i = 0; i < p; ++i)
              {
                double s, m, g;
                statistics(sample, i, s, m, g);
                rep_star[i].push_back(s), rep_mu[i].push_back(m), rep_sigma[i].push_back(g);
              }
          }
        for (unsigned int i = 0; i < p; ++i)
          {
            double s, m, g;
            statistics(used, i, s, m, g);
            indices["mu_star"].push_back(percentile_interval(s, rep_star[i]));
            indices["mu"].push_back(percentile_interval(m, rep_mu[i]));
            indices["sigma"].push_back(percentile_interval(g, rep_sigma[i]));
          }
        result.push_back(indices);
      }
    return result;
  }
} // namespace jointcal
