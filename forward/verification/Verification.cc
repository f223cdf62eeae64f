// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/verification/Verification.h"

#include "forward/CellPoints.h"
#include "forward/ParameterFile.h"
#include "forward/io/FieldOutput.h"
#include "forward/io/ResultFile.h"
#include "forward/verification/ColumnScenes.h"
#include "forward/verification/ExactSolutions.h"
#include "forward/verification/MandelScene.h"
#include "forward/verification/UniformGrowthScene.h"
#include "forward/verification/UnconfinedCompressionScene.h"

#include <deal.II/base/hdf5.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>

namespace jointcal
{
  using namespace dealii;

  bool VerificationReport::passed() const
  {
    return std::all_of(checks.begin(), checks.end(), [](const auto &c) { return c.passed(); });
  }

  const VerificationCheck &VerificationReport::check(const std::string &quantity) const
  {
    for (const auto &c : checks)
      if (c.quantity == quantity)
        return c;
    throw std::out_of_range("no verification check named '" + quantity + "' in scene " + scene);
  }

  namespace
  {
    // Writes each output time of a verification run (HDF5 and VTU) when an output directory is set.
    class Recorder
    {
    public:
      Recorder(const VerificationOptions &o, const std::string &name, const std::string &description)
      {
        if (o.output_directory.empty())
          return;
        prefix_ = o.output_directory + "/" + name;
        file_ = std::make_unique<ResultFile>(prefix_ + ".h5", "forward verify", name, description);
      }
      template <int dim>
      void operator()(const BiphasicSolver<dim> &s, const std::map<std::string, double> &scalars = {})
      {
        if (!file_)
          return;
        char index[16];
        std::snprintf(index, sizeof(index), "-%04u.vtu", file_->steps_written());
        write_vtu(s, prefix_ + index);
        file_->append(s, scalars);
      }

    private:
      std::string prefix_;
      std::unique_ptr<ResultFile> file_;
    };

    // The checks of a finished run, added to its result file, which is then complete: /checks with
    // the run's cost as attributes and one group NN per check (quantity, error, tolerance, passed).
    void write_checks(const std::string &file, const VerificationReport &r)
    {
      {
        HDF5::File h5(ResultFile::in_progress(file), HDF5::File::FileAccessMode::open);
        auto g = h5.create_group("checks");
        g.set_attribute("passed", r.passed() ? 1u : 0u);
        g.set_attribute("seconds", r.seconds);
        g.set_attribute("dofs", static_cast<unsigned int>(r.dofs));
        g.set_attribute("steps", r.statistics.steps);
        g.set_attribute("newton_iterations", r.statistics.newton_iterations);
        for (std::size_t k = 0; k < r.checks.size(); ++k)
          {
            const std::string name = (k < 10 ? "0" : "") + std::to_string(k); // "00", "01", ...
            auto c = g.create_group(name);
            c.set_attribute("quantity", r.checks[k].quantity);
            c.set_attribute("error", r.checks[k].error);
            c.set_attribute("tolerance", r.checks[k].tolerance);
            c.set_attribute("passed", r.checks[k].passed() ? 1u : 0u);
          }
      }
      ResultFile::complete(file);
    }

    // ‖p_h − p‖_L2 and ‖p‖-normalising volume over the whole domain.
    double pressure_l2_error(const BiphasicSolver<3> &s, const std::function<double(const Point<3> &)> &exact,
                             double &volume)
    {
      const QGauss<3> quad(s.fe().degree + 2);
      FEValues<3> fv(s.fe(), quad, update_values | update_quadrature_points | update_JxW_values);
      std::vector<double> p(quad.size());
      const FEValuesExtractors::Scalar pe(pressure_component);
      double err = 0;
      volume = 0;
      for (const auto &cell : s.dof_handler().active_cell_iterators())
        {
          fv.reinit(cell);
          fv[pe].get_function_values(s.solution(), p);
          for (unsigned int q = 0; q < quad.size(); ++q)
            {
              const double d = p[q] - exact(fv.quadrature_point(q));
              err += d * d * fv.JxW(q);
              volume += fv.JxW(q);
            }
        }
      return std::sqrt(err);
    }

    double field_at(const BiphasicSolver<3> &s, const Point<3> &x, unsigned int component)
    {
      Vector<double> v(4);
      VectorTools::point_value(s.dof_handler(), s.solution(), x, v);
      return v(component);
    }

