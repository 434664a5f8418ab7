#include <ifem/ifem/solid_quantities.h>

#include <iomanip>

namespace ifem
{
  template <int dim>
  SolidQuantities<dim>::SolidQuantities(const solid::LagrangianSolid<dim>      &solid,
                                        const Vector<double>                   &mass,
                                        const std::vector<std::vector<double>> &tracked_points,
                                        const bool                              with_power)
    : solid(solid)
    , mass(mass)
    , with_power(with_power)
    , total_mass(0)
    , initial_volume(solid.current_volume())
  {
    for (const auto &p : tracked_points)
      {
        Point<dim> X;
        for (unsigned int d = 0; d < dim; ++d)
          X[d] = p[d];
        tracked.push_back(solid.node_at(X, "Solid/Tracked points"));
      }
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      total_mass += mass[solid.node_dofs(n)[0]];
  }



  template <int dim>
  std::vector<std::string>
  SolidQuantities<dim>::columns() const
  {
    std::vector<std::string> columns = {"time"};
    for (unsigned int d = 0; d < dim; ++d)
      columns.push_back(std::string("centroid_") + "xyz"[d]);
    for (unsigned int d = 0; d < dim; ++d)
      columns.push_back(std::string("centroid_v") + "xyz"[d]);
    columns.push_back(dim == 2 ? "area" : "volume");
    for (unsigned int i = 0; i < tracked.size(); ++i)
      {
        for (unsigned int d = 0; d < dim; ++d)
          columns.push_back(std::string(1, "xyz"[d]) + "(" + std::to_string(i) + ")");
        for (unsigned int d = 0; d < dim; ++d)
          columns.push_back(std::string("v") + "xyz"[d] + "(" + std::to_string(i) + ")");
      }
    if (with_power)
      {
        columns.push_back("power_solid");
        columns.push_back("power_fluid");
      }
    return columns;
  }



  template <int dim>
  std::vector<double>
  SolidQuantities<dim>::evaluate(const double                     time,
                                 const std::pair<double, double> &power) const
  {
    Tensor<1, dim> x_c, v_c;
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      {
        const auto  x = solid.current_node(n);
        const auto &d = solid.node_dofs(n);
        for (unsigned int c = 0; c < dim; ++c)
          {
            x_c[c] += mass[d[c]] * x[c];
            v_c[c] += mass[d[c]] * solid.velocity[d[c]];
          }
      }
    std::vector<double> row = {time};
    for (unsigned int c = 0; c < dim; ++c)
      row.push_back(x_c[c] / total_mass);
    for (unsigned int c = 0; c < dim; ++c)
      row.push_back(v_c[c] / total_mass);
    row.push_back(solid.current_volume());
    for (const auto n : tracked)
      {
        const auto x = solid.current_node(n);
        for (unsigned int c = 0; c < dim; ++c)
          row.push_back(x[c]);
        for (unsigned int c = 0; c < dim; ++c)
          row.push_back(solid.velocity[solid.node_dofs(n)[c]]);
      }
    if (with_power)
      {
        row.push_back(power.first);
        row.push_back(power.second);
      }
    return row;
  }



  template <int dim>
  void
  SolidQuantities<dim>::print(ConditionalOStream &out, const std::vector<double> &row) const
  {
    std::ostringstream prefix;
    prefix << "  t = " << std::setprecision(6) << row[0] << ": ";
    auto vector = [&](const unsigned int first) {
      std::ostringstream v;
      v << "(";
      for (unsigned int c = 0; c < dim; ++c)
        v << (c ? ", " : "") << std::setprecision(6) << row[first + c];
      v << ")";
      return v.str();
    };
    out << prefix.str() << "centroid " << vector(1) << ", velocity " << vector(1 + dim) << ", "
        << (dim == 2 ? "area" : "volume") << " change " << std::scientific
        << std::setprecision(3) << volume_change(row) << std::defaultfloat << "\n";
    for (unsigned int i = 0; i < tracked.size(); ++i)
      {
        const unsigned int first = 2 + 2 * dim + 2 * dim * i;
        out << prefix.str() << "point " << i << " (" << solid.reference_node(tracked[i])
            << "): x = " << vector(first) << ", v = " << vector(first + dim) << "\n";
      }
  }



  template class SolidQuantities<2>;
  template class SolidQuantities<3>;
} // namespace ifem
