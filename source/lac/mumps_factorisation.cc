#include <ifem/base/input_error.h>
#include <ifem/lac/mumps_factorisation.h>

#include <deal.II/base/timer.h>

#include <Epetra_Import.h>
#include <Epetra_Map.h>
#include <Epetra_Vector.h>
#include <dmumps_c.h>

#include <algorithm>
#include <cmath>

namespace ifem
{
  namespace lac
  {
    // MUMPS's control and information arrays are 1-based in its documentation
#define ICNTL(i) instance->id.icntl[(i)-1]
#define INFOG(i) instance->id.infog[(i)-1]

    struct MumpsFactorisation::Instance
    {
      DMUMPS_STRUC_C id;
    };



    MumpsFactorisation::MumpsFactorisation() = default;



    MumpsFactorisation::~MumpsFactorisation()
    {
      clear();
    }



    void
    MumpsFactorisation::run(const int job, const char *phase)
    {
      instance->id.job = job;
      dmumps_c(&instance->id);
      if (INFOG(1) < 0)
        throw RunAborted("MUMPS: the " + std::string(phase) + " of " + what +
                         " failed (INFOG(1) = " + std::to_string(INFOG(1)) +
                         ", INFOG(2) = " + std::to_string(INFOG(2)) +
                         (INFOG(1) == -10 ? ": the matrix is numerically singular" : "") + ")");
    }



    void
    MumpsFactorisation::clear()
    {
      if (instance)
        {
          instance->id.job = -2; // collective: frees MUMPS's memory on every rank
          dmumps_c(&instance->id);
          instance.reset();
        }
      to_host.reset();
      host_map.reset();
      row_map.reset();
      rows_1.clear();
      columns_1.clear();
      values.clear();
      n                = 0;
      memory           = 0;
      n_factor_entries = 0;
    }



    void
    MumpsFactorisation::factorise(const TrilinosWrappers::SparseMatrix &A,
                                  const std::string                    &name,
                                  const Ordering                        ordering)
    {
      clear();
      what                      = name;
      const Epetra_CrsMatrix &M = A.trilinos_matrix();
      comm                      = A.get_mpi_communicator();
      host                      = Utilities::MPI::this_mpi_process(comm) == 0;
      n                         = A.m();
      AssertThrow(A.m() == A.n(), ExcMessage("MumpsFactorisation: the matrix is not square"));

      symmetric = is_symmetric(A);

      append_entries(A, symmetric, rows_1, columns_1, values);

      analyse_and_factorise(M.RowMap(), ordering);
    }



    void
    MumpsFactorisation::factorise(const TrilinosWrappers::SparseMatrix &layout,
                                  std::vector<int>                    &&rows_1_,
                                  std::vector<int>                    &&columns_1_,
                                  std::vector<double>                 &&values_,
                                  const bool                            symmetric_,
                                  const std::string                    &name,
                                  const Ordering                        ordering)
    {
      clear();
      AssertThrow(layout.m() == layout.n(),
                  ExcMessage("MumpsFactorisation: the matrix is not square"));
      AssertThrow(rows_1_.size() == values_.size() && columns_1_.size() == values_.size(),
                  ExcMessage("MumpsFactorisation: as many row and column indices as values"));
      what      = name;
      comm      = layout.get_mpi_communicator();
      host      = Utilities::MPI::this_mpi_process(comm) == 0;
      n         = layout.m();
      symmetric = symmetric_;
      rows_1    = std::move(rows_1_);
      columns_1 = std::move(columns_1_);
      values    = std::move(values_);
      analyse_and_factorise(layout.trilinos_matrix().RowMap(), ordering);
    }



