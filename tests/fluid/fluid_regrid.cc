// The fluid's state across a regrid (NavierStokes::execute_refinement): a divergence-free
// velocity that vanishes on the walls, v = curl psi with psi = sin^2(pi x) sin^2(pi y), on
// the unit square (Q2/Q1, 8 x 8 cells, v = 0 prescribed on all walls).
// - Refining the left half and then coarsening it back carries the field exactly (the coarse
//   Q2 field is in the refined space, and the refined one is the coarse one): the kinetic
//   energy, the L2 norm of div v and the flux through the walls are the same to round-off
//   after each (the expected values: those of the field before, relative differences printed
//   with 1 digit and asserted below 1e-12).
// - Two BDF2 steps with a refine-and-coarsen round trip between them give the same velocity
//   as two steps without (the rebuilt matrices and factorisation on the same mesh): the
//   relative difference of the kinetic energies, below 1e-10.
// - On the refined mesh (hanging nodes) a third step runs and keeps div v of the order it
//   has on the uniform mesh (printed to 2 digits: a regression value).
// - The same steps and regrids with FGMRES (relative tolerance 1e-8, its preconditioner's
//   AMG hierarchies rebuilt on each mesh) give the direct solver's energy within 1e-7.

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/grid/grid_generator.h>

#include <ifem/fluid/boundary_conditions.h>
#include <ifem/fluid/fluid_parameters.h>
#include <ifem/fluid/navier_stokes.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "../test_output.h"

using namespace ifem;

namespace
{
  using test::one_digit;

