#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <ifem/ifem/sign_flip_eigenvalue.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace ifem
{
  namespace
  {
    /** S = c rho M + (dt mu / 2) A with the divergence constraint, on the fluid's DoFs. */
    template <int dim>
    void
    assemble_mode_operator(const fluid::NavierStokes<dim> &fluid,
                           const double                    mass_factor,
                           const double                    stiffness_factor,
                           TrilinosWrappers::SparseMatrix &matrix)
    {
      const auto    &dof_handler = fluid.get_dof_handler();
      const auto    &fe          = fluid.get_fe();
      const auto    &constraints = fluid.homogeneous_constraints();
      const MPI_Comm comm        = dof_handler.get_communicator();

      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
      TrilinosWrappers::SparsityPattern sparsity(fluid.locally_owned_dofs_set(),
                                                 fluid.locally_owned_dofs_set(),
                                                 relevant,
                                                 comm);
      DoFTools::make_sparsity_pattern(
        dof_handler, sparsity, constraints, false, Utilities::MPI::this_mpi_process(comm));
      sparsity.compress();
      matrix.reinit(sparsity);

      const QGauss<dim>                    quadrature(fe.base_element(0).degree + 1);
      FEValues<dim>                        fe_values(fluid.get_mapping(),
                              fe,
                              quadrature,
                              update_values | update_gradients | update_JxW_values);
      const unsigned int                   n = fe.n_dofs_per_cell();
      FullMatrix<double>                   cell_matrix(n, n);
      std::vector<types::global_dof_index> dofs(n);
      std::vector<unsigned int>            component(n);
      for (unsigned int k = 0; k < n; ++k)
        component[k] = fe.system_to_component_index(k).first;

      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell_matrix = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                const double JxW = fe_values.JxW(q);
                for (unsigned int i = 0; i < n; ++i)
                  {
                    const unsigned int ci    = component[i];
                    const double       phi_i = fe_values.shape_value(i, q);
                    const auto         gi    = fe_values.shape_grad(i, q);
                    for (unsigned int j = 0; j < n; ++j)
                      {
                        const unsigned int cj    = component[j];
                        const double       phi_j = fe_values.shape_value(j, q);
                        const auto         gj    = fe_values.shape_grad(j, q);
                        double             value = 0;
                        if (ci < dim && cj == ci)
                          value = mass_factor * phi_i * phi_j + stiffness_factor * (gi * gj);
                        else if (ci < dim && cj == dim)
                          value = -gi[ci] * phi_j; // -(div v, q)
                        else if (ci == dim && cj < dim)
                          value = -phi_i * gj[cj];
                        cell_matrix(i, j) += value * JxW;
                      }
                  }
              }
            cell->get_dof_indices(dofs);
            constraints.distribute_local_to_global(cell_matrix, dofs, matrix);
          }
      matrix.compress(VectorOperation::add);
    }
  } // namespace



  template <int dim>
  SignFlipEigenvalue<dim>::SignFlipEigenvalue(const fluid::NavierStokes<dim>        &fluid,
                                              const coupling::CouplingOperator<dim> &coupling,
                                              const double                           rho,
                                              const double                           mu,
                                              const double                           dt,
                                              const bool                             bdf2,
                                              const std::string &direct_solver_package)
    : fluid(fluid)
    , coupling(coupling)
    , solver(direct_solver_package, lac::MumpsFactorisation::ordering_for(dim))
  {
    assemble_mode_operator(fluid, (bdf2 ? 2. : 1.) * rho, 0.5 * dt * mu, matrix);
    solver.factorise(matrix, "the start-up guard's fluid operator");
    const IndexSet owned = fluid.locally_owned_dofs_set();
    const MPI_Comm comm  = fluid.get_dof_handler().get_communicator();
    spread.reinit(owned, comm);
    rhs.reinit(owned, comm);
    solution.reinit(owned, comm);
  }



  template <int dim>
  void
  SignFlipEigenvalue<dim>::apply(const Vector<double> &f, Vector<double> &result) const
  {
    // spread, condense like the fluid's nodal force, solve, distribute, interpolate
    spread = 0;
    coupling.spread(f, spread);
    spread.compress(VectorOperation::add);
    rhs = 0;
    fluid.add_condensed(spread, 1., rhs);
    rhs.compress(VectorOperation::add);
    solver.solve(solution, rhs);
    fluid.homogeneous_constraints().distribute(solution);
    coupling.interpolate(solution, result);
  }



  template <int dim>
  SignFlipEstimate
  SignFlipEigenvalue<dim>::largest(const SolidOperator &G,
                                   const unsigned int   max_iterations,
                                   const double         tolerance) const
  {
    SignFlipEstimate   estimate;
    const unsigned int N = dim * coupling.n_points();
    Vector<double>     q(N), Gq(N), w(N), Gw(N);

    // the start: a reproducible random vector (the same on every rank: the solid is
    // replicated), so that every mode is in it; normalised in the G inner product
    std::mt19937                           random(12345);
    std::uniform_real_distribution<double> uniform(-1, 1);
    for (unsigned int i = 0; i < N; ++i)
      q[i] = uniform(random);
    G(q, Gq);
    const double start_norm = q * Gq;
    if (!(start_norm > 0))
      return estimate; // G vanishes (no excess mass, no stiffness): nothing to estimate
    q /= std::sqrt(start_norm);
    Gq /= std::sqrt(start_norm);

    // Lanczos for P G, self-adjoint in the G inner product <x, y> = x^T G y, with full
    // reorthogonalisation (G x kept alongside every basis vector x)
    const unsigned int          min_iterations = 10;
    std::vector<Vector<double>> basis, G_basis;
    std::vector<double>         alpha, beta;
    for (unsigned int k = 0; k < std::min(max_iterations, N); ++k)
      {
        basis.push_back(q);
        G_basis.push_back(Gq);
        apply(Gq, w);
        alpha.push_back(w * Gq);
        for (unsigned int pass = 0; pass < 2; ++pass)
          for (unsigned int j = 0; j < basis.size(); ++j)
            w.add(-(w * G_basis[j]), basis[j]);
        G(w, Gw);
        const double norm = std::sqrt(std::max(w * Gw, 0.));

        // the largest Ritz value of the tridiagonal matrix, and its residual
        // beta_m |y_m| (y the Ritz vector's coefficients): an eigenvalue of P G lies
        // within it
        const unsigned int       m = alpha.size();
        LAPACKFullMatrix<double> T(m, m);
        for (unsigned int i = 0; i < m; ++i)
          {
            T(i, i) = alpha[i];
            if (i + 1 < m)
              T(i, i + 1) = T(i + 1, i) = beta[i];
          }
        Vector<double>     ritz_values;
        FullMatrix<double> ritz_vectors;
        T.compute_eigenvalues_symmetric(-std::numeric_limits<double>::max(),
                                        std::numeric_limits<double>::max(),
                                        0,
                                        ritz_values,
                                        ritz_vectors);
        unsigned int top = 0;
        for (unsigned int i = 1; i < ritz_values.size(); ++i)
          if (ritz_values[i] > ritz_values[top])
            top = i;
        const double largest = ritz_values.size() > 0 ? ritz_values[top] : 0.;
        const double residual =
          ritz_values.size() > 0 ? norm * std::abs(ritz_vectors(m - 1, top)) : 0.;
        estimate.ratio      = largest;
        estimate.iterations = m;
        estimate.residual   = residual / std::max(std::abs(largest), 1e-300);
        if ((m >= min_iterations && estimate.residual < tolerance) ||
            norm <= 1e-12 * std::abs(largest))
          break;
        beta.push_back(norm);
        q = w;
        q /= norm;
        Gq = Gw;
        Gq /= norm;
      }
    return estimate;
  }



  template class SignFlipEigenvalue<2>;
  template class SignFlipEigenvalue<3>;
} // namespace ifem
