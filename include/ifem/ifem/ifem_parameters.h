#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ifem/lac/added_operator.h>

namespace ifem
{
  using namespace dealii;

  /**
   * How the IFEM solver couples the fluid and the solid (subsection "IFEM"): which terms of
   * the interaction force (Eq. 23a) it computes, how the solid's fixed points are held
   * (tether springs, as the paper's leaflet), and what it checks and reports.
   */
  struct IFEMParameters
  {
    /** How the interaction force of a step depends on the step's new velocity. */
    enum class Scheme
    {
      explicit_force, ///< the paper's Section 2.6: F from the state at the step's start
      semi_implicit   ///< F linearised about the start, taken at the new velocity
    };

    /** Which mass matrix carries the solid's excess inertia in the interaction force. */
    enum class InertiaMass
    {
      automatic, ///< consistent with quadrature coupling points, lumped with the nodes
      lumped,    ///< the nodes' lumped masses m_I (the paper's)
      consistent ///< the coupling points' mass matrix: the inertia of the points themselves
    };

    /** Declares the entries of "IFEM", each bound to its member. */
    void
    add_parameters(ParameterHandler &prm);

    Scheme scheme = Scheme::explicit_force;
    /** How the fluid solves its system with the semi-implicit coupling's operator. */
    lac::AddedOperatorSolve semi_implicit_solve;
    /**
     * Gauss points, semi-implicit: the terms of the series for the points' M^-1 beyond
     * M_L^-1 in the preconditioner's form of the added operator (ImmersedSolidOperator).
     */
    unsigned int point_mass_inverse_terms = 0;
    /** Which mass matrix carries the excess inertia (Inertia mass). */
    InertiaMass inertia_mass = InertiaMass::automatic;
    /** Subtract the artificial fluid's viscous stress inside the solid (Eq. 23a). */
    bool artificial_fluid_viscous_stress = false;
    /** Tether springs on the nodes of Solid/Fixed boundary ids: k_I = m_I omega^2. */
    double tether_frequency = 0;
    /** c_I = 2 zeta omega m_I. */
    double tether_damping_ratio = 1;
    /** C of the explicit coupling's bound dt < C (a/2)^2 h_f sqrt(rho / M). */
    double time_step_bound_constant = 1.6;
    /** The explicit coupling's limit of the sign-flip eigenvalue (SignFlipEigenvalue). */
    double sign_flip_limit = 1;
    /** Take dt = safety factor * bound instead of Time/Time step. */
    bool   time_step_from_bound    = false;
    double time_step_safety_factor = 0.5;
    /** Run the explicit coupling above its bounds, with a warning instead of an error. */
    bool allow_unstable_time_step = false;
    /**
     * The semi-implicit coupling keeps its tangent stiffness while the solid's strain has
     * changed by less than this since it was computed (IFEMSolver::strain_change()); 0: a
     * new tangent every step.
     */
    double tangent_update_tolerance = 0;
    /** Compute sum_I F_I . v_I and b . v every step (the power identity). */
    bool check_power_identity = false;
  };
} // namespace ifem
