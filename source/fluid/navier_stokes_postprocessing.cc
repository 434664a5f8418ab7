// What NavierStokes computes from a solution: point pressures, errors against an exact
// solution, and its fields for output. Kept apart from the set-up, the assembly and the time
// step (navier_stokes.cc, navier_stokes_assembly.cc, navier_stokes_time_step.cc), which they
// do not touch.

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/numerics/vector_tools.h>

#include <ifem/base/input_error.h>
#include <ifem/fluid/navier_stokes.h>

#include <algorithm>
#include <unordered_set>

namespace ifem
{
  namespace fluid
  {
    namespace
    {
      /** Vorticity: the scalar dv/dx - du/dy in 2D, the vector curl v in 3D. */
      template <int dim>
      class VorticityPostprocessor : public DataPostprocessor<dim>
      {
      public:
        void
        evaluate_vector_field(const DataPostprocessorInputs::Vector<dim> &inputs,
                              std::vector<Vector<double>> &computed) const override
        {
          for (unsigned int q = 0; q < inputs.solution_gradients.size(); ++q)
            {
              const auto &g = inputs.solution_gradients[q];
              if (dim == 2)
                computed[q](0) = g[1][0] - g[0][1];
              else
                {
                  computed[q](0) = g[2][1] - g[1][2];
                  computed[q](1) = g[0][2] - g[2][0];
                  computed[q](2) = g[1][0] - g[0][1];
                }
            }
        }

        std::vector<std::string>
        get_names() const override
        {
          return std::vector<std::string>(dim == 2 ? 1 : dim, "vorticity");
        }

        std::vector<DataComponentInterpretation::DataComponentInterpretation>
        get_data_component_interpretation() const override
        {
          return std::vector<DataComponentInterpretation::DataComponentInterpretation>(
            dim == 2 ? 1 : dim,
            dim == 2 ? DataComponentInterpretation::component_is_scalar :
                       DataComponentInterpretation::component_is_part_of_vector);
        }

        UpdateFlags
        get_needed_update_flags() const override
        {
          return update_gradients;
        }
      };
    } // namespace



    template <int dim>
    double
    NavierStokes<dim>::pressure_at(const Point<dim> &point) const
    {
      // the mesh is fixed: find the cell holding a point once, then reuse it
      auto cached = std::find_if(point_cache.begin(),
                                 point_cache.end(),
                                 [&](const auto &entry) { return entry.point == point; });
      if (cached == point_cache.end())
        {
          PointLocation location;
          location.point = point;
          try
            {
              const auto cell_and_point =
                GridTools::find_active_cell_around_point(mapping, dof_handler, point);
              if (cell_and_point.first.state() == IteratorState::valid &&
                  cell_and_point.first->is_locally_owned())
                {
                  location.cell = cell_and_point.first;
                  location.unit_point =
                    GeometryInfo<dim>::project_to_unit_cell(cell_and_point.second);
                  location.owned = true;
                }
            }
          catch (...)
            {
              // not on this rank's part of the mesh
            }
          point_cache.push_back(location);
          cached = point_cache.end() - 1;
        }

      double value = 0, found = 0;
      if (cached->owned)
        {
          const Quadrature<dim> q(cached->unit_point);
          FEValues<dim>         fe_values(mapping, fe, q, update_values);
          std::vector<double>   p(1);
          fe_values.reinit(cached->cell);
          fe_values[FEValuesExtractors::Scalar(dim)].get_function_values(solution(), p);
          value = p[0];
          found = 1;
        }
      found = Utilities::MPI::sum(found, mpi_communicator);
      value = Utilities::MPI::sum(value, mpi_communicator);
      if (found == 0)
        {
          std::ostringstream s;
          s << "the point (" << point << ") is not inside the fluid mesh";
          throw InputError(s.str());
        }
      return value / found;
    }



