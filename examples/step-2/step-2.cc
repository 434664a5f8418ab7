/* ifem tutorial step-2: the Lagrangian solid alone, on the Turek-Hron CSM1 benchmark, and
 * the nodal force of Eq. 23a that the solid gives the fluid in every IFEM step.
 *
 * The introduction is doc/intro.dox, the results doc/results.dox; this file is the
 * commented program. Run it as `step-2 [step-2.prm] [--timing]`.
 */

// @sect3{Include files}
//
// deal.II's MPI set-up, parameters, a timer and the SVG writer for the picture; then the
// ifem classes of this step: the grid description, the material's parameters, the solid's
// parameters (degree, clamp, gravity, load steps), the Lagrangian solid itself, which
// evaluates every nodal quantity of the IFEM step, and the structural solver, which only a
// solid-only problem needs (inside IFEM the solid never solves for its displacement).
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <deal.II/grid/grid_out.h>
#include <deal.II/grid/tria.h>

#include <ifem/base/grid_description.h>
#include <ifem/solid/lagrangian_solid.h>
#include <ifem/solid/materials/material.h>
#include <ifem/solid/materials/material_parameters.h>
#include <ifem/solid/solid_parameters.h>
#include <ifem/solid/structural_solver.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace Step2
{
  using namespace dealii;

  // @sect3{The reference values}
  //
  // CSM1's displacement of the flag's tip A = (0.6, 0.2), the finest values of Turek and
  // Hron (2006). The program's errors are measured against them.
  struct CSM1Reference
  {
    static constexpr double u_x = -7.18767e-3;
    static constexpr double u_y = -66.1023e-3;
  };

  // @sect3{The parameters}
  //
  // The library's own parameter structures, in the subsections the `ifem` scene runner
  // reads (compare prm/csm1.prm), and the refinement levels of the study.
  struct Parameters
  {
    Parameters()
      : grid("Solid grid",
             "subdivided_hyper_rectangle",
             "35, 2 : 0.2489898, 0.19 : 0.6, 0.21 : true",
             0)
    {
    }

    void
    add_parameters(ParameterHandler &prm)
    {
      grid.add_parameters(prm);
      material.add_parameters(prm);
      solid.add_parameters(prm);
      prm.enter_subsection("Convergence study");
      prm.add_parameter("Levels",
                        levels,
                        "The global refinements of the solid grid to solve on, one run "
                        "each, coarsest first.");
      prm.leave_subsection();
    }

    ifem::GridDescription           grid;
    ifem::solid::MaterialParameters material;
    ifem::solid::SolidParameters    solid;
    std::vector<unsigned int>       levels = {0, 1, 2};
  };

  // @sect3{The CSM1 class}
  class CSM1
  {
  public:
    CSM1(const Parameters &parameters, const bool print_timing);

    void
    run();

  private:
    /** Solves on the grid refined @p level times; prints u(A); the last level also
     * checks Eq. 23a's nodal force and writes the picture. */
    void
    solve_on_level(const unsigned int level, const bool last);

    /** The nodal force of Eq. 23a at the solved state, against what it must be. */
    void
    check_interaction_force(const ifem::solid::LagrangianSolid<2> &solid) const;

    const Parameters  &parameters;
    const bool         print_timing;
    MPI_Comm           communicator;
    ConditionalOStream pcout;
    TimerOutput        timer;
  };



  CSM1::CSM1(const Parameters &parameters, const bool print_timing)
    : parameters(parameters)
    , print_timing(print_timing)
    , communicator(MPI_COMM_WORLD)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(communicator) == 0)
    , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
  {
  }



  // @sect4{CSM1::solve_on_level}
  //
  // The solid's reference mesh is the grid description's, refined @p level times: a
  // rectangle of 35 x 2 cells whose left edge the `Vertex transformation` of the
  // parameter file bends onto the cylinder, where the flag is clamped (boundary id 0).
  // LagrangianSolid distributes the Q_k DoFs (k = `Solid/Degree`) and owns the nodal
  // vectors; StructuralSolver holds the clamp's constraints and solves
  // f_int(u) = lambda f_ext by Newton's method, lambda the load factor, in
  // `Solid/Load steps` increments (one suffices here: the flag bends by a third of its
  // thickness).
  void
  CSM1::solve_on_level(const unsigned int level, const bool last)
  {
    Timer                 wall_clock;
    ifem::GridDescription grid = parameters.grid;
    grid.initial_refinements += level;
    ifem::solid::LagrangianSolid<2>  solid(grid,
                                          parameters.material,
                                          parameters.solid.degree,
                                          communicator);
    ifem::solid::StructuralSolver<2> solver(solid, parameters.solid);

    unsigned int iterations = 0;
    for (unsigned int s = 1; s <= parameters.solid.load_steps; ++s)
      {
        TimerOutput::Scope scope(timer, "static Newton");
        iterations += solver.solve_static(double(s) / parameters.solid.load_steps);
      }

    // The tip: the node at A in the reference configuration (node_at() stops with a
    // message naming the entry if there is none).
    const unsigned int tip =
      solid.node_at(Point<2>(0.6, 0.2), "the tip A = (0.6, 0.2) of the CSM1 flag");
    const double u_x = solid.displacement[solid.node_dofs(tip)[0]];
    const double u_y = solid.displacement[solid.node_dofs(tip)[1]];

    const auto relative_error = [](const double value, const double reference) {
      return std::abs(value - reference) / std::abs(reference);
    };
    pcout << std::setw(5) << level << std::setw(8) << solid.n_dofs() << std::setw(4)
          << iterations << std::scientific << std::setprecision(5) << std::setw(14) << u_x
          << std::setprecision(2) << std::setw(10) << relative_error(u_x, CSM1Reference::u_x)
          << std::setprecision(5) << std::setw(14) << u_y << std::setprecision(2)
          << std::setw(10) << relative_error(u_y, CSM1Reference::u_y);
    if (print_timing)
      pcout << std::fixed << std::setprecision(2) << std::setw(9) << wall_clock.wall_time();
    pcout << std::defaultfloat << std::endl;

    if (last)
      {
        check_interaction_force(solid);

        // The picture: the deformed mesh (its vertices moved by the displacement of the
        // nodes at them) as SVG, for doc/results.dox. The copy's cells come in the order
        // of the DoFHandler's.
        Triangulation<2> deformed;
        deformed.copy_triangulation(solid.get_triangulation());
        std::vector<bool> moved(deformed.n_vertices(), false);
        auto              copy = deformed.begin_active();
        for (const auto &cell : solid.get_dof_handler().active_cell_iterators())
          {
            for (const unsigned int v : cell->vertex_indices())
              if (!moved[cell->vertex_index(v)])
                {
                  copy->vertex(v) +=
                    Tensor<1, 2>({solid.displacement[cell->vertex_dof_index(v, 0)],
                                  solid.displacement[cell->vertex_dof_index(v, 1)]});
                  moved[cell->vertex_index(v)] = true;
                }
            ++copy;
          }
        if (Utilities::MPI::this_mpi_process(communicator) == 0)
          {
            std::ofstream svg("step-2-deformed.svg");
            GridOut().write_svg(deformed, svg);
          }
      }
  }



  // @sect4{CSM1::check_interaction_force}
  //
  // Inside an IFEM step the solid does not solve anything: it evaluates, at the
  // displacement the fluid's velocity has carried it to, the nodal force of Eq. 23a,
  //
  //   F_I = -(1 - rho_f/rho_s) m_I (a_I - g) - int_{Omega_0} P : grad_X N_I dX,
  //
  // (without the artificial fluid's viscous stress, which a solid-only problem has no use
  // for), and the fluid receives it. At a static equilibrium in vacuum (rho_f = 0, a = 0)
  // this is the residual of the equations StructuralSolver just solved: m_I g is the
  // consistent weight (the lumped mass m_I = int rho_s N_I is exactly the weight's
  // integral over g), so F must vanish at every free node and be the clamp's reaction at
  // the clamped ones. And whatever the displacement, sum_I F_I = m g: the internal forces
  // sum to zero (the shape functions sum to one), the identity that makes the spread force
  // conserve momentum. Both are printed against the flag's weight.
  void
  CSM1::check_interaction_force(const ifem::solid::LagrangianSolid<2> &solid) const
  {
    const Vector<double> mass = solid.lumped_mass();
    Vector<double>       zero(solid.n_dofs()), F(solid.n_dofs());
    solid.interaction_force(solid.displacement,
                            zero, // velocity
                            zero, // acceleration
                            mass,
                            parameters.solid.gravity,
                            0., // rho_f: the solid in vacuum
                            0., // mu_f: no artificial-fluid viscous stress
                            F);

    std::vector<bool> clamped(solid.n_nodes(), false);
    for (const unsigned int n :
         solid.boundary_nodes(parameters.solid.fixed_boundary_ids, "Solid/Fixed boundary ids"))
      clamped[n] = true;
    double       free_max = 0, weight = 0;
    Tensor<1, 2> reaction, total;
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int d = 0; d < 2; ++d)
        {
          const double f = F[solid.node_dofs(n)[d]];
          total[d] += f;
          if (clamped[n])
            reaction[d] += f;
          else
            free_max = std::max(free_max, std::abs(f));
          if (d == 1)
            weight += mass[solid.node_dofs(n)[d]] * std::abs(parameters.solid.gravity[1]);
        }
    pcout << "Eq. 23a at the equilibrium (rho_f = 0, a = 0), relative to the flag's weight "
          << std::scientific << std::setprecision(6) << weight << ":\n"
          << std::setprecision(0)
          << "  largest |F_I| at a free node: " << std::max(free_max / weight, 1e-16)
          << " (0: the equilibrium)\n"
          << std::setprecision(6) << "  sum of F_I at the clamped nodes: ("
          << reaction[0] / weight << ", " << reaction[1] / weight
          << ") (all of the weight, (0, -1): minus the clamp's reaction)\n"
          << "  sum of F_I over all nodes: (" << total[0] / weight << ", " << total[1] / weight
          << ") (the weight: (0, -1))" << std::defaultfloat << std::endl;
  }



  // @sect4{CSM1::run}
  void
  CSM1::run()
  {
    pcout << "Turek-Hron CSM1: the flag's tip displacement against the reference (Turek & "
             "Hron 2006), Q"
          << parameters.solid.degree << ", " << parameters.material.model << "\n";
    pcout << "level    DoFs  it           u_x     error           u_y     error"
          << (print_timing ? "   wall s" : "") << "\n";
    for (unsigned int i = 0; i < parameters.levels.size(); ++i)
      solve_on_level(parameters.levels[i], i + 1 == parameters.levels.size());
    if (print_timing)
      timer.print_summary();
  }
} // namespace Step2



// @sect3{The main function}
//
// As in step-1: MPI, then the parameters declared, read from the file named on the command
// line (step-2.prm by default) and checked (the material's constants, the gravity's and
// the tracked points' dimension), then the study.
int
main(int argc, char *argv[])
{
  try
    {
      using namespace dealii;
      Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

      std::string prm_file     = "step-2.prm";
      bool        print_timing = false;
      for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--timing")
          print_timing = true;
        else
          prm_file = argv[i];

      Step2::Parameters parameters;
      ParameterHandler  prm;
      parameters.add_parameters(prm);
      prm.parse_input(prm_file);
      parameters.material.check();
      parameters.solid.check(2);

      Step2::CSM1 benchmark(parameters, print_timing);
      benchmark.run();
    }
  catch (std::exception &exc)
    {
      std::cerr << "\n----------------------------------------------------\n"
                << "Exception: " << exc.what() << "\n"
                << "----------------------------------------------------" << std::endl;
      return 1;
    }
  catch (...)
    {
      std::cerr << "\n----------------------------------------------------\n"
                << "Unknown exception!\n"
                << "----------------------------------------------------" << std::endl;
      return 1;
    }
  return 0;
}
