// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/io/Hdf5Probe.h"

#include "forward/io/InputError.h"

#include <hdf5.h>

#include <fstream>
#include <sstream>

namespace jointcal
{
  namespace
  {
    // An open file with HDF5's error printing off for the probes (closed at the end of the scope).
    class ProbedFile
    {
    public:
      explicit ProbedFile(const std::string &file)
      {
        H5Eget_auto2(H5E_DEFAULT, &handler_, &data_);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        id_ = H5Fis_hdf5(file.c_str()) > 0 ? H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT) : -1;
      }
      ~ProbedFile()
      {
        if (id_ >= 0)
          H5Fclose(id_);
        H5Eset_auto2(H5E_DEFAULT, handler_, data_);
      }
      ProbedFile(const ProbedFile &) = delete;
      ProbedFile &operator=(const ProbedFile &) = delete;

      // Every link along the path exists (H5Lexists needs each parent to).
      bool has(const std::string &path) const
      {
        if (id_ < 0)
          return false;
        std::istringstream parts(path);
        std::string prefix, part;
        while (std::getline(parts, part, '/'))
          if (!part.empty())
            {
              prefix += "/" + part;
              if (H5Lexists(id_, prefix.c_str(), H5P_DEFAULT) <= 0)
                return false;
            }
        return true;
      }
      hid_t id() const { return id_; }

    private:
      hid_t id_ = -1;
      H5E_auto2_t handler_ = nullptr;
      void *data_ = nullptr;
    };
  } // namespace

  std::optional<double> read_hdf5_attribute(const std::string &file, const std::string &path, const std::string &attribute)
  {
    const ProbedFile f(file);
    if (!f.has(path) || H5Aexists_by_name(f.id(), path.c_str(), attribute.c_str(), H5P_DEFAULT) <= 0)
      return std::nullopt;
    const hid_t a = H5Aopen_by_name(f.id(), path.c_str(), attribute.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    double value = 0;
    const herr_t status = H5Aread(a, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(a);
    return status < 0 ? std::nullopt : std::optional<double>(value);
  }

  bool hdf5_has_object(const std::string &file, const std::string &path) { return ProbedFile(file).has(path); }

  Hdf5Dataset read_hdf5_dataset(const std::string &file, const std::string &path, const std::string &what)
  {
    if (!std::ifstream(file))
      throw InputError(file + ": cannot open the file");
    const std::string unreadable = file + ": no readable dataset '" + path + "' (" + what + ")";
    if (!hdf5_has_object(file, path))
      throw InputError(unreadable);
    H5E_auto2_t handler = nullptr;
    void *handler_data = nullptr;
    H5Eget_auto2(H5E_DEFAULT, &handler, &handler_data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Hdf5Dataset dataset;
    bool read = false;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = f < 0 ? -1 : H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    const hid_t space = d < 0 ? -1 : H5Dget_space(d);
    const int rank = space < 0 ? -1 : H5Sget_simple_extent_ndims(space);
    if (rank >= 0)
      {
        dataset.shape.resize(std::size_t(rank));
        H5Sget_simple_extent_dims(space, dataset.shape.data(), nullptr);
        std::size_t size = 1;
        for (const hsize_t n : dataset.shape)
          size *= n;
        dataset.values.resize(size);
        read = H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, dataset.values.data()) >= 0;
      }
    if (space >= 0)
      H5Sclose(space);
    if (d >= 0)
      H5Dclose(d);
    if (f >= 0)
      H5Fclose(f);
    H5Eset_auto2(H5E_DEFAULT, handler, handler_data);
    if (!read)
      throw InputError(unreadable);
    return dataset;
  }
} // namespace jointcal
