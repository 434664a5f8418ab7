#include <deal.II/base/mpi.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q_eulerian.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparsity_tools.h>

#include <deal.II/numerics/data_postprocessor.h>

#include <ifem/base/collective.h>
#include <ifem/base/input_error.h>
#include <ifem/solid/lagrangian_solid.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace ifem
{
  namespace solid
  {
    namespace
    {
      /**
       * Cauchy stress components, von Mises stress and J from the displacement gradient on
       * the deformed mesh (the patches are built with the Eulerian mapping, so the gradient
       * is grad_x u and F = (I - grad_x u)^{-1}).
       */
      template <int dim>
      class StressPostprocessor : public DataPostprocessor<dim>
      {
      public:
        explicit StressPostprocessor(const Material<dim> &material)
          : material(material)
        {
        }

        void
        evaluate_vector_field(const DataPostprocessorInputs::Vector<dim> &inputs,
                              std::vector<Vector<double>> &computed) const override
        {
          for (unsigned int q = 0; q < inputs.solution_gradients.size(); ++q)
            {
              Tensor<2, dim> F_inv = unit_symmetric_tensor<dim>();
              for (unsigned int i = 0; i < dim; ++i)
                F_inv[i] -= inputs.solution_gradients[q][i];
              const double   J_inv = determinant(F_inv);
              Tensor<2, dim> F;
              if (J_inv > 0)
                F = invert(F_inv);
              const Tensor<2, 3> s = J_inv > 0 ? material.cauchy_stress(F) : Tensor<2, 3>();
              unsigned int       k = 0;
              computed[q][k++]     = s[0][0];
              computed[q][k++]     = s[1][1];
              computed[q][k++]     = s[0][1];
              computed[q][k++]     = s[2][2];
              if (dim == 3)
                {
                  computed[q][k++] = s[0][2];
                  computed[q][k++] = s[1][2];
                }
              const double von_mises =
                std::sqrt(0.5 * ((s[0][0] - s[1][1]) * (s[0][0] - s[1][1]) +
                                 (s[1][1] - s[2][2]) * (s[1][1] - s[2][2]) +
                                 (s[2][2] - s[0][0]) * (s[2][2] - s[0][0])) +
                          3 * (s[0][1] * s[0][1] + s[0][2] * s[0][2] + s[1][2] * s[1][2]));
              computed[q][k++] = von_mises;
              computed[q][k++] = J_inv > 0 ? 1. / J_inv : 0.;
            }
        }

        std::vector<std::string>
        get_names() const override
        {
          std::vector<std::string> names = {"sigma_xx", "sigma_yy", "sigma_xy", "sigma_zz"};
          if (dim == 3)
            {
              names.emplace_back("sigma_xz");
              names.emplace_back("sigma_yz");
            }
          names.emplace_back("von_mises");
          names.emplace_back("J");
          return names;
        }

        UpdateFlags
        get_needed_update_flags() const override
        {
          return update_gradients;
        }

      private:
        const Material<dim> &material;
      };
    } // namespace



    template <int dim>
    LagrangianSolid<dim>::LagrangianSolid(const GridDescription    &grid,
                                          const MaterialParameters &material_parameters,
                                          const unsigned int        degree,
                                          MPI_Comm                  communicator)
      : communicator(communicator)
      , triangulation(communicator,
                      Triangulation<dim>::none,
                      false,
                      parallel::shared::Triangulation<dim>::partition_metis)
      , fe(FE_Q<dim>(degree), dim)
      , mapping(degree)
      , quadrature(degree + 1)
      , dof_handler(triangulation)
      , material(create_material<dim>(material_parameters))
      , rho_s(material_parameters.density)
    {
      grid.create(triangulation);
      dof_handler.distribute_dofs(fe);
      owned_dofs = dof_handler.locally_owned_dofs();
      displacement.reinit(dof_handler.n_dofs());
      velocity.reinit(dof_handler.n_dofs());

      // nodes: the support points; every cell is known on every rank (no artificial cells)
      dof_to_node.assign(dof_handler.n_dofs(), numbers::invalid_unsigned_int);
      dof_to_component.assign(dof_handler.n_dofs(), 0);
      FEValues<dim>                                   fe_values(mapping,
                              fe,
                              Quadrature<dim>(fe.get_unit_support_points()),
                              update_quadrature_points);
      std::vector<types::global_dof_index>            dofs(fe.n_dofs_per_cell());
      std::map<types::global_dof_index, unsigned int> first_dof_to_node;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fe_values.reinit(cell);
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              const auto [component, base_index] = fe.system_to_component_index(i);
              if (component != 0 || dof_to_node[dofs[i]] != numbers::invalid_unsigned_int)
                continue;
              const unsigned int node = reference_nodes.size();
              reference_nodes.push_back(fe_values.quadrature_point(i));
              std::array<types::global_dof_index, dim> node_dof;
              for (unsigned int c = 0; c < dim; ++c)
                {
                  node_dof[c]              = dofs[fe.component_to_system_index(c, base_index)];
                  dof_to_node[node_dof[c]] = node;
                  dof_to_component[node_dof[c]] = c;
                }
              node_to_dofs.push_back(node_dof);
            }
        }
    }



    template <int dim>
    unsigned int
    LagrangianSolid<dim>::node_at(const Point<dim> &X, const std::string &entry) const
    {
      const double tolerance = 1e-8 * cell_size_range().first;
      for (unsigned int n = 0; n < reference_nodes.size(); ++n)
        if (reference_nodes[n].distance(X) <= tolerance)
          return n;
      std::ostringstream message;
      message << entry << ": no solid node at the reference position (" << X << ")";
      throw InputError(message.str());
    }



    template <int dim>
    Point<dim>
    LagrangianSolid<dim>::current_node(const unsigned int n) const
    {
      Point<dim> x = reference_nodes[n];
      for (unsigned int c = 0; c < dim; ++c)
        x[c] += displacement[node_to_dofs[n][c]];
      return x;
    }



    template <int dim>
    std::vector<unsigned int>
    LagrangianSolid<dim>::boundary_nodes(const std::vector<types::boundary_id> &ids,
                                         const std::string                     &entry) const
    {
      const auto mesh_ids = triangulation.get_boundary_ids();
      for (const auto id : ids)
        IFEM_CHECK_INPUT(std::find(mesh_ids.begin(), mesh_ids.end(), id) != mesh_ids.end(),
                         entry + ": the solid mesh has no boundary id " + std::to_string(id));
      const std::set<types::boundary_id> id_set(ids.begin(), ids.end());
      // the shared triangulation knows every cell: the result is the same on every rank
      std::set<unsigned int>               nodes;
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_face());
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && id_set.count(face->boundary_id()))
            {
              face->get_dof_indices(dofs);
              for (const auto d : dofs)
                nodes.insert(dof_to_node[d]);
            }
      return {nodes.begin(), nodes.end()};
    }



    template <int dim>
    double
    LagrangianSolid<dim>::current_volume() const
    {
      const FEValuesExtractors::Vector displacements(0);
      FEValues<dim> fe_values(mapping, fe, quadrature, update_gradients | update_JxW_values);
      std::vector<Tensor<2, dim>> grad_u(quadrature.size());
      double                      volume = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[displacements].get_function_gradients(displacement, grad_u);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              volume += determinant(unit_symmetric_tensor<dim>() + grad_u[q]) * fe_values.JxW(q);
          }
      return Utilities::MPI::sum(volume, communicator);
    }



    template <int dim>
    std::pair<double, double>
    LagrangianSolid<dim>::cell_size_range() const
    {
      double h_min = std::numeric_limits<double>::max(), h_max = 0;
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          h_min = std::min(h_min, cell->diameter());
          h_max = std::max(h_max, cell->diameter());
        }
      return {h_min, h_max};
    }



    namespace
    {
      template <typename Cell>
      std::string
      inverted_element_message(const Cell        &cell,
                               const double       J,
                               const std::string &time_label,
                               const double       time)
      {
        std::ostringstream message;
        message << "solid element inverted: cell " << cell->id().to_string()
                << " (reference centre " << cell->center() << ") has J = " << J << " at "
                << time_label << " = " << time;
        return message.str();
      }
    } // namespace



    template <int dim>
    Vector<double>
    LagrangianSolid<dim>::lumped_mass() const
    {
      Vector<double> m(dof_handler.n_dofs());
      FEValues<dim>  fe_values(mapping, fe, quadrature, update_values | update_JxW_values);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell->get_dof_indices(dofs);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                m[dofs[i]] += rho_s * fe_values.shape_value(i, q) * fe_values.JxW(q);
          }
      sum_over_ranks(m, communicator);
      return m;
    }



    template <int dim>
    void
    LagrangianSolid<dim>::internal_force(const Vector<double> &u, Vector<double> &f) const
    {
      f.reinit(dof_handler.n_dofs());
      const FEValuesExtractors::Vector displacements(0);
      FEValues<dim> fe_values(mapping, fe, quadrature, update_gradients | update_JxW_values);
      std::vector<Tensor<2, dim>>          grad_u(quadrature.size());
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      Vector<double>                       cell_force(fe.n_dofs_per_cell());
      std::string                          error;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && error.empty())
          {
            fe_values.reinit(cell);
            cell->get_dof_indices(dofs);
            fe_values[displacements].get_function_gradients(u, grad_u);
            cell_force = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                const Tensor<2, dim> F = unit_symmetric_tensor<dim>() + grad_u[q];
                const double         J = determinant(F);
                if (!(J > 0))
                  {
                    error = inverted_element_message(cell, J, time_label, time);
                    break;
                  }
                const Tensor<2, dim> P = material->first_piola_kirchhoff(F);
                for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                  cell_force[i] += scalar_product(P, fe_values[displacements].gradient(i, q)) *
                                   fe_values.JxW(q);
              }
            for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
              f[dofs[i]] += cell_force[i];
          }
      throw_on_all_ranks_if_any<RunAborted>(error, communicator);
      sum_over_ranks(f, communicator);
    }



    template <int dim>
    void
    LagrangianSolid<dim>::artificial_fluid_viscous_force(const Vector<double> &u,
                                                         const Vector<double> &v,
                                                         const double          mu,
                                                         Vector<double>       &f) const
    {
      f.reinit(dof_handler.n_dofs());
      const FEValuesExtractors::Vector displacements(0);
      FEValues<dim> fe_values(mapping, fe, quadrature, update_gradients | update_JxW_values);
      std::vector<Tensor<2, dim>>          grad_u(quadrature.size()), grad_v(quadrature.size());
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      std::string                          error;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && error.empty())
          {
            fe_values.reinit(cell);
            cell->get_dof_indices(dofs);
            fe_values[displacements].get_function_gradients(u, grad_u);
            fe_values[displacements].get_function_gradients(v, grad_v);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                const Tensor<2, dim> F = unit_symmetric_tensor<dim>() + grad_u[q];
                const double         J = determinant(F);
                if (!(J > 0))
                  {
                    error = inverted_element_message(cell, J, time_label, time);
                    break;
                  }
                const Tensor<2, dim> F_inv = invert(F);
                const Tensor<2, dim> L     = grad_v[q] * F_inv; // grad_x v
                const Tensor<2, dim> P     = J * mu * (L + transpose(L)) * transpose(F_inv);
                for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                  f[dofs[i]] += scalar_product(P, fe_values[displacements].gradient(i, q)) *
                                fe_values.JxW(q);
              }
          }
      throw_on_all_ranks_if_any<RunAborted>(error, communicator);
      sum_over_ranks(f, communicator);
    }



    template <int dim>
    void
    LagrangianSolid<dim>::gravity_force(const std::vector<double> &g, Vector<double> &f) const
    {
      f.reinit(dof_handler.n_dofs());
      if (g.empty())
        return;
      const Vector<double> m = lumped_mass(); // integral of rho_s N_I: exact for the load
      for (types::global_dof_index d = 0; d < f.size(); ++d)
        f[d] = m[d] * g[dof_to_component[d]];
    }



    template <int dim>
    void
    LagrangianSolid<dim>::interaction_force(const Vector<double>      &u,
                                            const Vector<double>      &v,
                                            const Vector<double>      &a,
                                            const Vector<double>      &mass,
                                            const std::vector<double> &g,
                                            const double               rho_f,
                                            const double               mu_f,
                                            Vector<double>            &F) const
    {
      internal_force(u, F);
      F *= -1.;
      if (mu_f > 0)
        {
          Vector<double> viscous;
          artificial_fluid_viscous_force(u, v, mu_f, viscous);
          F += viscous;
        }
      const double excess = 1. - rho_f / rho_s;
      for (types::global_dof_index d = 0; d < F.size(); ++d)
        F[d] -= excess * mass[d] * (a[d] - (g.empty() ? 0. : g[dof_to_component[d]]));
    }



    template <int dim>
    void
    LagrangianSolid<dim>::reinit_matrix(TrilinosWrappers::SparseMatrix  &matrix,
                                        const AffineConstraints<double> &constraints) const
    {
      const IndexSet         relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);
      DynamicSparsityPattern dsp(relevant);
      DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
      SparsityTools::distribute_sparsity_pattern(dsp, owned_dofs, communicator, relevant);
      matrix.reinit(owned_dofs, owned_dofs, dsp, communicator);
    }



    template <int dim>
    template <typename CellAction>
    void
    LagrangianSolid<dim>::tangent_cell_loop(const Vector<double> &u,
                                            const CellAction     &action) const
    {
      const unsigned int               n = fe.n_dofs_per_cell();
      const FEValuesExtractors::Vector displacements(0);
      FEValues<dim> fe_values(mapping, fe, quadrature, update_gradients | update_JxW_values);
      std::vector<Tensor<2, dim>>          grad_u(quadrature.size());
      std::vector<Tensor<2, dim>>          grad_N(n), A_grad_N(n);
      std::vector<types::global_dof_index> dofs(n);
      FullMatrix<double>                   cell_matrix(n, n);
      Vector<double>                       cell_force(n);
      std::string                          error;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && error.empty())
          {
            fe_values.reinit(cell);
            cell->get_dof_indices(dofs);
            fe_values[displacements].get_function_gradients(u, grad_u);
            cell_matrix = 0;
            cell_force  = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                const Tensor<2, dim> F = unit_symmetric_tensor<dim>() + grad_u[q];
                const double         J = determinant(F);
                if (!(J > 0))
                  {
                    error = inverted_element_message(cell, J, time_label, time);
                    break;
                  }
                Tensor<2, dim> P;
                Tensor<4, dim> A;
                material->stress_and_tangent(F, P, A);
                const double JxW = fe_values.JxW(q);
                for (unsigned int j = 0; j < n; ++j)
                  {
                    grad_N[j]   = fe_values[displacements].gradient(j, q);
                    A_grad_N[j] = double_contract<2, 0, 3, 1>(A, grad_N[j]);
                  }
                for (unsigned int i = 0; i < n; ++i)
                  {
                    cell_force[i] += scalar_product(P, grad_N[i]) * JxW;
                    for (unsigned int j = 0; j < n; ++j)
                      cell_matrix(i, j) += scalar_product(grad_N[i], A_grad_N[j]) * JxW;
                  }
              }
            if (error.empty())
              action(dofs, cell_matrix, cell_force);
          }
      throw_on_all_ranks_if_any<RunAborted>(error, communicator);
    }



    template <int dim>
    void
    LagrangianSolid<dim>::assemble_tangent(const Vector<double>            &u,
                                           const double                     stiffness_factor,
                                           const AffineConstraints<double> &constraints,
                                           TrilinosWrappers::SparseMatrix  &matrix,
                                           Vector<double>                  &f) const
    {
      matrix = 0;
      f.reinit(dof_handler.n_dofs());
      tangent_cell_loop(u,
                        [&](const std::vector<types::global_dof_index> &dofs,
                            FullMatrix<double>                         &cell_matrix,
                            const Vector<double>                       &cell_force) {
                          for (unsigned int i = 0; i < dofs.size(); ++i)
                            f[dofs[i]] += cell_force[i];
                          cell_matrix *= stiffness_factor;
                          constraints.distribute_local_to_global(cell_matrix, dofs, matrix);
                        });
      matrix.compress(VectorOperation::add);
      sum_over_ranks(f, communicator);
    }



    template <int dim>
    void
    LagrangianSolid<dim>::tangent_stiffness(const Vector<double> &u,
                                            SparseMatrix<double> &K,
                                            Vector<double>       &f) const
    {
      if (full_sparsity.n_rows() != dof_handler.n_dofs())
        {
          // every cell's couplings, not only the locally owned ones
          DynamicSparsityPattern               dsp(dof_handler.n_dofs());
          std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
          for (const auto &cell : dof_handler.active_cell_iterators())
            {
              cell->get_dof_indices(dofs);
              for (const auto i : dofs)
                dsp.add_entries(i, dofs.begin(), dofs.end());
            }
          full_sparsity.copy_from(dsp);
        }
      if (K.empty() || &K.get_sparsity_pattern() != &full_sparsity)
        K.reinit(full_sparsity);
      K = 0;
      f.reinit(dof_handler.n_dofs());
      tangent_cell_loop(u,
                        [&](const std::vector<types::global_dof_index> &dofs,
                            const FullMatrix<double>                   &cell_matrix,
                            const Vector<double>                       &cell_force) {
                          for (unsigned int i = 0; i < dofs.size(); ++i)
                            {
                              f[dofs[i]] += cell_force[i];
                              for (unsigned int j = 0; j < dofs.size(); ++j)
                                K.add(dofs[i], dofs[j], cell_matrix(i, j));
                            }
                        });
      sum_over_ranks(f, communicator);
      if (Utilities::MPI::n_mpi_processes(communicator) > 1)
        {
          // the same full matrix on every rank: sum the entries (same pattern everywhere)
          Vector<double> values(K.n_nonzero_elements());
          unsigned int   k = 0;
          for (auto it = K.begin(); it != K.end(); ++it)
            values[k++] = it->value();
          sum_over_ranks(values, communicator);
          k = 0;
          for (auto it = K.begin(); it != K.end(); ++it)
            it->value() = values[k++];
        }
    }



    template <int dim>
    void
    LagrangianSolid<dim>::assemble_mass(const bool                       lumped,
                                        const AffineConstraints<double> &constraints,
                                        TrilinosWrappers::SparseMatrix  &matrix) const
    {
      matrix               = 0;
      const unsigned int n = fe.n_dofs_per_cell();
      FEValues<dim>      fe_values(mapping, fe, quadrature, update_values | update_JxW_values);
      std::vector<types::global_dof_index> dofs(n);
      FullMatrix<double>                   cell_matrix(n, n);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell->get_dof_indices(dofs);
            cell_matrix = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  if (fe.system_to_component_index(i).first ==
                      fe.system_to_component_index(j).first)
                    {
                      const double m = rho_s * fe_values.shape_value(i, q) *
                                       fe_values.shape_value(j, q) * fe_values.JxW(q);
                      cell_matrix(i, lumped ? i : j) += m;
                    }
            constraints.distribute_local_to_global(cell_matrix, dofs, matrix);
          }
      matrix.compress(VectorOperation::add);
    }



    template <int dim>
    void
    LagrangianSolid<dim>::attach_output(DataOut<dim> &data_out) const
    {
      std::vector<DataComponentInterpretation::DataComponentInterpretation> vector_kind(
        dim, DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(dof_handler,
                               displacement,
                               std::vector<std::string>(dim, "displacement"),
                               vector_kind);
      data_out.add_data_vector(dof_handler,
                               velocity,
                               std::vector<std::string>(dim, "velocity"),
                               vector_kind);
      stress_postprocessor = std::make_unique<StressPostprocessor<dim>>(*material);
      data_out.add_data_vector(dof_handler, displacement, *stress_postprocessor);
    }



    template <int dim>
    std::unique_ptr<Mapping<dim>>
    LagrangianSolid<dim>::deformed_mapping() const
    {
      return std::make_unique<MappingQEulerian<dim, Vector<double>>>(fe.degree,
                                                                     dof_handler,
                                                                     displacement);
    }



    template class LagrangianSolid<2>;
    template class LagrangianSolid<3>;
  } // namespace solid
} // namespace ifem
