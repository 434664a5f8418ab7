#pragma once

namespace ifem
{
  namespace lac
  {
    /**
     * A matrix or preconditioner for deal.II's Krylov solvers whose vmult(dst, src) is the
     * function @p F (a lambda of the caller, which must outlive this object).
     */
    template <typename VectorType, typename F>
    class FunctionOperator
    {
    public:
      explicit FunctionOperator(const F &function)
        : function(function)
      {
      }

      void
      vmult(VectorType &dst, const VectorType &src) const
      {
        function(dst, src);
      }

    private:
      const F &function;
    };

    /** FunctionOperator with its function's type deduced. */
    template <typename VectorType, typename F>
    FunctionOperator<VectorType, F>
    make_function_operator(const F &function)
    {
      return FunctionOperator<VectorType, F>(function);
    }
  } // namespace lac
} // namespace ifem
