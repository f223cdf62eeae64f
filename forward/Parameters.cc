// Declaration, parsing and range checks of the forward-model parameters (units in every name).
#include "forward/GrowthParameters.h"
#include "forward/MaterialParameters.h"
#include "forward/ParameterFile.h"
#include "forward/SolverParameters.h"

#include <iomanip>
#include <sstream>

using dealii::ParameterHandler;
using dealii::Patterns::Bool;
using dealii::Patterns::Double;
using dealii::Patterns::Integer;
using dealii::Patterns::Selection;

namespace jointcal
{
  namespace
  {
    std::string number_text(double v)
    {
      std::ostringstream s;
      s << std::setprecision(17) << v;
      return s.str();
    }

    // prm.get_double, refusing by name a value that the pattern lets through but a double cannot
    // hold (1e-320, below the smallest normal double, makes deal.II's conversion throw).
    double get_number(ParameterHandler &prm, const std::string &section, const std::string &name)
    {
      double v = 0;
      if (!parse_number(prm.get(name), v))
        throw InputError("parameter '" + section + "/" + name + "' = " + prm.get(name) + " is not a number a double holds");
      return prm.get_double(name);
    }

    // prm.get_bool and prm.get_integer, refusing by name a value deal.II cannot convert (the
    // patterns let some through, e.g. '{ false'), rather than by deal.II's exception.
    bool get_flag(ParameterHandler &prm, const std::string &section, const std::string &name)
    {
      const std::string v = prm.get(name);
      if (v != "true" && v != "false" && v != "yes" && v != "no")
        throw InputError("parameter '" + section + "/" + name + "' = " + v + " must be true or false");
      return prm.get_bool(name);
    }

    long get_whole(ParameterHandler &prm, const std::string &section, const std::string &name)
    {
      const std::string v = prm.get(name);
      const std::size_t sign = !v.empty() && (v[0] == '+' || v[0] == '-') ? 1 : 0;
      if (v.size() == sign || v.size() - sign > 9 || v.find_first_not_of("0123456789", sign) != std::string::npos)
        throw InputError("parameter '" + section + "/" + name + "' = " + v + " is not a whole number");
      return prm.get_integer(name);
    }
  } // namespace

  void MaterialParameters::declare(ParameterHandler &prm, const MaterialParameters &d)
  {
    prm.enter_subsection("Material");
    prm.declare_entry("shear modulus [kPa]", number_text(d.shear_modulus), Double(), "neo-Hookean μ");
    prm.declare_entry("Lame lambda [kPa]", number_text(d.lame_lambda), Double(), "first Lamé parameter λ");
    prm.declare_entry("initial solid fraction", number_text(d.initial_solid_fraction), Double(), "n0S in (0, 1)");
    prm.declare_entry("initial permeability [um^2]", number_text(d.initial_permeability), Double(), "intrinsic K0");
    prm.declare_entry("fluid viscosity [kPa s]", number_text(d.fluid_viscosity), Double(),
                      "μ_f; water at 25 °C is 8.9e-7 kPa s, the paper's runs used 0.89");
    prm.declare_entry("permeability exponent", number_text(d.permeability_exponent), Double(), "κ");
    prm.leave_subsection();
  }

