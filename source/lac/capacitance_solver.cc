#include <deal.II/lac/lapack_full_matrix.h>

#include <Amesos.h>

#include <ifem/base/input_error.h>
#include <ifem/lac/capacitance_solver.h>

namespace ifem
{
  namespace lac
  {
    CapacitanceSolver::CapacitanceSolver(const AffineConstraints<double> &constraints,
                                         const std::string               &package,
                                         TimerOutput                     &timer)
      : package(package)
      , constraints(constraints)
      , timer(timer)
    {
    }



    CapacitanceSolver::~CapacitanceSolver()
    {
      clear();
    }



    void
    CapacitanceSolver::factorise(const TrilinosWrappers::SparseMatrix &J)
    {
      clear();
      TimerOutput::Scope scope(timer, "fluid: factorise (direct)");
      map     = std::make_unique<Epetra_Map>(J.trilinos_matrix().RowMap());
      problem = std::make_unique<Epetra_LinearProblem>();
      problem->SetOperator(const_cast<Epetra_CrsMatrix *>(&J.trilinos_matrix()));
      Amesos factory;
      AssertThrow(factory.Query(package.c_str()),
                  ExcMessage("the direct solver package " + package + " is not available"));
      solver.reset(factory.Create(package.c_str(), *problem));
      if (solver->SymbolicFactorization() != 0 || solver->NumericFactorization() != 0)
        throw RunAborted("fluid: the " + package +
                         " factorisation of the fluid's matrix (for the capacitance solve) "
                         "failed");
    }



    void
    CapacitanceSolver::back_substitute(Epetra_MultiVector &x, const Epetra_MultiVector &b)
    {
      problem->SetLHS(&x);
      problem->SetRHS(const_cast<Epetra_MultiVector *>(&b));
      if (solver->Solve() != 0)
        throw RunAborted("fluid: a back-substitution with the " + package +
                         " factorisation failed (capacitance solve)");
    }



    void
    CapacitanceSolver::clear()
    {
      solver.reset(); // before the problem it refers to
      problem.reset();
      map.reset();
      column_of_dof.clear();
      column_dofs.clear();
      columns.clear();
      G.reinit(0, 0);
    }



