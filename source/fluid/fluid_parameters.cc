#include <ifem/base/input_error.h>
#include <ifem/base/named_values.h>
#include <ifem/fluid/fluid_parameters.h>

#include <sstream>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      const NamedValues<ViscousForm>  viscous_forms  = {{"laplacian", ViscousForm::laplacian},
                                                        {"symmetric", ViscousForm::symmetric}};
      const NamedValues<TimeScheme>   time_schemes   = {{"steady", TimeScheme::steady},
                                                        {"backward euler",
                                                         TimeScheme::backward_euler},
                                                        {"bdf2", TimeScheme::bdf2}};
      const NamedValues<Convection>   convections    = {{"none", Convection::none},
                                                        {"newton", Convection::newton},
                                                        {"oseen", Convection::oseen},
                                                        {"imex", Convection::imex}};
      const NamedValues<LinearSolver> linear_solvers = {{"direct", LinearSolver::direct},
                                                        {"fgmres", LinearSolver::fgmres}};
    } // namespace



    void
    FluidParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Fluid");
      {
        prm.add_parameter("Velocity degree",
                          velocity_degree,
                          "Degree k of the Taylor-Hood pair Q(k)^dim x Q(k-1).",
                          Patterns::Integer(2, 5));
        prm.add_parameter("Mapping degree",
                          mapping_degree,
                          "Degree of the polynomial mapping; above 1, curved boundaries "
                          "(a cylinder, a disk) follow the grid's manifold.",
                          Patterns::Integer(1, 5));
        prm.add_parameter("Density", density, "Fluid density rho.", Patterns::Double(0, 1e30));
        prm.add_parameter("Viscosity",
                          viscosity,
                          "Dynamic viscosity mu (must be positive).",
                          Patterns::Double(0, 1e30));
        viscous_forms.add_parameter(
          prm,
          "Viscous term",
          viscous_form,
          "laplacian: mu grad v:grad w, whose natural (do-nothing) condition "
          "mu dv/dn - p n = 0 lets a Poiseuille profile leave a channel; "
          "symmetric: 2 mu eps(v):eps(w), natural condition sigma n = 0.");
        prm.add_parameter("Grad-div stabilisation",
                          grad_div,
                          "gamma of the term gamma (div v)(div w); it also improves the "
                          "pressure-mass Schur complement preconditioner.",
                          Patterns::Double(0, 1e30));
        prm.add_parameter("Body force",
                          body_force,
                          "Force per unit volume, one expression of x, y, z, t per velocity "
                          "component separated by ';' (e.g. '0; -981'). Empty: no body "
                          "force term is assembled.");
        prm.add_parameter("Initial velocity",
                          initial_velocity,
                          "Velocity at the start time, one expression of x, y, z per "
                          "component separated by ';'. Empty: at rest.");
        time_schemes.add_parameter(
          prm,
          "Time scheme",
          time_scheme,
          "steady: the steady equations, one Newton solve; backward euler; "
          "bdf2 (second order, first step backward Euler).");
        convections.add_parameter(
          prm,
          "Convection",
          convection,
          "none: Stokes; newton: fully implicit; oseen: linearised about the "
          "extrapolated velocity; imex: explicit, extrapolated, so that the "
          "matrix is constant and its factorisation is reused every step.");
        prm.add_parameter(
          "IMEX CFL limit",
          imex_cfl_limit,
          "With Convection = imex the run stops (exit status 2, the last good "
          "state written) when a step's CFL number max |v| dt k / h (k the "
          "velocity degree, h the cell's smallest vertex distance) exceeds this "
          "limit and grew by more than 10 % in the step: an instability, which "
          "would end in NaN a few steps later (doc/fluid.md). 0: no check.",
          Patterns::Double(0));
        prm.add_parameter("Nonlinear tolerance",
                          nonlinear_tolerance,
                          "Newton stops when the l2 norm of the residual is below this ...",
                          Patterns::Double(0, 1));
        prm.add_parameter("Nonlinear relative tolerance",
                          nonlinear_relative_tolerance,
                          "... or below this times the residual of its first Newton step "
                          "(for problems whose forces are far from 1).",
                          Patterns::Double(0, 1));
        prm.add_parameter("Max nonlinear iterations",
                          max_nonlinear_iterations,
                          "Newton gives up (and the run stops) after this many iterations.",
                          Patterns::Integer(1, 1000));
        linear_solvers.add_parameter(
          prm,
          "Linear solver",
          linear_solver,
          "direct: sparse LU (MUMPS), the faster one in 2D and in 3D while the "
          "matrix stays (doc/three_d.md measures the crossover); fgmres: FGMRES "
          "with a block-triangular preconditioner, one AMG cycle each on the "
          "velocity block and, for the Cahouet-Chabard Schur complement, on the "
          "pressure mass matrix and (transient steps) the pressure Laplacian; its "
          "iterations stay about flat in the mesh and in dt.");
        prm.add_parameter("Direct solver package",
                          direct_solver_package,
                          "The direct solver's package. Amesos_Mumps: MUMPS, called directly "
                          "by the fluid, the start-up guard and the semi-implicit coupling "
                          "(L D L^T for a symmetric matrix; the AMD ordering in 2D, MUMPS's "
                          "own, PORD, in 3D: doc/fluid.md); Amesos_Klu, Amesos_Lapack: "
                          "through Trilinos's Amesos.",
                          Patterns::Selection("Amesos_Mumps|Amesos_Klu|Amesos_Lapack"));
        prm.add_parameter("Linear relative tolerance",
                          linear_relative_tolerance,
                          "FGMRES stops when the residual fell by this factor.",
                          Patterns::Double(0, 1));
        prm.add_parameter("Max linear iterations",
                          max_linear_iterations,
                          "FGMRES gives up after this many iterations.",
                          Patterns::Integer(1, 100000));
      }
      prm.leave_subsection();
    }



    void
    FluidParameters::check()
    {
      auto positive = [](const double value, const std::string &entry) {
        std::ostringstream message;
        message << "Fluid/" << entry << ": must be positive (got " << value << ")";
        IFEM_CHECK_INPUT(value > 0, message.str());
      };
      positive(viscosity, "Viscosity");
      positive(density, "Density");
      if (time_scheme == TimeScheme::steady && convection != Convection::none)
        convection = Convection::newton; // the steady equations are solved by Newton
    }
  } // namespace fluid
} // namespace ifem
