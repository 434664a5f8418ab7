#pragma once

#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <ifem/coupling/coupling_operator.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/solid/lagrangian_solid.h>

#include <limits>

namespace ifem
{
  using namespace dealii;

  /**
   * The start-up estimate of where the explicit coupling (the paper's Section 2.6) is
   * stable, calibrated against the measured stability map of doc/stability.md. Two limits:
   *
   * - the elastic time-step bound dt < C (a/2)^2 h_f sqrt(rho / M): h_f the smallest fluid
   *   velocity-node spacing, a the kernel's support half-width in those spacings (the RKPM
   *   dilation), rho the fluid's density and M the solid's p-wave modulus. The fluid's
   *   density, not the solid's: the fluid carries the solid's elastic force, and the
   *   kernel passes no solid mode shorter than its support, so neither h_s nor rho_s enters;
   * - the excess-density limit, which no time step cures: the spread excess mass
   *   rho_e(x_J) = sum_I phi_J(x_I) (1 - rho/rho_s) m_I / V_J (V_J = integral of the
   *   velocity shape function J) must stay below a limit times rho, since the explicit
   *   force -(1 - rho/rho_s) m a, with a from the last two velocities, feeds the fluid node's
   *   acceleration back with that ratio. For a solid thicker than the kernel's support
   *   rho_e = rho_s - rho inside it; for a thinner one, less.
   *
   * The tethers of the solid's fixed nodes add their own bound, 2 / omega (sqrt(1 + zeta^2)
   * - zeta).
   */
  struct ExplicitCouplingBound
  {
    double fluid_spacing = 0; ///< h_f, the smallest fluid velocity-node spacing
    double half_width    = 0; ///< a, the kernel's support half-width in units of h_f
    double elastic       = std::numeric_limits<double>::infinity(); ///< the elastic bound
    double tether        = std::numeric_limits<double>::infinity(); ///< the tethers' bound
    double excess_density_ratio = 0; ///< max_J rho_e(x_J) / rho, over free fluid nodes
    double excess_density_limit = 0; ///< its limit for the fluid's time scheme

    /** The smaller of the two time-step bounds. */
    double
    time_step() const
    {
      return std::min(elastic, tether);
    }

    /** Whether the excess density stays below its limit. */
    bool
    excess_density_stable() const
    {
      return excess_density_ratio < excess_density_limit;
    }
  };



  /**
   * The bounds of ExplicitCouplingBound for the fluid @p fluid (smallest velocity-node
   * spacing @p fluid_spacing, density @p rho), the solid @p solid with lumped nodal masses
   * @p lumped_mass (per solid DoF) and the kernel's support half-width @p half_width (in
   * fluid node spacings), with the constants @p elastic_constant (C) and
   * @p excess_density_limit. @p boundary_marks is positive on the velocity DoFs of the
   * fluid's boundary, which the excess density leaves out; it must be readable at the DoFs
   * of the coupling's nodes (ghosted over FluidNodes::relevant_dofs()). Collective.
   */
  template <int dim>
  ExplicitCouplingBound
  estimate_explicit_coupling_bound(const fluid::NavierStokes<dim>        &fluid,
                                   const double                           fluid_spacing,
                                   const double                           rho,
                                   const solid::LagrangianSolid<dim>     &solid,
                                   const Vector<double>                  &lumped_mass,
                                   const coupling::CouplingOperator<dim> &coupling,
                                   const TrilinosWrappers::MPI::Vector   &boundary_marks,
                                   const double                           half_width,
                                   const double                           elastic_constant,
                                   const double                           excess_density_limit);
} // namespace ifem
