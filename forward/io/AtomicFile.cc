// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/io/AtomicFile.h"

#include "forward/ParameterFile.h"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace jointcal
{
  namespace
  {
    std::string directory_of(const std::string &file)
    {
      const auto slash = file.rfind('/');
      return slash == std::string::npos ? "." : slash == 0 ? "/" : file.substr(0, slash);
    }
  } // namespace

  void write_atomically(const std::string &file, const std::function<void(const std::string &temporary)> &write)
  {
    const std::string temporary = file + ".partial";
    try
      {
        write(temporary);
      }
    catch (...)
      {
        std::remove(temporary.c_str());
        throw;
      }
    if (std::rename(temporary.c_str(), file.c_str()) != 0)
      {
        const std::string reason = std::strerror(errno);
        std::remove(temporary.c_str());
        throw InputError(file + ": cannot write the file (" + reason + ")");
      }
  }

  void write_text_atomically(const std::string &file, const std::function<void(std::ostream &out)> &write,
                             const bool binary)
  {
    write_atomically(file, [&](const std::string &temporary) {
      std::ofstream out(temporary, binary ? std::ios::binary : std::ios::out);
      if (out)
        write(out);
      out.close();
      if (!out)
        throw InputError(file + ": cannot write the file");
    });
  }

  void require_writable(const std::string &option, const std::string &file, const std::uintmax_t bytes)
  {
    if (file.empty())
      return;
    // Create (and remove) a file beside it: this also catches read-only file systems, which
    // permissions alone do not show to root. The name is the process's own (MPI ranks check at once).
    const std::string directory = directory_of(file);
    const std::string probe = file + ".probe-" + std::to_string(::getpid());
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0)
      throw InputError(option + " " + file + ": cannot write in " + directory + " (" + std::strerror(errno) + ")");
    ::close(fd);
    ::unlink(probe.c_str());
    struct statvfs disk;
    if (::statvfs(directory.c_str(), &disk) == 0)
      {
        const std::uintmax_t free_bytes = std::uintmax_t(disk.f_bavail) * disk.f_frsize;
        if (free_bytes < bytes)
          throw InputError(option + " " + file + ": only " + std::to_string(free_bytes >> 20) + " MiB free in " +
                           directory + " (at least " + std::to_string(bytes >> 20) + " MiB needed)");
      }
  }

  void require_writable(const std::vector<std::pair<std::string, std::string>> &outputs)
  {
    for (const auto &[option, file] : outputs)
      require_writable(option, file);
  }
} // namespace jointcal
