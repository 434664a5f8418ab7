#pragma once

#include <deal.II/base/symmetric_tensor.h>

#include <deal.II/differentiation/ad/sacado_math.h>
#include <deal.II/differentiation/ad/sacado_number_types.h>
#include <deal.II/differentiation/ad/sacado_product_types.h>

#include <ifem/solid/materials/law_material.h>

#include <Sacado.hpp>

// deal.II 9.4 declares the product types of Sacado's DFad only: those of SFad (derivatives
// of a size fixed at compile time, on the stack), which the tangents below use
DEAL_II_NAMESPACE_OPEN
namespace internal
{
  template <typename T, int N>
  struct ProductTypeImpl<Sacado::Fad::SFad<T, N>, double>
  {
    using type = Sacado::Fad::SFad<T, N>;
  };
  template <typename T, int N>
  struct ProductTypeImpl<double, Sacado::Fad::SFad<T, N>>
  {
    using type = Sacado::Fad::SFad<T, N>;
  };
  template <typename T, int N>
  struct ProductTypeImpl<Sacado::Fad::SFad<T, N>, Sacado::Fad::SFad<T, N>>
  {
    using type = Sacado::Fad::SFad<T, N>;
  };
} // namespace internal
template <typename T, int N>
struct EnableIfScalar<Sacado::Fad::SFad<T, N>>
{
  using type = Sacado::Fad::SFad<T, N>;
};
DEAL_II_NAMESPACE_CLOSE

namespace ifem
{
  namespace solid
  {
    namespace internal
    {
      /** F (dim x dim) embedded in 3D with F_zz = 1 in 2D. */
      template <int dim, typename Number>
      Tensor<2, 3, Number>
      embed(const Tensor<2, dim, Number> &F)
      {
        Tensor<2, 3, Number> F3;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            F3[i][j] = (i < dim && j < dim) ? F[i][j] : Number(i == j ? 1. : 0.);
        return F3;
      }
    } // namespace internal



    template <int dim, typename Law>
    Tensor<2, dim>
    LawMaterial<dim, Law>::first_piola_kirchhoff(const Tensor<2, dim> &F) const
    {
      const Tensor<2, 3> P3 = law.first_piola_kirchhoff(internal::embed<dim>(F));
      Tensor<2, dim>     P;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          P[i][j] = P3[i][j];
      return P;
    }



    template <int dim, typename Law>
    void
    LawMaterial<dim, Law>::stress_and_tangent(const Tensor<2, dim> &F,
                                              Tensor<2, dim>       &P,
                                              Tensor<4, dim>       &A) const
    {
      // the dim x dim derivatives on the stack: DFad's heap-allocated ones made every
      // temporary of the law's expressions a malloc and a free
      using ADNumber = Sacado::Fad::SFad<double, dim * dim>;
      Tensor<2, dim, ADNumber> F_ad;
      for (unsigned int k = 0; k < dim; ++k)
        for (unsigned int l = 0; l < dim; ++l)
          F_ad[k][l] = ADNumber(dim * dim, k * dim + l, F[k][l]);
      const Tensor<2, 3, ADNumber> P3 = law.first_piola_kirchhoff(internal::embed<dim>(F_ad));
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          {
            P[i][j] = P3[i][j].val();
            for (unsigned int k = 0; k < dim; ++k)
              for (unsigned int l = 0; l < dim; ++l)
                A[i][j][k][l] = P3[i][j].dx(k * dim + l);
          }
    }



    template <int dim, typename Law>
    Tensor<2, 3>
    LawMaterial<dim, Law>::cauchy_stress(const Tensor<2, dim> &F) const
    {
      const Tensor<2, 3> F3 = internal::embed<dim>(F);
      const Tensor<2, 3> P3 = law.first_piola_kirchhoff(F3);
      return P3 * transpose(F3) / determinant(F3);
    }
  } // namespace solid
} // namespace ifem
