#include <deal.II/base/utilities.h>

#include <ifem/base/input_error.h>
#include <ifem/fluid/flow_functionals.h>

namespace ifem
{
  namespace fluid
  {
    template <int dim>
    void
    FlowFunctionals<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Flow functionals");
      {
        prm.declare_entry("Force boundary ids",
                          "",
                          Patterns::List(Patterns::Integer(0, 254)),
                          "Boundary ids on which drag and lift coefficients "
                          "c = 2 F / (rho U^2 L) are computed (x: drag, y: lift).");
        prm.declare_entry("Reference velocity",
                          "1",
                          Patterns::Double(0),
                          "U in the force coefficients (DFG: the mean inflow velocity).");
        prm.declare_entry("Reference length",
                          "1",
                          Patterns::Double(0),
                          "L in the force coefficients (DFG: the cylinder diameter).");
        prm.declare_entry("Pressure points",
                          "",
                          Patterns::Anything(),
                          "Points where the pressure is reported, coordinates separated by "
                          "',' and points by ';'. With two or more, dp = p_0 - p_1 too.");
      }
      prm.leave_subsection();
    }



    template <int dim>
    void
    FlowFunctionals<dim>::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Flow functionals");
      force_ids.clear();
      for (const auto &s : Utilities::split_string_list(prm.get("Force boundary ids"), ','))
        force_ids.push_back(static_cast<types::boundary_id>(Utilities::string_to_int(s)));
      reference_velocity = prm.get_double("Reference velocity");
      reference_length   = prm.get_double("Reference length");
      IFEM_CHECK_INPUT(force_ids.empty() || (reference_velocity > 0 && reference_length > 0),
                       "Flow functionals/Reference velocity and Reference length must be "
                       "positive when forces are asked for");
      points.clear();
      for (const auto &s : Utilities::split_string_list(prm.get("Pressure points"), ';'))
        {
          const auto coords = Utilities::split_string_list(s, ',');
          IFEM_CHECK_INPUT(coords.size() == dim,
                           "Flow functionals/Pressure points: '" + s + "' does not have " +
                             std::to_string(dim) + " coordinates");
          Point<dim> p;
          for (unsigned int d = 0; d < dim; ++d)
            {
              try
                {
                  p[d] = std::stod(coords[d]);
                }
              catch (...)
                {
                  throw InputError("Flow functionals/Pressure points: '" + coords[d] +
                                   "' is not a number");
                }
            }
          points.push_back(p);
        }
      prm.leave_subsection();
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
