#include <ifem/base/input_error.h>
#include <ifem/coupling/rkpm_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ifem
{
  namespace coupling
  {
    namespace
    {
      /** Extent of @p cell per direction, from its vertices. */
      template <typename Cell, int dim = Cell::AccessorType::dimension>
      Tensor<1, dim>
      cell_extent(const Cell &cell)
      {
        Point<dim> lo = cell->vertex(0), hi = lo;
        for (const unsigned int v : cell->vertex_indices())
          for (unsigned int d = 0; d < dim; ++d)
            {
              lo[d] = std::min(lo[d], cell->vertex(v)[d]);
              hi[d] = std::max(hi[d], cell->vertex(v)[d]);
            }
        return hi - lo;
      }


      /** The largest column sum of |A| (the l1 norm, as FullMatrix::l1_norm()). */
      template <unsigned int n>
      double
      l1_norm(const double (&A)[n][n])
      {
        double max = 0;
        for (unsigned int column = 0; column < n; ++column)
          {
            double sum = 0;
            for (unsigned int row = 0; row < n; ++row)
              sum += std::abs(A[row][column]);
            if (sum > max)
              max = sum;
          }
        return max;
      }


      /**
       * Inverts the small matrix @p A in place by Gauss-Jordan elimination with row
       * pivoting, the operations of FullMatrix::gauss_jordan() in the same order (so the
       * weights are those of that routine to the last bit), on the stack: a kernel
       * evaluation per coupling point per step allocates nothing. A singular matrix gives
       * infinite or NaN entries (the caller's condition check refuses them).
       */
      template <unsigned int n>
      void
      gauss_jordan(double (&A)[n][n])
      {
        unsigned int p[n];
        for (unsigned int i = 0; i < n; ++i)
          p[i] = i;
        for (unsigned int j = 0; j < n; ++j)
          {
            double       max = std::abs(A[j][j]);
            unsigned int r   = j;
            for (unsigned int i = j + 1; i < n; ++i)
              if (std::abs(A[i][j]) > max)
                {
                  max = std::abs(A[i][j]);
                  r   = i;
                }
            if (r > j)
              {
                for (unsigned int k = 0; k < n; ++k)
                  std::swap(A[j][k], A[r][k]);
                std::swap(p[j], p[r]);
              }
            const double hr = 1. / A[j][j];
            A[j][j]         = hr;
            for (unsigned int k = 0; k < n; ++k)
              {
                if (k == j)
                  continue;
                for (unsigned int i = 0; i < n; ++i)
                  {
                    if (i == j)
                      continue;
                    A[i][k] -= A[i][j] * A[j][k] * hr;
                  }
              }
            for (unsigned int i = 0; i < n; ++i)
              {
                A[i][j] *= hr;
                A[j][i] *= -hr;
              }
            A[j][j] = hr;
          }
        double row[n];
        for (unsigned int i = 0; i < n; ++i)
          {
            for (unsigned int k = 0; k < n; ++k)
              row[p[k]] = A[i][k];
            for (unsigned int k = 0; k < n; ++k)
              A[i][k] = row[k];
          }
      }
    } // namespace



    template <int dim>
    RKPMKernel<dim>::RKPMKernel(const double       dilation,
                                const unsigned int fluid_degree,
                                const ReachField   field)
      : dilation(dilation)
      , fluid_degree(fluid_degree)
      , field(field)
    {
    }



    template <int dim>
    double
    RKPMKernel<dim>::window(const double z)
    {
      if (z <= 0.5)
        return 2. / 3. - 4 * z * z + 4 * z * z * z;
      if (z <= 1)
        return 4. / 3. - 4 * z + 4 * z * z - 4. / 3. * z * z * z;
      return 0;
    }



    template <int dim>
    Tensor<1, dim>
    RKPMKernel<dim>::reach(const typename DoFHandler<dim>::active_cell_iterator &cell) const
    {
      return (dilation / fluid_degree) * cell_extent(cell);
    }



    template <int dim>
    void
    RKPMKernel<dim>::weights(const PointInCell<dim>                       &point,
                             const FluidNodes<dim>                        &nodes,
                             std::vector<std::pair<unsigned int, double>> &row) const
    {
      constexpr unsigned int n = dim + 1;
      const Tensor<1, dim>   a = nodes.reach(point.cell->active_cell_index(), point.x_unit);
      const auto             candidates = nodes.candidates(point.cell->active_cell_index());

      // windows and the moment matrix, with H scaled by a (phi does not change)
      const std::size_t first   = row.size();
      double            M[n][n] = {};
      double            H[n];
      for (const unsigned int J : candidates)
        {
          double W = nodes.weights[J];
          for (unsigned int d = 0; d < dim && W != 0; ++d)
            W *= window(std::abs(point.x[d] - nodes.positions[J][d]) / a[d]);
          if (W == 0)
            continue;
          row.emplace_back(J, W);
          H[0] = 1;
          for (unsigned int d = 0; d < dim; ++d)
            H[d + 1] = (point.x[d] - nodes.positions[J][d]) / a[d];
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              M[i][j] += H[i] * H[j] * W;
        }

      // M^{-1} H(0): refuse a singular or badly conditioned moment matrix
      double M_inv[n][n];
      double condition = std::numeric_limits<double>::infinity();
      if (row.size() - first >= n)
        {
          std::copy(&M[0][0], &M[0][0] + n * n, &M_inv[0][0]);
          gauss_jordan(M_inv);
          condition = l1_norm(M) * l1_norm(M_inv);
        }
      if (!(condition < 1e10))
        {
          std::ostringstream message;
          message << "RKPM kernel: the moment matrix of solid point " << point.id << " at ("
                  << point.x << ") is singular or badly conditioned (condition number "
                  << condition << ", " << row.size() - first
                  << " fluid nodes in the support); increase Coupling/Dilation";
          throw RunAborted(message.str());
        }
      double c[n];
      for (unsigned int i = 0; i < n; ++i)
        c[i] = M_inv[i][0];
      for (std::size_t k = first; k < row.size(); ++k)
        {
          const unsigned int J   = row[k].first;
          double             phi = c[0];
          for (unsigned int d = 0; d < dim; ++d)
            phi += c[d + 1] * (point.x[d] - nodes.positions[J][d]) / a[d];
          row[k].second *= phi;
        }
    }



    template class RKPMKernel<2>;
    template class RKPMKernel<3>;
  } // namespace coupling
} // namespace ifem
