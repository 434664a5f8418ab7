#include <deal.II/numerics/rtree.h>
#include <deal.II/base/mpi.h>

#include <ifem/ifem/coupling_report.h>

#include <algorithm>
#include <iomanip>
#include <limits>
#include <sstream>

namespace ifem
{
  template <int dim>
  std::pair<double, double>
  node_spacing_range(const Triangulation<dim> &tria,
                     const unsigned int        degree,
                     const MPI_Comm            comm)
  {
    double lo = std::numeric_limits<double>::max(), hi = 0;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const double h = cell->minimum_vertex_distance() / degree;
          lo             = std::min(lo, h);
          hi             = std::max(hi, h);
        }
    return {Utilities::MPI::min(lo, comm), Utilities::MPI::max(hi, comm)};
  }



  template <int dim>
  std::vector<double>
  fluid_spacing_at_solid_cells(const Triangulation<dim> &fluid_tria,
                               const Triangulation<dim> &solid_tria,
                               const unsigned int        degree,
                               const MPI_Comm            comm)
  {
    namespace bgi = boost::geometry::index;
    std::vector<std::pair<BoundingBox<dim>, double>> boxes;
    for (const auto &cell : fluid_tria.active_cell_iterators())
      if (cell->is_locally_owned())
        boxes.emplace_back(cell->bounding_box(), cell->minimum_vertex_distance() / degree);
    const auto          tree = pack_rtree(boxes);
    std::vector<double> spacing;
    for (const auto &cell : solid_tria.active_cell_iterators())
      {
        double h = std::numeric_limits<double>::max();
        for (auto it = tree.qbegin(bgi::intersects(cell->center())); it != tree.qend(); ++it)
          h = std::min(h, it->second);
        spacing.push_back(h);
      }
    Utilities::MPI::min(spacing, comm, spacing);
    const double smallest = node_spacing_range(fluid_tria, degree, comm).first;
    for (auto &h : spacing)
      if (h == std::numeric_limits<double>::max())
        h = smallest;
    return spacing;
  }



  template <int dim>
  TrilinosWrappers::MPI::Vector
  boundary_marks(const fluid::NavierStokes<dim>        &fluid,
                 const coupling::CouplingOperator<dim> &coupling)
  {
    const auto                          &dof_handler = fluid.get_dof_handler();
    const MPI_Comm                       comm        = dof_handler.get_communicator();
    std::vector<types::global_dof_index> face_dofs(dof_handler.get_fe().n_dofs_per_face());
    std::vector<types::global_dof_index> marked;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            {
              face->get_dof_indices(face_dofs);
              marked.insert(marked.end(), face_dofs.begin(), face_dofs.end());
            }
    std::sort(marked.begin(), marked.end());
    marked.erase(std::unique(marked.begin(), marked.end()), marked.end());
    TrilinosWrappers::MPI::Vector marks(fluid.locally_owned_dofs_set(), comm);
    marks.add(marked, std::vector<double>(marked.size(), 1.));
    marks.compress(VectorOperation::add);
    TrilinosWrappers::MPI::Vector ghosted(fluid.locally_owned_dofs_set(),
                                          coupling.get_nodes().relevant_dofs(),
                                          comm);
    ghosted = marks;
    return ghosted;
  }



  template <int dim>
  unsigned int
  points_reaching_boundary(const coupling::CouplingOperator<dim> &coupling,
                           const TrilinosWrappers::MPI::Vector   &marks)
  {
    const auto  &node_dofs = coupling.get_nodes().dofs;
    unsigned int count     = 0;
    for (unsigned int r = 0; r < coupling.n_local_rows(); ++r)
      for (const auto &[node, phi] : coupling.local_row(r))
        if (marks[node_dofs[node][0]] > 0)
          {
            ++count;
            break;
          }
    return Utilities::MPI::sum(count, marks.get_mpi_communicator());
  }



  template <int dim>
  std::string
  describe_coupling(const CouplingReport                    &report,
                    const coupling::CouplingOperator<dim>   &coupling,
                    const typename IFEMSolver<dim>::Physics &physics,
                    const IFEMParameters                    &parameters)
  {
    const auto        &h_f           = report.fluid_spacing;
    const auto        &h_s           = report.solid_spacing;
    const unsigned int k_f           = report.fluid_degree;
    const bool         fe_kernel     = coupling.get_kernel().name() == "fe";
    const double       support       = 2 * coupling.get_kernel().half_width();
    const unsigned int near_boundary = report.points_near_boundary;
    const auto        &bound         = report.bound;
    const bool         bdf2          = report.bdf2;
    const double       dt            = report.time_step;
    const double       duration      = report.duration;
    const std::size_t  n_weights     = coupling.n_nonzeros();

    std::ostringstream out;
    out << "Coupling: kernel " << coupling.get_kernel().name() << ", ";
    if (coupling.get_point_map())
      out << coupling.n_coupling_points() << " coupling points (for the solid's "
          << coupling.n_points() << " nodes), ";
    else
      out << coupling.n_points() << " solid points (the solid's nodes), ";
    out << n_weights << " weights; support ";
    if (fe_kernel)
      out << "the " << k_f + 1 << " nodes per direction of the cell holding the point\n";
    else
      out << std::setprecision(3) << support << " fluid node spacings per direction\n";
    out << "  node spacing: fluid " << std::setprecision(4) << h_f.first << " ... "
        << h_f.second << ", solid " << h_s.first << " ... " << h_s.second
        << "; fluid/solid = " << std::setprecision(3) << h_f.first / h_s.first
        << (coupling.get_point_map() ?
              " (the coupling points' density is below)\n" :
              " (Remark iv: about 2; below 1 the fluid may leak through the solid)\n");
    if (near_boundary > 0)
      out << "  " << near_boundary << (coupling.get_point_map() ? " coupling" : " solid")
          << " points have fluid boundary nodes in their kernel's support: their "
             "velocity includes the boundary's prescribed one (near a moving wall the "
             "solid is dragged along, doc/stability.md)\n";

    out << "  explicit-coupling bound: dt < " << std::setprecision(3) << bound.time_step()
        << " (elastic: " << parameters.time_step_bound_constant
        << " (a/2)^2 h_f sqrt(rho/M) = " << bound.elastic << ", a = " << bound.half_width
        << ", h_f = " << bound.fluid_spacing;
    if (!physics.tethered_nodes.empty())
      out << "; " << physics.tethered_nodes.size()
          << " tethered nodes, omega = " << parameters.tether_frequency
          << ", zeta = " << parameters.tether_damping_ratio << ": " << bound.tether;
    out << "); dt = " << dt << (parameters.time_step_from_bound ? " (from the bound)" : "")
        << "\n";
    out << "  explicit-coupling sign-flip eigenvalue: lambda = " << std::setprecision(3)
        << bound.sign_flip.ratio << " at this dt, limit " << bound.sign_flip_limit
        << " (Phi^T (M_e + dt^2 K/4) Phi w = lambda (" << (bdf2 ? 2 : 1)
        << " rho M + dt mu A/2) w, " << (bdf2 ? "bdf2" : "backward Euler")
        << "); spread excess density max rho_e / rho = " << bound.excess_density_ratio << "\n";
    if (!bound.sign_flip_stable())
      out << "    its parts: excess inertia alone (G = M_e) " << bound.sign_flip_inertia.ratio
          << ", elasticity alone (G = dt^2 K/4) " << bound.sign_flip_elastic.ratio << "\n";
    const bool semi_implicit = parameters.scheme == IFEMParameters::Scheme::semi_implicit;
    if (semi_implicit)
      {
        out << "  coupling scheme: semi-implicit (Phi^T ((1 - rho/rho_s) M/dt + dt K) Phi "
               "in the fluid's matrix; ";
        if (parameters.semi_implicit_solve.path == lac::SemiImplicitPath::capacitance)
          out << "solved with the capacitance matrix once the fluid's matrix stays, before "
                 "that ";
        else if (parameters.semi_implicit_solve.path == lac::SemiImplicitPath::by_cost)
          out << "solved, once the fluid's matrix stays, with the capacitance matrix or GMRES, "
                 "whichever measures cheaper per step (trials of "
              << parameters.semi_implicit_solve.trial_steps << " counted steps), before that ";
        out << "GMRES to " << parameters.semi_implicit_solve.relative_tolerance
            << " preconditioned by its factorisation, renewed ";
        if (parameters.semi_implicit_solve.refactorisation_iterations > 0)
          out << "after more than " << parameters.semi_implicit_solve.refactorisation_iterations
              << " iterations";
        else
          out << "when the extra iterations cost as much as a factorisation";
        out << "): the bounds above are the explicit coupling's\n";
      }
    else
      {
        out << "  coupling scheme: explicit\n";
        if (!bound.sign_flip_stable())
          out << "  WARNING: the sign-flip eigenvalue is above its limit: the explicit "
                 "coupling is unstable at this time step\n";
        if (dt > bound.tether)
          out << "  WARNING: the time step is " << std::setprecision(3) << dt / bound.tether
              << " times the tethers' bound: the tethers are unstable\n";
        else if (dt > bound.elastic && bound.sign_flip_stable())
          out << "  note: the time step is " << std::setprecision(3) << dt / bound.elastic
              << " times the elastic formula's bound, but the sign-flip eigenvalue (what "
                 "the guard judges by) is below its limit\n";
        if (bdf2)
          {
            // |z| = 1 + 0.75 (omega dt)^2 per step for an undamped mode, omega = 2 / bound;
            // the fluid's viscosity damps a mode of the kernel's width (a h_f) at about
            // mu / rho (pi / (a h_f))^2
            const double growth  = 0.75 * 4 * dt / (bound.elastic * bound.elastic);
            const double width   = bound.half_width * bound.fluid_spacing;
            const double damping = physics.fluid_viscosity / physics.fluid_density *
                                   (numbers::PI / width) * (numbers::PI / width);
            out << "  note: with bdf2 in the fluid the explicit coupling lets undamped "
                   "elastic modes grow, here at up to "
                << std::setprecision(3) << growth << " per unit time; the fluid's viscosity "
                << "damps modes of the kernel's width at about " << damping;
            if (damping > growth)
              out << ", faster: no growth expected (doc/stability.md)\n";
            else
              out << ": they may grow by up to " << (growth - damping) * duration
                  << " e-folds over the run (backward Euler has no such growth; "
                     "doc/stability.md)\n";
          }
      }
    if (!physics.gravity.empty())
      {
        out << "  gravity on the solid's excess mass (1 - rho/rho_s) m: (";
        for (unsigned int d = 0; d < dim; ++d)
          out << (d ? ", " : "") << physics.gravity[d];
        out << ")\n";
      }
    out << "  artificial-fluid viscous stress: "
        << (parameters.artificial_fluid_viscous_stress ? "subtracted" : "not subtracted")
        << "\n";
    return out.str();
  }



  template std::pair<double, double>
  node_spacing_range(const Triangulation<2> &, const unsigned int, const MPI_Comm);
  template std::pair<double, double>
  node_spacing_range(const Triangulation<3> &, const unsigned int, const MPI_Comm);
  template std::vector<double>
  fluid_spacing_at_solid_cells(const Triangulation<2> &,
                               const Triangulation<2> &,
                               const unsigned int,
                               const MPI_Comm);
  template std::vector<double>
  fluid_spacing_at_solid_cells(const Triangulation<3> &,
                               const Triangulation<3> &,
                               const unsigned int,
                               const MPI_Comm);
  template TrilinosWrappers::MPI::Vector
  boundary_marks(const fluid::NavierStokes<2> &, const coupling::CouplingOperator<2> &);
  template TrilinosWrappers::MPI::Vector
  boundary_marks(const fluid::NavierStokes<3> &, const coupling::CouplingOperator<3> &);
  template unsigned int
  points_reaching_boundary(const coupling::CouplingOperator<2> &,
                           const TrilinosWrappers::MPI::Vector &);
  template unsigned int
  points_reaching_boundary(const coupling::CouplingOperator<3> &,
                           const TrilinosWrappers::MPI::Vector &);
  template std::string
  describe_coupling<2>(const CouplingReport &,
                       const coupling::CouplingOperator<2> &,
                       const IFEMSolver<2>::Physics &,
                       const IFEMParameters &);
  template std::string
  describe_coupling<3>(const CouplingReport &,
                       const coupling::CouplingOperator<3> &,
                       const IFEMSolver<3>::Physics &,
                       const IFEMParameters &);
} // namespace ifem
