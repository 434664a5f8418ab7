#include <ifem/base/named_values.h>
#include <ifem/ifem/ifem_parameters.h>

namespace ifem
{
  namespace
  {
    const NamedValues<IFEMParameters::Scheme> schemes = {
      {"explicit", IFEMParameters::Scheme::explicit_force},
      {"semi-implicit", IFEMParameters::Scheme::semi_implicit}};
    const NamedValues<lac::CapacitanceSpace> capacitance_spaces = {
      {"automatic", lac::CapacitanceSpace::automatic},
      {"solid points", lac::CapacitanceSpace::solid_points},
      {"fluid band", lac::CapacitanceSpace::fluid_band}};
  } // namespace



  void
  IFEMParameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("IFEM");
    {
      prm.declare_entry(
        "Coupling scheme",
        "explicit",
        schemes.pattern(),
        "explicit: the paper's Section 2.6, the interaction force of a step computed from the "
        "state at its start; stable only within the bounds the start-up report prints "
        "(doc/stability.md). semi-implicit: the solid moves with the step's new fluid "
        "velocity, x^{n+1} = x^n "
        "+ dt Phi v^{n+1}, and its force is linearised about x^n, so the fluid's matrix gains "
        "Phi^T ((1 - rho/rho_s) M / dt + dt K) Phi (M the lumped mass, K the tangent "
        "stiffness, and the tethers' springs and dampers): stable at the fluid's own time "
        "step for stiff solids (doc/ifem.md). Needs Fluid/Linear solver = direct and one "
        "MPI rank.");
      prm.declare_entry(
        "Semi-implicit solver",
        "capacitance",
        Patterns::Selection("capacitance|gmres"),
        "How the fluid's system with the semi-implicit coupling's term Phi^T C Phi is solved. "
        "capacitance: exactly, with the fluid's own factorisation, through a dense "
        "capacitance matrix (see 'Capacitance space'; the columns of J^{-1} on the fluid "
        "nodes the kernels reach are computed once): two back-substitutions and one dense "
        "LU per step, whatever the stiffness; for steps whose fluid matrix is new (the first "
        "two of BDF2) GMRES is "
        "used. gmres: GMRES preconditioned by a factorisation of the whole matrix, renewed as "
        "'Refactorisation iterations' says (cheap only while the solid hardly moves).");
      prm.declare_entry(
        "Capacitance space",
        "automatic",
        capacitance_spaces.pattern(),
        "Where the capacitance solver forms its dense matrix: solid points, I + S C of size "
        "dim x solid nodes; fluid band, I + W G of size the number of fluid velocity DoFs "
        "the kernels reach (W = Phi^T C Phi and G = J^{-1} on them), which does not grow "
        "when the solid is refined or of higher degree; automatic: the one with fewer "
        "estimated flops (doc/ifem.md). Both give the same solution to round-off.");
      prm.declare_entry("Semi-implicit tolerance",
                        "1e-10",
                        Patterns::Double(0),
                        "Relative tolerance of the GMRES solve of the fluid's system with the "
                        "semi-implicit coupling (preconditioned by a factorisation of the same "
                        "system at an earlier step): the residual must fall below it times "
                        "the norm of the system's left-hand side at the step's start, "
                        "||(J + L) x||, a scale that does not vanish as the flow settles.");
      prm.declare_entry("Refactorisation iterations",
                        "0",
                        Patterns::Integer(0),
                        "The semi-implicit coupling factorises the fluid's matrix with the "
                        "solid's term again when a GMRES solve needed more than this many "
                        "iterations (the solid has moved or stiffened since the last "
                        "factorisation). 0: automatic, when the iterations beyond those of "
                        "the first solve after the last factorisation have cost as much "
                        "wall time as that factorisation (the iteration counts then depend "
                        "on the machine's timing; set a number for reproducible counts).");
      prm.declare_entry("Max semi-implicit iterations",
                        "100",
                        Patterns::Integer(1),
                        "GMRES iterations of one solve before the factorisation is renewed "
                        "(and, right after a renewal, before the run stops).");
      prm.declare_entry(
        "Artificial fluid viscous stress",
        "false",
        Patterns::Bool(),
        "Subtract the viscous stress of the artificial fluid inside the solid from the "
        "interaction force (the -sigma_ij,j term of Eq. 23a, pressure excluded), computed "
        "from the solid's interpolated velocity. false leaves the fluid's viscosity acting "
        "inside the solid in addition to its elasticity (negligible when the solid's stress "
        "dominates, as for the paper's disk and leaflet). The term is explicit and "
        "anti-diffusive: see doc/ifem.md before switching it on.");
      prm.declare_entry(
        "Tether frequency",
        "0",
        Patterns::Double(0),
        "The nodes on 'Solid/Fixed boundary ids' are held at their reference positions by "
        "tether springs (as the paper's leaflet is): F_I += -k_I (x_I - X_I) - c_I v_I with "
        "k_I = m_I omega^2 and c_I = 2 zeta omega m_I (m_I the node's lumped mass), so that "
        "omega [rad/s] and zeta below do not depend on the mesh. With the explicit coupling "
        "the tethers are explicit: omega dt must stay below the bound the start-up report "
        "prints (the semi-implicit coupling takes them implicitly). Required (> 0) when "
        "fixed boundary ids are given.");
      prm.declare_entry("Tether damping ratio",
                        "1",
                        Patterns::Double(0),
                        "zeta of the tether springs (1: critically damped).");
      prm.declare_entry(
        "Time step bound constant",
        "1.6",
        Patterns::Double(0),
        "C of the explicit coupling's elastic time-step bound dt < C (a/2)^2 h_f "
        "sqrt(rho / M): h_f the smallest fluid velocity-node spacing, a the kernel's support "
        "half-width in those spacings (the RKPM dilation), rho the fluid's density, M the "
        "solid's p-wave modulus. Calibrated with backward Euler in the fluid on the "
        "stability map of doc/stability.md (measured / predicted 1.0 ... 1.4).");
      prm.declare_entry(
        "Sign-flip eigenvalue limit",
        "1",
        Patterns::Double(0),
        "The explicit coupling is unstable at the given time step when the largest "
        "eigenvalue lambda of Phi^T G Phi w = lambda (c rho M + dt mu A / 2) w, on "
        "divergence-free fluid velocities w, exceeds this limit: G = M_e + dt^2 K / 4 (the "
        "solid's excess masses (1 - rho/rho_s) m_I and tangent stiffness, at its points), "
        "M and A the fluid's mass matrix and Laplacian, c = 1 with backward Euler and 2 with "
        "BDF2. At lambda = 1 the fluid's step has the root z = -1 (a mode that flips sign "
        "every step). Theory gives 1; the stability map agrees to within 1 % "
        "(doc/stability.md, contrib/bench/excess_inertia_check.py).");
      prm.declare_entry(
        "Time step choice",
        "given",
        Patterns::Selection("given|from bound"),
        "given: Time/Time step. from bound (explicit coupling only): the time step is the "
        "safety factor times the estimated bound, and Time/Time step is not used.");
      prm.declare_entry("Time step safety factor",
                        "0.5",
                        Patterns::Double(0, 1),
                        "The fraction of the estimated bound that 'Time step choice = from "
                        "bound' takes.");
      prm.declare_entry(
        "Allow unstable time step",
        "false",
        Patterns::Bool(),
        "false: with the explicit coupling, a sign-flip eigenvalue above its limit or a "
        "time step above the tethers' bound is an input error. true: the start-up report "
        "only warns, and the run goes on (for studies of the instability).");
      prm.declare_entry("Check power identity",
                        "false",
                        Patterns::Bool(),
                        "Every step, compute the power the solid gives, sum_I F_I . v_I, and "
                        "the power the fluid receives, b . v (b the spread force as the "
                        "fluid's equations take it: without the shares of nodes of "
                        "prescribed velocity), and write both to the CSV series; and the "
                        "momentum, sum_I F_I against sum_J b_J. Both agree to round-off when "
                        "no kernel reaches a node of prescribed velocity (spreading is the "
                        "transpose of interpolation; the kernels reproduce constants).");
    }
    prm.leave_subsection();
  }



  void
  IFEMParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("IFEM");
    {
      scheme                          = schemes.value(prm.get("Coupling scheme"));
      semi_implicit_solve.capacitance = prm.get("Semi-implicit solver") == "capacitance";
      semi_implicit_solve.capacitance_space =
        capacitance_spaces.value(prm.get("Capacitance space"));
      semi_implicit_solve.relative_tolerance = prm.get_double("Semi-implicit tolerance");
      semi_implicit_solve.refactorisation_iterations =
        prm.get_integer("Refactorisation iterations");
      semi_implicit_solve.max_iterations = prm.get_integer("Max semi-implicit iterations");
      artificial_fluid_viscous_stress    = prm.get_bool("Artificial fluid viscous stress");
      tether_frequency                   = prm.get_double("Tether frequency");
      tether_damping_ratio               = prm.get_double("Tether damping ratio");
      time_step_bound_constant           = prm.get_double("Time step bound constant");
      sign_flip_limit                    = prm.get_double("Sign-flip eigenvalue limit");
      time_step_from_bound               = prm.get("Time step choice") == "from bound";
      time_step_safety_factor            = prm.get_double("Time step safety factor");
      allow_unstable_time_step           = prm.get_bool("Allow unstable time step");
      check_power_identity               = prm.get_bool("Check power identity");
    }
    prm.leave_subsection();
  }
} // namespace ifem
