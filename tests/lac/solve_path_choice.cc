// SolvePathChoice, the measured choice between the capacitance path and GMRES, on model
// costs (seconds per step; the first step after a change of path pays a set-up as well).
// What is checked, against the rule of the class's documentation worked out by hand:
// - the stints (path and length): trials of 4 counted steps (5 with the set-up step after a
//   change of path, which is not counted), then the cheaper path for max(10, 10 (r - 1)) x 5
//   counted steps, r the ratio of the costs; with costs 10 and 50 (r = 5) that is 200 steps
//   (201 with the set-up step), with 13 and 2 (r = 6.5) 275 (the trial's path goes on: 5 +
//   275 = 280 in a row), with nearly equal costs 50 (51);
// - a trial ends early once its counted steps cost more than twice the other path's cost
//   times 4: the GMRES trials at 50 against 10 after 2 counted steps (3 with the set-up,
//   100 > 80), the capacitance trials at 13 against 2 after 2 (26 > 16); the first trial
//   (nothing to compare with yet) counts all 4;
// - a change of costs during a run (the capacitance path three times dearer from step 300
//   on, as when the solid's band grows) is found when the run ends, and the choice follows;
// - the overhead of the trials against the cheaper path alone (model time with the choice
//   over model time of the best single path, set-ups included) is printed with one digit:
//   the rule bounds a trial's extra cost by about a tenth of the run that follows, so it
//   stays near 1.1, and below 1 where the cheaper path changes.

#include <ifem/lac/solve_path_choice.h>

#include <functional>
#include <iomanip>
#include <iostream>

using namespace ifem::lac;

namespace
{
  using Cost = std::function<double(SolvePathChoice::Path, unsigned int step)>;

  void
  run(const char *name, const unsigned int n_steps, const Cost &steady, const double setup)
  {
    std::cout << name << '\n';
    SolvePathChoice choice(4);
    double          time   = 0;
    auto            last   = SolvePathChoice::gmres; // the first step sets up too
    unsigned int    length = 0;
    auto            print  = [&](const SolvePathChoice::Path p, const unsigned int n) {
      std::cout << "  " << (p == SolvePathChoice::capacitance ? "capacitance" : "gmres")
                << ' ' << n << '\n';
    };
    for (unsigned int step = 0; step < n_steps; ++step)
      {
        const auto   p = choice.path();
        const double s = steady(p, step) + (p != last || step == 0 ? setup : 0.);
        if (p != last && step > 0)
          {
            print(last, length);
            length = 0;
          }
        ++length;
        last = p;
        time += s;
        choice.record(s);
      }
    print(last, length);
    // the better single path over the whole run, its one set-up included
    double alone[2] = {setup, setup};
    for (unsigned int step = 0; step < n_steps; ++step)
      for (const auto p : {SolvePathChoice::capacitance, SolvePathChoice::gmres})
        alone[p] += steady(p, step);
    std::cout << "  steps: capacitance " << choice.steps(SolvePathChoice::capacitance)
              << ", gmres " << choice.steps(SolvePathChoice::gmres) << "; changes "
              << choice.switches() << "; time over the best single path "
              << std::setprecision(2) << time / std::min(alone[0], alone[1]) << '\n';
  }
} // namespace

int
main()
{
  // OpenIFEM's scene as shipped: the capacitance path 5 times cheaper
  run("capacitance 10, gmres 50",
      500,
      [](const SolvePathChoice::Path p, unsigned int) {
        return p == SolvePathChoice::capacitance ? 10. : 50.;
      },
      20.);
  // a fine band while the solid swings: GMRES 6.5 times cheaper
  run("capacitance 13, gmres 2",
      600,
      [](const SolvePathChoice::Path p, unsigned int) {
        return p == SolvePathChoice::capacitance ? 13. : 2.;
      },
      5.);
  // nearly equal costs: runs of the minimum length, 50 counted steps
  run("capacitance 10, gmres 10.5",
      130,
      [](const SolvePathChoice::Path p, unsigned int) {
        return p == SolvePathChoice::capacitance ? 10. : 10.5;
      },
      1.);
  // the capacitance path three times dearer from step 300 on (r = 2 before: runs of 51
  // steps, the sixth of them steps 291-341 counted from 1): that run ends with the dearer
  // cost, the gmres trial of steps 342-346 finds GMRES cheaper (r = 1.5), and GMRES runs
  // from there (5 + 50 in a row), with a capacitance trial after each 51 steps; the choice
  // beats either path alone
  run("capacitance 10 then 30, gmres 20",
      1000,
      [](const SolvePathChoice::Path p, unsigned int step) {
        if (p == SolvePathChoice::gmres)
          return 20.;
        return step < 300 ? 10. : 30.;
      },
      5.);
}
