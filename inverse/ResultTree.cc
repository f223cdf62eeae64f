// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/ResultTree.h"

#include "forward/ParameterFile.h"
#include "forward/io/AtomicFile.h"

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace jointcal
{
  namespace
  {
    using nlohmann::json;

    // A variable-length UTF-8 string type (closed at the end of the scope).
    struct StringType
    {
      hid_t id = H5Tcopy(H5T_C_S1);
      StringType() { H5Tset_size(id, H5T_VARIABLE), H5Tset_cset(id, H5T_CSET_UTF8); }
      ~StringType() { H5Tclose(id); }
    };

    void check(const herr_t status, const std::string &what)
    {
      if (status < 0)
        throw std::runtime_error("HDF5: cannot write " + what);
    }

    void attribute(const hid_t group, const std::string &name, const json &v)
    {
      const hid_t space = H5Screate(H5S_SCALAR);
      if (v.is_string())
        {
          const StringType type;
          const std::string s = v.get<std::string>();
          const char *text = s.c_str();
          const hid_t a = H5Acreate2(group, name.c_str(), type.id, space, H5P_DEFAULT, H5P_DEFAULT);
          check(H5Awrite(a, type.id, &text), name);
          H5Aclose(a);
        }
      else if (v.is_number_integer() || v.is_boolean())
        {
          const long long x = v.is_boolean() ? (v.get<bool>() ? 1 : 0) : v.get<long long>();
          const hid_t a = H5Acreate2(group, name.c_str(), H5T_NATIVE_LLONG, space, H5P_DEFAULT, H5P_DEFAULT);
          check(H5Awrite(a, H5T_NATIVE_LLONG, &x), name);
          H5Aclose(a);
        }
      else
        {
          const double x = v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
          const hid_t a = H5Acreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
          check(H5Awrite(a, H5T_NATIVE_DOUBLE, &x), name);
          H5Aclose(a);
        }
      H5Sclose(space);
    }

    double number(const json &v) { return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN(); }

    void dataset(const hid_t group, const std::string &name, const json &array)
    {
      const bool strings = !array.empty() && array[0].is_string();
      const bool matrix = !array.empty() && array[0].is_array();
      hsize_t dims[2] = {array.size(), matrix ? array[0].size() : 1};
      const hid_t space = H5Screate_simple(matrix ? 2 : 1, dims, nullptr);
      if (strings)
        {
          const StringType type;
          std::vector<std::string> text;
          std::vector<const char *> pointers;
          for (const auto &s : array)
            text.push_back(s.is_string() ? s.get<std::string>() : s.dump());
          for (const auto &s : text)
            pointers.push_back(s.c_str());
          const hid_t d = H5Dcreate2(group, name.c_str(), type.id, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
          check(H5Dwrite(d, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), name);
          H5Dclose(d);
        }
      else
        {
          std::vector<double> values;
          for (const auto &row : array)
            if (matrix)
              {
                if (!row.is_array() || row.size() != dims[1])
                  throw std::logic_error("result tree: the rows of '" + name + "' differ in length");
                for (const auto &x : row)
                  values.push_back(number(x));
              }
            else
              values.push_back(number(row));
          const hid_t d = H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
          check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), name);
          H5Dclose(d);
        }
      H5Sclose(space);
    }

    void write_group(const hid_t group, const json &tree)
    {
      for (const auto &[name, v] : tree.items())
        if (v.is_object())
          {
            const hid_t g = H5Gcreate2(group, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
            if (g < 0)
              throw std::runtime_error("HDF5: cannot write " + name);
            write_group(g, v);
            H5Gclose(g);
          }
        else if (v.is_array())
          dataset(group, name, v);
        else
          attribute(group, name, v);
    }
  } // namespace

  void write_result_tree(const std::string &file, const nlohmann::json &tree)
  {
    write_atomically(file, [&](const std::string &temporary) {
      H5E_auto2_t handler;
      void *data;
      H5Eget_auto2(H5E_DEFAULT, &handler, &data);
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // the message below says it in one line
      const hid_t f = H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
      H5Eset_auto2(H5E_DEFAULT, handler, data);
      if (f < 0)
        throw InputError(file + ": cannot write the result");
      try
        {
          write_group(f, tree);
        }
      catch (...)
        {
          H5Fclose(f);
          throw;
        }
      if (H5Fclose(f) < 0)
        throw InputError(file + ": cannot write the result");
    });
  }
} // namespace jointcal