    void
    MumpsFactorisation::append_entries(const TrilinosWrappers::SparseMatrix &A,
                                       const bool                            upper_triangle,
                                       std::vector<int>                     &rows_1,
                                       std::vector<int>                     &columns_1,
                                       std::vector<double>                  &values)
    {
      const Epetra_CrsMatrix &M = A.trilinos_matrix();
      rows_1.reserve(rows_1.size() + M.NumMyNonzeros());
      columns_1.reserve(columns_1.size() + M.NumMyNonzeros());
      values.reserve(values.size() + M.NumMyNonzeros());
      for (int r = 0; r < M.NumMyRows(); ++r)
        {
          int     length  = 0;
          double *entries = nullptr;
          int    *indices = nullptr;
          M.ExtractMyRowView(r, length, entries, indices);
          const int row = M.GRID(r) + 1;
          for (int k = 0; k < length; ++k)
            {
              const int column = M.GCID(indices[k]) + 1;
              if (upper_triangle && column < row)
                continue;
              rows_1.push_back(row);
              columns_1.push_back(column);
              values.push_back(entries[k]);
            }
        }
    }



    bool
    MumpsFactorisation::is_symmetric(const TrilinosWrappers::SparseMatrix &A)
    {
      const MPI_Comm comm = A.get_mpi_communicator();
      VectorType     x(A.locally_owned_domain_indices(), comm), y(x), yt(x);
      for (unsigned int k = 1; k <= 2; ++k)
        {
          for (const auto i : A.locally_owned_domain_indices())
            x[i] = std::sin(0.37 * k * i + 0.1) + 0.2 * k;
          x.compress(VectorOperation::insert);
          A.vmult(y, x);
          A.Tvmult(yt, x);
          const double size = y.l2_norm();
          yt -= y;
          if (yt.l2_norm() > 1e-13 * size)
            return false;
        }
      return true;
    }



    void
    MumpsFactorisation::analyse_and_factorise(const Epetra_Map &rows, const Ordering ordering)
    {
      row_map  = std::make_unique<Epetra_Map>(rows);
      host_map = std::make_unique<Epetra_Map>(static_cast<int>(n),
                                              host ? static_cast<int>(n) : 0,
                                              0,
                                              rows.Comm());
      to_host  = std::make_unique<Epetra_Import>(*host_map, *row_map);

      instance                  = std::make_unique<Instance>();
      instance->id.comm_fortran = static_cast<MUMPS_INT>(MPI_Comm_c2f(comm));
      instance->id.par          = 1;                 // the host works too
      instance->id.sym          = symmetric ? 2 : 0; // general symmetric, or unsymmetric
      run(-1, "initialisation");
      ICNTL(1)  = -1; // no messages: errors are reported through INFOG
      ICNTL(2)  = -1;
      ICNTL(3)  = -1;
      ICNTL(4)  = 0;
      ICNTL(5)  = 0;  // assembled
      ICNTL(18) = 3;  // distributed by rows, as the matrix is
      ICNTL(14) = 30; // percent of extra workspace for pivoting
      if (ordering == Ordering::amd)
        ICNTL(7) = 0;
      instance->id.n       = static_cast<MUMPS_INT>(n);
      instance->id.nnz_loc = static_cast<MUMPS_INT8>(values.size());
      instance->id.irn_loc = rows_1.data();
      instance->id.jcn_loc = columns_1.data();
      instance->id.a_loc   = values.data();
      run(1, "analysis");
      // the estimate of the workspace may be short when pivoting delays many pivots: retry
      // with more (INFOG(1) = -8 or -9)
      for (unsigned int attempt = 0;; ++attempt)
        {
          instance->id.job = 2;
          dmumps_c(&instance->id);
          if ((INFOG(1) == -8 || INFOG(1) == -9) && attempt < 3)
            {
              ICNTL(14) *= 2;
              continue;
            }
          if (INFOG(1) < 0)
            run(2, "factorisation"); // reports the error
          break;
        }
      memory = INFOG(22);
      n_factor_entries =
        INFOG(29) >= 0 ? std::int64_t(INFOG(29)) : -std::int64_t(INFOG(29)) * 1000000;
    }



