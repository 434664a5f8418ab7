#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <ifem/base/input_error.h>
#include <ifem/base/parsed_function.h>
#include <ifem/fluid/fluid_setup.h>

#include <iomanip>
#include <set>
#include <sstream>

namespace ifem
{
  namespace fluid
  {
    template <int dim>
    void
    apply_initial_velocity(fluid::NavierStokes<dim>             &fluid,
                           const fluid::FluidParameters         &parameters,
                           const fluid::BoundaryConditions<dim> &boundary_conditions,
                           const double                          start_time)
    {
      if (parameters.initial_velocity.empty())
        return;
      IFEM_CHECK_INPUT(Utilities::split_string_list(parameters.initial_velocity, ';').size() ==
                         dim,
                       "Fluid/Initial velocity: expected " + std::to_string(dim) +
                         " expressions separated by ';'");
      auto v0 = make_parsed_function<dim>(parameters.initial_velocity + ";0",
                                          dim + 1,
                                          boundary_conditions.constants(),
                                          "Fluid/Initial velocity");
      v0->set_time(start_time);
      fluid.set_initial_velocity(*v0);
    }



    template <int dim>
    std::string
    describe_fluid(const fluid::NavierStokes<dim>                  &fluid,
                   const fluid::FluidParameters                    &parameters,
                   const parallel::distributed::Triangulation<dim> &triangulation,
                   const fluid::BoundaryConditions<dim>            &boundary_conditions,
                   const std::string                               &title)
    {
      const auto         n_fields           = fluid.n_dofs_per_field();
      const char        *scheme_names[]     = {"steady", "backward Euler", "BDF2"};
      const char        *convection_names[] = {"none (Stokes)", "Newton", "Oseen", "IMEX"};
      const MPI_Comm     comm               = triangulation.get_communicator();
      std::ostringstream out;
      out << title << ": " << triangulation.n_global_active_cells() << " cells, "
          << fluid.n_dofs() << " DoFs (" << n_fields.first << " velocity + " << n_fields.second
          << " pressure), Q" << parameters.velocity_degree << "/Q"
          << parameters.velocity_degree - 1 << ", " << Utilities::MPI::n_mpi_processes(comm)
          << " MPI rank(s)\n"
          << "  time scheme: " << scheme_names[static_cast<int>(parameters.time_scheme)]
          << ", convection: " << convection_names[static_cast<int>(parameters.convection)]
          << ", linear solver: "
          << (parameters.linear_solver == fluid::LinearSolver::direct ? "direct" : "FGMRES")
          << "\n";
      std::set<types::boundary_id> ids;
      for (const auto id : triangulation.get_boundary_ids())
        ids.insert(id);
      ids = Utilities::MPI::compute_set_union(ids, comm);
      out << boundary_conditions.describe(ids);
      if (fluid.pressure_is_pinned())
        out << "  velocity prescribed on the whole boundary: pressure normalised to mean 0\n";
      if (fluid.backward_euler_start_steps() > 1 &&
          parameters.time_scheme == fluid::TimeScheme::bdf2)
        out << "  impulsive start: the Dirichlet data at the start time differ from the "
               "initial velocity (by up to "
            << std::setprecision(3) << fluid.impulsive_start()
            << " of its scale): the velocity jumps in the first step, and BDF2 takes its "
               "first "
            << fluid.backward_euler_start_steps()
            << " steps with backward Euler so that its history does not reach across the "
               "solid's response to the jump (doc/fluid.md)\n";
      return out.str();
    }



    template void
    apply_initial_velocity(fluid::NavierStokes<2> &,
                           const fluid::FluidParameters &,
                           const fluid::BoundaryConditions<2> &,
                           const double);
    template void
    apply_initial_velocity(fluid::NavierStokes<3> &,
                           const fluid::FluidParameters &,
                           const fluid::BoundaryConditions<3> &,
                           const double);
    template std::string
    describe_fluid(const fluid::NavierStokes<2> &,
                   const fluid::FluidParameters &,
                   const parallel::distributed::Triangulation<2> &,
                   const fluid::BoundaryConditions<2> &,
                   const std::string &);
    template std::string
    describe_fluid(const fluid::NavierStokes<3> &,
                   const fluid::FluidParameters &,
                   const parallel::distributed::Triangulation<3> &,
                   const fluid::BoundaryConditions<3> &,
                   const std::string &);
  } // namespace fluid
} // namespace ifem
