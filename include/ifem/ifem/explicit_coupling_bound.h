#pragma once

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <ifem/coupling/coupling_operator.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/ifem/sign_flip_eigenvalue.h>
#include <ifem/solid/lagrangian_solid.h>

#include <limits>

namespace ifem
{
  using namespace dealii;

  /**
   * The start-up estimates of where the explicit coupling (the paper's Section 2.6) is
   * stable (doc/stability.md):
   *
   * - the sign-flip eigenvalue lambda at the run's time step (SignFlipEigenvalue, with
   *   G = M_e + dt^2 K / 4): above 1 the mode that flips sign every step grows. It holds
   *   the excess inertia and the elasticity together and predicts the measured stability
   *   map; it is what the guard judges by. Its two parts (G = M_e alone: the excess
   *   inertia, which a smaller time step does not cure; G = dt^2 K / 4 alone: the
   *   elasticity, which it does) tell which way out there is;
   * - the elastic time-step bound dt < C (a/2)^2 h_f sqrt(rho / M): h_f the smallest fluid
   *   velocity-node spacing, a the kernel's support half-width in those spacings, rho the
   *   fluid's density and M the solid's p-wave modulus, calibrated on the stability map
   *   (C = 1.6). A closed formula for the step that IFEM/Time step choice = from bound
   *   takes (times a safety factor);
   * - the spread excess density rho_e(x_J) = sum_I phi_J(x_I) (1 - rho/rho_s) m_I / V_J
   *   (V_J = integral of the velocity shape function J), max over the free fluid nodes:
   *   reported only. It depends on how the solid's points sample the kernel (the FE
   *   kernel's vertex nodes have small V_J) and leaves out viscosity and incompressibility,
   *   which is why it misjudged runs as a limit;
   * - the tethers of the solid's fixed nodes, whose springs are not in K, have their own
   *   bound, 2 / omega (sqrt(1 + zeta^2) - zeta).
   */
  struct ExplicitCouplingBound
  {
    double fluid_spacing = 0; ///< h_f, the smallest fluid velocity-node spacing
    double half_width    = 0; ///< a, the kernel's support half-width in units of h_f
    double elastic       = std::numeric_limits<double>::infinity(); ///< the elastic bound
    double tether        = std::numeric_limits<double>::infinity(); ///< the tethers' bound
    double excess_density_ratio = 0;    ///< max_J rho_e(x_J) / rho, over free fluid nodes
    SignFlipEstimate sign_flip;         ///< lambda at the run's time step (G = M_e + dt^2 K/4)
    SignFlipEstimate sign_flip_inertia; ///< the same with G = M_e (when lambda is too large)
    SignFlipEstimate sign_flip_elastic; ///< the same with G = dt^2 K / 4 (ditto)
    double           sign_flip_limit = 1; ///< stable while lambda is below it

    /** The smaller of the two time-step bounds. */
    double
    time_step() const
    {
      return std::min(elastic, tether);
    }

    /** Whether the sign-flip mode is stable at the time step it was estimated for. */
    bool
    sign_flip_stable() const
    {
      return sign_flip.ratio < sign_flip_limit;
    }
  };



  /**
   * The bounds of ExplicitCouplingBound for the fluid @p fluid (smallest velocity-node
   * spacing @p fluid_spacing, density @p rho), the solid @p solid with lumped nodal masses
   * @p lumped_mass (per solid DoF) and the kernel's support half-width @p half_width (in
   * fluid node spacings), with the constant @p elastic_constant (C). @p boundary_marks is
   * positive on the velocity DoFs of the fluid's boundary, which the excess density leaves out;
   * it must be readable at the DoFs of the coupling's nodes (ghosted over
   * FluidNodes::relevant_dofs()). Collective.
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
                                   const double                           elastic_constant);

  /**
   * The solid points' excess masses (1 - rho/rho_s) m_I, entry dim I + c (the coupling's
   * ordering), from the lumped nodal masses @p lumped_mass (per solid DoF).
   */
  template <int dim>
  Vector<double>
  excess_masses(const solid::LagrangianSolid<dim> &solid,
                const Vector<double>              &lumped_mass,
                const double                       rho);

  /**
   * The solid-side operator G = w_m M_e + w_k K of SignFlipEigenvalue over the solid points
   * (entry dim I + c; w_m = @p mass_weight, w_k = @p stiffness_weight, dt^2 / 4 for the
   * explicit coupling): M_e = diag of the positive excess masses (1 - rho/rho_s) m_I
   * (@p lumped_mass per solid DoF; a solid lighter than the fluid has negative ones, whose
   * explicit force does not drive the mode that flips sign), K the solid's tangent
   * stiffness @p stiffness (per solid DoF, as LagrangianSolid::tangent_stiffness()), which
   * must outlive the returned operator. With @p consistent_mass, M_e is instead
   * max(1 - rho/rho_s, 0) rho_s M with the mass matrix M of those coupling points (the
   * inertia evaluated at the points); the map must outlive the operator too.
   */
  template <int dim>
  SolidOperator
  solid_mode_operator(const solid::LagrangianSolid<dim> &solid,
                      const Vector<double>              &lumped_mass,
                      const double                       rho,
                      const double                       mass_weight,
                      const double                       stiffness_weight,
                      const SparseMatrix<double>        &stiffness,
                      const coupling::PointMap<dim>     *consistent_mass = nullptr);
} // namespace ifem
