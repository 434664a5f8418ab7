#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ifem/solid/materials/material.h>

#include <memory>
#include <string>

namespace ifem
{
  namespace solid
  {
    /**
     * The solid's material from the subsection "Solid material": the model, its constants
     * (as Young's modulus and Poisson's ratio, or as the model's own constants), the 2D
     * plane model and the density.
     */
    struct MaterialParameters
    {
      /** Declares the entries of "Solid material", each bound to its member. */
      void
      add_parameters(ParameterHandler &prm);

      /** After parsing: refuses a density the pattern lets through (zero). */
      void
      check() const;

      std::string model         = "mooney rivlin";
      bool        young_poisson = true;
      double      young_modulus = 1e4;
      double      poisson_ratio = 0.3;
      double      C1            = 0;
      double      C2            = 0;
      double      bulk_modulus  = 0;
      double      shear_modulus = 0;
      double      lame_lambda   = 0;
      bool        plane_stress  = false;
      double      density       = 1;
    };

    /**
     * The Material the parameters describe. Throws InputError naming the entry when a
     * constant is out of range for the model, e.g. Poisson's ratio 0.5 where the model would
     * need an infinite bulk modulus or Lame constant.
     */
    template <int dim>
    std::unique_ptr<Material<dim>>
    create_material(const MaterialParameters &parameters);
  } // namespace solid
} // namespace ifem
