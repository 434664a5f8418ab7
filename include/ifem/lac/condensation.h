#pragma once

#include <deal.II/base/index_set.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <ifem/lac/added_operator.h>

namespace ifem
{
  namespace lac
  {
    using namespace dealii;

    /**
     * Adds @p factor times the owned entries of @p b to @p dst condensed with the homogeneous
     * @p constraints, as distribute_local_to_global() treats a cell's right-hand side: a
     * constrained DoF's share goes to the DoFs of its constraint line with their weights (a
     * hanging node's to its masters), and that of a DoF constrained to zero (Dirichlet) is
     * dropped. Then b . v is the same for every v that satisfies the constraints. @p dst
     * needs a compress(add) afterwards (the targets may be owned by another rank).
     */
    void
    add_condensed(const AffineConstraints<double>     &constraints,
                  const IndexSet                      &owned,
                  const TrilinosWrappers::MPI::Vector &b,
                  const double                         factor,
                  TrilinosWrappers::MPI::Vector       &dst);

    /**
     * Collective: the rows @p P (the same on every rank, columns fluid DoFs) with their
     * columns condensed by the homogeneous @p constraints, as add_condensed() treats a
     * vector: a hanging node's weight goes to its masters, a Dirichlet DoF's is dropped.
     * Then P_c v = P v for every v that satisfies the constraints, and P_c^T y is the
     * condensed P^T y. Each rank condenses the entries of the DoFs it owns (@p owned), whose
     * constraints it knows, and the result is gathered on every rank; each row holds its
     * DoFs in increasing order, once each.
     */
    SparseRows
    condense_rows(const SparseRows                &P,
                  const AffineConstraints<double> &constraints,
                  const IndexSet                  &owned,
                  const MPI_Comm                   comm);
  } // namespace lac
} // namespace ifem
