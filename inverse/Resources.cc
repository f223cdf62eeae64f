// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/Resources.h"

#include "forward/ParameterFile.h"

#include <filesystem>
#include <system_error>

namespace jointcal
{
  namespace
  {
    namespace fs = std::filesystem;

    bool holds_resources(const fs::path &p)
    {
      std::error_code e;
      return fs::is_directory(p / "reports", e) && fs::is_directory(p / "configs", e);
    }

    ResourceDirectory find_resources()
    {
      if (const char *d = std::getenv("JOINTCAL_DATA_DIR"); d && *d)
        return {d, "JOINTCAL_DATA_DIR"};
      std::error_code e;
      const fs::path executable = fs::read_symlink("/proc/self/exe", e);
      if (!e)
        if (const fs::path installed = executable.parent_path().parent_path() / "share" / "jointcal"; holds_resources(installed))
          return {installed.string(), "installed"};
      return {JOINTCAL_SOURCE_DIR, "source tree"};
    }
  } // namespace

  const ResourceDirectory &resource_directory()
  {
    static const ResourceDirectory d = find_resources();
    return d;
  }

  std::string resource(const std::string &relative)
  {
    const ResourceDirectory &d = resource_directory();
    const fs::path p = fs::path(d.path) / relative;
    std::error_code e;
    if (!fs::exists(p, e))
      throw InputError("cannot find " + relative + " in " + d.path + " (" + d.source +
                       "; an installed jointcal looks in PREFIX/share/jointcal, or set JOINTCAL_DATA_DIR)");
    return p.string();
  }
} // namespace jointcal
