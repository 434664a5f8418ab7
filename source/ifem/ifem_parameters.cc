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
    const NamedValues<lac::SemiImplicitPath> semi_implicit_solvers = {
      {"capacitance", lac::SemiImplicitPath::capacitance},
      {"gmres", lac::SemiImplicitPath::gmres},
      {"by cost", lac::SemiImplicitPath::by_cost}};
    const NamedValues<bool> time_step_choices = {{"given", false}, {"from bound", true}};
    const NamedValues<IFEMParameters::InertiaMass> inertia_masses = {
      {"automatic", IFEMParameters::InertiaMass::automatic},
      {"lumped", IFEMParameters::InertiaMass::lumped},
      {"consistent", IFEMParameters::InertiaMass::consistent}};
  } // namespace



  void
  IFEMParameters::add_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("IFEM");
    {
      schemes.add_parameter(
        prm,
        "Coupling scheme",
        scheme,
        "explicit: the paper's Section 2.6, the interaction force of a step computed from the "
        "state at its start; stable only within the bounds the start-up report prints "
        "(doc/stability.md). semi-implicit: the solid moves with the step's new fluid "
        "velocity, x^{n+1} = x^n "
        "+ dt Phi v^{n+1}, and its force is linearised about x^n, so the fluid's matrix gains "
        "Phi^T ((1 - rho/rho_s) M / dt + dt K) Phi (M the lumped mass, K the tangent "
        "stiffness, and the tethers' springs and dampers): stable at the fluid's own time "
        "step for stiff solids (doc/ifem.md). Needs Fluid/Linear solver = direct; runs on "
        "any number of MPI ranks (the solid and its dense capacitance work stay on every "
        "rank and on rank 0).");
      semi_implicit_solvers.add_parameter(
        prm,
        "Semi-implicit solver",
        semi_implicit_solve.path,
        "How the fluid's system with the semi-implicit coupling's term Phi^T C Phi is solved. "
        "capacitance: exactly, with the fluid's own factorisation, through a dense "
        "capacitance matrix (see 'Capacitance space'; J^{-1} on the fluid DoFs the kernels "
        "reach is computed once, as selected entries of the inverse by MUMPS): two "
        "back-substitutions and one dense "
        "LU per step, whatever the stiffness; for steps whose fluid matrix is new (the first "
        "two of BDF2) GMRES is "
        "used. gmres: GMRES preconditioned by a factorisation of the whole matrix, renewed as "
        "'Refactorisation iterations' says (cheap only while the solid hardly moves). by "
        "cost: each of the two in turn for a trial of 'Solver trial steps' steps (the step "
        "after a change of path, which pays for setting the path up, not counted; a trial "
        "that is clearly dearer than the other path ends early), then the one with the "
        "lower measured wall time per step for at least ten trials' length, longer the more "
        "the two differ, then a trial of the other again (doc/ifem.md); the answers agree "
        "to the GMRES tolerance.");
      prm.add_parameter("Solver trial steps",
                        semi_implicit_solve.trial_steps,
                        "With 'Semi-implicit solver = by cost': the steps of a trial whose "
                        "mean wall time is a path's measured cost.",
                        Patterns::Integer(1));
      capacitance_spaces.add_parameter(
        prm,
        "Capacitance space",
        semi_implicit_solve.capacitance_space,
        "Where the capacitance solver forms its dense matrix: solid points, I + S C of size "
        "dim x solid nodes; fluid band, I + W G of size the number of fluid velocity DoFs "
        "the kernels reach (W = Phi^T C Phi and G = J^{-1} on them), which does not grow "
        "when the solid is refined or of higher degree; automatic: the one with fewer "
        "estimated flops (doc/ifem.md). Both give the same solution to round-off.");
      prm.add_parameter("Semi-implicit tolerance",
                        semi_implicit_solve.relative_tolerance,
                        "Relative tolerance of the GMRES solve of the fluid's system with the "
                        "semi-implicit coupling (preconditioned by a factorisation of the same "
                        "system at an earlier step): the residual must fall below it times "
                        "the norm of the system's left-hand side at the step's start, "
                        "||(J + L) x||, a scale that does not vanish as the flow settles.",
                        Patterns::Double(0));
      prm.add_parameter("Refactorisation iterations",
                        semi_implicit_solve.refactorisation_iterations,
                        "The semi-implicit coupling factorises the fluid's matrix with the "
                        "solid's term again when a GMRES solve needed more than this many "
                        "iterations (the solid has moved or stiffened since the last "
                        "factorisation). 0: automatic, when the iterations beyond those of "
                        "the first solve after the last factorisation have cost as much "
                        "wall time as that factorisation (the iteration counts then depend "
                        "on the machine's timing; set a number for reproducible counts).",
                        Patterns::Integer(0));
      prm.add_parameter("Max semi-implicit iterations",
                        semi_implicit_solve.max_iterations,
                        "GMRES iterations of one solve before the factorisation is renewed "
                        "(and, right after a renewal, before the run stops).",
                        Patterns::Integer(1));
      prm.add_parameter(
        "Point mass inverse terms",
        point_mass_inverse_terms,
        "With Coupling/Points = quadrature and the semi-implicit coupling (its gmres "
        "path): the added operator Phi^T R^T C R Phi, R = M^-1 N^T W the points' L2 "
        "projection onto the nodes, is applied exactly, but its factored form has the dense "
        "M^-1. The preconditioner's factorisation takes instead the first terms of M^-1 = "
        "sum_i (I - M_L^-1 M)^i M_L^-1 (M_L the lumped M): this many after the first; 0: "
        "M_L^-1 alone. More terms: fewer GMRES iterations, but wider rows of the "
        "preconditioner's added operator and many more entries to factorise: on "
        "Turek-Hron's Q2 flag 1.7e7 at 0, 6.3e7 at 1, 2.2e8 at 3 (doc/ifem.md).",
        Patterns::Integer(0, 20));
      prm.add_parameter(
        "Tangent update tolerance",
        tangent_update_tolerance,
        "The semi-implicit coupling's tangent stiffness K (in Phi^T (... + dt K) Phi) is "
        "kept from step to step while the solid's strain has changed by less than this "
        "since K was computed: the largest over the solid's cells of the spread of the "
        "displacement change over the cell's nodes, per component, divided by the cell's "
        "reference diameter (a rigid translation does not count; a rotation by theta counts "
        "about theta). 0: a new K every step. The internal force is evaluated at every "
        "step's displacement either way: only the implicit part dt K v^{n+1} lags "
        "(doc/ifem.md has its measured effect on the answer). A checkpoint keeps the "
        "displacement K belongs to, so a restart continues with the same K.",
        Patterns::Double(0));
      inertia_masses.add_parameter(
        prm,
        "Inertia mass",
        inertia_mass,
        "The mass matrix of the solid's excess inertia -(1 - rho/rho_s) rho_s (a - g) in the "
        "interaction force (Eq. 23a). lumped: the nodes' masses m_I (the paper's). "
        "consistent: the mass matrix M = N^T W N of the coupling points, so that what is "
        "spread is the inertia of the points themselves, -(rho_s - rho) w_p (a_p - g); needs "
        "Coupling/Points = quadrature. Through the points' L2 projection the lumped masses "
        "overstate the excess inertia of the solid's short modes (the explicit coupling's "
        "sign-flip eigenvalue of the paper's disk at 80 cells: 2.22 lumped, 0.98 "
        "consistent; doc/ifem.md). Gravity's load and a rigid motion's inertia are the same "
        "either way. automatic: consistent with Points = quadrature, lumped with nodes.");
      prm.add_parameter(
        "Artificial fluid viscous stress",
        artificial_fluid_viscous_stress,
        "Subtract the viscous stress of the artificial fluid inside the solid from the "
        "interaction force (the -sigma_ij,j term of Eq. 23a, pressure excluded), computed "
        "from the solid's interpolated velocity. false leaves the fluid's viscosity acting "
        "inside the solid in addition to its elasticity (negligible when the solid's stress "
        "dominates, as for the paper's disk and leaflet). The term is explicit and "
        "anti-diffusive: see doc/ifem.md before switching it on.");
      prm.add_parameter(
        "Tether frequency",
        tether_frequency,
        "The nodes on 'Solid/Fixed boundary ids' are held at their reference positions by "
        "tether springs (as the paper's leaflet is): F_I += -k_I (x_I - X_I) - c_I v_I with "
        "k_I = m_I omega^2 and c_I = 2 zeta omega m_I (m_I the node's lumped mass), so that "
        "omega [rad/s] and zeta below do not depend on the mesh. With the explicit coupling "
        "the tethers are explicit: omega dt must stay below the bound the start-up report "
        "prints (the semi-implicit coupling takes them implicitly). Required (> 0) when "
        "fixed boundary ids are given.",
        Patterns::Double(0));
      prm.add_parameter("Tether damping ratio",
                        tether_damping_ratio,
                        "zeta of the tether springs (1: critically damped).",
                        Patterns::Double(0));
      prm.add_parameter(
        "Time step bound constant",
        time_step_bound_constant,
        "C of the explicit coupling's elastic time-step bound dt < C (a/2)^2 h_f "
        "sqrt(rho / M): h_f the smallest fluid velocity-node spacing, a the kernel's support "
        "half-width in those spacings (the RKPM dilation), rho the fluid's density, M the "
        "solid's p-wave modulus. Calibrated with backward Euler in the fluid on the "
        "stability map of doc/stability.md (measured / predicted 1.0 ... 1.4).",
        Patterns::Double(0));
      prm.add_parameter(
        "Sign-flip eigenvalue limit",
        sign_flip_limit,
        "The explicit coupling is unstable at the given time step when the largest "
        "eigenvalue lambda of Phi^T G Phi w = lambda (c rho M + dt mu A / 2) w, on "
        "divergence-free fluid velocities w, exceeds this limit: G = M_e + dt^2 K / 4 (the "
        "solid's excess masses (1 - rho/rho_s) m_I, or that times the consistent mass "
        "matrix with 'Inertia mass', and tangent stiffness, at its points), "
        "M and A the fluid's mass matrix and Laplacian, c = 1 with backward Euler and 2 with "
        "BDF2. At lambda = 1 the fluid's step has the root z = -1 (a mode that flips sign "
        "every step). Theory gives 1; the stability map agrees to within 1 % "
        "(doc/stability.md, contrib/bench/excess_inertia_check.py).",
        Patterns::Double(0));
      time_step_choices.add_parameter(
        prm,
        "Time step choice",
        time_step_from_bound,
        "given: Time/Time step. from bound (explicit coupling only): the time step is the "
        "safety factor times the estimated bound, and Time/Time step is not used.");
      prm.add_parameter("Time step safety factor",
                        time_step_safety_factor,
                        "The fraction of the estimated bound that 'Time step choice = from "
                        "bound' takes.",
                        Patterns::Double(0, 1));
      prm.add_parameter(
        "Allow unstable time step",
        allow_unstable_time_step,
        "false: with the explicit coupling, a sign-flip eigenvalue above its limit or a "
        "time step above the tethers' bound is an input error. true: the start-up report "
        "only warns, and the run goes on (for studies of the instability).");
      prm.add_parameter("Check power identity",
                        check_power_identity,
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



} // namespace ifem