    // The paper's material (Table C.1): ν ≈ 0.49, so confined compression is nearly undrained-stiff.
    MaterialParameters paper_material() { return MaterialParameters{}; }

    SolverParameters fixed_steps(double dt)
    {
      SolverParameters p;
      p.time_step = dt;
      p.adaptive_time_step = false;
      p.verbose = std::getenv("JOINTCAL_VERBOSE") != nullptr;
      return p;
    }

    template <int dim>
    VerificationReport finish(VerificationReport r, const BiphasicSolver<dim> &s, const Timer &timer)
    {
      r.statistics = s.statistics();
      r.seconds = timer.wall_time();
      r.dofs = s.dof_handler().n_dofs();
      return r;
    }

    // Terzaghi: L = 100 µm, σ0 = 0.1 kPa (strain 1e-6, linear regime), outputs at c t/L² = 0.05, 0.2, 0.5.
    VerificationReport terzaghi(const VerificationOptions &o)
    {
      const MaterialParameters m = paper_material();
      const double L = 100, sigma0 = 0.1, c = m.consolidation_coefficient(), T = L * L / c;
      const std::vector<double> Tv = {0.05, 0.2, 0.5};
      std::vector<double> times;
      for (double v : Tv)
        times.push_back(v * T);
      const TerzaghiScene scene(L, 8 * o.refinement, sigma0, times.back(), times);
      BiphasicSolver<3> solver(scene, m, GrowthParameters{}, fixed_steps(0.002 * T * o.time_step_factor));

      double p_err = 0, s_err = 0;
      const double s_inf = sigma0 * L / m.aggregate_modulus();
      Recorder record(o, "terzaghi", "Terzaghi consolidation");
      Timer timer;
      solver.run([&](const BiphasicSolver<3> &s) {
        const double t = s.time();
        double volume;
        const double e = pressure_l2_error(s, [&](const Point<3> &x) { return exact::terzaghi_pressure(x[2], t, sigma0, L, c); }, volume);
        p_err = std::max(p_err, e / (sigma0 * std::sqrt(volume)));
        const double w = L / scene.n, settlement = field_at(s, Point<3>(0.5 * w, 0.5 * w, 0.0), uz);
        const double exact_settlement = exact::terzaghi_settlement(t, sigma0, L, c, m.aggregate_modulus());
        s_err = std::max(s_err, std::abs(settlement - exact_settlement) / s_inf);
        record(s, {{"settlement_um", settlement}, {"exact_settlement_um", exact_settlement}});
      });
      VerificationReport r{"terzaghi", "Terzaghi consolidation, 8 Q2-Q1 elements, dt = 0.002 L^2/c, c t/L^2 = 0.05, 0.2, 0.5", {}, {}, 0, 0};
      r.checks.push_back({"pressure L2 error / (sigma0 sqrt(V))", p_err, 5e-3});
      r.checks.push_back({"settlement error / final settlement", s_err, 5e-3});
      return finish(r, solver, timer);
    }

    // Ramp-hold confined compression: h = 100 µm, strain 1e-6 reached at t0 = 0.5 h²/c, hold to 3 t0.
    VerificationReport ramp_hold(const VerificationOptions &o)
    {
      const MaterialParameters m = paper_material();
      const double h = 100, c = m.consolidation_coefficient(), T = h * h / c, t0 = 0.5 * T, V0 = 1e-6 * h / t0;
      const std::vector<double> times = {0.25 * t0, 0.5 * t0, t0, 1.25 * t0, 2 * t0, 3 * t0};
      const RampHoldScene scene(h, 8 * o.refinement, V0, t0, times.back(), times);
      BiphasicSolver<3> solver(scene, m, GrowthParameters{}, fixed_steps(0.002 * T * o.time_step_factor));

      const double peak = std::abs(exact::ramp_hold_stress(t0, V0, t0, h, m.aggregate_modulus(), m.hydraulic_permeability()));
      double err = 0;
      Recorder record(o, "mow", "confined ramp-hold stress relaxation");
      Timer timer;
      solver.run([&](const BiphasicSolver<3> &s) {
        const double w = h / scene.n;
        const double sigma = -s.reaction(ConfinedColumn::loaded_face, uz) / (w * w);
        const double ref = exact::ramp_hold_stress(s.time(), V0, t0, h, m.aggregate_modulus(), m.hydraulic_permeability());
        err = std::max(err, std::abs(sigma - ref) / peak);
        record(s, {{"platen_stress_kPa", sigma}, {"exact_platen_stress_kPa", ref}});
      });
      VerificationReport r{"mow", "confined ramp-hold relaxation, 8 elements, dt = 0.002 h^2/c, t0 = 0.5 h^2/c", {}, {}, 0, 0};
      r.checks.push_back({"stress error / peak stress", err, 1e-2});
      return finish(r, solver, timer);
    }

