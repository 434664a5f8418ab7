#include <ifem/ifem/body_force.h>

#include <iomanip>
#include <sstream>

namespace ifem
{
  template <int dim>
  BodyForce<dim>::BodyForce(const std::vector<unsigned int> &boundary_ids,
                            const double                     density,
                            const double                     velocity,
                            const double                     length)
    : boundary_ids(boundary_ids)
    , coefficient_scale(2. / (density * velocity * velocity * length))
  {
  }



  template <int dim>
  std::vector<std::string>
  BodyForce<dim>::columns() const
  {
    std::vector<std::string> names = {"time"};
    auto                     add   = [&](const std::string &of) {
      for (unsigned int c = 0; c < dim; ++c)
        names.push_back(std::string("F") + "xyz"[c] + "_" + of);
    };
    for (const auto id : boundary_ids)
      add(std::to_string(id));
    add("solid");
    add("body");
    names.emplace_back("cD");
    names.emplace_back("cL");
    if (dim == 3)
      names.emplace_back("cZ");
    return names;
  }



  template <int dim>
  std::vector<double>
  BodyForce<dim>::evaluate(const double                    time,
                           const fluid::NavierStokes<dim> &fluid,
                           const IFEMSolver<dim>          &solver) const
  {
    std::vector<double> row = {time};
    Tensor<1, dim>      sum;
    auto                add = [&](const Tensor<1, dim> &f) {
      for (unsigned int c = 0; c < dim; ++c)
        row.push_back(f[c]);
      sum += f;
    };
    for (const auto id : boundary_ids)
      add(fluid.boundary_force(id));
    add(solver.fluid_force_on_solid());
    const Tensor<1, dim> body = sum;
    for (unsigned int c = 0; c < dim; ++c)
      row.push_back(body[c]);
    for (unsigned int c = 0; c < dim; ++c)
      row.push_back(coefficient_scale * body[c]);
    return row;
  }



  template <int dim>
  void
  BodyForce<dim>::print(ConditionalOStream &out, const std::vector<double> &row) const
  {
    auto vector = [&](const unsigned int first) {
      std::ostringstream v;
      v << "(";
      for (unsigned int c = 0; c < dim; ++c)
        v << (c ? ", " : "") << std::setprecision(6) << row[first + c];
      v << ")";
      return v.str();
    };
    std::ostringstream line;
    line << "  t = " << std::setprecision(6) << row[0] << ": force on the body "
         << vector(1 + dim * (boundary_ids.size() + 1)) << " (";
    for (unsigned int i = 0; i < boundary_ids.size(); ++i)
      line << "boundary " << boundary_ids[i] << " " << vector(1 + dim * i) << ", ";
    line << "solid " << vector(1 + dim * boundary_ids.size())
         << "), cD = " << std::setprecision(6) << row[1 + dim * (boundary_ids.size() + 2)]
         << ", cL = " << row[2 + dim * (boundary_ids.size() + 2)] << "\n";
    out << line.str();
  }



  template class BodyForce<2>;
  template class BodyForce<3>;
} // namespace ifem
