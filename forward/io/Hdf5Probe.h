#pragma once
// Probes of an HDF5 file: whether an object exists, and a double attribute read only after checking
// that the file, the object and the attribute exist (deal.II's HDF5 classes check those only in
// Debug builds).

#include <optional>
#include <string>

namespace jointcal
{
  // The attribute `attribute` of the group or dataset at `path` (e.g. "/estimates/K0"), or nothing
  // when the file is not HDF5 or has no such object or attribute.
  std::optional<double> read_hdf5_attribute(const std::string &file, const std::string &path,
                                            const std::string &attribute);
  bool hdf5_has_object(const std::string &file, const std::string &path); // e.g. "/DMSO_HeatmapMean"
} // namespace jointcal