    // Mandel: ν = 0.2, a = b = 100 µm, undrained pressure p0 = 0.1 kPa; c t/a² = 0.01 … 0.5.
    VerificationReport mandel(const VerificationOptions &o)
    {
      MaterialParameters m = paper_material();
      const double nu = 0.2;
      m.lame_lambda = 2 * m.shear_modulus * nu / (1 - 2 * nu);
      const double a = 100, p0 = 0.1, c = m.consolidation_coefficient(), T = a * a / c;
      const std::vector<double> Tv = {0.01, 0.05, 0.1, 0.2, 0.5};
      std::vector<double> times;
      for (double v : Tv)
        times.push_back(v * T);
      const MandelScene scene(a, a, 8 * o.refinement, 4 * o.refinement, 2 * a * p0, times.back(), times);
      BiphasicSolver<3> solver(scene, m, GrowthParameters{}, fixed_steps(0.002 * T * o.time_step_factor));
      const exact::MandelSolution exact(nu, c, a);

      double err = 0, overshoot = 0, overshoot_exact = 0;
      Recorder record(o, "mandel", "Mandel's problem");
      Timer timer;
      solver.run([&](const BiphasicSolver<3> &s) {
        const double pc = field_at(s, Point<3>(0, 0.5 * scene.thickness(), 0.5 * a), pressure_component) / p0;
        const double pe = exact.normalised_pressure(0, s.time());
        err = std::max(err, std::abs(pc - pe));
        overshoot = std::max(overshoot, pc);
        overshoot_exact = std::max(overshoot_exact, pe);
        record(s, {{"centre_pressure_over_p0", pc}, {"exact_centre_pressure_over_p0", pe}});
      });
      VerificationReport r{"mandel", "Mandel plane strain, nu = 0.2, 8 x 4 elements, dt = 0.002 a^2/c", {}, {}, 0, 0};
      r.checks.push_back({"centre pressure error / p0", err, 1.5e-2});
      r.checks.push_back({"peak centre pressure / p0 minus exact peak", std::abs(overshoot - overshoot_exact), 1e-2});
      r.checks.push_back({"overshoot present: 1 - peak/p0 (must be < 0)", 1.0 - overshoot, -0.05});
      return finish(r, solver, timer);
    }

    // Loop over quadrature points of the converged state: F, p and ϑ.
    void for_each_point(const BiphasicSolver<3> &s,
                        const std::function<void(const Kinematics &, double, const PointHistory &)> &f)
    {
      CellPoints<3> points(s.fe(), s.quadrature());
      for (const auto &cell : s.dof_handler().active_cell_iterators())
        {
          points.reinit(cell, s.solution());
          for (unsigned int q = 0; q < points.size(); ++q)
            {
              const PointHistory &h = s.history(cell->active_cell_index(), q);
              f(points.kinematics(q, h.theta), points.pressure(q), h);
            }
        }
    }

    GrowthParameters constant_growth(double kb, bool consistent)
    {
      GrowthParameters g;
      g.law = GrowthLawKind::constant;
      g.biological_rate = kb;
      g.consistent_volume = consistent;
      return g;
    }

