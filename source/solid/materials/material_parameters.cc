#include <ifem/base/input_error.h>
#include <ifem/base/named_values.h>
#include <ifem/solid/materials/hooke.h>
#include <ifem/solid/materials/law_material.h>
#include <ifem/solid/materials/material_parameters.h>
#include <ifem/solid/materials/mooney_rivlin.h>
#include <ifem/solid/materials/neo_hookean.h>
#include <ifem/solid/materials/st_venant_kirchhoff.h>

#include <sstream>

namespace ifem
{
  namespace solid
  {
    namespace
    {
      const NamedValues<bool> constant_forms = {{"young poisson", true}, {"model", false}};
      const NamedValues<bool> plane_models = {{"plane strain", false}, {"plane stress", true}};
    } // namespace



    void
    MaterialParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solid material");
      {
        prm.add_parameter("Model",
                          model,
                          "mooney rivlin: the paper's Eq. 14 (C1, C2, Bulk modulus); "
                          "neo hookean: C1 (J^-2/3 I1 - 3) + kappa/4 (J^2 - 1 - 2 ln J); "
                          "st venant kirchhoff: S = lambda tr(E) I + 2 mu E; hooke: the "
                          "paper's Eq. 16, linear in the Green strain, rotated with the body.",
                          Patterns::Selection(
                            "mooney rivlin|neo hookean|st venant kirchhoff|hooke"));
        constant_forms.add_parameter(
          prm,
          "Constants",
          young_poisson,
          "young poisson: the model's constants follow from Young's modulus "
          "and Poisson's ratio (C1 = mu/2, C2 = 0, kappa = E/(3(1-2nu)), "
          "Lame lambda and mu); model: give the model's own constants "
          "(mooney rivlin: C1, C2, Bulk modulus; neo hookean: C1, Bulk "
          "modulus; st venant kirchhoff: Shear modulus, Lame lambda; hooke "
          "always takes Young's modulus and Poisson's ratio).");
        prm.add_parameter("Young's modulus", young_modulus, "E", Patterns::Double(0));
        prm.add_parameter("Poisson's ratio",
                          poisson_ratio,
                          "nu; 0.5 only where the model stays finite (hooke in plane "
                          "stress).",
                          Patterns::Double(-1, 0.5));
        prm.add_parameter("C1", C1, "Mooney-Rivlin / neo-Hookean C1.", Patterns::Double(0));
        prm.add_parameter("C2", C2, "Mooney-Rivlin C2.", Patterns::Double(0));
        prm.add_parameter("Bulk modulus", bulk_modulus, "kappa.", Patterns::Double(0));
        prm.add_parameter("Shear modulus", shear_modulus, "Lame mu.", Patterns::Double(0));
        prm.add_parameter("Lame lambda", lame_lambda, "Lame lambda.", Patterns::Double(0));
        plane_models.add_parameter(
          prm,
          "Plane model",
          plane_stress,
          "In 2D: plane strain (F_zz = 1, every model) or plane stress "
          "(sigma_zz = 0, the hooke model: the paper's Eq. 16). Ignored in "
          "3D.");
        prm.add_parameter("Density", density, "Solid density rho_s.", Patterns::Double(0));
      }
      prm.leave_subsection();
    }



    void
    MaterialParameters::check() const
    {
      IFEM_CHECK_INPUT(density > 0, "Solid material/Density must be positive");
    }



    template <int dim>
    std::unique_ptr<Material<dim>>
    create_material(const MaterialParameters &p)
    {
      const std::string section      = "Solid material/";
      const bool        plane_stress = (dim == 2 && p.plane_stress);
      IFEM_CHECK_INPUT(!plane_stress || p.model == "hooke",
                       section +
                         "Plane model = plane stress: only the hooke model has a "
                         "plane stress form here; the " +
                         p.model + " model is plane strain in 2D");

      const double E  = p.young_modulus;
      const double nu = p.poisson_ratio;
      const double mu = E / (2 * (1 + nu));
      // the moduli that are infinite at nu = 1/2: a clear error, never an infinity
      auto needs_compressible = [&](const std::string &what) {
        std::ostringstream message;
        message << section << "Poisson's ratio = " << nu << ": the " << p.model
                << " model needs a finite " << what << ", which nu = 0.5 makes infinite; "
                << "give nu < 0.5"
                << (p.model == "hooke" ? std::string(dim == 2 ? " or Plane model = plane "
                                                                "stress" :
                                                                "") :
                                         std::string(" or Constants = model"));
        IFEM_CHECK_INPUT(nu < 0.5 - 1e-12, message.str());
      };
      if (p.young_poisson || p.model == "hooke")
        IFEM_CHECK_INPUT(E > 0, section + "Young's modulus must be positive");

      if (p.model == "mooney rivlin")
        {
          MooneyRivlin law{p.C1, p.C2, p.bulk_modulus};
          if (p.young_poisson)
            {
              needs_compressible("bulk modulus E/(3(1-2nu))");
              law = MooneyRivlin{mu / 2, 0, E / (3 * (1 - 2 * nu))};
            }
          IFEM_CHECK_INPUT(law.C1 + law.C2 > 0 && law.kappa > 0,
                           section + "C1 + C2 and Bulk modulus must be positive");
          return std::make_unique<LawMaterial<dim, MooneyRivlin>>(law);
        }
      else if (p.model == "neo hookean")
        {
          NeoHookean law{p.C1, p.bulk_modulus};
          if (p.young_poisson)
            {
              needs_compressible("bulk modulus E/(3(1-2nu))");
              law = NeoHookean{mu / 2, E / (3 * (1 - 2 * nu))};
            }
          IFEM_CHECK_INPUT(law.C1 > 0 && law.kappa > 0,
                           section + "C1 and Bulk modulus must be positive");
          return std::make_unique<LawMaterial<dim, NeoHookean>>(law);
        }
      else if (p.model == "st venant kirchhoff")
        {
          StVenantKirchhoff law{p.lame_lambda, p.shear_modulus};
          if (p.young_poisson)
            {
              needs_compressible("Lame constant lambda = E nu/((1+nu)(1-2nu))");
              law = StVenantKirchhoff{E * nu / ((1 + nu) * (1 - 2 * nu)), mu};
            }
          IFEM_CHECK_INPUT(law.mu > 0, section + "Shear modulus must be positive");
          return std::make_unique<LawMaterial<dim, StVenantKirchhoff>>(law);
        }
      else
        {
          AssertThrow(p.model == "hooke", ExcInternalError());
          if (plane_stress)
            return std::make_unique<LawMaterial<dim, Hooke>>(
              Hooke{E * nu / (1 - nu * nu), mu, true});
          needs_compressible("Lame constant lambda = E nu/((1+nu)(1-2nu))");
          return std::make_unique<LawMaterial<dim, Hooke>>(
            Hooke{E * nu / ((1 + nu) * (1 - 2 * nu)), mu, false});
        }
    }

    template std::unique_ptr<Material<2>>
    create_material<2>(const MaterialParameters &);
    template std::unique_ptr<Material<3>>
    create_material<3>(const MaterialParameters &);
  } // namespace solid
} // namespace ifem
