#include <deal.II/base/symmetric_tensor.h>

#include <ifem/base/input_error.h>
#include <ifem/solid/materials/hooke.h>
#include <ifem/solid/materials/law_material.templates.h>

#include <sstream>

namespace ifem
{
  namespace solid
  {
    namespace
    {
      /**
       * The rotation R of the polar decomposition F = R U (det F > 0), by Higham's Newton
       * iteration R <- (R + R^{-T}) / 2, which converges quadratically and can be
       * differentiated through (it is made of products and inverses only).
       */
      template <typename Number>
      Tensor<2, 3, Number>
      polar_rotation(const Tensor<2, 3, Number> &F)
      {
        Tensor<2, 3, Number> R      = F;
        double               change = 0;
        for (unsigned int it = 0; it < 50; ++it)
          {
            const Tensor<2, 3, Number> next = 0.5 * (R + transpose(invert(R)));
            change                          = 0;
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = 0; j < 3; ++j)
                change =
                  std::max(change,
                           std::abs(Sacado::ScalarValue<Number>::eval(next[i][j] - R[i][j])));
            R = next;
            if (change < 1e-15)
              break;
          }
        // quadratic convergence reaches round-off in a few steps for det F > 0; what has
        // not converged in 50 is a (nearly) inverted or degenerate F
        if (!(change < 1e-12))
          {
            std::ostringstream message;
            message << "solid: the polar decomposition F = R U (Hooke) did not converge in 50 "
                       "iterations (last change "
                    << change
                    << ", det F = " << Sacado::ScalarValue<Number>::eval(determinant(F))
                    << "): the element is inverted or degenerate";
            throw RunAborted(message.str());
          }
        return R;
      }
    } // namespace



    template <typename Number>
    Tensor<2, 3, Number>
    Hooke::first_piola_kirchhoff(const Tensor<2, 3, Number> &F) const
    {
      const Tensor<2, 3>         I         = unit_symmetric_tensor<3>();
      const Tensor<2, 3, Number> E         = 0.5 * (transpose(F) * F - I);
      const Number               a         = lambda * trace(E);
      Tensor<2, 3, Number>       sigma_hat = a * I + (2. * mu) * E;
      if (plane_stress)
        sigma_hat[2][2] = 0;
      const Tensor<2, 3, Number> R     = polar_rotation(F);
      const Tensor<2, 3, Number> sigma = R * sigma_hat * transpose(R);
      const Number               J     = determinant(F);
      return J * sigma * transpose(invert(F));
    }

    template class LawMaterial<2, Hooke>;
    template class LawMaterial<3, Hooke>;
  } // namespace solid
} // namespace ifem