    // Free uniform growth to ϑ = 1.1: F = ϑI, τ = 0, p = 0, J = ϑ³ to round-off.
    VerificationReport free_growth(const VerificationOptions &o)
    {
      const MaterialParameters m = paper_material();
      const unsigned int steps = 10;
      const UniformGrowthScene scene(false, 2 * o.refinement, 1.0, steps);
      BiphasicSolver<3> solver(scene, m, constant_growth(0.01, true), fixed_steps(1.0));
      Recorder record(o, "free-growth", "free uniform growth");
      Timer timer;
      solver.run([&](const BiphasicSolver<3> &s) { record(s); });
      const double theta = 1.0 + steps * 0.01;
      double f_err = 0, stress = 0, j_err = 0, theta_err = 0, p_max = 0;
      for_each_point(solver, [&](const Kinematics &k, double p, const PointHistory &h) {
        f_err = std::max(f_err, (k.F - theta * Tensor<2, 3>(unit_symmetric_tensor<3>())).norm() / theta);
        stress = std::max(stress, solver.material().stress(k, p).tau.norm() / m.shear_modulus);
        j_err = std::max(j_err, std::abs(k.J - theta * theta * theta));
        theta_err = std::max(theta_err, std::abs(h.theta - theta));
        p_max = std::max(p_max, std::abs(p) / m.shear_modulus);
      });
      VerificationReport r{"free-growth", "free uniform growth to theta = 1.1 (k_b = 0.01/s, 10 growth steps)", {}, {}, 0, 0};
      r.checks.push_back({"max |F - theta I| / theta", f_err, 1e-10});
      r.checks.push_back({"max |J - theta^3|", j_err, 1e-10});
      r.checks.push_back({"max |tau| / mu", stress, 1e-8});
      r.checks.push_back({"max |p| / mu", p_max, 1e-8});
      r.checks.push_back({"max |theta - (1 + 10 dt k_b)|", theta_err, 1e-12});
      return finish(r, solver, timer);
    }

    // Confined uniform growth to ϑ = 1.05: F = I, Je = ϑ⁻³, σ = g_ϑ[μ(ϑ⁻² − 1) + f(ϑ⁻³)] I, p → 0.
    VerificationReport confined_growth(const VerificationOptions &o)
    {
      const MaterialParameters m = paper_material();
      const unsigned int steps = 5;
      const double theta = 1.0 + steps * 0.01, n0 = m.initial_solid_fraction, Je = std::pow(theta, -3);
      const double f = m.lame_lambda * (1 - n0) * (1 - n0) * (Je / (1 - n0) - Je / (Je - n0));
      const double sigma_paper = m.shear_modulus * (std::pow(theta, -2) - 1) + f;
      VerificationReport r{"confined-growth", "confined uniform growth to theta = 1.05, both volume conventions", {}, {}, 0, 0};
      Timer timer;
      for (const bool consistent : {true, false})
        {
          const UniformGrowthScene scene(true, 2 * o.refinement, 1.0, steps);
          BiphasicSolver<3> solver(scene, m, constant_growth(0.01, consistent), fixed_steps(1.0));
          const std::string convention = consistent ? "consistent" : "paper";
          Recorder record(o, "confined-growth-" + convention, "confined uniform growth, " + convention + " convention");
          solver.run([&](const BiphasicSolver<3> &s) { record(s); });
          const double sigma = consistent ? theta * theta * theta * sigma_paper : sigma_paper;
          double s_err = 0, p_max = 0, f_err = 0;
          for_each_point(solver, [&](const Kinematics &k, double p, const PointHistory &) {
            const Tensor<2, 3> cauchy = solver.material().stress(k, p).tau / k.J;
            s_err = std::max(s_err, (cauchy - sigma * Tensor<2, 3>(unit_symmetric_tensor<3>())).norm() / std::abs(sigma));
            p_max = std::max(p_max, std::abs(p) / std::abs(sigma));
            f_err = std::max(f_err, (k.F - Tensor<2, 3>(unit_symmetric_tensor<3>())).norm());
          });
          // The consistent reaction on the top face (area 1 µm²) carries the same stress.
          const double reaction = solver.reaction(5, uz);
          const std::string tag = " (" + convention + ")";
          r.checks.push_back({"max |sigma - sigma_exact| / |sigma_exact|" + tag, s_err, 1e-9});
          r.checks.push_back({"|top reaction - sigma_exact A| / |sigma_exact A|" + tag, std::abs(reaction - sigma) / std::abs(sigma), 1e-9});
          r.checks.push_back({"max |p| / |sigma_exact|" + tag, p_max, 1e-9});
          r.checks.push_back({"max |F - I|" + tag, f_err, 1e-12});
          r.statistics = solver.statistics();
          r.dofs = solver.dof_handler().n_dofs();
        }
      r.seconds = timer.wall_time();
      return r;
    }