    void
    MumpsFactorisation::gather(const VectorType &v, std::vector<double> &host_values) const
    {
      Assert(v.trilinos_vector().Map().SameAs(*row_map), ExcInternalError());
      Epetra_Vector on_host(*host_map);
      on_host.Import(v.trilinos_vector(), *to_host, Insert);
      host_values.assign(on_host.Values(), on_host.Values() + on_host.MyLength());
    }



    void
    MumpsFactorisation::scatter(const std::vector<double> &host_values, VectorType &v) const
    {
      Assert(v.trilinos_vector().Map().SameAs(*row_map), ExcInternalError());
      Assert(!host || host_values.size() == n, ExcInternalError());
      Epetra_Vector on_host(View, *host_map, const_cast<double *>(host_values.data()));
      v.trilinos_vector().Export(on_host, *to_host, Insert);
    }



    void
    MumpsFactorisation::solve_on_host(std::vector<double> &rhs,
                                      const unsigned int   n_rhs,
                                      const bool           transpose)
    {
      Assert(is_factorised(), ExcInternalError());
      Assert(!host || rhs.size() == n * n_rhs, ExcInternalError());
      ICNTL(9)          = transpose ? 0 : 1;
      ICNTL(20)         = 0; // dense right-hand sides
      ICNTL(21)         = 0; // the solution centralised, in place
      ICNTL(30)         = 0;
      instance->id.nrhs = static_cast<MUMPS_INT>(n_rhs);
      instance->id.lrhs = static_cast<MUMPS_INT>(n);
      instance->id.rhs  = host ? rhs.data() : nullptr;
      run(3, "back-substitution");
    }



    void
    MumpsFactorisation::solve(VectorType &x, const VectorType &b, const bool transpose)
    {
      std::vector<double> host_values;
      gather(b, host_values);
      solve_on_host(host_values, 1, transpose);
      scatter(host_values, x);
    }



    void
    MumpsFactorisation::inverse_entries(
      const std::vector<types::global_dof_index>              &columns,
      const std::vector<std::vector<types::global_dof_index>> &rows,
      std::vector<std::vector<double>>                        &entries)
    {
      Assert(is_factorised(), ExcInternalError());
      Assert(columns.size() == rows.size(), ExcInternalError());
      const std::size_t total =
        Utilities::MPI::broadcast(comm, host ? columns.size() : std::size_t(0), 0);
      entries.assign(columns.size(), {});
      // the requests [next, next + count) by @p method, timed
      std::size_t next = 0;
      const auto  part = [&](const InverseMethod method, const std::size_t count) {
        const auto                                        from = next, to = next + count;
        std::vector<types::global_dof_index>              c;
        std::vector<std::vector<types::global_dof_index>> r;
        std::vector<std::vector<double>>                  e;
        if (host)
          {
            c.assign(columns.begin() + from, columns.begin() + to);
            r.assign(rows.begin() + from, rows.begin() + to);
          }
        Timer timer;
        if (method == InverseMethod::unit_solves)
          unit_solve_inverse_entries(c, r, e);
        else
          selected_inverse_entries(c, r, e);
        const int m = method == InverseMethod::unit_solves ? 1 : 0;
        measured[m] = true; // on every rank
        if (host)
          {
            seconds_per_column[m] = timer.wall_time() / count;
            std::move(e.begin(), e.end(), entries.begin() + from);
          }
        last_method = method;
        next        = to;
      };
      if (total == 0)
        return;

      // One rank: MUMPS's pruned solve unless told otherwise (measured on the paper's
      // leaflet: 0.19 s for what takes 13.7 s on 2 ranks).
      if (inverse_method != InverseMethod::by_cost ||
          Utilities::MPI::n_mpi_processes(comm) == 1)
        {
          part(inverse_method == InverseMethod::unit_solves ? InverseMethod::unit_solves :
                                                              InverseMethod::selected_entries,
               total);
          return;
        }
      // Several ranks: a method not measured yet takes (a block of) 64 requests, then the
      // rest goes to the one that cost less per column the last time
      constexpr std::size_t trial = 64;
      for (const InverseMethod method :
           {InverseMethod::selected_entries, InverseMethod::unit_solves})
        if (!measured[method == InverseMethod::unit_solves ? 1 : 0] && next < total)
          part(method, std::min(trial, total - next));
      if (next < total)
        {
          int unit = host && seconds_per_column[1] <= seconds_per_column[0];
          unit     = Utilities::MPI::broadcast(comm, unit, 0);
          part(unit ? InverseMethod::unit_solves : InverseMethod::selected_entries,
               total - next);
        }
    }



