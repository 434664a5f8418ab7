#pragma once

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <ifem/coupling/coupling_operator.h>
#include <ifem/lac/added_operator.h>
#include <ifem/solid/lagrangian_solid.h>

#include <vector>

namespace ifem
{
  /**
   * The immersed solid's linearised response to the fluid's velocity, as the semi-implicit
   * IFEM coupling adds it to the fluid's momentum equation (doc/ifem.md):
   *
   *   L = Phi^T C Phi,   C = dt K + diag(d),
   *
   * Phi the coupling's current interpolation map (solid points = the solid's nodes), K the
   * solid's tangent stiffness at the step's start and d the excess inertia
   * (1 - rho/rho_s) m / dt plus the tethers' k dt + c. The interaction force of the step is
   * then F = F_rem - C Phi v^{n+1}, and L v^{n+1} is minus its spread part.
   *
   * C is held in the coupling's point numbering (dim * node + component); solid DoF vectors
   * are mapped to it.
   *
   * With Gauss points as the coupling points (Coupling/Points = quadrature) the coupling's
   * interpolation and spreading already include the points' map (PointMap: the velocity
   * projected onto the nodes, the force onto the points), so Phi above is R Phi_p with
   * R = M^-1 N^T W, and vmult_add() applies L exactly. Its factored form would have the
   * dense M^-1; factor_rows() gives instead the rows of S N^T W Phi_p, S the first terms of
   * M^-1 = sum_i E^i M_L^-1 (E = I - M_L^-1 M, M_L the lumped M), so that P^T C P is a
   * sparse approximation of L, which only preconditions (the GMRES path; the capacitance
   * path would solve with it, and is refused). The factored form is P = Phi (row dim * I + c:
   * point I's weights on the c-components of the fluid nodes) and the middle matrix C. The
   * solid is replicated: each rank holds C whole, and the rows of Phi, which the rank owning a
   * point's particle computes, are gathered on every rank when they are asked for.
   */
  template <int dim>
  class ImmersedSolidOperator : public lac::AddedOperator
  {
  public:
    /**
     * Both objects must outlive this one. With Gauss points, factor_rows() takes
     * @p mass_inverse_terms terms of the series for M^-1 beyond M_L^-1.
     */
    ImmersedSolidOperator(const coupling::CouplingOperator<dim> &coupling,
                          const solid::LagrangianSolid<dim>     &solid,
                          const unsigned int                     mass_inverse_terms = 0);

    /**
     * C = dt K + diag(@p diagonal) + @p mass_factor M, K and @p diagonal per solid DoF, M
     * the coupling's Gauss points' mass matrix (PointMap::mass_matrix(), in each
     * component; only with Gauss points).
     */
    void
    set(const SparseMatrix<double> &K,
        const double                dt,
        const Vector<double>       &diagonal,
        const double                mass_factor = 0);

    /** @p z = C @p y, point vectors. */
    void
    vmult_points(Vector<double> &z, const Vector<double> &y) const;

    /** dst += Phi^T C Phi src. */
    void
    vmult_add(VectorType &dst, const VectorType &src) const override;

    unsigned int
    n_factor_rows() const override
    {
      return dof_to_point.size();
    }

    /** Collective: all rows of Phi, from the ranks that own the points' particles. */
    void
    factor_rows(lac::SparseRows &P) const override;

    const SparseMatrix<double> &
    middle_matrix() const override
    {
      return C;
    }

    /** Point vector (dim * node + component) to solid DoF vector, and back. */
    void
    points_to_dofs(const Vector<double> &points, Vector<double> &dofs) const;
    void
    dofs_to_points(const Vector<double> &dofs, Vector<double> &points) const;

  private:
    const coupling::CouplingOperator<dim> &coupling;
    const unsigned int                     mass_inverse_terms;
    std::vector<types::global_dof_index>   point_to_dof;
    std::vector<unsigned int>              dof_to_point;
    SparsityPattern                        point_sparsity;
    SparseMatrix<double>                   C; ///< point numbering
    mutable Vector<double>                 y_points, z_points;
  };
} // namespace ifem
