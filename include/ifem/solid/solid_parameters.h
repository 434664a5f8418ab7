#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

#include <string>
#include <vector>

namespace ifem
{
  using namespace dealii;

  namespace solid
  {
    /**
     * The solid's discretisation and loads (subsection "Solid"), and how a solid-only scene
     * solves for its displacement (static Newton or generalised-alpha dynamics). Inside an
     * IFEM scene the solid never solves for its displacement: only the first entries apply.
     */
    struct SolidParameters
    {
      /** Declares the entries of "Solid", each bound to its member. */
      void
      add_parameters(ParameterHandler &prm);

      /** After parsing: refuses a gravity or a tracked point without @p dim components. */
      void
      check(const unsigned int dim) const;

      unsigned int                     degree = 1;
      std::vector<types::boundary_id>  fixed_boundary_ids;
      std::vector<double>              gravity; ///< empty: no gravity
      std::vector<std::vector<double>> tracked_points;

      bool         dynamic         = false;
      double       spectral_radius = 1;     ///< of generalised-alpha
      bool         newmark         = false; ///< Newmark average acceleration instead
      bool         lumped_mass     = false; ///< in a solid-only dynamic scene
      unsigned int load_steps      = 1;
      double       tolerance       = 1e-10;
      unsigned int max_iterations  = 30;
    };
  } // namespace solid
} // namespace ifem
