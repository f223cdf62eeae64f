// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// A biological rate shape b(X) read from samples, e.g. a measured chondrocyte density: a CSV with a
// header row naming the columns x_um, y_um, z_um (the sample's reference position in the mesh's FE
// frame [µm]) and b (>= 0, in any unit: k_b scales it), one sample per row. Between samples, b is the
// inverse-distance-weighted mean of the nearest ones (Shepard):
//   b(X) = Σ w_i b_i / Σ w_i,  w_i = |X − X_i|⁻²,  over the 8 samples nearest X,
// and a sample's value at the sample. A weighted mean: b stays within the samples' range, a constant
// field is exact, and b(X) differs from a smooth density by at most the distance to the farthest of
// those samples times the density's gradient.

#include <deal.II/base/point.h>

#include <string>
#include <vector>

namespace jointcal
{
  class BiologicalField
  {
  public:
    static constexpr unsigned int neighbours = 8;

    // InputError naming the file, and the line or column, when a sample is not a finite
    // position with a finite b >= 0, a column is missing, or there is no sample.
    static BiologicalField read(const std::string &file);
    BiologicalField(std::vector<dealii::Point<3>> points, std::vector<double> values, std::string source);

    double at(const dealii::Point<3> &X) const;
    std::size_t size() const { return values_.size(); }
    const std::string &source() const { return source_; }

  private:
    std::vector<dealii::Point<3>> points_;
    std::vector<double> values_;
    std::string source_; // the file it was read from
  };
} // namespace jointcal
