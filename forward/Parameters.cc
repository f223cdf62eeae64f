// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Declaration, parsing and range checks of the forward-model parameters (units in every name).
#include "forward/GrowthParameters.h"
#include "forward/MaterialParameters.h"
#include "forward/ParameterFile.h"
#include "forward/SolverParameters.h"
#include "forward/humerus/HumerusLoading.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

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
      void text(const std::string &name, const std::string &v, const std::string &doc = "")
      {
        prm_.declare_entry(name, v, dealii::Patterns::Anything(), doc);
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
      void text(const std::string &name, std::string &v, const std::string & = "") { v = reader_->text(name); }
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
                    "growth rate: none, k_b, k_b + k_m<p>, k_b + k_m<div w>, k_b + k_m<-Δnorm> (stretch, paper eq. "
                    "11, compression positive), or k_b + k_m<E_max> (tension: the largest principal Green-Lagrange "
                    "strain of F_e)");
        list.number("biological rate [1/s]", g.biological_rate, "k_b");
        list.number("mechanical rate [1/(kPa s)]", g.mechanical_rate,
                    "k_m (dimensionless for the seepage-divergence stimulus, in 1/s for stretch and tension)");
        list.either("volume convention", g.consistent_volume, "consistent", "paper",
                    "consistent: energy per grown volume (ϑ³ weights); paper: without them");
        list.number("mechanical exponent", g.mechanical_exponent,
                    "γ > 0 of the mechanical rate k_m Ξ_ref <Ξ/Ξ_ref>^γ (1: the paper's k_m <Ξ>)");
        list.number("stimulus reference", g.stimulus_reference,
                    "Ξ_ref > 0, in the stimulus's unit (kPa for the pressure, 1/s for the seepage divergence, "
                    "dimensionless for stretch and tension)");
        const char *const power[] = {"c0", "c1", "c2", "c3"};
        for (unsigned int k = 0; k < 4; ++k)
          list.number(std::string("biological profile ") + power[k], g.biological_profile[k],
                      "of b(χ) = c0 + c1 χ + c2 χ² + c3 χ³, the biological rate's shape along χ = (z + L − R)/L "
                      "(0 at the proximal cut, 1 at the cap's apex; b must stay >= 0 on [0, 1])");
        list.text("biological field", g.biological_field,
                  "a CSV of samples x_um, y_um, z_um, b (reference positions in the mesh's frame): b(X) from them "
                  "in place of the profile (a measured chondrocyte density); empty: the profile");
        list.number("joint length [um]", g.joint_length, "L of χ (500 µm × the humerus's grid scale 2.5)");
        list.number("cap radius [um]", g.cap_radius, "R of χ (100 µm × 2.5)");
        list.number("treated mechanosensitivity", g.treated_mechanosensitivity,
                    "α in [0, 1]: k_m of the treated (GSK101) group = α k_m (the paper: 0)");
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
    field.reset();
    if (!biological_field.empty())
      field = std::make_shared<const BiologicalField>(BiologicalField::read(biological_field));
    validate();
  }

  void GrowthParameters::validate() const
  {
    require_nonnegative("Growth/biological rate [1/s]", biological_rate);
    require_nonnegative("Growth/mechanical rate [1/(kPa s)]", mechanical_rate);
    require_positive("Growth/mechanical exponent", mechanical_exponent);
    require_positive("Growth/stimulus reference", stimulus_reference);
    require_positive("Growth/joint length [um]", joint_length);
    require_nonnegative("Growth/cap radius [um]", cap_radius);
    require_closed_interval("Growth/treated mechanosensitivity", treated_mechanosensitivity, 0, 1);
    if (!biological_field.empty() && !field)
      throw InputError("parameter 'Growth/biological field' = " + biological_field + ": its samples have not been read");
    if (field && biological_profile != std::array<double, 4>{{1, 0, 0, 0}})
      throw InputError("parameters 'Growth/biological field' and 'Growth/biological profile': set one of them, not "
                       "both (the field replaces the profile)");
    for (const double c : biological_profile)
      if (!std::isfinite(c))
        throw InputError("parameter 'Growth/biological profile': its coefficients must be finite numbers");
    // b ≥ 0 over χ ∈ [0, 1] (the cubic's least value there, at an end or where b' = 0).
    const auto &c = biological_profile;
    std::vector<double> at = {0.0, 1.0};
    const double a = 3 * c[3], b = 2 * c[2], d = c[1]; // b'(χ) = a χ² + b χ + d
    if (a != 0 && b * b - 4 * a * d >= 0)
      for (const double sign : {-1.0, 1.0})
        at.push_back((-b + sign * std::sqrt(b * b - 4 * a * d)) / (2 * a));
    else if (a == 0 && b != 0)
      at.push_back(-d / b);
    double least = std::numeric_limits<double>::max(), where = 0;
    for (const double chi : at)
      if (const double value = c[0] + chi * (c[1] + chi * (c[2] + chi * c[3])); chi >= 0 && chi <= 1 && value < least)
        least = value, where = chi;
    const double scale = std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]) + std::abs(c[3]);
    if (least < -1e-12 * scale) // zero at a point is allowed; round-off is not a negative rate
      {
        std::ostringstream m;
        m << "parameter 'Growth/biological profile' gives b(" << where << ") = " << least
          << " < 0 within the joint (χ in [0, 1]): growth would resorb tissue";
        throw InputError(m.str());
      }
  }

  double GrowthParameters::biological_profile_at(const double z) const
  {
    const double chi = (z + joint_length - cap_radius) / joint_length;
    const auto &c = biological_profile;
    return c[0] + chi * (c[1] + chi * (c[2] + chi * c[3])); // b(χ) = c0 + c1 χ + c2 χ² + c3 χ³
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
