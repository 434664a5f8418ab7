#include <ifem/base/input_error.h>
#include <ifem/base/named_values.h>
#include <ifem/fluid/fluid_parameters.h>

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
    FluidParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Fluid");
      {
        prm.declare_entry("Velocity degree",
                          "2",
                          Patterns::Integer(2, 5),
                          "Degree k of the Taylor-Hood pair Q(k)^dim x Q(k-1).");
        prm.declare_entry("Mapping degree",
                          "2",
                          Patterns::Integer(1, 5),
                          "Degree of the polynomial mapping; above 1, curved boundaries "
                          "(a cylinder, a disk) follow the grid's manifold.");
        prm.declare_entry("Density", "1", Patterns::Double(0, 1e30), "Fluid density rho.");
        prm.declare_entry("Viscosity",
                          "1",
                          Patterns::Double(0, 1e30),
                          "Dynamic viscosity mu (must be positive).");
        prm.declare_entry("Viscous term",
                          "laplacian",
                          viscous_forms.pattern(),
                          "laplacian: mu grad v:grad w, whose natural (do-nothing) condition "
                          "mu dv/dn - p n = 0 lets a Poiseuille profile leave a channel; "
                          "symmetric: 2 mu eps(v):eps(w), natural condition sigma n = 0.");
        prm.declare_entry("Grad-div stabilisation",
                          "0",
                          Patterns::Double(0, 1e30),
                          "gamma of the term gamma (div v)(div w); it also improves the "
                          "pressure-mass Schur complement preconditioner.");
        prm.declare_entry("Body force",
                          "",
                          Patterns::Anything(),
                          "Force per unit volume, one expression of x, y, z, t per velocity "
                          "component separated by ';' (e.g. '0; -981'). Empty: no body "
                          "force term is assembled.");
        prm.declare_entry("Initial velocity",
                          "",
                          Patterns::Anything(),
                          "Velocity at the start time, one expression of x, y, z per "
                          "component separated by ';'. Empty: at rest.");
        prm.declare_entry("Time scheme",
                          "bdf2",
                          time_schemes.pattern(),
                          "steady: the steady equations, one Newton solve; backward euler; "
                          "bdf2 (second order, first step backward Euler).");
        prm.declare_entry("Convection",
                          "imex",
                          convections.pattern(),
                          "none: Stokes; newton: fully implicit; oseen: linearised about the "
                          "extrapolated velocity; imex: explicit, extrapolated, so that the "
                          "matrix is constant and its factorisation is reused every step.");
        prm.declare_entry(
          "IMEX CFL limit",
          "1",
          Patterns::Double(0),
          "With Convection = imex the run stops (exit status 2, the last good "
          "state written) when a step's CFL number max |v| dt k / h (k the "
          "velocity degree, h the cell's smallest vertex distance) exceeds this "
          "limit and grew by more than 10 % in the step: an instability, which "
          "would end in NaN a few steps later (doc/fluid.md). 0: no check.");
        prm.declare_entry("Nonlinear tolerance",
                          "1e-10",
                          Patterns::Double(0, 1),
                          "Newton stops when the l2 norm of the residual is below this ...");
        prm.declare_entry("Nonlinear relative tolerance",
                          "1e-12",
                          Patterns::Double(0, 1),
                          "... or below this times the residual of its first Newton step "
                          "(for problems whose forces are far from 1).");
        prm.declare_entry("Max nonlinear iterations",
                          "20",
                          Patterns::Integer(1, 1000),
                          "Newton gives up (and the run stops) after this many iterations.");
        prm.declare_entry("Linear solver",
                          "direct",
                          linear_solvers.pattern(),
                          "direct: sparse LU (MUMPS), best below ~1e5 DoFs in 2D; fgmres: "
                          "FGMRES with a block preconditioner (AMG on the velocity block, "
                          "pressure mass matrix for the Schur complement).");
        prm.declare_entry("Direct solver package",
                          "Amesos_Mumps",
                          Patterns::Selection("Amesos_Mumps|Amesos_Klu|Amesos_Lapack"),
                          "The Amesos package used by the direct solver.");
        prm.declare_entry("Linear relative tolerance",
                          "1e-8",
                          Patterns::Double(0, 1),
                          "FGMRES stops when the residual fell by this factor.");
        prm.declare_entry("Max linear iterations",
                          "500",
                          Patterns::Integer(1, 100000),
                          "FGMRES gives up after this many iterations.");
      }
      prm.leave_subsection();
    }



    void
    FluidParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Fluid");
      {
        velocity_degree = prm.get_integer("Velocity degree");
        mapping_degree  = prm.get_integer("Mapping degree");
        density         = prm.get_double("Density");
        viscosity       = prm.get_double("Viscosity");
        IFEM_CHECK_INPUT(viscosity > 0,
                         "Fluid/Viscosity: must be positive (got " + prm.get("Viscosity") +
                           ")");
        IFEM_CHECK_INPUT(density > 0,
                         "Fluid/Density: must be positive (got " + prm.get("Density") + ")");
        viscous_form     = viscous_forms.value(prm.get("Viscous term"));
        grad_div         = prm.get_double("Grad-div stabilisation");
        body_force       = prm.get("Body force");
        initial_velocity = prm.get("Initial velocity");

        time_scheme    = time_schemes.value(prm.get("Time scheme"));
        convection     = convections.value(prm.get("Convection"));
        imex_cfl_limit = prm.get_double("IMEX CFL limit");
        if (time_scheme == TimeScheme::steady && convection != Convection::none)
          convection = Convection::newton; // the steady equations are solved by Newton

        nonlinear_tolerance          = prm.get_double("Nonlinear tolerance");
        nonlinear_relative_tolerance = prm.get_double("Nonlinear relative tolerance");
        max_nonlinear_iterations     = prm.get_integer("Max nonlinear iterations");
        linear_solver                = linear_solvers.value(prm.get("Linear solver"));
        direct_solver_package        = prm.get("Direct solver package");
        linear_relative_tolerance    = prm.get_double("Linear relative tolerance");
        max_linear_iterations        = prm.get_integer("Max linear iterations");
      }
      prm.leave_subsection();
    }
  } // namespace fluid
} // namespace ifem
