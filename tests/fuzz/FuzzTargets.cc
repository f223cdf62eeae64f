// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "tests/fuzz/FuzzTargets.h"

#include "forward/ParameterFile.h"
#include "forward/geometry/AbaqusMesh.h"
#include "forward/morphometrics/SurfaceInput.h"
#include "forward/io/CsvCells.h"
#include "inverse/EvaluationJournal.h"
#include "inverse/humerus/GrowthTargets.h"
#include "forward/humerus/HumerusConfiguration.h"
#include "inverse/indentation/CurveMetadataFile.h"
#include "inverse/indentation/IndentationReader.h"
#include "inverse/sensitivity/ParameterRange.h"
#include "inverse/statistics/MorphometricsTable.h"

#include <deal.II/grid/tria.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace fs = std::filesystem;

namespace jointcal
{
  namespace
  {
    constexpr std::size_t max_seed_bytes = 256 * 1024;

    // A seed file's text, cut at the last line end within max_seed_bytes.
    std::string seed_text(const std::string &file)
    {
      std::ifstream in(file, std::ios::binary);
      if (!in)
        throw std::runtime_error(file + ": cannot read the seed");
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (text.size() > max_seed_bytes)
        {
          const std::size_t cut = text.rfind('\n', max_seed_bytes);
          text.resize(cut == std::string::npos ? max_seed_bytes : cut + 1);
        }
      return text;
    }