    void
    CapacitanceSolver::solve(const AddedOperator   &L,
                             VectorType            &x,
                             const VectorType      &r,
                             const CapacitanceSpace space)
    {
      Assert(is_factorised(), ExcInternalError());
      const SparseMatrix<double> *C = L.middle_matrix();
      Assert(C != nullptr && C->m() == L.n_factor_rows(), ExcInternalError());

      // P with condensed columns, and the columns of J^{-1} its band needs
      std::vector<std::vector<std::pair<types::global_dof_index, double>>> dof_rows(
        L.n_factor_rows());
      {
        std::vector<types::global_dof_index>                dofs;
        std::vector<double>                                 weights;
        std::unordered_map<types::global_dof_index, double> row;
        for (unsigned int i = 0; i < dof_rows.size(); ++i)
          {
            L.factor_row(i, dofs, weights);
            row.clear();
            for (unsigned int k = 0; k < dofs.size(); ++k)
              if (!constraints.is_constrained(dofs[k]))
                row[dofs[k]] += weights[k];
              else if (const auto *entries = constraints.get_constraint_entries(dofs[k]))
                for (const auto &[master, c] : *entries) // a Dirichlet DoF has none
                  row[master] += c * weights[k];
            dof_rows[i].assign(row.begin(), row.end());
          }
      }
      {
        std::vector<types::global_dof_index> missing;
        for (const auto &row : dof_rows)
          for (const auto &[dof, w] : row)
            if (column_of_dof.find(dof) == column_of_dof.end())
              {
                column_of_dof.emplace(dof, column_dofs.size() + missing.size());
                missing.push_back(dof);
              }
        if (!missing.empty())
          {
            TimerOutput::Scope scope(timer, "fluid: capacitance columns J^-1 e_b");
            // in blocks of right-hand sides (one back-substitution each, BLAS 3)
            constexpr unsigned int block = 128;
            for (unsigned int first = 0; first < missing.size(); first += block)
              {
                const unsigned int m = std::min<unsigned int>(block, missing.size() - first);
                Epetra_MultiVector e(*map, m), z(*map, m);
                for (unsigned int j = 0; j < m; ++j)
                  e.ReplaceGlobalValue(static_cast<int>(missing[first + j]), j, 1.0);
                back_substitute(z, e);
                for (unsigned int j = 0; j < m; ++j)
                  {
                    Vector<double> column(z.GlobalLength());
                    for (int i = 0; i < z.MyLength(); ++i)
                      column[map->GID(i)] = z[j][i];
                    columns.push_back(std::move(column));
                    column_dofs.push_back(missing[first + j]);
                  }
              }
            // G(a, c) = (J^{-1})_{dof a, dof c}: column c of G is column c on the band
            G.reinit(columns.size(), columns.size());
            for (unsigned int c = 0; c < columns.size(); ++c)
              for (unsigned int a = 0; a < columns.size(); ++a)
                G(a, c) = columns[c][column_dofs[a]];
          }
      }

      TimerOutput::Scope scope(timer, "fluid: capacitance solve");
      // P on the columns the points reach now (fewer than those computed once the solid
      // has moved: the band keeps the columns of where it has been), numbered in order
      rows.resize(dof_rows.size());
      active_dofs.clear();
      std::vector<unsigned int> active_columns;
      std::size_t               n_entries = 0;
      {
        std::vector<unsigned int> active_of(columns.size(), numbers::invalid_unsigned_int);
        for (unsigned int i = 0; i < dof_rows.size(); ++i)
          {
            rows[i].clear();
            for (const auto &[dof, w] : dof_rows[i])
              {
                const unsigned int c = column_of_dof[dof];
                if (active_of[c] == numbers::invalid_unsigned_int)
                  {
                    active_of[c] = active_columns.size();
                    active_columns.push_back(c);
                    active_dofs.push_back(dof);
                  }
                rows[i].emplace_back(active_of[c], w);
              }
            n_entries += rows[i].size();
          }
      }
      const unsigned int n_active = active_columns.size();
      G_active.reinit(n_active, n_active);
      for (unsigned int b = 0; b < n_active; ++b)
        for (unsigned int a = 0; a < n_active; ++a)
          G_active(a, b) = G(active_columns[a], active_columns[b]);
      // Estimated work of the two forms (k: entries per row of P, c: of C): the point
      // space's loops for P G^T, S and S C and its LU, against the band's W, its GEMM W G
      // and its LU; the band's BLAS-3 work counted at a third (measured on the leaflets:
      // the estimate then orders the two as their wall times do)
      const double n          = rows.size();
      const double nb         = n_active;
      const double k          = n_entries / std::max(n, 1.);
      const double c          = C->n_nonzero_elements() / std::max(n, 1.);
      const double point_cost = 2. / 3. * n * n * n + n * k * nb + n * n * (k + c);
      const double band_cost  = (2. + 2. / 3.) * nb * nb * nb / 3. + n * k * c * k;
      last_space              = space;
      if (space == CapacitanceSpace::automatic)
        last_space = band_cost < point_cost ? CapacitanceSpace::fluid_band :
                                              CapacitanceSpace::solid_points;
      last_size = last_space == CapacitanceSpace::fluid_band ? n_active : rows.size();

      // z = J^{-1} r; x = z - J^{-1} b with b from the capacitance system
      back_substitute(x.trilinos_vector(), r.trilinos_vector());
      VectorType b(r), z(r);
      b = 0;
      if (last_space == CapacitanceSpace::solid_points)
        solve_in_point_space(*C, x, b);
      else
        solve_in_band_space(*C, x, b);
      b.compress(VectorOperation::add);
      back_substitute(z.trilinos_vector(), b.trilinos_vector());
      x -= z;
    }



    void
    CapacitanceSolver::factorise_capacitance(const char *space)
    {
      try
        {
          capacitance.compute_lu_factorization();
        }
      catch (const std::exception &)
        {
          throw RunAborted(std::string("fluid: the capacitance matrix (in the ") + space +
                           " space, size " + std::to_string(capacitance.m()) +
                           ") is singular: the semi-implicit coupling's solid term Phi^T C "
                           "Phi cannot be solved for (a non-finite or degenerate solid "
                           "tangent?)");
        }
    }



