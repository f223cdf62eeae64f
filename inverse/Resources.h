// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The files the program reads besides its inputs: the report scripts (reports/), the bundled
// configurations (configs/) and the reference data (data/: the demo's mesh). Installed, they are in PREFIX/share/jointcal next to PREFIX/bin; in a
// build tree, in the source tree the program was built from; JOINTCAL_DATA_DIR overrides both.

#include <string>

namespace jointcal
{
  // The directory holding reports/ and configs/, and where it was found from.
  struct ResourceDirectory
  {
    std::string path, source; // source: JOINTCAL_DATA_DIR | installed | source tree
  };
  const ResourceDirectory &resource_directory();

  // resource_directory()/relative; an InputError naming the places searched when it is missing.
  std::string resource(const std::string &relative);
} // namespace jointcal
