// The fluid mesh following a solid (Mesh adaptation, IFEMSolver::follow_solid): a disk of
// radius 0.15 in the box [0, 1] x [0, 2] (8 x 16 cells, h = 0.125), two levels added around
// it (finest cells 1/32), carried down from y = 1.5 to y = 1.0 in 20 shifts of 0.025 (0.8
// of a finest cell each, above the regrid fraction 0.5: a regrid after every shift).
// The fluid holds v = curl psi, psi = sin^2(pi x) sin^2(pi y / 2), set on the base mesh and
// never stepped until the end, so every mesh the regrids make carries it exactly (a Q2
// field of the base mesh is in the refined spaces, and restricting it back is exact). Checked
// against these expectations:
// - after the start's adaptation and after every regrid, every solid node lies in a cell of
//   the top level, and the cell at the disk's start centre (0.35 below the disk at the end,
//   beyond its refined band of 0.15 + 4/32) is back at the base level (yes/no lines);
// - kinetic energy and ||div v|| relative to the base mesh's: round-off (printed with 1
//   digit, asserted below 1e-12 by the ABS tolerance);
// - one IFEM step at the end on the adapted mesh: the power identity sum F.v_s = b.v and
//   the momentum identity to round-off (relative, 1 digit);
// - the cell counts and the number of regrids: regression values.
// Every regrid there makes one refine/coarsen pass: the disk moves 0.8 finest cells, less than
// the band of level-2 cells (two finest cells) that the 2:1 grading keeps around the top
// region. A faster disk, 5 shifts of 0.1 (3.2 finest cells; Margin 4, Regrid fraction 3),
// outruns that band: some regrids need two passes (regression value). With Mesh
// adaptation/Level band = 4 finest cells (more than the move) the region wanted at level 2
// holds the top region's move between regrids, so every regrid refines in one pass
// (asserted: "passes per regrid: at most 1"); the same checks hold on the wider mesh.

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <ifem/base/grid_description.h>
#include <ifem/coupling/coupling_operator.h>
#include <ifem/coupling/coupling_parameters.h>
#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/ifem/ifem_parameters.h>
#include <ifem/ifem/ifem_solver.h>
#include <ifem/ifem/mesh_adaptation_parameters.h>
#include <ifem/ifem/solid_following_refinement.h>
#include <ifem/solid/lagrangian_solid.h>
#include <ifem/solid/materials/material_parameters.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../test_output.h"

using namespace ifem;

namespace
{
  using test::one_digit;

  /** v = curl psi, psi = sin^2(pi x) sin^2(pi y / 2): zero on the walls of [0,1] x [0,2]. */
  class Vortex : public Function<2>
  {
  public:
    Vortex()
      : Function<2>(3)
    {
    }
    double
    value(const Point<2> &p, const unsigned int c) const override
    {
      const double k  = M_PI / 2;
      const double sx = std::sin(M_PI * p[0]), cx = std::cos(M_PI * p[0]);
      const double sy = std::sin(k * p[1]), cy = std::cos(k * p[1]);
      if (c == 0)
        return 2 * k * sx * sx * sy * cy;
      if (c == 1)
        return -2 * M_PI * sy * sy * sx * cx;
      return 0;
    }
  };

  /**
   * Whether every solid node lies in a top-level cell (on the rank that owns the cell) and
   * the level of the cell around @p probe: collective.
   */
  std::pair<bool, int>
  levels(const parallel::distributed::Triangulation<2> &tria,
         const solid::LagrangianSolid<2>               &solid,
         const Point<2>                                &probe,
         const unsigned int                             top)
  {
    bool       all_top     = true;
    int        probe_level = -1;
    const auto find        = [&](const Point<2> &x) {
      const auto cell = GridTools::find_active_cell_around_point(tria, x);
      return cell;
    };
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      {
        const auto cell = find(solid.current_node(n));
        if (cell.state() == IteratorState::valid && cell->is_locally_owned())
          all_top = all_top && cell->level() == int(top);
      }
    const auto cell = find(probe);
    if (cell.state() == IteratorState::valid && cell->is_locally_owned())
      probe_level = cell->level();
    return {!Utilities::MPI::logical_or(!all_top, MPI_COMM_WORLD),
            Utilities::MPI::max(probe_level, MPI_COMM_WORLD)};
  }


