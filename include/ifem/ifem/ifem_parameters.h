#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ifem/fluid/added_operator.h>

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

    static void
    declare_parameters(ParameterHandler &prm);
    void
    parse_parameters(ParameterHandler &prm);

    Scheme scheme = Scheme::explicit_force;
    /** How the fluid solves its system with the semi-implicit coupling's operator. */
    fluid::AddedOperatorSolve semi_implicit_solve;
    /** Subtract the artificial fluid's viscous stress inside the solid (Eq. 23a). */
    bool artificial_fluid_viscous_stress = false;
    /** Tether springs on the nodes of Solid/Fixed boundary ids: k_I = m_I omega^2. */
    double tether_frequency = 0;
    /** c_I = 2 zeta omega m_I. */
    double tether_damping_ratio = 1;
    /** C of the explicit-coupling bound dt < C h_s sqrt(rho_s / M) (Remark v). */
    double time_step_bound_constant = 0.5;
    /** Compute sum_I F_I . v_I and b . v every step (the power identity). */
    bool check_power_identity = false;
  };
} // namespace ifem
