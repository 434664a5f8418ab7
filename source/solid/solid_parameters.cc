#include <deal.II/base/utilities.h>

#include <ifem/base/input_error.h>
#include <ifem/solid/solid_parameters.h>

namespace ifem
{
  namespace solid
  {
    void
    SolidParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solid");
      {
        prm.declare_entry("Degree",
                          "1",
                          Patterns::Integer(1, 4),
                          "Degree k of the solid's vector FE_Q(k) displacement field.");
        prm.declare_entry("Fixed boundary ids",
                          "",
                          Patterns::List(Patterns::Integer(0, 255)),
                          "Boundary ids of the solid mesh where the displacement is zero "
                          "(clamped), in a solid-only scene.");
        prm.declare_entry("Gravity",
                          "",
                          Patterns::Anything(),
                          "Gravitational acceleration g, dim comma-separated components "
                          "(e.g. '0, -981'); empty: no gravity term at all.");
        prm.declare_entry("Tracked points",
                          "",
                          Patterns::Anything(),
                          "Solid nodes, by their reference position (coordinates separated "
                          "by ',', points by ';'), whose displacement is written to the CSV "
                          "time series and printed at the end, e.g. the flag tip '0.6, 0.2'.");
        prm.declare_entry("Analysis",
                          "static",
                          Patterns::Selection("static|dynamic"),
                          "Solid-only scenes: static equilibrium (Newton, in load steps) or "
                          "dynamics in time (generalised-alpha).");
        prm.declare_entry("Time integrator",
                          "generalized alpha",
                          Patterns::Selection("generalized alpha|newmark"),
                          "Solid-only dynamic scenes: the generalised-alpha scheme of Chung "
                          "and Hulbert with the spectral radius below, or Newmark's average "
                          "acceleration rule (beta = 1/4, gamma = 1/2: no numerical damping).");
        prm.declare_entry("Spectral radius",
                          "1",
                          Patterns::Double(0, 1),
                          "rho_inf of the generalised-alpha scheme (Chung-Hulbert): 1 gives "
                          "no numerical damping (alpha_m = alpha_f = 1/2), smaller values "
                          "damp the highest frequencies.");
        prm.declare_entry("Mass",
                          "consistent",
                          Patterns::Selection("consistent|lumped"),
                          "Mass matrix of a solid-only dynamic scene (IFEM uses the lumped "
                          "nodal masses of Eq. 23a in any case).");
        prm.declare_entry("Load steps",
                          "1",
                          Patterns::Integer(1, 1000),
                          "Static analysis: the load is applied in this many equal steps.");
        prm.declare_entry("Nonlinear tolerance",
                          "1e-10",
                          Patterns::Double(0),
                          "Newton stops when the residual norm falls below this times the "
                          "norm of the external load (or of the first residual), or when "
                          "the update is below this times the displacement norm (the "
                          "round-off floor of a stiff, thin solid).");
        prm.declare_entry("Max nonlinear iterations",
                          "30",
                          Patterns::Integer(1, 1000),
                          "Newton iterations per load or time step before the run stops.");
      }
      prm.leave_subsection();
    }



    namespace
    {
      std::vector<double>
      parse_vector(const std::string &text, const unsigned int dim, const std::string &entry)
      {
        std::vector<double> values;
        for (const auto &s : Utilities::split_string_list(text, ','))
          {
            try
              {
                std::size_t end = 0;
                values.push_back(std::stod(s, &end));
                IFEM_CHECK_INPUT(end == s.size(), "");
              }
            catch (const std::exception &)
              {
                throw InputError(entry + ": '" + s + "' is not a number");
              }
          }
        IFEM_CHECK_INPUT(values.size() == dim,
                         entry + ": expected " + std::to_string(dim) +
                           " comma-separated components, got '" + text + "'");
        return values;
      }
    } // namespace



    template <int dim>
    void
    SolidParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solid");
      {
        degree = prm.get_integer("Degree");
        fixed_boundary_ids.clear();
        for (const int id : Utilities::string_to_int(
               Utilities::split_string_list(prm.get("Fixed boundary ids"))))
          fixed_boundary_ids.push_back(id);
        gravity.clear();
        if (!prm.get("Gravity").empty())
          gravity = parse_vector(prm.get("Gravity"), dim, "Solid/Gravity");
        tracked_points.clear();
        for (const auto &p : Utilities::split_string_list(prm.get("Tracked points"), ';'))
          tracked_points.push_back(parse_vector(p, dim, "Solid/Tracked points"));
        dynamic         = prm.get("Analysis") == "dynamic";
        spectral_radius = prm.get_double("Spectral radius");
        newmark         = prm.get("Time integrator") == "newmark";
        lumped_mass     = prm.get("Mass") == "lumped";
        load_steps      = prm.get_integer("Load steps");
        tolerance       = prm.get_double("Nonlinear tolerance");
        max_iterations  = prm.get_integer("Max nonlinear iterations");
      }
      prm.leave_subsection();
    }

    template void
    SolidParameters::parse_parameters<2>(ParameterHandler &);
    template void
    SolidParameters::parse_parameters<3>(ParameterHandler &);
  } // namespace solid
} // namespace ifem
