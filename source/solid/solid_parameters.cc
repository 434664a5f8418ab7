#include <deal.II/base/utilities.h>

#include <ifem/base/bound_parameters.h>
#include <ifem/base/input_error.h>
#include <ifem/base/named_values.h>
#include <ifem/solid/solid_parameters.h>

#include <sstream>

namespace ifem
{
  namespace solid
  {
    namespace
    {
      const NamedValues<bool> analyses         = {{"static", false}, {"dynamic", true}};
      const NamedValues<bool> time_integrators = {{"generalized alpha", false},
                                                  {"newmark", true}};
      const NamedValues<bool> mass_matrices    = {{"consistent", false}, {"lumped", true}};
    } // namespace



    void
    SolidParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solid");
      {
        prm.add_parameter("Degree",
                          degree,
                          "Degree k of the solid's vector FE_Q(k) displacement field.",
                          Patterns::Integer(1, 4));
        prm.add_parameter("Fixed boundary ids",
                          fixed_boundary_ids,
                          "Boundary ids of the solid mesh where the displacement is zero "
                          "(clamped), in a solid-only scene.",
                          Patterns::List(Patterns::Integer(0, 255)));
        bound_parameters::add_numbers(
          prm,
          "Gravity",
          "Solid/Gravity",
          gravity,
          "Gravitational acceleration g, dim comma-separated components "
          "(e.g. '0, -981'); empty: no gravity term at all.");
        bound_parameters::add_points(
          prm,
          "Tracked points",
          "Solid/Tracked points",
          tracked_points,
          "Solid nodes, by their reference position (coordinates separated "
          "by ',', points by ';'), whose displacement is written to the CSV "
          "time series and printed at the end, e.g. the flag tip '0.6, 0.2'.");
        analyses.add_parameter(
          prm,
          "Analysis",
          dynamic,
          "Solid-only scenes: static equilibrium (Newton, in load steps) or "
          "dynamics in time (generalised-alpha).");
        time_integrators.add_parameter(
          prm,
          "Time integrator",
          newmark,
          "Solid-only dynamic scenes: the generalised-alpha scheme of Chung "
          "and Hulbert with the spectral radius below, or Newmark's average "
          "acceleration rule (beta = 1/4, gamma = 1/2: no numerical damping).");
        prm.add_parameter("Spectral radius",
                          spectral_radius,
                          "rho_inf of the generalised-alpha scheme (Chung-Hulbert): 1 gives "
                          "no numerical damping (alpha_m = alpha_f = 1/2), smaller values "
                          "damp the highest frequencies.",
                          Patterns::Double(0, 1));
        mass_matrices.add_parameter(
          prm,
          "Mass",
          lumped_mass,
          "Mass matrix of a solid-only dynamic scene (IFEM uses the lumped "
          "nodal masses of Eq. 23a in any case).");
        prm.add_parameter("Load steps",
                          load_steps,
                          "Static analysis: the load is applied in this many equal steps.",
                          Patterns::Integer(1, 1000));
        prm.add_parameter("Nonlinear tolerance",
                          tolerance,
                          "Newton stops when the residual norm falls below this times the "
                          "norm of the external load (or of the first residual), or when "
                          "the update is below this times the displacement norm (the "
                          "round-off floor of a stiff, thin solid).",
                          Patterns::Double(0));
        prm.add_parameter("Max nonlinear iterations",
                          max_iterations,
                          "Newton iterations per load or time step before the run stops.",
                          Patterns::Integer(1, 1000));
      }
      prm.leave_subsection();
    }



    void
    SolidParameters::check(const unsigned int dim) const
    {
      auto check_length = [dim](const std::vector<double> &values, const std::string &entry) {
        std::ostringstream text;
        for (unsigned int i = 0; i < values.size(); ++i)
          text << (i ? ", " : "") << values[i];
        IFEM_CHECK_INPUT(values.size() == dim,
                         entry + ": expected " + std::to_string(dim) +
                           " comma-separated components, got '" + text.str() + "'");
      };
      if (!gravity.empty())
        check_length(gravity, "Solid/Gravity");
      for (const auto &p : tracked_points)
        check_length(p, "Solid/Tracked points");
    }
  } // namespace solid
} // namespace ifem