    // Every file of dir whose name ends with one of the suffixes, sorted (a fixed order keeps runs reproducible).
    std::vector<std::string> files_in(const std::string &dir, const std::vector<std::string> &suffixes)
    {
      std::vector<std::string> files;
      for (const auto &entry : fs::directory_iterator(dir))
        for (const auto &suffix : suffixes)
          {
            const std::string name = entry.path().filename().string();
            if (entry.is_regular_file() && name.size() >= suffix.size() &&
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
              files.push_back(entry.path().string());
          }
      std::sort(files.begin(), files.end());
      return files;
    }

    std::function<std::vector<std::string>()> seed_files(const std::vector<std::vector<std::string>> &groups)
    {
      return [groups]() {
        std::vector<std::string> seeds;
        for (const auto &files : groups)
          for (const auto &f : files)
            seeds.push_back(seed_text(f));
        return seeds;
      };
    }

    std::string not_finite(const std::string &what, double v)
    {
      return std::isfinite(v) ? std::string() : what + " = " + std::to_string(v) + " is not finite";
    }

    // The parameter names of the sensitivity scenes: the first cell of every data row of their range files.
    std::vector<std::string> scene_parameters(const std::string &source_dir)
    {
      std::vector<std::string> names;
      for (const auto &file : files_in(source_dir + "/configs", {".csv"}))
        {
          if (file.find("sensitivity-") == std::string::npos)
            continue;
          std::ifstream in(file);
          std::string line;
          bool header = true;
          while (std::getline(in, line))
            {
              if (line.empty() || line[0] == '#')
                continue;
              if (!header)
                names.push_back(line.substr(0, line.find(',')));
              header = false;
            }
        }
      std::sort(names.begin(), names.end());
      names.erase(std::unique(names.begin(), names.end()), names.end());
      return names;
    }

    std::string read_curves(const std::string &file)
    {
      for (const auto &c : read_indentation_curves(file))
        {
          const std::size_t n = c.time_s.size();
          if (n == 0 || c.depth_um.size() != n || c.force_nN.size() != n || c.line.size() != n)
            return "curve '" + c.name + "' has columns of different lengths (or none)";
          for (std::size_t i = 0; i < n; ++i)
            for (const std::string &p : {not_finite("time_s", c.time_s[i]), not_finite("depth_um", c.depth_um[i]),
                                         not_finite("force_nN", c.force_nN[i])})
              if (!p.empty())
                return "curve '" + c.name + "' line " + std::to_string(c.line[i]) + ": " + p;
        }
      return "";
    }

    // The cells reader on its own: the header, every row's cells and every cell read as a number
    // (a cell that is not one is the expected InputError, its message checked here).
    std::string read_cells(const std::string &file)
    {
      std::ifstream in;
      std::string text;
      std::size_t line = 0;
      const std::vector<std::string> header = open_csv(in, file, text, line);
      while (next_csv_line(in, text, line))
        {
          const std::string at = csv_where(file, line);
          for (const auto &cell : csv_row(text, header.size(), at))
            try
              {
                const std::string p = not_finite("cell '" + cell + "'", csv_number(cell, "c", at));
                if (!p.empty())
                  return at + p;
              }
            catch (const InputError &e)
              {
                if (const std::string p = message_problem(e.what(), file); !p.empty())
                  return "a cell's InputError: " + p;
              }
        }
      return "";
    }

    std::string read_table(const std::string &file)
    {
      const MorphometricsTable t = read_morphometrics_csv(file);
      for (const auto &r : t.rows)
        {
          if (r.values.size() != t.metrics.size())
            return "a row of " + std::to_string(r.values.size()) + " values for " + std::to_string(t.metrics.size()) +
                   " metrics";
          for (std::size_t m = 0; m < r.values.size(); ++m)
            if (const std::string p = not_finite(t.metrics[m], r.values[m]); !p.empty())
              return p;
        }
      t.groups();
      return "";
    }

    std::string read_targets(const std::string &file)
    {
      for (const SampleUnit u : {SampleUnit::limb, SampleUnit::animal})
        {
          const GrowthTargets g = read_growth_targets(file, u);
          const std::string unit = word(sample_units(), u);
          for (std::size_t m = 0; m < n_fitted_metrics; ++m)
            for (const auto *t : {&g.control[m], &g.gsk101[m]})
              {
                if (t->n < 2)
                  return std::string(unit) + ": " + fitted_metrics[m] + " from " + std::to_string(t->n) + " samples";
                for (const std::string &p : {not_finite(fitted_metrics[m] + " mean", t->mean),
                                             not_finite(fitted_metrics[m] + " se", t->se)})
                  if (!p.empty())
                    return std::string(unit) + ": " + p;
              }
        }
      return "";
    }

    std::string read_ranges(const std::string &file, const std::vector<std::string> &known)
    {
      for (const auto &r : read_parameter_ranges(file, known))
        for (const std::string &p : {not_finite(r.name + " nominal", r.nominal), not_finite(r.name + " lower", r.lower),
                                     not_finite(r.name + " upper", r.upper), not_finite(r.name + "(0)", r.value(0)),
                                     not_finite(r.name + "(0.5)", r.value(0.5)), not_finite(r.name + "(1)", r.value(1)),
                                     not_finite(r.name + " coordinate of the nominal", r.coordinate(r.nominal))})
          if (!p.empty())
            return p;
      return "";
    }

    std::string read_mesh(const std::string &file)
    {
      dealii::Triangulation<3> tria;
      const AbaqusMeshInfo info = read_abaqus_mesh(file, 2.5, tria);
      if (tria.n_active_cells() != info.elements)
        return std::to_string(info.elements) + " elements read, " + std::to_string(tria.n_active_cells()) + " cells made";
      for (const auto &v : tria.get_vertices())
        for (unsigned int d = 0; d < 3; ++d)
          if (const std::string p = not_finite("a vertex coordinate", v[d]); !p.empty())
            return p;
      return "";
    }

    std::string read_surface(const std::string &file)
    {
      for (const auto &x : read_vtk_surface(file, 1.0, 5))
        for (unsigned int d = 0; d < 3; ++d)
          if (const std::string p = not_finite("a surface point coordinate", x[d]); !p.empty())
            return p;
      return "";
    }

    std::string read_parameters(const std::string &file)
    {
      const MaterialParameters alone = MaterialParameters::from_file(file);
      const HumerusConfiguration c = read_humerus_configuration(file);
      const MaterialParameters &m = c.material;
      const SolverParameters &s = c.solver;
      for (const std::string &p :
           {not_finite("shear modulus", m.shear_modulus), not_finite("lambda", m.lame_lambda),
            not_finite("n0S", m.initial_solid_fraction), not_finite("K0", m.initial_permeability),
            not_finite("fluid viscosity", m.fluid_viscosity), not_finite("kappa", m.permeability_exponent),
            not_finite("K0 alone", alone.initial_permeability), not_finite("k_b", c.growth.biological_rate),
            not_finite("k_m", c.growth.mechanical_rate), not_finite("time step", s.time_step),
            not_finite("min time step", s.min_time_step), not_finite("step growth", s.step_growth_factor),
            not_finite("residual tolerance", s.residual_tolerance), not_finite("max contraction", s.max_contraction),
            not_finite("krylov tolerance", s.krylov_tolerance)})
        if (!p.empty())
          return p;
      return "";
    }

    std::vector<IndentationCurve> metadata_curves()
    {
      std::vector<IndentationCurve> curves(2);
      curves[0].name = "a";
      curves[1].name = "b";
      return curves;
    }

    std::string read_metadata(const std::string &file)
    {
      std::vector<IndentationCurve> curves = metadata_curves();
      read_curve_metadata(file, curves);
      for (const auto &c : curves)
        for (const std::string &p :
             {not_finite("indenter radius", c.metadata.indenter_radius_um),
              not_finite("sample thickness", c.metadata.sample_thickness_um),
              not_finite("contact point", c.metadata.contact_point_um.value_or(0)),
              not_finite("baseline force", c.metadata.baseline_force_nN.value_or(0))})
          if (!p.empty())
            return "curve '" + c.name + "': " + p;
      return "";
    }

    // The inputs a journal is keyed on, in the shape the fits give them.
    nlohmann::json journal_inputs()
    {
      return {{"scene", {{"name", "idealised humerus"}, {"mesh_fnv1a64", "9ae16a3b2f90404f"}, {"refinement", 2}}},
              {"material", {{"K0", 1e-3}, {"mu", 2e3}, {"lambda", 1e5}}},
              {"solver", {{"time step", 0.01}, {"adaptive", false}}}};
    }

    // Journals as the fits write them: a header and three records, and the same with a torn last line.
    std::vector<std::string> journal_seeds()
    {
      const std::string path = fs::temp_directory_path() / ("jointcal-fuzz-seed-" + std::to_string(::getpid()) + ".journal");
      {
        EvaluationJournal journal(path, journal_inputs(), false);
        journal.append({{"evaluation", 0}, {"parameters", {1e-4, 2e-5}}, {"objective", 0.25}, {"status", "ok"}});
        journal.append_all({{{"evaluation", 1}, {"parameters", {2e-4, 1e-5}}, {"objective", 1.5e-3}, {"wall_s", 12.5}},
                            {{"cycle", "k_b"}, {"values", {0.0, -1.25e-7, 1.5e308}}, {"status", "ok"}}});
      }
      std::vector<std::string> seeds{seed_text(path)};
      seeds.push_back(seeds[0] + R"({"evaluation": 3, "parameters": [1e-4)");
      fs::remove(path);
      return seeds;
    }

    std::string resume_journal(const std::string &file)
    {
      EvaluationJournal journal(file, journal_inputs(), true);
      for (const auto &r : journal.resumed())
        if (r.is_discarded())
          return "a discarded record read back";
      return "";
    }
  } // namespace

