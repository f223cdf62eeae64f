// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Probes of an HDF5 file: whether an object exists, and a double attribute read only after checking
// that the file, the object and the attribute exist (deal.II's HDF5 classes check those only in
// Debug builds); and a dataset of numbers read the same way.

#include <hdf5.h>

#include <optional>
#include <string>
#include <vector>

namespace jointcal
{
  // The attribute `attribute` of the group or dataset at `path` (e.g. "/estimates/K0"), or nothing
  // when the file is not HDF5 or has no such object or attribute.
  std::optional<double> read_hdf5_attribute(const std::string &file, const std::string &path,
                                            const std::string &attribute);
  bool hdf5_has_object(const std::string &file, const std::string &path); // e.g. "/DMSO_HeatmapMean"

  // A dataset's numbers and shape.
  struct Hdf5Dataset
  {
    std::vector<hsize_t> shape;
    std::vector<double> values; // row-major
    std::string shape_text() const // e.g. "209 x 152"
    {
      if (shape.empty())
        return "a single value";
      std::string t;
      for (const hsize_t d : shape)
        t += (t.empty() ? "" : " x ") + std::to_string(d);
      return t;
    }
  };

  // A dataset of numbers; throws InputError "FILE: no readable dataset 'PATH' (WHAT)" when the
  // file is not HDF5 or PATH is no such dataset. Read with the C library, errors not printed:
  // deal.II's HDF5 classes check only in Debug builds, and abort the run when an exception passes
  // one of them.
  // The file is opened read-only, so that MPI ranks may read it at once.
  Hdf5Dataset read_hdf5_dataset(const std::string &file, const std::string &path, const std::string &what);
} // namespace jointcal
