#include <deal.II/base/timer.h>

#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>

#include <ifem/base/input_error.h>
#include <ifem/lac/capacitance_solver.h>
#include <ifem/lac/condensation.h>
#include <ifem/lac/function_operator.h>

#include <cmath>
#include <limits>

namespace ifem
{
  namespace lac
  {
    CapacitanceSolver::CapacitanceSolver(const AffineConstraints<double> &constraints,
                                         TimerOutput                     &timer)
      : constraints(constraints)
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
      factorisation.factorise(J, "the fluid's matrix (for the capacitance solve)");
    }



    void
    CapacitanceSolver::clear()
    {
      factorisation.clear();
      column_of_dof.clear();
      column_dofs.clear();
      G.clear();
      G.shrink_to_fit();
      capacity = 0;
      forget_reference();
    }



    bool
    CapacitanceSolver::may_reuse() const
    {
      return lu_reuse == LUReuse::always ||
             (lu_reuse == LUReuse::by_cost && reference_time < lu_time);
    }



    double
    CapacitanceSolver::reuse_budget() const
    {
      return lu_reuse == LUReuse::always ? std::numeric_limits<double>::max() :
                                           lu_time - reference_time;
    }



    void
    CapacitanceSolver::forget_reference()
    {
      reference_space = Reference::none;
      reference_size  = 0;
      reference_index.clear();
      g_active_columns.clear();
    }



    double
    CapacitanceSolver::memory_mb() const
    {
      const double dense = G.capacity() + TT.m() * TT.n() + S.m() * S.n() + W.m() * W.n() +
                           capacitance.m() * capacitance.n() + G_active.m() * G_active.n();
      return factorisation.memory_mb() + 8 * dense / 1e6;
    }



    void
    CapacitanceSolver::extend_band(const unsigned int first)
    {
      const unsigned int n_all = column_dofs.size();
      if (n_all > capacity)
        {
          // a quarter more storage (the square grows fast), and copy what is known
          const unsigned int new_capacity = std::max(n_all, capacity + capacity / 4 + 64);
          if (factorisation.is_host()) // G lives there
            {
              std::vector<double> grown(std::size_t(new_capacity) * new_capacity, 0.);
              for (unsigned int c = 0; c < first; ++c)
                std::copy(G.begin() + std::size_t(c) * capacity,
                          G.begin() + std::size_t(c) * capacity + first,
                          grown.begin() + std::size_t(c) * new_capacity);
              G.swap(grown);
            }
          capacity = new_capacity;
        }
      // the new columns on every band row, and the new rows on the old columns (for a
      // symmetric J those are the new columns' old rows)
      const bool                           symmetric = factorisation.is_symmetric();
      std::vector<types::global_dof_index> columns;
      std::vector<std::vector<types::global_dof_index>> rows;
      if (factorisation.is_host())
        {
          for (unsigned int c = first; c < n_all; ++c)
            {
              columns.push_back(column_dofs[c]);
              rows.push_back(column_dofs);
            }
          const std::vector<types::global_dof_index> new_dofs(column_dofs.begin() + first,
                                                              column_dofs.end());
          for (unsigned int c = 0; c < first && !symmetric; ++c)
            {
              columns.push_back(column_dofs[c]);
              rows.push_back(new_dofs);
            }
        }
      std::vector<std::vector<double>> entries;
      factorisation.inverse_entries(columns, rows, entries);
      if (factorisation.is_host())
        {
          for (unsigned int c = first; c < n_all; ++c)
            for (unsigned int a = 0; a < n_all; ++a)
              g(a, c) = entries[c - first][a];
          for (unsigned int c = 0; c < first; ++c)
            for (unsigned int a = first; a < n_all; ++a)
              g(a, c) = symmetric ? g(c, a) : entries[n_all - first + c][a - first];
        }
    }



