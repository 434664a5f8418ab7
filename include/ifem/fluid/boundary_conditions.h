#pragma once

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/fe/component_mask.h>

#include <ifem/base/parsed_function.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  namespace fluid
  {
    /**
     * The text of the subsection "Fluid boundary conditions", as a scene file states it;
     * BoundaryConditions reads it (its documentation says the syntax).
     */
    struct BoundaryConditionParameters
    {
      /** Declares the entries, each bound to its member. */
      void
      add_parameters(ParameterHandler &prm);

      std::string dirichlet;
      std::string traction;
      std::string constants;
    };

    /**
     * The fluid's boundary conditions as a scene file states them, in the subsection
     * "Fluid boundary conditions":
     *
     * - `Dirichlet = ids : components : expressions | ...` prescribes velocity components
     *   (`u`, `v`, `w`, or `velocity` for all) on boundary ids, one expression of x, y, z, t
     *   per named component, separated by ';'. Example:
     *   `0 : u, v : 4*U*y*(H-y)/H^2; 0 | 2, 3 : velocity : 0; 0`.
     *   A mask naming only `u` imposes v_x alone (a symmetry line).
     * - `Traction = ids : expressions | ...` prescribes the traction (dim expressions).
     * - Every other boundary is do-nothing (zero traction).
     * - `Constants = name = value, ...` are available in all expressions.
     *
     * The object then provides the Dirichlet functions and component masks per boundary id
     * and the traction function for the assembly. check_boundary_ids() refuses ids that the
     * mesh does not have.
     */
    template <int dim>
    class BoundaryConditions
    {
    public:
      /**
       * The conditions @p parameters state. Throws InputError naming the entry when one is
       * not understood or names a boundary id twice.
       */
      explicit BoundaryConditions(const BoundaryConditionParameters &parameters);

      /** Throws InputError if a condition names a boundary id not in @p mesh_ids. */
      void
      check_boundary_ids(const std::set<types::boundary_id> &mesh_ids) const;

      /** Sets the time of all functions. */
      void
      set_time(const double t);

      /** A Dirichlet condition: its ids, mask (dim+1 components) and function. */
      struct Dirichlet
      {
        std::vector<types::boundary_id>      ids;
        ComponentMask                        mask;
        std::unique_ptr<FunctionParser<dim>> function; ///< dim+1 components
        bool                                 time_dependent = false;
      };

      /** A traction condition: its ids and function (dim components). */
      struct Traction
      {
        std::vector<types::boundary_id>      ids;
        std::unique_ptr<FunctionParser<dim>> function;
      };

      const std::vector<Dirichlet> &
      dirichlet() const
      {
        return dirichlet_conditions;
      }

      const std::vector<Traction> &
      traction() const
      {
        return traction_conditions;
      }

      /** The traction on @p id, or nullptr when @p id has none (do-nothing). */
      const FunctionParser<dim> *
      traction_on(const types::boundary_id id) const;

      /** True if any Dirichlet value changes in time (constraints must be rebuilt). */
      bool
      dirichlet_is_time_dependent() const;

      /** True if every velocity component is prescribed on all of @p mesh_ids: then the
       * pressure is fixed only up to a constant. */
      bool
      velocity_prescribed_everywhere(const std::set<types::boundary_id> &mesh_ids) const;

      /** A human-readable list of the conditions, for the start-up report. */
      std::string
      describe(const std::set<types::boundary_id> &mesh_ids) const;

      /** The constants of the "Constants" entry (e.g. for the body force and exact solution).
       */
      const std::map<std::string, double> &
      constants() const
      {
        return function_constants;
      }

    private:
      std::vector<Dirichlet>        dirichlet_conditions;
      std::vector<Traction>         traction_conditions;
      std::map<std::string, double> function_constants;
    };

  } // namespace fluid
} // namespace ifem
