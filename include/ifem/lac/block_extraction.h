#pragma once

#include <deal.II/base/index_set.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <vector>

namespace ifem
{
  namespace lac
  {
    using namespace dealii;

    /**
     * The velocity and the pressure block of vectors and matrices whose velocity and pressure
     * DoFs are interleaved in one index space (the fluid's DoFs are not renumbered by
     * component; the pressure DoFs are an IndexSet), each block renumbered contiguously:
     * block b's DoFs owned by rank r are numbered after those of ranks below r, in the order
     * of the monolithic numbering. With it a preconditioner works on one block alone, e.g. an
     * AMG hierarchy of the velocity block without the pressure's rows.
     *
     * Built once per mesh; extract() exchanges the new numbers of a matrix's ghost columns.
     */
    class BlockExtraction
    {
    public:
      using VectorType = TrilinosWrappers::MPI::Vector;

      enum Block : unsigned int
      {
        velocity = 0,
        pressure = 1
      };

      /**
       * @p owned: the monolithic locally owned DoFs; @p owned_pressure: those of the
       * pressure block (all others are velocity).
       */
      BlockExtraction(const IndexSet &owned,
                      const IndexSet &owned_pressure,
                      const MPI_Comm  comm);

      /** Block @p b's locally owned DoFs in its own numbering. */
      const IndexSet &
      owned(const Block b) const
      {
        return owned_block[b];
      }

      /**
       * Block @p b of @p monolithic, a matrix on the monolithic owned rows (entries that
       * couple the two blocks are dropped). @p compact gets its sparsity pattern on the
       * first call (when it is empty); later calls only copy the values, so the monolithic
       * pattern must not change in between (clear @p compact when the mesh does).
       */
      void
      extract(const TrilinosWrappers::SparseMatrix &monolithic,
              const Block                           b,
              TrilinosWrappers::SparseMatrix       &compact) const;

      /** The owned entries of block @p b of @p monolithic into @p compact (owned(b)). */
      void
      gather(const VectorType &monolithic, const Block b, VectorType &compact) const;

      /**
       * Writes @p compact (owned(b)) into the owned entries of block @p b of @p monolithic;
       * the other block's entries are left as they are.
       */
      void
      scatter(const VectorType &compact, const Block b, VectorType &monolithic) const;

      /**
       * @p modes, masks over the monolithic owned DoFs (as DoFTools::extract_constant_modes
       * gives them), restricted to block @p b: the masks that are true somewhere in it.
       */
      std::vector<std::vector<bool>>
      restrict_modes(const std::vector<std::vector<bool>> &modes, const Block b) const;

      /**
       * The positions in owned(pressure) of the owned pressure DoFs that @p is_constrained
       * (a predicate on monolithic indices) holds for.
       */
      template <typename Predicate>
      std::vector<unsigned int>
      pressure_positions_where(const Predicate &is_constrained) const
      {
        std::vector<unsigned int> positions;
        for (unsigned int k = 0; k < monolithic_index[pressure].size(); ++k)
          if (is_constrained(monolithic_index[pressure][k]))
            positions.push_back(k);
        return positions;
      }

    private:
      MPI_Comm comm;
      /** Per block: the local positions in the monolithic owned vector of its owned DoFs. */
      std::array<std::vector<unsigned int>, 2> local_position;
      /** Per block: the monolithic indices of its owned DoFs. */
      std::array<std::vector<types::global_dof_index>, 2> monolithic_index;
      std::array<IndexSet, 2>                             owned_block;
      /**
       * Per owned monolithic DoF: its block and number in the block's numbering, as
       * +(n + 1) for the velocity, -(n + 1) for the pressure.
       */
      VectorType codes;
    };
  } // namespace lac
} // namespace ifem