  /**
   * The disk carried down in @p n_shifts shifts of @p shift on a mesh that follows it with
   * @p margin, @p regrid_fraction and @p level_band.
   */
  void
  follow_disk(const unsigned int n_shifts,
              const double       shift,
              const double       margin,
              const double       regrid_fraction,
              const double       level_band)
  {
    ConditionalOStream pcout(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0);
    pcout << n_shifts << " shifts of " << shift << ", Margin = " << margin
          << ", Regrid fraction = " << regrid_fraction << ", Level band = " << level_band
          << "\n";
    ConditionalOStream quiet(std::cout, false);
    TimerOutput timer(MPI_COMM_WORLD, quiet, TimerOutput::never, TimerOutput::wall_times);

    parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
    GridGenerator::subdivided_hyper_rectangle(
      tria, {4, 8}, Point<2>(0, 0), Point<2>(1, 2), true);
    tria.refine_global(1);
    fluid::FluidParameters             fluid_parameters;
    fluid::BoundaryConditionParameters walls;
    walls.dirichlet = "0, 1, 2, 3 : velocity : 0; 0";
    fluid::BoundaryConditions<2> boundary_conditions(walls);
    fluid::NavierStokes<2>       fluid(tria, fluid_parameters, boundary_conditions, timer);
    fluid.setup(0);
    fluid.set_initial_velocity(Vortex());
    const auto base = fluid.energy_and_divergence();

    GridDescription solid_grid;
    solid_grid.generator           = "hyper_ball";
    solid_grid.arguments           = "0.5, 1.5 : 0.15 : false";
    solid_grid.initial_refinements = 3;
    solid::MaterialParameters material;
    material.model   = "hooke";
    material.density = 3;
    solid::LagrangianSolid<2>    solid(solid_grid, material, 1, MPI_COMM_WORLD);
    coupling::CouplingParameters coupling_parameters;
    coupling_parameters.dilation_field = coupling::ReachField::continuous;
    coupling::CouplingOperator<2> coupling(
      fluid.get_dof_handler(),
      fluid.get_mapping(),
      coupling::create_kernel<2>(coupling_parameters, fluid.get_fe().base_element(0)));

    MeshAdaptationParameters adaptation;
    adaptation.levels          = 2;
    adaptation.margin          = margin;
    adaptation.regrid_fraction = regrid_fraction;
    adaptation.level_band      = level_band;
    SolidFollowingRefinement<2> refinement(adaptation,
                                           fluid.get_dof_handler(),
                                           coupling.get_kernel());
    IFEMParameters              ifem_parameters;
    ifem_parameters.check_power_identity = true;
    IFEMSolver<2>::Physics physics;
    physics.gravity = {0, -981};
    IFEMSolver<2> solver(fluid, solid, coupling, ifem_parameters, physics, timer);
    solver.initialise(&refinement);

    const Point<2> start(0.5, 1.5);
    auto           report = [&](const std::string &label) {
      const auto [all_top, probe_level] = levels(tria, solid, start, refinement.top_level());
      const auto m                      = fluid.energy_and_divergence();
      pcout << label << ": " << tria.n_global_active_cells()
            << " cells, solid nodes in top-level (" << refinement.top_level()
            << ") cells: " << (all_top ? "yes" : "no") << ", level at the start centre "
            << probe_level << ", energy "
            << one_digit(std::abs(m.first - base.first) / base.first) << ", ||div v|| "
            << one_digit(std::abs(m.second - base.second) / base.second)
            << " (relative to the base mesh)\n";
    };
    report("start");

    unsigned int regrids = 0, most_passes = 0, passes = 0;
    for (unsigned int k = 1; k <= n_shifts; ++k)
      {
        auto state = solver.get_state();
        for (unsigned int n = 0; n < solid.n_nodes(); ++n)
          state.displacement[solid.node_dofs(n)[1]] -= shift;
        solver.set_state(state);
        const unsigned int n = solver.follow_solid();
        if (n > 0)
          ++regrids;
        passes += n;
        most_passes = std::max(most_passes, n);
        if (k % 10 == 0 || k == n_shifts)
          report("after " + std::to_string(k) + " shifts (" + std::to_string(regrids) +
                 " regrids)");
      }

    solver.advance(1e-4);
    const auto [p_s, p_f] = solver.power();
    const auto [m_s, m_f] = solver.momentum();
    pcout << "a step on the adapted mesh: power identity "
          << one_digit(std::abs(p_s - p_f) / std::abs(p_s)) << ", momentum identity "
          << one_digit((m_s - m_f).norm() / m_s.norm()) << " (relative)\n";
    pcout << "passes per regrid: at most " << most_passes << ", " << passes << " in " << regrids
          << " regrids\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  follow_disk(20, 0.025, 2, 0.5, 0);
  follow_disk(5, 0.1, 4, 3, 0);
  follow_disk(5, 0.1, 4, 3, 4);
}
