// Cost of the coupling operator on a fixed 2D fluid mesh (unit square, Q2/Q1 Taylor-Hood
// DoFs, MappingQ2), for each kernel: the set-up (node table, candidate lists), building
// Phi for a cloud of particles (global insertion, then per step: move + re-sort + weights),
// and one interpolate + spread pair. Run by contrib/bench/coupling_cost.sh; prints a table.
//
// Usage: bench_coupling_cost kernel refinement n_particles [n_repetitions]

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/grid/grid_generator.h>

#include <ifem/coupling/coupling_operator.h>
#include <ifem/coupling/fe_kernel.h>
#include <ifem/coupling/peskin_kernel.h>
#include <ifem/coupling/rkpm_kernel.h>

#include <iomanip>
#include <iostream>
#include <random>

using namespace ifem;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 4)
    {
      std::cerr << "usage: bench_coupling_cost kernel refinement n_particles [repetitions]\n";
      return 1;
    }
  const std::string  name        = argv[1];
  const unsigned int refinement  = std::stoi(argv[2]);
  const unsigned int n_particles = std::stoi(argv[3]);
  const unsigned int repetitions = argc > 4 ? std::stoi(argv[4]) : 5;

  parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
  GridGenerator::hyper_cube(tria, 0, 1);
  tria.refine_global(refinement);
  FESystem<2>   fe(FE_Q<2>(2), 2, FE_Q<2>(1), 1);
  DoFHandler<2> dof_handler(tria);
  dof_handler.distribute_dofs(fe);
  MappingQ<2> mapping(2);

  std::unique_ptr<coupling::Kernel<2>> kernel;
  if (name == "rkpm")
    kernel = std::make_unique<coupling::RKPMKernel<2>>(2.0, 2);
  else if (name == "peskin")
    kernel = std::make_unique<coupling::PeskinKernel<2>>(2);
  else
    kernel = std::make_unique<coupling::FEKernel<2>>(fe.base_element(0));

  Timer timer;
  timer.restart();
  coupling::CouplingOperator<2> op(dof_handler, mapping, std::move(kernel));
  const double                  setup = timer.wall_time();

  std::mt19937          generator(1);
  std::vector<Point<2>> points(n_particles);
  for (auto &p : points)
    p = Point<2>(0.1 + 0.8 * generator() / double(generator.max()),
                 0.1 + 0.8 * generator() / double(generator.max()));
  timer.restart();
  op.reinit(points);
  const double insert = timer.wall_time();

  // moves of a tenth of a cell per step
  const double h    = 1. / (1u << refinement);
  double       move = 0;
  for (unsigned int r = 0; r < repetitions; ++r)
    {
      for (auto &p : points)
        p[0] += 0.1 * h * (r % 2 == 0 ? 1 : -1);
      timer.restart();
      op.move(points);
      move += timer.wall_time();
    }
  move /= repetitions;

  TrilinosWrappers::MPI::Vector v(dof_handler.locally_owned_dofs(), MPI_COMM_WORLD), b(v);
  v = 1.;
  Vector<double> solid_values, forces(2 * n_particles);
  forces       = 1.;
  double apply = 0;
  for (unsigned int r = 0; r < repetitions; ++r)
    {
      timer.restart();
      op.interpolate(v, solid_values);
      op.spread(forces, b);
      apply += timer.wall_time();
    }
  apply /= repetitions;
  std::cout << std::setw(7) << name << std::setw(8) << dof_handler.n_dofs() << std::setw(9)
            << n_particles << std::setw(10) << op.n_nonzeros() << std::fixed
            << std::setprecision(4) << std::setw(10) << setup << std::setw(10) << insert
            << std::setw(10) << move << std::setw(10) << apply << std::endl;
}
