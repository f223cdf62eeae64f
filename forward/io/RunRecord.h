// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// What every result file says about the run that wrote it, at its root: result_type (the command,
// e.g. "fit-permeability", "forward verify"), command_line (this process's exact command line),
// version and date (UTC, ISO 8601); and the FNV-1a 64-bit hash of each input file, as an attribute
// NAME_fnv1a64 beside the input's NAME. `jointcal report` reads them (data/README.md).

#include <deal.II/base/hdf5.h>

#include <string>

namespace jointcal
{
  std::string file_hash(const std::string &file); // FNV-1a 64-bit of the file's bytes, 16 hex digits
  // This process's command line, each argument shell-quoted where it needs it ("" where unknown).
  std::string invocation();
  std::string shell_quoted(const std::string &argument); // as a POSIX shell reads it back
  std::string run_date_utc();                              // now, ISO 8601 UTC
  void write_run_record(dealii::HDF5::File &file, const std::string &result_type);
  // Sets attribute NAME_fnv1a64 of group when path names a readable regular file.
  void write_file_hash(dealii::HDF5::Group &group, const std::string &name, const std::string &path);
} // namespace jointcal
