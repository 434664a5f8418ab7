#include <deal.II/base/utilities.h>

#include <ifem/base/bound_parameters.h>
#include <ifem/base/input_error.h>
#include <ifem/fluid/flow_functionals.h>

#include <sstream>

namespace ifem
{
  namespace fluid
  {
    void
    FlowFunctionalParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Flow functionals");
      {
        prm.add_parameter("Force boundary ids",
                          force_ids,
                          "Boundary ids on which drag and lift coefficients "
                          "c = 2 F / (rho U^2 L) are computed (x: drag, y: lift).",
                          Patterns::List(Patterns::Integer(0, 254)));
        prm.add_parameter("Reference velocity",
                          reference_velocity,
                          "U in the force coefficients (DFG: the mean inflow velocity).",
                          Patterns::Double(0));
        prm.add_parameter("Reference length",
                          reference_length,
                          "L in the force coefficients (DFG: the cylinder diameter).",
                          Patterns::Double(0));
        prm.add_parameter(
          "Immersed body force",
          immersed_body_force,
          "IFEM scenes: write body_force.csv, every step the force of the fluid on the "
          "immersed solid, on each of the Force boundary ids, and on all of them together "
          "(the body the solid is attached to, as Turek-Hron's flag to its cylinder; with no "
          "ids the solid alone), with the coefficients 2 F / (rho U^2 L) of the whole "
          "(doc/ifem.md, 'Forces on an immersed body').");
        bound_parameters::add_points(
          prm,
          "Pressure points",
          "Flow functionals/Pressure points",
          pressure_points,
          "Points where the pressure is reported, coordinates separated by "
          "',' and points by ';'. With two or more, dp = p_0 - p_1 too.");
      }
      prm.leave_subsection();
    }



    template <int dim>
    FlowFunctionals<dim>::FlowFunctionals(const FlowFunctionalParameters &parameters)
      : force_ids(parameters.force_ids.begin(), parameters.force_ids.end())
      , reference_velocity(parameters.reference_velocity)
      , reference_length(parameters.reference_length)
    {
      IFEM_CHECK_INPUT(force_ids.empty() || (reference_velocity > 0 && reference_length > 0),
                       "Flow functionals/Reference velocity and Reference length must be "
                       "positive when forces are asked for");
      for (const auto &coordinates : parameters.pressure_points)
        {
          std::ostringstream text;
          for (unsigned int d = 0; d < coordinates.size(); ++d)
            text << (d ? ", " : "") << coordinates[d];
          IFEM_CHECK_INPUT(coordinates.size() == dim,
                           "Flow functionals/Pressure points: '" + text.str() +
                             "' does not have " + std::to_string(dim) + " coordinates");
          Point<dim> p;
          for (unsigned int d = 0; d < dim; ++d)
            p[d] = coordinates[d];
          points.push_back(p);
        }
    }



    template <int dim>
    std::vector<std::string>
    FlowFunctionals<dim>::columns() const
    {
      std::vector<std::string> names;
      for (const auto id : force_ids)
        {
          names.push_back("cD_" + std::to_string(id));
          names.push_back("cL_" + std::to_string(id));
        }
      for (unsigned int i = 0; i < points.size(); ++i)
        names.push_back("p_" + std::to_string(i));
      if (points.size() >= 2)
        names.emplace_back("dp");
      return names;
    }



    template <int dim>
    std::vector<double>
    FlowFunctionals<dim>::evaluate(const NavierStokes<dim> &fluid, const double density) const
    {
      std::vector<double> values;
      const double        scale =
        2.0 / (density * reference_velocity * reference_velocity * reference_length);
      for (const auto id : force_ids)
        {
          const Tensor<1, dim> force = fluid.boundary_force(id);
          values.push_back(scale * force[0]);
          values.push_back(scale * force[1]);
        }
      std::vector<double> p;
      for (const auto &point : points)
        {
          try
            {
              p.push_back(fluid.pressure_at(point));
            }
          catch (const InputError &e)
            {
              throw InputError(std::string("Flow functionals/Pressure points: ") + e.what());
            }
        }
      values.insert(values.end(), p.begin(), p.end());
      if (p.size() >= 2)
        values.push_back(p[0] - p[1]);
      return values;
    }



    template class FlowFunctionals<2>;
    template class FlowFunctionals<3>;
  } // namespace fluid
} // namespace ifem
