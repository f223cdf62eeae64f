// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The HDF5 result file of a forward run: the run record (RunRecord), the inputs, then one group per output time written as
// soon as that time is reached. The file grows as FILENAME.partial (closed after each output, so
// an interrupted run keeps every finished output there) and complete() renames it into place:
// FILENAME itself is complete or absent. Layout: /inputs (attributes), /steps/NNNNNN with attribute time_s and datasets
// solution (dofs: u then p), and per quadrature point growth_stretch, elastic_jacobian,
// pressure_kPa, stimulus_integral; scene scalars as attributes.

#include "forward/BiphasicSolver.h"

#include <map>
#include <string>

namespace jointcal
{
  class ResultFile
  {
  public:
    // result_type: the command that writes it (RunRecord), e.g. "forward verify".
    ResultFile(const std::string &filename, const std::string &result_type, const std::string &scene,
               const std::string &description);
    template <int dim>
    void append(const BiphasicSolver<dim> &solver, const std::map<std::string, double> &scalars = {});
    unsigned int steps_written() const { return count_; }

    static std::string in_progress(const std::string &filename) { return filename + ".partial"; }
    static void complete(const std::string &filename); // renames in_progress(filename) to filename

  private:
    std::string filename_;
    unsigned int count_ = 0;
  };
} // namespace jointcal