    void
    CapacitanceSolver::solve_in_point_space(const SparseMatrix<double> &C,
                                            const VectorType           &z,
                                            VectorType                 &b)
    {
      const unsigned int n  = rows.size();
      const unsigned int nb = active_dofs.size();

      // TT = P G^T (n x nb): row k = sum over row k of P of w G(:, c)^T
      TT.reinit(n, nb);
      for (unsigned int k = 0; k < n; ++k)
        for (const auto &[c, w] : rows[k])
          {
            const double *g = &G_active(0, c);
            double       *t = &TT(k, 0);
            for (unsigned int a = 0; a < nb; ++a)
              t[a] += w * g[a];
          }
      // S = P G P^T: S(i, k) = sum over row i of P of w TT(k, c)
      S.reinit(n, n);
      for (unsigned int k = 0; k < n; ++k)
        {
          const double *tt_k = &TT(k, 0);
          for (unsigned int i = 0; i < n; ++i)
            {
              double s = 0;
              for (const auto &[c, w] : rows[i])
                s += w * tt_k[c];
              S(i, k) = s;
            }
        }
      // M = I + S C, row by row (C's rows copied to flat arrays once)
      std::vector<unsigned int> c_offsets(n + 1, 0), c_columns;
      std::vector<double>       c_values;
      c_columns.reserve(C.n_nonzero_elements());
      c_values.reserve(C.n_nonzero_elements());
      for (unsigned int k = 0; k < n; ++k)
        {
          for (auto it = C.begin(k); it != C.end(k); ++it)
            {
              c_columns.push_back(it->column());
              c_values.push_back(it->value());
            }
          c_offsets[k + 1] = c_columns.size();
        }
      capacitance.reinit(n, n);
      for (unsigned int i = 0; i < n; ++i)
        {
          const double *s_i = &S(i, 0);
          capacitance(i, i) += 1;
          for (unsigned int k = 0; k < n; ++k)
            if (const double s = s_i[k]; s != 0)
              for (unsigned int e = c_offsets[k]; e < c_offsets[k + 1]; ++e)
                capacitance(i, c_columns[e]) += s * c_values[e];
        }
      factorise_capacitance("solid points'");

      // (I + S C) y = P z, b = P^T C y
      Vector<double> y(n);
      for (unsigned int i = 0; i < n; ++i)
        for (const auto &[c, w] : rows[i])
          y[i] += w * z[active_dofs[c]];
      capacitance.solve(y);
      Vector<double> q(n);
      C.vmult(q, y);
      for (unsigned int i = 0; i < n; ++i)
        for (const auto &[c, w] : rows[i])
          b[active_dofs[c]] += w * q[i];
    }



    void
    CapacitanceSolver::solve_in_band_space(const SparseMatrix<double> &C,
                                           const VectorType           &z,
                                           VectorType                 &b)
    {
      const unsigned int n  = rows.size();
      const unsigned int nb = active_dofs.size();

      // W = P^T C P (nb x nb), row of C by row: t = (C P)(i, :) on the columns it touches
      W.reinit(nb, nb);
      std::vector<double>       t(nb, 0.);
      std::vector<char>         touched(nb, 0);
      std::vector<unsigned int> touched_list;
      for (unsigned int i = 0; i < n; ++i)
        {
          touched_list.clear();
          for (auto it = C.begin(i); it != C.end(i); ++it)
            for (const auto &[c, w] : rows[it->column()])
              {
                if (!touched[c])
                  {
                    touched[c] = 1;
                    touched_list.push_back(c);
                  }
                t[c] += it->value() * w;
              }
          for (const auto &[a, w] : rows[i])
            for (const unsigned int c : touched_list)
              W(a, c) += w * t[c];
          for (const unsigned int c : touched_list)
            {
              t[c]       = 0;
              touched[c] = 0;
            }
        }
      // (I + W G) u = W z_B, b = E u
      capacitance.reinit(nb, nb);
      W.mmult(capacitance, G_active);
      for (unsigned int a = 0; a < nb; ++a)
        capacitance(a, a) += 1;
      factorise_capacitance("fluid band's");
      Vector<double> z_band(nb), u(nb);
      for (unsigned int a = 0; a < nb; ++a)
        z_band[a] = z[active_dofs[a]];
      W.vmult(u, z_band);
      capacitance.solve(u);
      for (unsigned int a = 0; a < nb; ++a)
        b[active_dofs[a]] = u[a];
    }
  } // namespace lac
} // namespace ifem
