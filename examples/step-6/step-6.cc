/* ifem tutorial step-6: the scene runner as a library. A study of extreme cases, each a
 * variation of one scene file run through the `ifem` runner's own classes: how to read the
 * start-up report, what the stability guard refuses and why, and how a run that goes bad
 * is stopped.
 *
 * The introduction is doc/intro.dox, the results doc/results.dox; this file is the
 * commented program. Run it as `step-6 [step-6.prm]`.
 */

// @sect3{Include files}
//
// The application layer: SceneInput (every entry a scene file may set, bound to a member)
// and IFEMScene (what `ifem scene.prm` builds and runs for Scene/Kind = ifem). The two
// exceptions of base/input_error.h separate the ways a run can end early: InputError for
// what the input asks that cannot be done (the `ifem` program's exit status 1), RunAborted
// for a run that went bad (exit status 2, after the last good state was written).
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <ifem/app/ifem_scene.h>
#include <ifem/app/run_options.h>
#include <ifem/app/scene_input.h>
#include <ifem/base/input_error.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace Step6
{
  using namespace dealii;

  // @sect3{The cases}
  //
  // Each case is the scene file with some entries changed, written as the `ifem` program's
  // `--set "Section/Entry=value"` options would be. The scene, step-6.prm, is the stability
  // study's: a soft disk (radius 0.2, Hooke, E = 1e5, rho_s = 3) carried round by the
  // vortex of a lid-driven cavity (Re = 100), with the explicit coupling and BDF2 in the
  // fluid at dt = 1e-5 (doc/stability.md measured the map of where each coupling is
  // stable on this scene).
  struct Case
  {
    std::string                                      title;
    std::vector<std::pair<std::string, std::string>> entries;
  };

  std::vector<Case>
  cases()
  {
    return {
      // The scene as given, for 200 steps: BDF2 keeps the disk's excess inertia below the
      // guard's limit at rho_s = 3.
      {"the scene as given (explicit, BDF2, rho_s = 3, dt = 1e-5)",
       {{"Time/End time", "2e-3"}}},
      // Backward Euler in the fluid: the same disk is now too heavy for the explicit
      // coupling at any time step, and the guard refuses the run, naming the density.
      {"backward Euler in the fluid",
       {{"Fluid/Time scheme", "backward euler"}, {"Time/End time", "2e-3"}}},
      // A lighter disk (1.1 times the fluid's density), but a time step twice the elastic
      // bound: refused, naming the time step.
      {"rho_s = 1.1, backward Euler, dt = 3e-4",
       {{"Fluid/Time scheme", "backward euler"},
        {"Solid material/Density", "1.1"},
        {"Time/Time step", "3e-4"},
        {"Time/End time", "6e-3"}}},
      // The same with the time step taken from the bound (half of it): 30 steps.
      {"the same, dt from the bound",
       {{"Fluid/Time scheme", "backward euler"},
        {"Solid material/Density", "1.1"},
        {"IFEM/Time step choice", "from bound"},
        {"Time/End time", "2.0436e-3"}}},
      // A heavy disk (rho_s = 10) far below the elastic bound, the guard overridden: the
      // excess inertia grows by a factor of about -4 per step, and the run is stopped.
      {"rho_s = 10, dt = 1e-6, the guard overridden",
       {{"Solid material/Density", "10"},
        {"Time/Time step", "1e-6"},
        {"Time/End time", "1e-3"},
        {"IFEM/Allow unstable time step", "true"}}},
      // The heavy disk with the semi-implicit coupling, at a thousand times that step.
      {"rho_s = 10, semi-implicit, dt = 1e-3",
       {{"Solid material/Density", "10"},
        {"IFEM/Coupling scheme", "semi-implicit"},
        {"Time/Time step", "1e-3"},
        {"Time/End time", "0.2"}}},
      // A very soft disk (E = 1), semi-implicit, to t = 4: the vortex strains it by order
      // one. Linear elasticity does not resist inversion: an element inverts.
      {"E = 1 (Hooke), semi-implicit, dt = 1e-2",
       {{"Solid grid/Initial global refinements", "2"},
        {"Solid material/Young's modulus", "1"},
        {"Solid material/Density", "1.1"},
        {"IFEM/Coupling scheme", "semi-implicit"},
        {"Time/Time step", "1e-2"},
        {"Time/End time", "4"}}},
      // The same disk neo-Hookean (the same small-strain moduli): its energy grows without
      // bound as J -> 0, and it runs through.
      {"E = 1 (neo-Hookean), semi-implicit, dt = 1e-2",
       {{"Solid grid/Initial global refinements", "2"},
        {"Solid material/Model", "neo hookean"},
        {"Solid material/Young's modulus", "1"},
        {"Solid material/Density", "1.1"},
        {"IFEM/Coupling scheme", "semi-implicit"},
        {"Time/Time step", "1e-2"},
        {"Time/End time", "4"}}},
    };
  }

  // @sect3{Reading a scene and changing it}
  //
  // As the `ifem` program does: every entry declared by SceneInput::add_parameters(), the
  // file parsed, and then each changed entry parsed as a one-line parameter file of its
  // own (so that the entry's pattern checks the value and the action bound to it sets
  // the member). The output goes to a directory of the case's own, and only the CSV
  // series of the solid's quantities is written.
  std::string
  as_prm(const std::string &path, const std::string &value)
  {
    std::string  prm, entry = path;
    std::size_t  slash;
    unsigned int depth = 0;
    while ((slash = entry.find('/')) != std::string::npos)
      {
        prm += "subsection " + entry.substr(0, slash) + "\n";
        entry = entry.substr(slash + 1);
        ++depth;
      }
    prm += "set " + entry + " = " + value + "\n";
    for (unsigned int d = 0; d < depth; ++d)
      prm += "end\n";
    return prm;
  }

  // @sect3{The picture}
  //
  // The scene writes the solid's quantities of interest as a CSV series into the case's
  // directory (time, centroid, centroid velocity, area). For the long runs (to t >= 1), the
  // picture shows the centroid's path in the cavity and the area's relative change over
  // time (`step-6-soft-disks.svg`).
  struct Series
  {
    std::string         label;
    std::vector<double> t, x, y, area;
  };

  Series
  read_series(const std::string &directory, const std::string &label)
  {
    Series        series{label, {}, {}, {}, {}};
    std::ifstream csv(directory + "/solid_quantities.csv");
    std::string   line;
    std::getline(csv, line); // the header: time, centroid_x, centroid_y, vx, vy, area
    while (std::getline(csv, line))
      {
        std::vector<double> row;
        for (const std::string &field : Utilities::split_string_list(line, ','))
          row.push_back(Utilities::string_to_double(field));
        if (row.size() < 6)
          continue;
        series.t.push_back(row[0]);
        series.x.push_back(row[1]);
        series.y.push_back(row[2]);
        series.area.push_back(row[5]);
      }
    return series;
  }

  void
  write_picture(const std::vector<Series> &runs)
  {
    const double  size = 300, gap = 70, margin = 45;
    std::ofstream svg("step-6-soft-disks.svg");
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << 2 * size + gap + 2 * margin
        << "\" height=\"" << size + 2 * margin + 40
        << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    // left: the cavity, the lid on top, the centroid paths
    const auto px = [&](const double x) { return margin + size * x; };
    const auto py = [&](const double y) { return margin + size * (1 - y); };
    svg << "<rect x=\"" << px(0) << "\" y=\"" << py(1) << "\" width=\"" << size
        << "\" height=\"" << size << "\" fill=\"none\" stroke=\"black\"/>\n"
        << "<text x=\"" << px(0.35) << "\" y=\"" << py(1) - 8 << "\">lid, speed 1</text>\n"
        << "<circle cx=\"" << px(0.5) << "\" cy=\"" << py(0.5) << "\" r=\"" << 0.2 * size
        << "\" fill=\"none\" stroke=\"#999999\" stroke-dasharray=\"4 3\"/>\n"
        << "<text x=\"" << px(0) << "\" y=\"" << py(0) + 20
        << "\">the centroid's path (grey: the disk at t = 0)</text>\n";
    // right: the area's relative change
    double change_max = 0, t_max = 0;
    for (const Series &s : runs)
      for (unsigned int i = 0; i < s.t.size(); ++i)
        {
          change_max = std::max(change_max, std::abs(s.area[i] / s.area[0] - 1));
          t_max      = std::max(t_max, s.t[i]);
        }
    change_max      = std::ceil(change_max * 50) / 50; // to the next 2 %
    const double x0 = 2 * margin + size + gap - margin;
    const auto   qx = [&](const double t) { return x0 + size * t / t_max; };
    const auto   qy = [&](const double c) { return margin + size * (1 - c / change_max) / 2; };
    svg << "<rect x=\"" << x0 << "\" y=\"" << margin << "\" width=\"" << size << "\" height=\""
        << size << "\" fill=\"none\" stroke=\"black\"/>\n"
        << "<line x1=\"" << x0 << "\" y1=\"" << qy(0) << "\" x2=\"" << x0 + size << "\" y2=\""
        << qy(0) << "\" stroke=\"#999999\"/>\n";
    for (const double c : {-change_max, 0., change_max})
      svg << "<text x=\"" << x0 - 42 << "\" y=\"" << qy(c) + 4 << "\">" << std::showpos
          << 100 * c << std::noshowpos << " %</text>\n";
    for (unsigned int i = 0; i <= 4; ++i)
      svg << "<text x=\"" << qx(t_max * i / 4) - 6 << "\" y=\"" << margin + size + 16 << "\">"
          << t_max * i / 4 << "</text>\n";
    svg << "<text x=\"" << x0 << "\" y=\"" << margin + size + 36
        << "\">the area's change against t</text>\n";

    const char *colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e"};
    for (unsigned int r = 0; r < runs.size(); ++r)
      {
        const Series &s = runs[r];
        svg << "<polyline fill=\"none\" stroke=\"" << colours[r % 4]
            << "\" stroke-width=\"1.5\" points=\"";
        for (unsigned int i = 0; i < s.t.size(); ++i)
          svg << px(s.x[i]) << ',' << py(s.y[i]) << ' ';
        svg << "\"/>\n<polyline fill=\"none\" stroke=\"" << colours[r % 4]
            << "\" stroke-width=\"1.5\" points=\"";
        for (unsigned int i = 0; i < s.t.size(); ++i)
          svg << qx(s.t[i]) << ',' << qy(s.area[i] / s.area[0] - 1) << ' ';
        svg << "\"/>\n<text x=\"" << x0 + 10 << "\" y=\"" << margin + 20 + 18 * r
            << "\" fill=\"" << colours[r % 4] << "\">" << s.label << "</text>\n";
      }
    svg << "</svg>\n";
  }



  // @sect3{Running a case}
  //
  // The scene prints its start-up report and progress lines to std::cout; the program
  // captures them and keeps the lines of the report that judge the coupling (the
  // explicit coupling's bound, the sign-flip eigenvalue and its parts, the notes and
  // warnings, the coupling scheme) and the last state it printed (the summary at the end,
  // or the last progress line before a stop), then says how the run ended.
  Series
  run_case(const std::string &prm_file, const Case &c, const unsigned int number)
  {
    std::cout << "case " << number << ": " << c.title << "\n";
    ifem::app::SceneInput input;
    ParameterHandler      prm;
    input.add_parameters(prm);
    prm.parse_input(prm_file);
    const std::string directory                              = "case-" + std::to_string(number);
    std::vector<std::pair<std::string, std::string>> entries = c.entries;
    entries.emplace_back("Output/Directory", directory);
    entries.emplace_back("Output/Interval", "0");
    for (const auto &[path, value] : entries)
      prm.parse_input_from_string(as_prm(path, value), "case " + std::to_string(number));
    std::filesystem::create_directories(directory);

    std::ostringstream captured;
    std::streambuf    *console = std::cout.rdbuf(captured.rdbuf());
    std::string        outcome;
    try
      {
        input.scene.check();
        input.check_modules();
        ifem::app::RunOptions options;
        options.print_timing = false;
        ifem::app::IFEMScene<2>(input, options).run();
        outcome = "ran to the end";
      }
    catch (const ifem::InputError &e)
      {
        outcome = std::string("refused (exit status 1): ") + e.what();
      }
    catch (const ifem::RunAborted &e)
      {
        outcome = std::string("stopped (exit status 2): ") + e.what();
      }
    std::cout.rdbuf(console);

    std::istringstream lines(captured.str());
    std::string        line, last_state;
    const auto         starts = [&](const std::string &prefix) {
      return line.compare(0, prefix.size(), prefix) == 0;
    };
    while (std::getline(lines, line))
      if (starts("  explicit-coupling") || starts("    its parts") || starts("  note") ||
          starts("  WARNING") || starts("  run stopped"))
        std::cout << line << "\n";
      else if (starts("  coupling scheme"))
        std::cout << line.substr(0, line.find(" (")) << "\n";
      else if ((starts("  t = ") || starts("  step ")) &&
               line.find("area change") != std::string::npos)
        last_state = line;
    std::cout << last_state << "\n  " << outcome << "\n\n";
    return read_series(directory,
                       "case " + std::to_string(number) + ": " +
                         c.title.substr(0, c.title.find(',')));
  }
} // namespace Step6



// @sect3{The main function}
int
main(int argc, char *argv[])
{
  try
    {
      using namespace dealii;
      Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
      AssertThrow(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1,
                  ExcMessage("step-6 runs on one MPI rank (it captures std::cout)"));
      const std::string          prm_file = argc > 1 ? argv[1] : "step-6.prm";
      const auto                 cases    = Step6::cases();
      std::vector<Step6::Series> long_runs;
      for (unsigned int i = 0; i < cases.size(); ++i)
        {
          const Step6::Series series = Step6::run_case(prm_file, cases[i], i + 1);
          if (!series.t.empty() && series.t.back() >= 1)
            long_runs.push_back(series);
        }
      Step6::write_picture(long_runs);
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
