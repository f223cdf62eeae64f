// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/BiologicalField.h"

#include "forward/io/CsvCells.h"
#include "forward/io/InputError.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace jointcal
{
  BiologicalField BiologicalField::read(const std::string &file)
  {
    std::ifstream in;
    std::string text;
    std::size_t line = 0;
    const std::vector<std::string> header = open_csv(in, file, text, line);
    const std::array<std::string, 4> names{{"x_um", "y_um", "z_um", "b"}};
    std::array<std::size_t, 4> column{};
    for (std::size_t k = 0; k < names.size(); ++k)
      {
        const auto at = std::find(header.begin(), header.end(), names[k]);
        if (at == header.end())
          throw InputError(csv_where(file, line) + "no column '" + names[k] +
                           "' (a biological field has columns x_um, y_um, z_um, b)");
        column[k] = std::size_t(at - header.begin());
      }
    std::vector<dealii::Point<3>> points;
    std::vector<double> values;
    while (next_csv_line(in, text, line))
      {
        const std::string where = csv_where(file, line);
        const std::vector<std::string> cells = csv_row(text, header.size(), where);
        dealii::Point<3> X;
        for (unsigned int d = 0; d < 3; ++d)
          X[d] = csv_number(cells[column[d]], names[d], where);
        const double b = csv_number(cells[column[3]], names[3], where);
        if (b < 0)
          throw InputError(where + "column 'b': " + cells[column[3]] + " < 0 (growth would resorb tissue)");
        points.push_back(X), values.push_back(b);
      }
    if (points.empty())
      throw InputError(file + ": no samples (a biological field needs at least one row under its header)");
    return BiologicalField(std::move(points), std::move(values), file);
  }

  BiologicalField::BiologicalField(std::vector<dealii::Point<3>> points, std::vector<double> values, std::string source)
    : points_(std::move(points)), values_(std::move(values)), source_(std::move(source))
  {
    if (points_.empty() || points_.size() != values_.size())
      throw InputError("biological field " + source_ + ": needs as many values as positions, at least one");
    for (std::size_t k = 0; k < values_.size(); ++k)
      if (!std::isfinite(values_[k]) || values_[k] < 0 ||
          !std::isfinite(points_[k][0] + points_[k][1] + points_[k][2]))
        throw InputError("biological field " + source_ + ": sample " + std::to_string(k + 1) +
                         " is not a finite position with a finite b >= 0");
  }

  double BiologicalField::at(const dealii::Point<3> &X) const
  {
    std::vector<std::size_t> nearest(points_.size());
    std::iota(nearest.begin(), nearest.end(), 0);
    const std::size_t n = std::min<std::size_t>(neighbours, nearest.size());
    const auto closer = [&](std::size_t a, std::size_t b) {
      return X.distance_square(points_[a]) < X.distance_square(points_[b]);
    };
    std::partial_sort(nearest.begin(), nearest.begin() + n, nearest.end(), closer);
    double weights = 0, sum = 0;
    for (std::size_t k = 0; k < n; ++k)
      {
        const double d2 = X.distance_square(points_[nearest[k]]);
        if (d2 == 0)
          return values_[nearest[k]]; // at a sample: its value
        weights += 1 / d2, sum += values_[nearest[k]] / d2; // w_i = |X − X_i|⁻²
      }
    return sum / weights;
  }
} // namespace jointcal