  void MaterialParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    shear_modulus = get_number(prm, "Material", "shear modulus [kPa]");
    lame_lambda = get_number(prm, "Material", "Lame lambda [kPa]");
    initial_solid_fraction = get_number(prm, "Material", "initial solid fraction");
    initial_permeability = get_number(prm, "Material", "initial permeability [um^2]");
    fluid_viscosity = get_number(prm, "Material", "fluid viscosity [kPa s]");
    permeability_exponent = get_number(prm, "Material", "permeability exponent");
    prm.leave_subsection();
    validate();
  }

  MaterialParameters MaterialParameters::from_file(const std::string &file)
  {
    ParameterHandler prm;
    MaterialParameters::declare(prm);
    GrowthParameters::declare(prm);
    SolverParameters::declare(prm);
    parse_parameter_file(prm, file);
    MaterialParameters m;
    try
      {
        m.parse(prm);
      }
    catch (const InputError &e) // a value out of range: name the file too
      {
        throw InputError(file + ": " + e.what());
      }
    return m;
  }

  void MaterialParameters::validate() const
  {
    require_positive("Material/shear modulus [kPa]", shear_modulus);
    require_nonnegative("Material/Lame lambda [kPa]", lame_lambda);
    require_open_interval("Material/initial solid fraction", initial_solid_fraction, 0.0, 1.0);
    require_positive("Material/initial permeability [um^2]", initial_permeability);
    require_positive("Material/fluid viscosity [kPa s]", fluid_viscosity);
    require_nonnegative("Material/permeability exponent", permeability_exponent);
  }

  void GrowthParameters::declare(ParameterHandler &prm, const GrowthParameters &d)
  {
    prm.enter_subsection("Growth");
    prm.declare_entry("law", d.law, Selection("none|constant|pressure|seepage divergence"),
                      "growth rate: none, k_b, k_b + k_m<p>, or k_b + k_m<div w>");
    prm.declare_entry("biological rate [1/s]", number_text(d.biological_rate), Double(), "k_b");
    prm.declare_entry("mechanical rate [1/(kPa s)]", number_text(d.mechanical_rate), Double(),
                      "k_m (dimensionless for the seepage-divergence stimulus)");
    prm.declare_entry("volume convention", d.consistent_volume ? "consistent" : "paper", Selection("consistent|paper"),
                      "consistent: energy per grown volume (ϑ³ weights); paper: without them");
    prm.leave_subsection();
  }

  void GrowthParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Growth");
    law = prm.get("law");
    biological_rate = get_number(prm, "Growth", "biological rate [1/s]");
    mechanical_rate = get_number(prm, "Growth", "mechanical rate [1/(kPa s)]");
    consistent_volume = prm.get("volume convention") == "consistent";
    prm.leave_subsection();
    validate();
  }

  void GrowthParameters::validate() const
  {
    require_nonnegative("Growth/biological rate [1/s]", biological_rate);
    require_nonnegative("Growth/mechanical rate [1/(kPa s)]", mechanical_rate);
  }

  void SolverParameters::declare(ParameterHandler &prm, const SolverParameters &d)
  {
    prm.enter_subsection("Time stepping");
    prm.declare_entry("time step [s]", number_text(d.time_step), Double());
    prm.declare_entry("adaptive", d.adaptive_time_step ? "true" : "false", Bool(),
                      "grow the step after easy Newton solves (steps are always cut back on failure)");
    prm.declare_entry("min time step [s]", number_text(d.min_time_step), Double());
    prm.declare_entry("max time step [s]", number_text(d.max_time_step), Double());
    prm.declare_entry("step growth factor", number_text(d.step_growth_factor), Double());
    prm.declare_entry("max cutbacks", number_text(d.max_cutbacks), Integer(0, 60));
    prm.declare_entry("easy iterations", number_text(d.easy_iterations), Integer(1, 1000),
                      "a step that converged within this many Newton iterations is easy");
    prm.declare_entry("extrapolate", d.extrapolate ? "true" : "false", Bool(),
                      "start each step's Newton from the last step's rate of change");
    prm.leave_subsection();
    prm.enter_subsection("Newton");
    prm.declare_entry("max iterations", number_text(d.max_newton_iterations), Integer(1, 1000));
    prm.declare_entry("residual tolerance", number_text(d.residual_tolerance), Double());
    prm.declare_entry("max line search halvings", number_text(d.max_line_search_halvings), Integer(0, 60));
    prm.declare_entry("reuse factorisation", d.reuse_factorisation ? "true" : "false", Bool(),
                      "modified Newton: refactorise only when the contraction rate degrades");
    prm.declare_entry("max contraction", number_text(d.max_contraction), Double());
    prm.declare_entry("residual line search", d.residual_line_search ? "true" : "false", Bool(),
                      "also halve (up to 4 times) a fresh step that increases the residual");
    prm.declare_entry("anderson depth", number_text(d.anderson_depth), Integer(0, 20),
                      "stale modified-Newton steps mixed with this many previous ones (0: none)");
    prm.declare_entry("krylov iterations", number_text(d.krylov_iterations), Integer(0, 1000),
                      "GMRES iterations with the stale factors before refactorising (0: refactorise at once)");
    prm.declare_entry("krylov tolerance", number_text(d.krylov_tolerance), Double(), "relative to the right-hand side");
    prm.leave_subsection();
    prm.enter_subsection("Discretisation");
    prm.declare_entry("quadrature order", number_text(d.quadrature_order), Integer(2, 10));
    prm.declare_entry("displacement degree", number_text(d.displacement_degree), Integer(2, 4),
                      "pressure degree is one lower (Taylor–Hood)");
    prm.leave_subsection();
  }

  void SolverParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Time stepping");
    time_step = get_number(prm, "Time stepping", "time step [s]");
    adaptive_time_step = get_flag(prm, "Time stepping", "adaptive");
    min_time_step = get_number(prm, "Time stepping", "min time step [s]");
    max_time_step = get_number(prm, "Time stepping", "max time step [s]");
    step_growth_factor = get_number(prm, "Time stepping", "step growth factor");
    max_cutbacks = get_whole(prm, "Time stepping", "max cutbacks");
    easy_iterations = get_whole(prm, "Time stepping", "easy iterations");
    extrapolate = get_flag(prm, "Time stepping", "extrapolate");
    prm.leave_subsection();
    prm.enter_subsection("Newton");
    max_newton_iterations = get_whole(prm, "Newton", "max iterations");
    residual_tolerance = get_number(prm, "Newton", "residual tolerance");
    max_line_search_halvings = get_whole(prm, "Newton", "max line search halvings");
    reuse_factorisation = get_flag(prm, "Newton", "reuse factorisation");
    max_contraction = get_number(prm, "Newton", "max contraction");
    residual_line_search = get_flag(prm, "Newton", "residual line search");
    anderson_depth = get_whole(prm, "Newton", "anderson depth");
    krylov_iterations = get_whole(prm, "Newton", "krylov iterations");
    krylov_tolerance = get_number(prm, "Newton", "krylov tolerance");
    prm.leave_subsection();
    prm.enter_subsection("Discretisation");
    quadrature_order = get_whole(prm, "Discretisation", "quadrature order");
    displacement_degree = get_whole(prm, "Discretisation", "displacement degree");
    prm.leave_subsection();
    validate();
  }

  void SolverParameters::validate() const
  {
    require_positive("Time stepping/time step [s]", time_step);
    require_positive("Time stepping/min time step [s]", min_time_step);
    require_positive("Time stepping/max time step [s]", max_time_step);
    if (!(step_growth_factor >= 1.0))
      throw InputError("parameter 'Time stepping/step growth factor' = " + number_text(step_growth_factor) +
                       " must be at least 1");
    require_positive("Newton/residual tolerance", residual_tolerance);
    require_open_interval("Newton/max contraction", max_contraction, 0.0, 1.0);
    require_open_interval("Newton/krylov tolerance", krylov_tolerance, 0.0, 1.0);
    if (!(min_time_step <= max_time_step))
      throw InputError("parameter 'Time stepping/min time step [s]' = " + number_text(min_time_step) +
                       " must not exceed 'max time step [s]' = " + number_text(max_time_step));
  }
} // namespace jointcal