  /** v = curl psi, psi = sin^2(pi x) sin^2(pi y); pressure 0. */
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
      const double sx = std::sin(M_PI * p[0]), cx = std::cos(M_PI * p[0]);
      const double sy = std::sin(M_PI * p[1]), cy = std::cos(M_PI * p[1]);
      if (c == 0)
        return 2 * M_PI * sx * sx * sy * cy;
      if (c == 1)
        return -2 * M_PI * sy * sy * sx * cx;
      return 0;
    }
  };

  struct Measures
  {
    double energy, divergence, flux;
  };

  /** (1/2) int |v|^2, ||div v||_L2 and the outward flux int v . n over the boundary. */
  Measures
  measure(const fluid::NavierStokes<2> &fluid)
  {
    const auto                      &fe = fluid.get_fe();
    QGauss<2>                        quadrature(4);
    QGauss<1>                        face_quadrature(4);
    FEValues<2>                      values(fluid.get_mapping(),
                       fe,
                       quadrature,
                       update_values | update_gradients | update_JxW_values);
    FEFaceValues<2>                  face_values(fluid.get_mapping(),
                                fe,
                                face_quadrature,
                                update_values | update_normal_vectors | update_JxW_values);
    const FEValuesExtractors::Vector velocity(0);
    std::vector<Tensor<1, 2>>        v(quadrature.size()), v_face(face_quadrature.size());
    std::vector<double>              div(quadrature.size());
    double                           energy = 0, divergence = 0, flux = 0;
    for (const auto &cell : fluid.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values[velocity].get_function_values(fluid.solution(), v);
          values[velocity].get_function_divergences(fluid.solution(), div);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              energy += 0.5 * v[q] * v[q] * values.JxW(q);
              divergence += div[q] * div[q] * values.JxW(q);
            }
          for (const auto f : cell->face_indices())
            if (cell->at_boundary(f))
              {
                face_values.reinit(cell, f);
                face_values[velocity].get_function_values(fluid.solution(), v_face);
                for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                  flux += v_face[q] * face_values.normal_vector(q) * face_values.JxW(q);
              }
        }
    return {Utilities::MPI::sum(energy, MPI_COMM_WORLD),
            std::sqrt(Utilities::MPI::sum(divergence, MPI_COMM_WORLD)),
            Utilities::MPI::sum(flux, MPI_COMM_WORLD)};
  }

  /** Refines the cells left of x = 1/2 (refine) or coarsens their children (coarsen). */
  void
  regrid(fluid::NavierStokes<2>                  &fluid,
         parallel::distributed::Triangulation<2> &tria,
         const bool                               refine)
  {
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned() && cell->center()[0] < 0.5)
        {
          if (refine)
            cell->set_refine_flag();
          else if (cell->level() > 0 && cell->parent()->level() >= 3)
            cell->set_coarsen_flag();
        }
    fluid.execute_refinement();
  }

  struct Run
  {
    parallel::distributed::Triangulation<2> tria{MPI_COMM_WORLD};
    fluid::FluidParameters                  parameters;
    fluid::BoundaryConditions<2>            boundary_conditions;
    ConditionalOStream                      quiet{std::cout, false};
    TimerOutput timer{MPI_COMM_WORLD, quiet, TimerOutput::never, TimerOutput::wall_times};
    std::unique_ptr<fluid::NavierStokes<2>> fluid;

    static fluid::BoundaryConditionParameters
    walls()
    {
      fluid::BoundaryConditionParameters p;
      p.dirichlet = "0, 1, 2, 3 : velocity : 0; 0";
      return p;
    }

    explicit Run(const fluid::LinearSolver solver = fluid::LinearSolver::direct)
      : boundary_conditions(walls())
    {
      parameters.linear_solver = solver;
      GridGenerator::hyper_cube(tria, 0, 1, true);
      tria.refine_global(3);
      fluid =
        std::make_unique<fluid::NavierStokes<2>>(tria, parameters, boundary_conditions, timer);
      fluid->setup(0);
      fluid->set_initial_velocity(Vortex());
    }
  };
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ConditionalOStream pcout(std::cout, Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0);

  Run            a;
  const Measures before  = measure(*a.fluid);
  auto           compare = [&](const std::string &label, const Measures &m) {
    pcout << label << ": cells " << a.tria.n_global_active_cells() << ", energy "
          << one_digit(std::abs(m.energy - before.energy) / before.energy) << ", ||div v|| "
          << one_digit(std::abs(m.divergence - before.divergence) / before.divergence)
          << ", flux " << one_digit(std::abs(m.flux - before.flux))
          << " (relative, relative, absolute)\n";
  };
  pcout << std::setprecision(6) << "before: energy " << before.energy << ", ||div v|| "
        << std::setprecision(2) << before.divergence << "\n";
  regrid(*a.fluid, a.tria, true);
  compare("refined", measure(*a.fluid));
  regrid(*a.fluid, a.tria, false);
  compare("coarsened back", measure(*a.fluid));

  // two steps with and without a round trip between them
  Run b;
  for (Run *run : {&a, &b})
    run->fluid->advance(0.01);
  regrid(*a.fluid, a.tria, true);
  regrid(*a.fluid, a.tria, false);
  for (Run *run : {&a, &b})
    run->fluid->advance(0.01);
  const double ea = measure(*a.fluid).energy, eb = measure(*b.fluid).energy;
  pcout << "two steps, round trip between them against none: energy differs by "
        << (std::abs(ea - eb) / eb < 1e-10 ? "less than 1e-10" :
                                             one_digit(std::abs(ea - eb) / eb))
        << "\n";

  // a step on the refined mesh
  regrid(*a.fluid, a.tria, true);
  a.fluid->advance(0.01);
  const Measures refined = measure(*a.fluid);
  pcout << "third step on the refined mesh (" << a.tria.n_global_active_cells()
        << " cells): energy " << std::setprecision(6) << refined.energy << ", ||div v|| "
        << std::setprecision(2) << refined.divergence << "\n";

  // the same three steps and regrids with FGMRES (its AMG hierarchies rebuilt for each mesh)
  Run c(fluid::LinearSolver::fgmres);
  c.fluid->advance(0.01);
  regrid(*c.fluid, c.tria, true);
  regrid(*c.fluid, c.tria, false);
  c.fluid->advance(0.01);
  regrid(*c.fluid, c.tria, true);
  c.fluid->advance(0.01);
  const double ec = measure(*c.fluid).energy;
  pcout << "the same with FGMRES against the direct solver: energy differs by "
        << (std::abs(ec - refined.energy) / refined.energy < 1e-7 ?
              "less than 1e-7" :
              one_digit(std::abs(ec - refined.energy) / refined.energy))
        << "\n";
}
