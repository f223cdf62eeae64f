// Declaration, parsing and range checks of the forward-model parameters (units in every name).
#include "forward/GrowthParameters.h"
#include "forward/MaterialParameters.h"
#include "forward/ParameterFile.h"
#include "forward/SolverParameters.h"

#include <iomanip>
#include <sstream>
#include <utility>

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

    // One subsection of a ParameterHandler, entered for the reader's lifetime, whose entries are
    // read refusing by name ("parameter 'Section/name' = v ...") a value that the pattern lets
    // through but deal.II's conversion refuses: 1e-320 (below the smallest normal double), '{ false'.
    class SectionReader
    {
    public:
      SectionReader(ParameterHandler &prm, std::string section) : prm_(prm), section_(std::move(section))
      {
        prm_.enter_subsection(section_);
      }
      ~SectionReader() { prm_.leave_subsection(); }
      SectionReader(const SectionReader &) = delete;
      SectionReader &operator=(const SectionReader &) = delete;

      std::string text(const std::string &name) const { return prm_.get(name); }

      double number(const std::string &name) const
      {
        double v = 0;
        if (!parse_number(prm_.get(name), v))
          refuse(name, "is not a number a double holds");
        return prm_.get_double(name);
      }

      bool flag(const std::string &name) const
      {
        const std::string v = prm_.get(name);
        if (v != "true" && v != "false" && v != "yes" && v != "no")
          refuse(name, "must be true or false");
        return prm_.get_bool(name);
      }

      long whole(const std::string &name) const
      {
        const std::string v = prm_.get(name);
        const std::size_t sign = !v.empty() && (v[0] == '+' || v[0] == '-') ? 1 : 0;
        if (v.size() == sign || v.size() - sign > 9 || v.find_first_not_of("0123456789", sign) != std::string::npos)
          refuse(name, "is not a whole number");
        return prm_.get_integer(name);
      }

    private:
      [[noreturn]] void refuse(const std::string &name, const std::string &why) const
      {
        throw InputError("parameter '" + section_ + "/" + name + "' = " + prm_.get(name) + " " + why);
      }

      ParameterHandler &prm_;
      std::string section_;
    };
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
    {
      const SectionReader m(prm, "Material");
      shear_modulus = m.number("shear modulus [kPa]");
      lame_lambda = m.number("Lame lambda [kPa]");
      initial_solid_fraction = m.number("initial solid fraction");
      initial_permeability = m.number("initial permeability [um^2]");
      fluid_viscosity = m.number("fluid viscosity [kPa s]");
      permeability_exponent = m.number("permeability exponent");
    }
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
    {
      const SectionReader g(prm, "Growth");
      law = g.text("law");
      biological_rate = g.number("biological rate [1/s]");
      mechanical_rate = g.number("mechanical rate [1/(kPa s)]");
      consistent_volume = g.text("volume convention") == "consistent";
    }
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
    {
      const SectionReader t(prm, "Time stepping");
      time_step = t.number("time step [s]");
      adaptive_time_step = t.flag("adaptive");
      min_time_step = t.number("min time step [s]");
      max_time_step = t.number("max time step [s]");
      step_growth_factor = t.number("step growth factor");
      max_cutbacks = t.whole("max cutbacks");
      easy_iterations = t.whole("easy iterations");
      extrapolate = t.flag("extrapolate");
    }
    {
      const SectionReader n(prm, "Newton");
      max_newton_iterations = n.whole("max iterations");
      residual_tolerance = n.number("residual tolerance");
      max_line_search_halvings = n.whole("max line search halvings");
      reuse_factorisation = n.flag("reuse factorisation");
      max_contraction = n.number("max contraction");
      residual_line_search = n.flag("residual line search");
      anderson_depth = n.whole("anderson depth");
      krylov_iterations = n.whole("krylov iterations");
      krylov_tolerance = n.number("krylov tolerance");
    }
    {
      const SectionReader d(prm, "Discretisation");
      quadrature_order = d.whole("quadrature order");
      displacement_degree = d.whole("displacement degree");
    }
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