    // Unconfined compression (axisymmetric, ν = 0.2, a = 100 µm, h = 50 µm, strain 1e-6): the
    // undrained force 3μ ε π a² (sealed rim), the drained force E ε π a² at c t/a² = 10, and the
    // ratio W(0+)/W(∞) = 3/(2(1 + ν)) at the end of a ramp of 1e-4 a²/c (drained rim).
    VerificationReport unconfined(const VerificationOptions &o)
    {
      MaterialParameters m = paper_material();
      const double nu = 0.2;
      m.lame_lambda = 2 * m.shear_modulus * nu / (1 - 2 * nu);
      const double a = 100, h = 50, strain = 1e-6, c = m.consolidation_coefficient(), T = a * a / c;
      const double E = m.shear_modulus * (3 * m.lame_lambda + 2 * m.shear_modulus) / (m.lame_lambda + m.shear_modulus);
      const double area = M_PI * a * a, ramp = 1e-4 * T;
      const unsigned int nr = 16 * o.refinement, nz = 2 * o.refinement;
      auto force = [](const BiphasicSolver<2> &s) {
        return -s.reaction(UnconfinedCompressionScene::top, axisymmetric::uz);
      };
      SolverParameters steps = fixed_steps(ramp * o.time_step_factor);
      steps.adaptive_time_step = true; // from the ramp's time scale to the drained state

      Timer timer;
      const UnconfinedCompressionScene sealed(a, h, nr, nz, strain, ramp, 2 * ramp, {}, true);
      BiphasicSolver<2> undrained(sealed, m, GrowthParameters{}, steps);
      undrained.run();
      const double W_undrained = force(undrained);

      const UnconfinedCompressionScene open(a, h, nr, nz, strain, ramp, 10 * T, {0.01 * T, 0.1 * T, T, 5 * T}, false);
      BiphasicSolver<2> solver(open, m, GrowthParameters{}, steps);
      double W0 = 0, W = 0, previous = INFINITY, rise = 0;
      Recorder record(o, "unconfined", "unconfined compression (axisymmetric)");
      solver.run([&](const BiphasicSolver<2> &s) {
        W = force(s);
        if (std::abs(s.time() - ramp) < 1e-9 * T)
          W0 = W;
        rise = std::max(rise, (W - previous) / (E * strain * area));
        previous = W;
        record(s, {{"platen_force_nN", W}});
      });
      VerificationReport r{"unconfined",
                           "unconfined compression (axisymmetric), nu = 0.2, 16 x 2 elements, ramp 1e-4 a^2/c", {}, {}, 0, 0};
      r.checks.push_back({"sealed: |W / (3 mu eps pi a^2) - 1|", std::abs(W_undrained / (3 * m.shear_modulus * strain * area) - 1), 1e-5});
      r.checks.push_back({"drained: |W(10 a^2/c) / (E eps pi a^2) - 1|", std::abs(W / (E * strain * area) - 1), 1e-5});
      r.checks.push_back({"|W(0+)/W(inf) - 3/(2(1 + nu))| / (3/(2(1 + nu)) - 1)",
                          std::abs(W0 / W - 1.5 / (1 + nu)) / (1.5 / (1 + nu) - 1), 5e-2});
      r.checks.push_back({"relaxation is monotone: largest rise / drained force", rise, 1e-9});
      return finish(r, solver, timer);
    }


    struct Entry
    {
      const char *name;
      VerificationReport (*run)(const VerificationOptions &);
    };
    const Entry entries[] = {{"terzaghi", terzaghi}, {"mow", ramp_hold}, {"mandel", mandel},
                             {"free-growth", free_growth}, {"confined-growth", confined_growth},
                             {"unconfined", unconfined}};
  } // namespace

  std::vector<std::string> verification_names()
  {
    std::vector<std::string> names;
    for (const auto &e : entries)
      names.push_back(e.name);
    return names;
  }

  VerificationReport verify(const std::string &name, const VerificationOptions &options)
  {
    for (const auto &e : entries)
      if (name == e.name)
        {
          const VerificationReport r = e.run(options);
          if (!options.output_directory.empty())
            write_checks(options.output_directory + "/" + name + ".h5", r);
          return r;
        }
    std::string known;
    for (const auto &e : entries)
      known += std::string(known.empty() ? "" : ", ") + e.name;
    throw InputError("unknown verification scene '" + name + "' (known: " + known + ")");
  }
} // namespace jointcal
