// Declaration, parsing and range checks of the forward-model parameters (units in every name).
#include "forward/GrowthParameters.h"
#include "forward/MaterialParameters.h"
#include "forward/ParameterFile.h"
#include "forward/SolverParameters.h"
#include "forward/humerus/HumerusLoading.h"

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

      // One of two words. deal.II's Selection pattern lets through some text that is neither ("consist{ent").
      bool either(const std::string &name, const std::string &yes, const std::string &no) const
      {
        const std::string v = prm_.get(name);
        if (v != yes && v != no)
          refuse(name, "must be " + yes + " or " + no);
        return v == yes;
      }

      // deal.II's Selection pattern lets through some text that is none of its words ("press{ure").
      template <class E>
      E choice(const std::string &name, const Words<E> &words) const
      {
        E value{};
        if (!from_word(words, prm_.get(name), value))
          refuse(name, "must be one of " + known_words(words));
        return value;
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

  namespace
  {
    // Declares each entry with the value of the member it is bound to as its default.
    class Declaring
    {
    public:
      explicit Declaring(ParameterHandler &prm) : prm_(prm) {}
      template <class Body>
      void section(const std::string &name, const Body &body)
      {
        prm_.enter_subsection(name);
        body();
        prm_.leave_subsection();
      }
      void number(const std::string &name, const double &v, const std::string &doc = "")
      {
        prm_.declare_entry(name, number_text(v), Double(), doc);
      }
      void flag(const std::string &name, const bool &v, const std::string &doc = "")
      {
        prm_.declare_entry(name, v ? "true" : "false", Bool(), doc);
      }
      void whole(const std::string &name, const unsigned int &v, int lo, int hi, const std::string &doc = "")
      {
        prm_.declare_entry(name, number_text(v), Integer(lo, hi), doc);
      }
      template <class E>
      void choice(const std::string &name, const E &v, const Words<E> &words, const std::string &doc)
      {
        std::string choices;
        for (const auto &[w, value] : words)
          choices += (choices.empty() ? "" : "|") + w;
        prm_.declare_entry(name, word(words, v), Selection(choices), doc);
      }
      // A flag written as one of two words.
      void either(const std::string &name, const bool &v, const std::string &yes, const std::string &no,
                  const std::string &doc)
      {
        prm_.declare_entry(name, v ? yes : no, Selection(yes + "|" + no), doc);
      }

    private:
      ParameterHandler &prm_;
    };

    // Reads each entry into the member it is bound to, refusing by name what deal.II would convert wrongly.
    class Reading
    {
    public:
      explicit Reading(ParameterHandler &prm) : prm_(prm) {}
      template <class Body>
      void section(const std::string &name, const Body &body)
      {
        const SectionReader reader(prm_, name); // entered for the body's entries
        reader_ = &reader;
        body();
        reader_ = nullptr;
      }
      void number(const std::string &name, double &v, const std::string & = "") { v = reader_->number(name); }
      void flag(const std::string &name, bool &v, const std::string & = "") { v = reader_->flag(name); }
      void whole(const std::string &name, unsigned int &v, int, int, const std::string & = "")
      {
        v = static_cast<unsigned int>(reader_->whole(name));
      }
      template <class E>
      void choice(const std::string &name, E &v, const Words<E> &words, const std::string &)
      {
        v = reader_->choice(name, words);
      }
      void either(const std::string &name, bool &v, const std::string &yes, const std::string &no, const std::string &)
      {
        v = reader_->either(name, yes, no);
      }

    private:
      ParameterHandler &prm_;
      const SectionReader *reader_ = nullptr;
    };

    // Each parameter struct's entries as one list, for declaring (P const) and for reading.
    template <class P, class List>
    void material_entries(P &m, List &&list)
    {
      list.section("Material", [&] {
        list.number("shear modulus [kPa]", m.shear_modulus, "neo-Hookean μ");
        list.number("Lame lambda [kPa]", m.lame_lambda, "first Lamé parameter λ");
        list.number("initial solid fraction", m.initial_solid_fraction, "n0S in (0, 1)");
        list.number("initial permeability [um^2]", m.initial_permeability, "intrinsic K0");
        list.number("fluid viscosity [kPa s]", m.fluid_viscosity,
                    "μ_f; water at 25 °C is 8.9e-7 kPa s, the paper's runs used 0.89");
        list.number("permeability exponent", m.permeability_exponent, "κ");
      });
    }

    template <class P, class List>
    void growth_entries(P &g, List &&list)
    {
      list.section("Growth", [&] {
        list.choice("law", g.law, growth_laws(),
                    "growth rate: none, k_b, k_b + k_m<p>, or k_b + k_m<div w>");
        list.number("biological rate [1/s]", g.biological_rate, "k_b");
        list.number("mechanical rate [1/(kPa s)]", g.mechanical_rate,
                    "k_m (dimensionless for the seepage-divergence stimulus)");
        list.either("volume convention", g.consistent_volume, "consistent", "paper",
                    "consistent: energy per grown volume (ϑ³ weights); paper: without them");
      });
    }

    template <class P, class List>
    void loading_entries(P &l, List &&list)
    {
      list.section("Loading", [&] {
        for (const auto &p : load_parameters())
          if (p.in_file())
            {
              std::ostringstream doc;
              doc << "in [" << p.lower << ", " << p.upper << "]: " << p.reason;
              list.number(p.entry, p.value(const_cast<HumerusLoading &>(l)), doc.str()); // declared from a const one
            }
      });
    }

    template <class P, class List>
    void solver_entries(P &s, List &&list)
    {
      list.section("Time stepping", [&] {
        list.number("time step [s]", s.time_step);
        list.flag("adaptive", s.adaptive_time_step,
                  "grow the step after easy Newton solves (steps are always cut back on failure)");
        list.number("min time step [s]", s.min_time_step);
        list.number("max time step [s]", s.max_time_step);
        list.number("step growth factor", s.step_growth_factor);
        list.whole("max cutbacks", s.max_cutbacks, 0, 60);
        list.whole("easy iterations", s.easy_iterations, 1, 1000,
                   "a step that converged within this many Newton iterations is easy");
        list.flag("extrapolate", s.extrapolate, "start each step's Newton from the last step's rate of change");
      });
      list.section("Newton", [&] {
        list.whole("max iterations", s.max_newton_iterations, 1, 1000);
        list.number("residual tolerance", s.residual_tolerance);
        list.whole("max line search halvings", s.max_line_search_halvings, 0, 60);
        list.flag("reuse factorisation", s.reuse_factorisation,
                  "modified Newton: refactorise only when the contraction rate degrades");
        list.number("max contraction", s.max_contraction);
        list.flag("residual line search", s.residual_line_search,
                  "also halve (up to 4 times) a fresh step that increases the residual");
        list.whole("anderson depth", s.anderson_depth, 0, 20,
                   "stale modified-Newton steps mixed with this many previous ones (0: none)");
        list.whole("krylov iterations", s.krylov_iterations, 0, 1000,
                   "GMRES iterations with the stale factors before refactorising (0: refactorise at once)");
        list.number("krylov tolerance", s.krylov_tolerance, "relative to the right-hand side");
      });
      list.section("Discretisation", [&] {
        list.whole("quadrature order", s.quadrature_order, 2, 10);
        list.whole("displacement degree", s.displacement_degree, 2, 4, "pressure degree is one lower (Taylor–Hood)");
      });
    }
  } // namespace

  void MaterialParameters::declare(ParameterHandler &prm, const MaterialParameters &d)
  {
    material_entries(d, Declaring(prm));
  }

  void MaterialParameters::parse(ParameterHandler &prm)
  {
    material_entries(*this, Reading(prm));
    validate();
  }

  MaterialParameters MaterialParameters::from_file(const std::string &file)
  {
    ParameterHandler prm;
    MaterialParameters::declare(prm);
    GrowthParameters::declare(prm);
    SolverParameters::declare(prm);
    HumerusLoading::declare(prm); // a humerus configuration is a valid file too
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
    growth_entries(d, Declaring(prm));
  }

  void GrowthParameters::parse(ParameterHandler &prm)
  {
    growth_entries(*this, Reading(prm));
    validate();
  }

  void GrowthParameters::validate() const
  {
    require_nonnegative("Growth/biological rate [1/s]", biological_rate);
    require_nonnegative("Growth/mechanical rate [1/(kPa s)]", mechanical_rate);
  }

  void HumerusLoading::declare(ParameterHandler &prm, const HumerusLoading &d)
  {
    loading_entries(d, Declaring(prm));
  }

  void HumerusLoading::parse(ParameterHandler &prm)
  {
    loading_entries(*this, Reading(prm));
    validate();
  }

  void SolverParameters::declare(ParameterHandler &prm, const SolverParameters &d)
  {
    solver_entries(d, Declaring(prm));
  }

  void SolverParameters::parse(ParameterHandler &prm)
  {
    solver_entries(*this, Reading(prm));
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