    void
    CapacitanceSolver::solve(const AddedOperator   &L,
                             VectorType            &x,
                             const VectorType      &r,
                             const CapacitanceSpace space)
    {
      Assert(is_factorised(), ExcInternalError());
      const SparseMatrix<double> *C = &L.middle_matrix();
      Assert(C->m() == L.n_factor_rows(), ExcInternalError());

      // P with condensed columns (on every rank), and the columns of J^{-1} its band needs
      std::vector<std::vector<std::pair<types::global_dof_index, double>>> dof_rows(
        L.n_factor_rows());
      {
        SparseRows P;
        L.factor_rows(P);
        P = condense_rows(P, constraints, r.locally_owned_elements(), r.get_mpi_communicator());
        AssertDimension(P.n_rows(), dof_rows.size());
        for (unsigned int i = 0; i < dof_rows.size(); ++i)
          for (std::size_t k = P.offsets[i]; k < P.offsets[i + 1]; ++k)
            dof_rows[i].emplace_back(P.columns[k], P.values[k]);
      }
      // The band keeps the DoFs of where the solid has been: once they are more than half
      // of it, G is cut down to the DoFs reached now (its memory stays bounded by the
      // solid's footprint however far the solid travels)
      {
        std::vector<char> reached(column_dofs.size(), 0);
        unsigned int      n_reached = 0;
        for (const auto &row : dof_rows)
          for (const auto &[dof, w] : row)
            if (const auto it = column_of_dof.find(dof); it != column_of_dof.end())
              if (!reached[it->second])
                {
                  reached[it->second] = 1;
                  ++n_reached;
                }
        if (column_dofs.size() > 2 * n_reached + 64)
          {
            std::vector<unsigned int> kept;
            for (unsigned int c = 0; c < column_dofs.size(); ++c)
              if (reached[c])
                kept.push_back(c);
            const unsigned int  new_capacity = kept.size() + kept.size() / 4 + 64;
            std::vector<double> compact;
            if (factorisation.is_host())
              {
                compact.assign(std::size_t(new_capacity) * new_capacity, 0.);
                for (unsigned int b = 0; b < kept.size(); ++b)
                  for (unsigned int a = 0; a < kept.size(); ++a)
                    compact[std::size_t(b) * new_capacity + a] = g(kept[a], kept[b]);
              }
            G.swap(compact);
            capacity = new_capacity;
            std::vector<types::global_dof_index> dofs;
            column_of_dof.clear();
            for (const unsigned int c : kept)
              {
                column_of_dof.emplace(column_dofs[c], dofs.size());
                dofs.push_back(column_dofs[c]);
              }
            column_dofs.swap(dofs);
            ++n_compactions;
            g_active_columns.clear(); // the columns are numbered anew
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
            TimerOutput::Scope scope(timer, "fluid: capacitance, J^-1 on new band DoFs");
            const unsigned int first = column_dofs.size();
            column_dofs.insert(column_dofs.end(), missing.begin(), missing.end());
            extend_band(first);
            n_computed += missing.size();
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
        std::vector<unsigned int> active_of(column_dofs.size(), numbers::invalid_unsigned_int);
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
      // (G's entries of a column do not change while J stays: copied again only when the
      // points reach other columns)
      if (factorisation.is_host() && active_columns != g_active_columns) // G is there
        {
          G_active.reinit(n_active, n_active);
          for (unsigned int b = 0; b < n_active; ++b)
            for (unsigned int a = 0; a < n_active; ++a)
              G_active(a, b) = g(active_columns[a], active_columns[b]);
          g_active_columns = active_columns;
        }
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

      // z = J^{-1} r; x = z - J^{-1} b with b from the capacitance system (on the host)
      std::vector<double> z, b;
      {
        TimerOutput::Scope back(timer, "fluid: capacitance, back-substitutions");
        factorisation.gather(r, z);
        factorisation.solve_on_host(z, 1, false);
      }
      {
        // (the scope on every rank: the timer's sections are collective)
        TimerOutput::Scope dense(timer, "fluid: capacitance, dense system (rank 0)");
        if (factorisation.is_host())
          {
            b.assign(z.size(), 0.);
            if (last_space == CapacitanceSpace::solid_points)
              solve_in_point_space(*C, z, b);
            else
              solve_in_band_space(*C, z, b);
          }
      }
      {
        TimerOutput::Scope back(timer, "fluid: capacitance, back-substitutions");
        factorisation.solve_on_host(b, 1, false);
        for (std::size_t i = 0; i < z.size(); ++i)
          z[i] -= b[i];
        factorisation.scatter(z, x);
      }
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
                                            const std::vector<double>  &z,
                                            std::vector<double>        &b)
    {
      const unsigned int n  = rows.size();
      const unsigned int nb = active_dofs.size();
      // (I + S C) y = P z, b = P^T C y
      Vector<double> y(n), rhs(n);
      for (unsigned int i = 0; i < n; ++i)
        for (const auto &[c, w] : rows[i])
          rhs[i] += w * z[active_dofs[c]];

      // M u = u + P G P^T C u with this solve's P, G and C, without forming M; the
      // reference: the LU factors of M at the step that last formed it
      Vector<double> cu(n), band_in(nb), band_out(nb);
      const auto     M = [&](Vector<double> &dst, const Vector<double> &src) {
        C.vmult(cu, src);
        band_in = 0;
        for (unsigned int i = 0; i < n; ++i)
          for (const auto &[c, w] : rows[i])
            band_in[c] += w * cu[i];
        G_active.vmult(band_out, band_in);
        for (unsigned int i = 0; i < n; ++i)
          {
            double s = src[i];
            for (const auto &[c, w] : rows[i])
              s += w * band_out[c];
            dst[i] = s;
          }
      };
      const auto reference = [&](Vector<double> &dst, const Vector<double> &src) {
        dst = src;
        capacitance.solve(dst);
      };
      Timer clock;
      if (reference_space == Reference::points && reference_size == n && may_reuse() &&
          iterate_with_reference(M, reference, rhs, y, reuse_budget()))
        reference_time += clock.wall_time();
      else
        {
          clock.restart();
          form_point_space_matrix(C);
          factorise_capacitance("solid points'");
          lu_time         = clock.wall_time();
          reference_time  = 0;
          reference_space = Reference::points;
          reference_size  = n;
          ++n_lu;
          y = rhs;
          capacitance.solve(y);
        }
      Vector<double> q(n);
      C.vmult(q, y);
      for (unsigned int i = 0; i < n; ++i)
        for (const auto &[c, w] : rows[i])
          b[active_dofs[c]] += w * q[i];
    }



    namespace
    {
      /**
       * Stops an iteration with the earlier LU factors once it would cost more wall time
       * than @p budget: when it has, or when the residual's mean reduction per iteration
       * so far predicts that reaching the tolerance would (stagnation included).
       */
      class BudgetControl : public SolverControl
      {
      public:
        BudgetControl(const unsigned int max_steps, const double tolerance, const double budget)
          : SolverControl(max_steps, tolerance, false, false)
          , budget(budget)
        {
        }

        State
        check(const unsigned int step, const double check_value) override
        {
          const State state = SolverControl::check(step, check_value);
          if (state != iterate)
            return state;
          if (step == 0)
            {
              first_value = check_value;
              return state;
            }
          const double elapsed = clock.wall_time();
          bool         over    = elapsed > budget;
          if (!over && step >= 3)
            {
              if (!(check_value < first_value))
                over = true;
              else
                {
                  const double rate   = std::log(check_value / first_value) / step;
                  const double needed = std::log(tolerance() / first_value) / rate;
                  over                = elapsed * needed / step > budget;
                }
            }
          if (over)
            lcheck = failure;
          return lcheck;
        }

      private:
        const double budget;
        double       first_value = 0;
        Timer        clock;
      };
    } // namespace



    bool
    CapacitanceSolver::iterate_with_reference(const DenseOperator  &M,
                                              const DenseOperator  &reference,
                                              const Vector<double> &rhs,
                                              Vector<double>       &y,
                                              const double          budget)
    {
      // (the callers' rule: the LU factors of an earlier step serve while the iterations
      // they need have cost less in all than forming and factorising anew, which minimises
      // the cost per step when the iterations grow steadily with the solid's motion; an
      // iteration that would exceed what is left of that is stopped early)
      BudgetControl               control(max_reference_iterations,
                            reference_tolerance * rhs.l2_norm(),
                            budget);
      SolverGMRES<Vector<double>> gmres(
        control, SolverGMRES<Vector<double>>::AdditionalData(reference_basis_size, true));
      y = 0;
      try
        {
          gmres.solve(make_function_operator<Vector<double>>(M),
                      y,
                      rhs,
                      make_function_operator<Vector<double>>(reference));
        }
      catch (const SolverControl::NoConvergence &)
        {
          return false;
        }
      n_reference_iterations += control.last_step();
      ++n_reference_solves;
      return true;
    }



    void
    CapacitanceSolver::form_point_space_matrix(const SparseMatrix<double> &C)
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
      // S = P G P^T (column-major): S(i, k) = sum over row i of P of w TT(k, c)
      S.reinit(n, n);
      for (unsigned int k = 0; k < n; ++k)
        {
          const double *tt_k = &TT(k, 0);
          double       *s_k  = &S(0, k);
          for (unsigned int i = 0; i < n; ++i)
            {
              double s = 0;
              for (const auto &[c, w] : rows[i])
                s += w * tt_k[c];
              s_k[i] = s;
            }
        }
      // M = I + S C by columns, M(:, j) = e_j + sum over C(k, j) of C(k, j) S(:, k)
      // (C's columns copied to flat arrays once)
      std::vector<unsigned int> c_offsets(n + 1, 0), c_rows(C.n_nonzero_elements());
      std::vector<double>       c_values(C.n_nonzero_elements());
      for (unsigned int k = 0; k < n; ++k)
        for (auto it = C.begin(k); it != C.end(k); ++it)
          ++c_offsets[it->column() + 1];
      for (unsigned int j = 0; j < n; ++j)
        c_offsets[j + 1] += c_offsets[j];
      {
        std::vector<unsigned int> next(c_offsets.begin(), c_offsets.end() - 1);
        for (unsigned int k = 0; k < n; ++k)
          for (auto it = C.begin(k); it != C.end(k); ++it)
            {
              const unsigned int e = next[it->column()]++;
              c_rows[e]            = k;
              c_values[e]          = it->value();
            }
      }
      capacitance.reinit(n, n);
      for (unsigned int j = 0; j < n; ++j)
        {
          double *m_j = &capacitance(0, j);
          m_j[j] += 1;
          for (unsigned int e = c_offsets[j]; e < c_offsets[j + 1]; ++e)
            {
              const double *s_k = &S(0, c_rows[e]);
              const double  v   = c_values[e];
              for (unsigned int i = 0; i < n; ++i)
                m_j[i] += v * s_k[i];
            }
        }
    }



    void
    CapacitanceSolver::solve_in_band_space(const SparseMatrix<double> &C,
                                           const std::vector<double>  &z,
                                           std::vector<double>        &b)
    {
      const unsigned int n  = rows.size();
      const unsigned int nb = active_dofs.size();

      // W x = P^T C P x, applied by P's rows without forming W
      Vector<double> q(n), cq(n);
      const auto     apply_W = [&](Vector<double> &dst, const Vector<double> &src) {
        for (unsigned int i = 0; i < n; ++i)
          {
            double s = 0;
            for (const auto &[c, w] : rows[i])
              s += w * src[c];
            q[i] = s;
          }
        C.vmult(cq, q);
        dst = 0;
        for (unsigned int i = 0; i < n; ++i)
          for (const auto &[c, w] : rows[i])
            dst[c] += w * cq[i];
      };
      // (I + W G) u = W z_B, b = E u
      Vector<double> z_band(nb), rhs(nb), u(nb);
      for (unsigned int a = 0; a < nb; ++a)
        z_band[a] = z[active_dofs[a]];
      apply_W(rhs, z_band);

      // The reference: the LU factors of I + W G at the step that last formed them, on the
      // band that step reached; the DoFs reached since are left as they are (identity)
      std::vector<unsigned int> reference_of(nb, numbers::invalid_unsigned_int);
      unsigned int              n_missing = 0;
      if (reference_space == Reference::band)
        {
          for (unsigned int a = 0; a < nb; ++a)
            {
              const auto it = reference_index.find(active_dofs[a]);
              if (it != reference_index.end())
                reference_of[a] = it->second;
              else
                ++n_missing;
            }
        }
      Timer clock;
      bool  solved = false;
      if (reference_space == Reference::band && may_reuse() && 10 * n_missing <= nb)
        {
          Vector<double> gu(nb), t(reference_size);
          const auto     M = [&](Vector<double> &dst, const Vector<double> &src) {
            G_active.vmult(gu, src);
            apply_W(dst, gu);
            dst += src;
          };
          const auto reference = [&](Vector<double> &dst, const Vector<double> &src) {
            t = 0;
            for (unsigned int a = 0; a < nb; ++a)
              if (reference_of[a] != numbers::invalid_unsigned_int)
                t[reference_of[a]] = src[a];
            capacitance.solve(t);
            for (unsigned int a = 0; a < nb; ++a)
              dst[a] =
                reference_of[a] != numbers::invalid_unsigned_int ? t[reference_of[a]] : src[a];
          };
          solved = iterate_with_reference(M, reference, rhs, u, reuse_budget());
          if (solved)
            reference_time += clock.wall_time();
        }
      if (!solved)
        {
          clock.restart();
          // W = P^T C P (nb x nb), row of C by row: t = (C P)(i, :) on the columns it
          // touches; then I + W G by BLAS-3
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
          capacitance.reinit(nb, nb);
          W.mmult(capacitance, G_active);
          for (unsigned int a = 0; a < nb; ++a)
            capacitance(a, a) += 1;
          factorise_capacitance("fluid band's");
          lu_time         = clock.wall_time();
          reference_time  = 0;
          reference_space = Reference::band;
          reference_size  = nb;
          reference_index.clear();
          for (unsigned int a = 0; a < nb; ++a)
            reference_index.emplace(active_dofs[a], a);
          ++n_lu;
          u = rhs;
          capacitance.solve(u);
        }
      for (unsigned int a = 0; a < nb; ++a)
        b[active_dofs[a]] = u[a];
    }
  } // namespace lac
} // namespace ifem
