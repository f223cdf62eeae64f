// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/io/ResultFile.h"
#include "forward/io/RunRecord.h"

#include <deal.II/base/hdf5.h>

#include <cstdio>
#include <vector>

namespace jointcal
{
  using namespace dealii;

  ResultFile::ResultFile(const std::string &filename, const std::string &result_type, const std::string &scene,
                         const std::string &description)
    : filename_(filename)
  {
    HDF5::File file(in_progress(filename_), HDF5::File::FileAccessMode::create);
    write_run_record(file, result_type);
    auto inputs = file.create_group("inputs");
    inputs.set_attribute("scene", scene);
    inputs.set_attribute("description", description);
    inputs.set_attribute("units", std::string("um, s, kPa, nN"));
    file.create_group("steps");
  }

  void ResultFile::complete(const std::string &filename)
  {
    if (std::rename(in_progress(filename).c_str(), filename.c_str()) != 0)
      throw std::runtime_error(filename + ": cannot write the result file");
  }

  template <int dim>
  void ResultFile::append(const BiphasicSolver<dim> &solver, const std::map<std::string, double> &scalars)
  {
    HDF5::File file(in_progress(filename_), HDF5::File::FileAccessMode::open);
    char name[16];
    std::snprintf(name, sizeof(name), "%06u", count_);
    auto step = file.open_group("steps").create_group(name);
    step.set_attribute("time_s", solver.time());
    step.set_attribute("displacement_dofs", static_cast<unsigned int>(solver.n_displacement_dofs()));
    for (const auto &[key, value] : scalars)
      step.set_attribute(key, value);
    step.write_dataset("solution", std::vector<double>(solver.solution().begin(), solver.solution().end()));
    const auto &history = solver.history();
    std::vector<double> theta, Je, p, stimulus;
    for (const auto &h : history)
      {
        theta.push_back(h.theta);
        Je.push_back(h.Je);
        p.push_back(h.pressure);
        stimulus.push_back(h.stimulus_integral);
      }
    step.write_dataset("growth_stretch", theta);
    step.write_dataset("elastic_jacobian", Je);
    step.write_dataset("pressure_kPa", p);
    step.write_dataset("stimulus_integral", stimulus);
    ++count_;
  }

  template void ResultFile::append(const BiphasicSolver<2> &, const std::map<std::string, double> &);
  template void ResultFile::append(const BiphasicSolver<3> &, const std::map<std::string, double> &);
} // namespace jointcal