    template <int dim>
    std::pair<double, double>
    NavierStokes<dim>::energy_and_divergence() const
    {
      const QGauss<dim>                    quadrature(parameters.velocity_degree + 1);
      FEValues<dim>                        values(mapping,
                           fe,
                           quadrature,
                           update_values | update_gradients | update_JxW_values);
      const FEValuesExtractors::Vector     velocity(0);
      std::vector<Tensor<1, dim>>          v(quadrature.size());
      std::vector<double>                  div(quadrature.size());
      double                               energy = 0, divergence = 0;
      const TrilinosWrappers::MPI::Vector &u = solution();
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            values.reinit(cell);
            values[velocity].get_function_values(u, v);
            values[velocity].get_function_divergences(u, div);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                energy += 0.5 * v[q] * v[q] * values.JxW(q);
                divergence += div[q] * div[q] * values.JxW(q);
              }
          }
      return {Utilities::MPI::sum(energy, mpi_communicator),
              std::sqrt(Utilities::MPI::sum(divergence, mpi_communicator))};
    }



    template <int dim>
    std::array<double, 3>
    NavierStokes<dim>::errors_against(const Function<dim> &exact_solution) const
    {
      const QGauss<dim> quadrature(parameters.velocity_degree + 2);
      Vector<double>    cellwise(triangulation.n_active_cells());

      const ComponentSelectFunction<dim> velocity_mask(std::make_pair(0, dim), dim + 1);
      const ComponentSelectFunction<dim> pressure_mask(dim, dim + 1);

      const auto error = [&](const TrilinosWrappers::MPI::Vector &v,
                             const VectorTools::NormType          norm,
                             const ComponentSelectFunction<dim>  &mask) {
        VectorTools::integrate_difference(
          mapping, dof_handler, v, exact_solution, cellwise, quadrature, norm, &mask);
        return VectorTools::compute_global_error(triangulation, cellwise, norm);
      };
      const double u_l2 = error(solution(), VectorTools::L2_norm, velocity_mask);
      const double u_h1 = error(solution(), VectorTools::H1_seminorm, velocity_mask);

      // with a pinned pressure, compare with the exact pressure shifted to mean 0
      double exact_mean = 0;
      if (pin_pressure)
        {
          FEValues<dim> fe_values(mapping,
                                  fe,
                                  quadrature,
                                  update_quadrature_points | update_JxW_values);
          double        integral = 0, volume = 0;
          for (const auto &cell : dof_handler.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                fe_values.reinit(cell);
                for (unsigned int q = 0; q < quadrature.size(); ++q)
                  {
                    integral += exact_solution.value(fe_values.quadrature_point(q), dim) *
                                fe_values.JxW(q);
                    volume += fe_values.JxW(q);
                  }
              }
          exact_mean = Utilities::MPI::sum(integral, mpi_communicator) /
                       Utilities::MPI::sum(volume, mpi_communicator);
        }
      TrilinosWrappers::MPI::Vector shifted(locally_owned_dofs, mpi_communicator);
      shifted = solution();
      for (const auto i : owned_pressure_dofs)
        shifted(i) += exact_mean;
      shifted.compress(VectorOperation::add);
      TrilinosWrappers::MPI::Vector shifted_ghosted(locally_owned_dofs,
                                                    locally_relevant_dofs,
                                                    mpi_communicator);
      shifted_ghosted   = shifted;
      const double p_l2 = error(shifted_ghosted, VectorTools::L2_norm, pressure_mask);
      return {{u_l2, u_h1, p_l2}};
    }



    template <int dim>
    void
    NavierStokes<dim>::attach_output(DataOut<dim> &data_out) const
    {
      std::vector<std::string> names(dim, "velocity");
      names.emplace_back("pressure");
      std::vector<DataComponentInterpretation::DataComponentInterpretation> interpretation(
        dim, DataComponentInterpretation::component_is_part_of_vector);
      interpretation.push_back(DataComponentInterpretation::component_is_scalar);
      data_out.add_data_vector(dof_handler, solution(), names, interpretation);

      if (!vorticity_postprocessor)
        vorticity_postprocessor = std::make_unique<VorticityPostprocessor<dim>>();
      data_out.add_data_vector(dof_handler, solution(), *vorticity_postprocessor);

      subdomain_indicator.reinit(triangulation.n_active_cells());
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          subdomain_indicator(cell->active_cell_index()) =
            triangulation.locally_owned_subdomain();
      data_out.add_data_vector(subdomain_indicator, "subdomain");
    }



#define IFEM_INSTANTIATE(dim)                                                                  \
  template double                    NavierStokes<dim>::pressure_at(const Point<dim> &) const; \
  template std::pair<double, double> NavierStokes<dim>::energy_and_divergence() const;         \
  template std::array<double, 3>     NavierStokes<dim>::errors_against(const Function<dim> &)  \
    const;                                                                                     \
  template void NavierStokes<dim>::attach_output(DataOut<dim> &) const;

    IFEM_INSTANTIATE(2)
    IFEM_INSTANTIATE(3)
#undef IFEM_INSTANTIATE
  } // namespace fluid
} // namespace ifem