    void
    MumpsFactorisation::unit_solve_inverse_entries(
      const std::vector<types::global_dof_index>              &columns,
      const std::vector<std::vector<types::global_dof_index>> &rows,
      std::vector<std::vector<double>>                        &entries)
    {
      const unsigned int n_columns =
        Utilities::MPI::broadcast(comm, host ? columns.size() : std::size_t(0), 0);
      entries.assign(columns.size(), {});
      constexpr unsigned int block = 64;
      std::vector<double>    rhs;
      for (unsigned int first = 0; first < n_columns; first += block)
        {
          const unsigned int b = std::min(block, n_columns - first);
          if (host)
            {
              rhs.assign(std::size_t(n) * b, 0.);
              for (unsigned int k = 0; k < b; ++k)
                rhs[std::size_t(k) * n + columns[first + k]] = 1;
            }
          solve_on_host(rhs, b, false);
          for (unsigned int k = 0; host && k < b; ++k)
            {
              auto &e = entries[first + k];
              e.resize(rows[first + k].size());
              for (unsigned int r = 0; r < e.size(); ++r)
                e[r] = rhs[std::size_t(k) * n + rows[first + k][r]];
            }
        }
    }



    void
    MumpsFactorisation::selected_inverse_entries(
      const std::vector<types::global_dof_index>              &columns,
      const std::vector<std::vector<types::global_dof_index>> &rows,
      std::vector<std::vector<double>>                        &entries)
    {
      // the requested pattern by column of A^{-1}, as MUMPS takes it (every column 1 ... n
      // listed, most of them empty)
      std::vector<int>    pointers, indices;
      std::vector<double> found;
      std::vector<int>    order; // of the requests, by column
      if (host)
        {
          order.resize(columns.size());
          for (unsigned int k = 0; k < order.size(); ++k)
            order[k] = k;
          std::sort(order.begin(), order.end(), [&](const int a, const int b) {
            return columns[a] < columns[b];
          });
          pointers.assign(n + 1, 0);
          for (const int k : order)
            pointers[columns[k] + 1] += rows[k].size();
          for (types::global_dof_index j = 0; j < n; ++j)
            pointers[j + 1] += pointers[j];
          for (const int k : order)
            for (const auto i : rows[k])
              indices.push_back(static_cast<int>(i) + 1);
          for (auto &p : pointers)
            ++p; // 1-based
          found.resize(indices.size());
        }
      if (Utilities::MPI::max(host ? indices.size() : std::size_t(0), comm) == 0)
        {
          entries.assign(columns.size(), {});
          return;
        }
      ICNTL(30)                = 1;
      instance->id.nrhs        = static_cast<MUMPS_INT>(n);
      instance->id.nz_rhs      = static_cast<MUMPS_INT>(indices.size());
      instance->id.irhs_ptr    = host ? pointers.data() : nullptr;
      instance->id.irhs_sparse = host ? indices.data() : nullptr;
      instance->id.rhs_sparse  = host ? found.data() : nullptr;
      try
        {
          run(3, "computation of entries of the inverse");
        }
      catch (...)
        {
          ICNTL(30) = 0;
          throw;
        }
      ICNTL(30) = 0;
      entries.assign(columns.size(), {});
      if (host)
        {
          std::size_t next = 0;
          for (const int k : order)
            {
              entries[k].assign(found.begin() + next, found.begin() + next + rows[k].size());
              next += rows[k].size();
            }
        }
    }

#undef ICNTL
#undef INFOG
  } // namespace lac
} // namespace ifem
