// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/sensitivity/LocalSensitivity.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace jointcal
{
  namespace
  {
    // θ moved by the relative step s in ln θ (or by s × range when θ = 0).
    double stepped(const ParameterRange &r, const double s)
    {
      return r.nominal != 0 ? r.nominal * std::exp(s) : s * (r.upper - r.lower);
    }
  } // namespace

  std::vector<std::vector<double>> local_points(const std::vector<ParameterRange> &ranges, const double h)
  {
    std::vector<double> nominal;
    for (const auto &r : ranges)
      nominal.push_back(r.nominal);
    std::vector<std::vector<double>> points{nominal};
    for (std::size_t i = 0; i < ranges.size(); ++i)
      for (const double s : {h, -h, h / 2, -h / 2})
        {
          points.push_back(nominal);
          points.back()[i] = stepped(ranges[i], s);
        }
    return points;
  }

  LocalResult local_sensitivities(const std::vector<ParameterRange> &ranges, const double h, const DesignOutputs &d,
                                  const std::vector<ReportedObservable> &observables,
                                  const std::vector<std::string> &column_names, const double noise)
  {
    const std::size_t p = ranges.size(), columns = d.outputs.empty() ? 0 : d.outputs[0].size();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (!d.valid[0])
      throw std::runtime_error("the nominal point could not be evaluated: the local sensitivities need it");
    const std::vector<double> &y0 = d.outputs[0];
    LocalResult result;
    result.noise_relative = noise;
    // e[c][i] and its step check.
    std::vector<std::vector<double>> e(columns, std::vector<double>(p, nan)), check = e;
    for (std::size_t i = 0; i < p; ++i)
      {
        const std::size_t row = 1 + 4 * i;
        bool ok = true;
        for (std::size_t k = 0; k < 4; ++k)
          ok = ok && d.valid[row + k];
        if (!ok)
          {
            result.step_warnings.push_back(ranges[i].name + ": a stepped point failed; no elasticity");
            continue;
          }
        for (std::size_t c = 0; c < columns; ++c)
          {
            if (ranges[i].nominal == 0)
              {
                e[c][i] = 0, check[c][i] = 0;
                continue;
              }
            const double D1 = (d.outputs[row][c] - d.outputs[row + 1][c]) / (2 * h);
            const double D2 = (d.outputs[row + 2][c] - d.outputs[row + 3][c]) / h;
            const double D = (4 * D2 - D1) / 3;
            if (y0[c] == 0)
              continue;
            e[c][i] = D / y0[c], check[c][i] = std::abs(D2 - D1) / std::abs(y0[c]);
            if (check[c][i] > 0.05 * std::abs(e[c][i]) + 1e-3)
              {
                char text[256];
                std::snprintf(text, sizeof text, "step check of d ln %s / d ln %s: %.3g at h against %.3g at h/2",
                              column_names[c].c_str(), ranges[i].name.c_str(), D1 / y0[c], D2 / y0[c]);
                result.step_warnings.push_back(text);
              }
          }
      }
    for (const auto &o : observables)
      {
        ParameterIndices indices;
        for (std::size_t i = 0; i < p; ++i)
          {
            IndexEstimate x;
            if (o.columns.size() == 1)
              x.value = e[o.columns[0]][i], x.lower95 = x.value - check[o.columns[0]][i],
              x.upper95 = x.value + check[o.columns[0]][i];
            else // a curve: the root mean square over its times
              {
                double square = 0, bound = 0;
                unsigned int n = 0;
                for (const std::size_t c : o.columns)
                  if (std::isfinite(e[c][i]))
                    square += e[c][i] * e[c][i], bound += check[c][i] * check[c][i], ++n;
                if (n > 0)
                  x.value = std::sqrt(square / n), x.lower95 = std::max(0.0, x.value - std::sqrt(bound / n)),
                  x.upper95 = x.value + std::sqrt(bound / n);
              }
            indices["elasticity"].push_back(x);
          }
        result.elasticity.push_back(indices);
      }

    // Fisher information over the output columns with a defined elasticity for every parameter.
    for (std::size_t c = 0; c < columns; ++c)
      {
        bool ok = true;
        for (std::size_t i = 0; i < p; ++i)
          ok = ok && std::isfinite(e[c][i]);
        if (ok)
          result.fisher_columns.push_back(c);
      }
    Eigen::MatrixXd J(result.fisher_columns.size(), p);
    for (std::size_t k = 0; k < result.fisher_columns.size(); ++k)
      for (std::size_t i = 0; i < p; ++i)
        J(k, i) = e[result.fisher_columns[k]][i] / noise;
    Eigen::VectorXd estimate(p);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < p; ++i)
      estimate(i) = std::log(std::abs(ranges[i].nominal)), names.push_back("ln " + ranges[i].name);
    result.fisher = fit_statistics(J, Eigen::VectorXd::Zero(J.rows()), estimate, names, 1e-8, 1.0);
    for (std::size_t i = 0; i < p; ++i)
      result.practically_unidentifiable.push_back(!result.fisher.determined[i] ||
                                                  result.fisher.half_width(i) / std::log(10.0) > 1.0);
    return result;
  }
} // namespace jointcal