  std::vector<FuzzTarget> fuzz_targets(const std::string &source_dir)
  {
    const std::string data = source_dir + "/data";
    const std::string seeds = source_dir + "/tests/fuzz/seeds";
    const std::string morphometrics = data + "/morphometrics/humeri_morphometrics.csv";
    const std::string growth_targets = source_dir + "/configs/growth-targets.csv";
    const std::vector<std::string> known = scene_parameters(source_dir);
    std::vector<FuzzTarget> targets;
    targets.push_back({"indentation", ".txt",
                       seed_files({files_in(data + "/indentation", {".csv", ".txt"}),
                                   files_in(seeds, {".csv", ".txt"})}),
                       read_curves});
    targets.push_back({"csv", ".csv",
                       seed_files({files_in(source_dir + "/configs", {".csv"}), {morphometrics},
                                   files_in(seeds, {".csv"})}),
                       read_cells});
    targets.push_back({"morphometrics", ".csv", seed_files({{morphometrics, growth_targets}}), read_table});
    targets.push_back({"growth-targets", ".csv", seed_files({{growth_targets, morphometrics}}), read_targets});
    targets.push_back({"parameter-ranges", ".csv", seed_files({files_in(source_dir + "/configs", {".csv"})}),
                       [known](const std::string &file) { return read_ranges(file, known); }});
    targets.push_back({"abaqus", ".inp",
                       seed_files({files_in(data + "/humerus", {".inp"}), files_in(seeds, {".inp"})}),
                       read_mesh});
    targets.push_back({"vtk", ".vtk",
                       seed_files({files_in(data + "/humerus", {".vtk"}), files_in(seeds, {".vtk"})}),
                       read_surface});
    targets.push_back({"prm", ".prm",
                       seed_files({files_in(source_dir + "/configs", {".prm"}), files_in(seeds, {".prm"})}),
                       read_parameters});
    targets.push_back({"metadata", ".json", seed_files({files_in(seeds, {".json"})}), read_metadata});
    targets.push_back({"journal", ".journal", journal_seeds, resume_journal});
    return targets;
  }

  std::string message_problem(const std::string &message, const std::string &file)
  {
    if (message.empty())
      return "an empty message";
    if (message.find_first_of("\r\n") != std::string::npos)
      return "a message of more than one line";
    if (message.find(file) == std::string::npos)
      return "a message that does not name the file";
    return "";
  }
} // namespace jointcal
