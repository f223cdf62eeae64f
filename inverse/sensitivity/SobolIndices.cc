// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/sensitivity/SobolIndices.h"

#include <boost/random/sobol.hpp>

#include <cmath>
#include <random>

namespace jointcal
{
  std::vector<std::vector<double>> saltelli_points(const unsigned int p, const std::size_t N)
  {
    boost::random::sobol sequence(2 * p);
    const auto next = [&]() { return std::ldexp(double(sequence()), -64); }; // 64-bit integers → [0, 1)
    sequence.discard(2 * p); // the first point is the origin
    std::vector<std::vector<double>> A(N, std::vector<double>(p)), B = A;
    for (std::size_t r = 0; r < N; ++r)
      {
        for (unsigned int i = 0; i < p; ++i)
          A[r][i] = next();
        for (unsigned int i = 0; i < p; ++i)
          B[r][i] = next();
      }
    std::vector<std::vector<double>> points = A;
    points.insert(points.end(), B.begin(), B.end());
    for (unsigned int i = 0; i < p; ++i)
      for (std::size_t r = 0; r < N; ++r)
        {
          points.push_back(A[r]);
          points.back()[i] = B[r][i];
        }
    return points;
  }

  namespace
  {
    // S_i and ST_i of one observable over the given rows (with repetition: a bootstrap sample).
    struct Estimator
    {
      const DesignOutputs &d;
      std::size_t N;
      const std::vector<std::size_t> &columns;

      double a(std::size_t r, std::size_t c) const { return d.outputs[r][c]; }
      double b(std::size_t r, std::size_t c) const { return d.outputs[N + r][c]; }
      double ab(unsigned int i, std::size_t r, std::size_t c) const { return d.outputs[(2 + i) * N + r][c]; }

      void operator()(const std::vector<std::size_t> &rows, unsigned int p, std::vector<double> &S,
                      std::vector<double> &ST) const
      {
        const double n = rows.size();
        double V = 0;
        for (const std::size_t c : columns)
          {
            double sum = 0, square = 0;
            for (const std::size_t r : rows)
              sum += a(r, c) + b(r, c), square += a(r, c) * a(r, c) + b(r, c) * b(r, c);
            V += square / (2 * n) - (sum / (2 * n)) * (sum / (2 * n));
          }
        S.assign(p, 0), ST.assign(p, 0);
        for (unsigned int i = 0; i < p; ++i)
          {
            for (const std::size_t c : columns)
              for (const std::size_t r : rows)
                {
                  const double change = ab(i, r, c) - a(r, c);
                  S[i] += b(r, c) * change, ST[i] += change * change;
                }
            S[i] /= n * V, ST[i] /= 2 * n * V;
          }
      }
    };
  } // namespace

  std::vector<ParameterIndices> sobol_indices(const DesignOutputs &d, const unsigned int p, const std::size_t N,
                                              const std::size_t rows, const std::vector<ReportedObservable> &observables,
                                              const unsigned int bootstrap, const std::uint64_t seed)
  {
    // A base row counts when all of its p + 2 evaluations succeeded.
    std::vector<std::size_t> used;
    for (std::size_t r = 0; r < rows; ++r)
      {
        bool ok = d.valid[r] && d.valid[N + r];
        for (unsigned int i = 0; i < p; ++i)
          ok = ok && d.valid[(2 + i) * N + r];
        if (ok)
          used.push_back(r);
      }
    std::vector<ParameterIndices> result;
    for (const auto &o : observables)
      {
        const Estimator estimate{d, N, o.columns};
        std::vector<double> S, ST;
        estimate(used, p, S, ST);
        std::vector<std::vector<double>> S_rep(p), ST_rep(p);
        std::mt19937_64 random(seed);
        std::vector<std::size_t> sample(used.size());
        std::vector<double> s, st;
        for (unsigned int k = 0; k < bootstrap && !used.empty(); ++k)
          {
            for (auto &r : sample)
              r = used[random() % used.size()];
            estimate(sample, p, s, st);
            for (unsigned int i = 0; i < p; ++i)
              S_rep[i].push_back(s[i]), ST_rep[i].push_back(st[i]);
          }
        ParameterIndices indices;
        for (unsigned int i = 0; i < p; ++i)
          {
            indices["first_order"].push_back(percentile_interval(S[i], S_rep[i]));
            indices["total"].push_back(percentile_interval(ST[i], ST_rep[i]));
          }
        result.push_back(indices);
      }
    return result;
  }
} // namespace jointcal
