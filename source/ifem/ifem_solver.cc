#include <ifem/base/input_error.h>
#include <ifem/ifem/ifem_solver.h>
#include <ifem/io/cell_values.h>

#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace ifem
{
  template <int dim>
  IFEMSolver<dim>::IFEMSolver(fluid::NavierStokes<dim>        &fluid,
                              solid::LagrangianSolid<dim>     &solid,
                              coupling::CouplingOperator<dim> &coupling,
                              const IFEMParameters            &parameters,
                              const Physics                   &physics,
                              TimerOutput                     &timer)
    : fluid(fluid)
    , solid(solid)
    , coupling(coupling)
    , parameters(parameters)
    , physics(physics)
    , timer(timer)
  {
    const MPI_Comm comm = fluid.get_dof_handler().get_communicator();
    IFEM_CHECK_INPUT(parameters.inertia_mass != IFEMParameters::InertiaMass::consistent ||
                       coupling.get_point_map(),
                     "IFEM/Inertia mass: consistent needs Coupling/Points = quadrature (the "
                     "mass matrix is the coupling points'); use lumped or automatic");
    consistent_inertia = coupling.get_point_map() &&
                         parameters.inertia_mass != IFEMParameters::InertiaMass::lumped;
    spread_force.reinit(fluid.locally_owned_dofs_set(), comm);
    owned_solution.reinit(fluid.locally_owned_dofs_set(), comm);
    if (parameters.scheme == IFEMParameters::Scheme::semi_implicit)
      {
        IFEM_CHECK_INPUT(!coupling.get_point_map() ||
                           parameters.semi_implicit_solve.path == lac::SemiImplicitPath::gmres,
                         "IFEM/Semi-implicit solver: with Coupling/Points = quadrature only "
                         "gmres (the added operator's factored form has the inverse of the "
                         "points' mass matrix, dense, which the capacitance path would need; "
                         "GMRES applies the operator exactly and preconditions with a "
                         "sparse approximation of it)");
        immersed_operator =
          std::make_unique<ImmersedSolidOperator<dim>>(coupling,
                                                       solid,
                                                       parameters.point_mass_inverse_terms);
      }
  }



  template <int dim>
  IFEMSolver<dim>::~IFEMSolver()
  {
    fluid.set_nodal_force(nullptr);
    if (immersed_operator)
      fluid.set_added_operator(nullptr);
  }



  template <int dim>
  std::vector<Point<dim>>
  IFEMSolver<dim>::current_points() const
  {
    std::vector<Point<dim>> points(solid.n_nodes());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      points[n] = solid.current_node(n);
    return points;
  }



  template <int dim>
  unsigned int
  IFEMSolver<dim>::refine_fluid_mesh(
    const std::function<typename SolidFollowingRefinement<dim>::Flagged(unsigned int)> &mark,
    const unsigned int max_passes)
  {
    unsigned int passes = 0;
    for (;;)
      {
        {
          TimerOutput::Scope scope(timer, "ifem: regrid (criterion, coupling)");
          if (passes == max_passes)
            break;
          const auto flagged = mark(passes);
          if (!flagged.refine && !flagged.coarsen)
            break;
          if (passes == 0)
            {
              coupling.release_mesh();
              fluid.set_nodal_force(nullptr);
              if (immersed_operator)
                fluid.set_added_operator(nullptr);
            }
        }
        const auto cells = fluid.get_dof_handler().get_triangulation().n_global_active_cells();
        fluid.execute_refinement();
        ++passes;
        // the mesh's balance may keep flagged cells (p4est's 2:1 rule): a pass that changes
        // nothing ends the loop
        if (fluid.get_dof_handler().get_triangulation().n_global_active_cells() == cells)
          break;
      }
    if (passes > 0)
      {
        TimerOutput::Scope scope(timer, "ifem: regrid (criterion, coupling)");
        coupling.mesh_changed();
        const MPI_Comm comm = fluid.get_dof_handler().get_communicator();
        spread_force.reinit(fluid.locally_owned_dofs_set(), comm);
        owned_solution.reinit(fluid.locally_owned_dofs_set(), comm);
        received_force.reinit(fluid.locally_owned_dofs_set(), comm);
      }
    return passes;
  }



  template <int dim>
  unsigned int
  IFEMSolver<dim>::regrid_pass_limit() const
  {
    return 2 * (refinement->top_level() - refinement->base_level()) + 2;
  }



  template <int dim>
  unsigned int
  IFEMSolver<dim>::adapt_to_solid()
  {
    const auto         boxes  = current_cell_boxes(solid);
    const unsigned int passes = refine_fluid_mesh(
      [&](const unsigned int pass) {
        // a pass while cells must be refined (the solid's kernels need them), and the first
        // also when only coarsening is flagged (behind the solid: the next regrid takes what
        // this one leaves)
        auto flagged = refinement->mark(boxes);
        if (pass > 0 && !flagged.refine && flagged.coarsen)
          {
            for (const auto &cell : fluid.get_dof_handler().active_cell_iterators())
              cell->clear_coarsen_flag(); // left for the next regrid
            flagged.coarsen = false;
          }
        return flagged;
      },
      regrid_pass_limit());
    refinement->remember(current_points());
    return passes;
  }



  template <int dim>
  unsigned int
  IFEMSolver<dim>::refine_fluid_where(
    const std::vector<std::shared_ptr<const Function<dim>>> &indicators)
  {
    Assert(!refinement,
           ExcMessage("refine_fluid_where() is for a fixed fluid mesh: the mesh adaptation's "
                      "criterion would undo it"));
    const MPI_Comm comm = fluid.get_dof_handler().get_communicator();
    unsigned int next = 0; // the indicator of the next pass (one that flags no cell is skipped)
    const unsigned int passes = refine_fluid_mesh(
      [&](const unsigned int) {
        typename SolidFollowingRefinement<dim>::Flagged flagged;
        while (next < indicators.size() && !flagged.refine)
          {
            bool any = false;
            for (const auto &cell : fluid.get_dof_handler().active_cell_iterators())
              if (cell->is_locally_owned() && indicators[next]->value(cell->center()) > 0)
                {
                  cell->set_refine_flag();
                  any = true;
                }
            ++next;
            flagged.refine = Utilities::MPI::logical_or(any, comm);
          }
        return flagged;
      },
      indicators.size());
    if (passes > 0)
      attach_to_new_mesh();
    return passes;
  }



  template <int dim>
  void
  IFEMSolver<dim>::attach_to_new_mesh()
  {
    {
      TimerOutput::Scope scope(timer, "ifem: regrid (criterion, coupling)");
      coupling.reinit(current_points());
    }
    if (immersed_operator)
      fluid.set_added_operator(immersed_operator.get(), parameters.semi_implicit_solve);
  }



  template <int dim>
  unsigned int
  IFEMSolver<dim>::follow_solid()
  {
    Assert(refinement,
           ExcMessage("follow_solid() needs a solver initialised with a refinement"));
    if (!refinement->regrid_due(current_points()))
      return 0;
    const unsigned int passes = adapt_to_solid();
    if (passes > 0)
      attach_to_new_mesh();
    return passes;
  }



  template <int dim>
  void
  IFEMSolver<dim>::initialise(SolidFollowingRefinement<dim> *refinement)
  {
    this->refinement = refinement;
    if (refinement)
      adapt_to_solid();
    {
      TimerOutput::Scope scope(timer, "ifem: set-up");
      mass = solid.lumped_mass();
      if (const auto pair = coupling::find_coincident_points(current_points()))
        {
          std::ostringstream message;
          message << "Solid grid: solid points " << pair->first << " and " << pair->second
                  << " (the solid's nodes) coincide at (" << current_points()[pair->first]
                  << "): a point given twice doubles both its interpolated velocity and its "
                     "spread force. Merge the mesh's duplicated vertices";
          throw InputError(message.str());
        }
      try
        {
          coupling.reinit(current_points());
        }
      catch (const RunAborted &e)
        {
          throw InputError(std::string("Solid grid: ") + e.what() +
                           " at the start: the solid must lie inside the fluid domain");
        }
    }
    solid.time = fluid.time();
    interpolate_velocity();
    old_velocity = solid.velocity;
    compute_interaction_force(0);
    last_power = {0, 0};
    if (immersed_operator)
      {
        linearise_solid();
        fluid.set_added_operator(immersed_operator.get(), parameters.semi_implicit_solve);
      }
  }



  template <int dim>
  double
  IFEMSolver<dim>::strain_change(const Vector<double> &u_K) const
  {
    const auto                          &dof_handler = solid.get_dof_handler();
    const auto                          &fe          = dof_handler.get_fe();
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    double                               change = 0;
    for (const auto &cell : dof_handler.active_cell_iterators()) // all: the solid is replicated
      {
        cell->get_dof_indices(dofs);
        std::array<double, dim> low, high;
        low.fill(std::numeric_limits<double>::max());
        high.fill(-std::numeric_limits<double>::max());
        for (unsigned int i = 0; i < dofs.size(); ++i)
          {
            const unsigned int c = fe.system_to_component_index(i).first;
            const double       d = solid.displacement[dofs[i]] - u_K[dofs[i]];
            low[c]               = std::min(low[c], d);
            high[c]              = std::max(high[c], d);
          }
        for (unsigned int c = 0; c < dim; ++c)
          change = std::max(change, (high[c] - low[c]) / cell->diameter());
      }
    return change;
  }



  template <int dim>
  void
  IFEMSolver<dim>::linearise_solid()
  {
    const double tolerance = parameters.tangent_update_tolerance;
    if (tolerance > 0 && n_tangents > 0 && strain_change(tangent_displacement) <= tolerance)
      {
        TimerOutput::Scope scope(timer, "ifem: internal force (tangent kept)");
        solid.internal_force(solid.displacement, internal_force);
        ++n_tangents_kept;
      }
    else
      linearise_solid_with_tangent_at(solid.displacement);
  }



  template <int dim>
  void
  IFEMSolver<dim>::linearise_solid_with_tangent_at(const Vector<double> &u_K)
  {
    TimerOutput::Scope scope(timer, "ifem: tangent stiffness");
    solid.tangent_stiffness(u_K, stiffness, internal_force);
    tangent_displacement = u_K;
    ++n_tangents;
    if (&u_K != &solid.displacement && u_K != solid.displacement)
      solid.internal_force(solid.displacement, internal_force);
  }



  template <int dim>
  void
  IFEMSolver<dim>::linearise_interaction_force(const double dt)
  {
    TimerOutput::Scope scope(timer, "ifem: force (23a)");
    const double       excess = 1. - physics.fluid_density / solid.density();
    Vector<double>     diagonal(solid.n_dofs());
    remainder.reinit(solid.n_dofs());
    // with the Gauss points' own inertia (IFEM/Inertia mass), their consistent mass matrix
    // M in place of the lumped m: (1 - rho/rho_s) rho_s M / dt in C
    const auto    *point_map = consistent_inertia_map();
    Vector<double> inertia; // rho_s M (v^n / dt + g), per point vector
    if (point_map)
      {
        Vector<double> v_plus_g(dim * solid.n_nodes());
        for (unsigned int n = 0; n < solid.n_nodes(); ++n)
          for (unsigned int c = 0; c < dim; ++c)
            v_plus_g[dim * n + c] = solid.velocity[solid.node_dofs(n)[c]] / dt +
                                    (physics.gravity.empty() ? 0. : physics.gravity[c]);
        point_map->mass_vmult(v_plus_g, inertia);
        inertia *= solid.density();
      }
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        {
          const auto   d = solid.node_dofs(n)[c];
          const double g = physics.gravity.empty() ? 0. : physics.gravity[c];
          // -(1 - rho/rho_s) m ((v^{n+1} - v^n) / dt - g) - f_int(u^n) - dt K v^{n+1}
          diagonal[d]  = point_map ? 0. : excess * mass[d] / dt;
          remainder[d] = (point_map ? excess * inertia[dim * n + c] :
                                      excess * mass[d] * (solid.velocity[d] / dt + g)) -
                         internal_force[d];
        }
    // tethers: -k (u^n + dt v^{n+1}) - c v^{n+1}
    const double omega = parameters.tether_frequency;
    for (const auto n : physics.tethered_nodes)
      for (unsigned int c = 0; c < dim; ++c)
        {
          const auto d = solid.node_dofs(n)[c];
          diagonal[d] += mass[d] * omega * (omega * dt + 2 * parameters.tether_damping_ratio);
          remainder[d] -= mass[d] * omega * omega * solid.displacement[d];
        }
    if (parameters.artificial_fluid_viscous_stress)
      {
        Vector<double> viscous;
        solid.artificial_fluid_viscous_force(solid.displacement,
                                             solid.velocity,
                                             physics.fluid_viscosity,
                                             viscous);
        remainder += viscous;
      }
    immersed_operator->set(stiffness,
                           dt,
                           diagonal,
                           point_map ? excess * solid.density() / dt : 0.);
    immersed_operator->dofs_to_points(remainder, force_at_points);
    if (!std::isfinite(force_at_points.l2_norm()))
      {
        std::ostringstream message;
        message << "the interaction force is not finite at t = " << fluid.time();
        throw RunAborted(message.str());
      }
  }



  template <int dim>
  void
  IFEMSolver<dim>::compute_interaction_force(const double dt)
  {
    TimerOutput::Scope scope(timer, "ifem: force (23a)");
    // a_I = (v^n - v^{n-1}) / dt
    Vector<double> acceleration(solid.velocity);
    acceleration -= old_velocity;
    if (dt > 0)
      acceleration /= dt;
    // with the points' mass matrix, the lumped masses' term is left out here
    const auto    *point_map = consistent_inertia_map();
    Vector<double> no_mass;
    if (point_map)
      no_mass.reinit(mass.size());
    solid.interaction_force(solid.displacement,
                            solid.velocity,
                            acceleration,
                            point_map ? no_mass : mass,
                            physics.gravity,
                            physics.fluid_density,
                            parameters.artificial_fluid_viscous_stress ?
                              physics.fluid_viscosity :
                              0.,
                            force);
    if (point_map)
      {
        // -(1 - rho/rho_s) rho_s M (a - g): the inertia of the coupling points
        Vector<double> a_minus_g(dim * solid.n_nodes()), inertia;
        for (unsigned int n = 0; n < solid.n_nodes(); ++n)
          for (unsigned int c = 0; c < dim; ++c)
            a_minus_g[dim * n + c] = acceleration[solid.node_dofs(n)[c]] -
                                     (physics.gravity.empty() ? 0. : physics.gravity[c]);
        point_map->mass_vmult(a_minus_g, inertia);
        const double scale = solid.density() - physics.fluid_density;
        for (unsigned int n = 0; n < solid.n_nodes(); ++n)
          for (unsigned int c = 0; c < dim; ++c)
            force[solid.node_dofs(n)[c]] -= scale * inertia[dim * n + c];
      }

    // tethers: F_I += -k_I (x_I - X_I) - c_I v_I, k_I = m_I omega^2, c_I = 2 zeta omega m_I
    const double omega = parameters.tether_frequency;
    for (const auto n : physics.tethered_nodes)
      for (unsigned int c = 0; c < dim; ++c)
        {
          const auto d = solid.node_dofs(n)[c];
          force[d] -= mass[d] * omega *
                      (omega * solid.displacement[d] +
                       2 * parameters.tether_damping_ratio * solid.velocity[d]);
        }

    force_at_points.reinit(dim * solid.n_nodes());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        force_at_points[dim * n + c] = force[solid.node_dofs(n)[c]];
    if (!std::isfinite(force_at_points.l2_norm()))
      {
        std::ostringstream message;
        message << "the interaction force is not finite at t = " << fluid.time();
        throw RunAborted(message.str());
      }
  }



  template <int dim>
  void
  IFEMSolver<dim>::spread_interaction_force()
  {
    TimerOutput::Scope scope(timer, "ifem: spread (23b)");
    spread_force = 0;
    coupling.spread(force_at_points, spread_force);
    fluid.set_nodal_force(&spread_force);
  }



  template <int dim>
  void
  IFEMSolver<dim>::solve_fluid(const double dt)
  {
    // the fluid's own timer sections split this into assembly and solve
    fluid.advance(dt);
  }



  template <int dim>
  void
  IFEMSolver<dim>::interpolate_velocity()
  {
    TimerOutput::Scope scope(timer, "ifem: interpolate (23e)");
    fluid.copy_solution(owned_solution);
    coupling.interpolate(owned_solution, velocity_at_points);
    if (!std::isfinite(velocity_at_points.l2_norm()))
      {
        std::ostringstream message;
        message << "the solid's velocity is not finite at t = " << fluid.time();
        throw RunAborted(message.str());
      }
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        solid.velocity[solid.node_dofs(n)[c]] = velocity_at_points[dim * n + c];
  }



  template <int dim>
  void
  IFEMSolver<dim>::update_positions(const double dt)
  {
    TimerOutput::Scope scope(timer, "ifem: update (23f)");
    solid.displacement.add(dt, solid.velocity);
    solid.time = fluid.time();
    try
      {
        coupling.move(current_points());
      }
    catch (const RunAborted &e)
      {
        std::ostringstream message;
        message << e.what() << " at t = " << fluid.time()
                << (coupling.get_point_map() ?
                      " (coupling points are the solid cells' Gauss points, cell by cell)" :
                      " (solid points are the solid's nodes, in order)");
        throw RunAborted(message.str());
      }
  }



  template <int dim>
  Tensor<1, dim>
  IFEMSolver<dim>::condense_received_force()
  {
    if (received_force.size() != spread_force.size())
      received_force.reinit(spread_force.locally_owned_elements(),
                            spread_force.get_mpi_communicator());
    received_force = 0;
    fluid.add_condensed(spread_force, 1., received_force);
    received_force.compress(VectorOperation::add);

    Tensor<1, dim>  sum;
    const auto     &nodes = coupling.get_nodes();
    const IndexSet &owned = received_force.locally_owned_elements();
    for (unsigned int J = 0; J < nodes.size(); ++J)
      if (owned.is_element(nodes.dofs[J][0]))
        for (unsigned int c = 0; c < dim; ++c)
          sum[c] += received_force[nodes.dofs[J][c]];
    const MPI_Comm comm = spread_force.get_mpi_communicator();
    for (unsigned int c = 0; c < dim; ++c)
      sum[c] = Utilities::MPI::sum(sum[c], comm);
    return sum;
  }



  template <int dim>
  void
  IFEMSolver<dim>::evaluate_identities()
  {
    // b as the fluid's equations receive it
    const Tensor<1, dim> fluid_sum = condense_received_force();
    last_power = {force_at_points * velocity_at_points, received_force * owned_solution};

    Tensor<1, dim> solid_sum;
    for (unsigned int i = 0; i < force_at_points.size(); ++i)
      solid_sum[i % dim] += force_at_points[i];
    last_momentum = {solid_sum, fluid_sum};
  }



  template <int dim>
  void
  IFEMSolver<dim>::evaluate_solid_force(const double dt)
  {
    // -sum_J b_J: the fluid's reaction to what the solid gives it (the solid's own share on
    // nodes of prescribed velocity is taken by those boundaries)
    const Tensor<1, dim> received =
      parameters.check_power_identity ? last_momentum.second : condense_received_force();
    // + the rate of change of the artificial fluid's momentum, rho v over the solid
    Tensor<1, dim> artificial;
    const double   scale = physics.fluid_density / solid.density() / dt;
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        {
          const auto d = solid.node_dofs(n)[c];
          artificial[c] += scale * mass[d] * (solid.velocity[d] - old_velocity[d]);
        }
    last_solid_force = artificial - received;
  }



  template <int dim>
  void
  IFEMSolver<dim>::advance(const double dt)
  {
    if (immersed_operator)
      advance_semi_implicit(dt);
    else
      advance_explicit(dt);
  }



  template <int dim>
  void
  IFEMSolver<dim>::advance_semi_implicit(const double dt)
  {
    linearise_interaction_force(dt);
    spread_interaction_force();
    solve_fluid(dt);
    interpolate_velocity();
    {
      TimerOutput::Scope scope(timer, "ifem: force (23a)");
      // the step's force at the new velocity: F = F_rem - C v_s^{n+1}
      Vector<double> remainder_at_points;
      immersed_operator->dofs_to_points(remainder, remainder_at_points);
      immersed_operator->vmult_points(force_at_points, velocity_at_points);
      force_at_points.sadd(-1., 1., remainder_at_points);
      immersed_operator->points_to_dofs(force_at_points, force);
    }
    if (parameters.check_power_identity || tracking_solid_force)
      {
        // F . (Phi v^{n+1}) and (Phi^T F) . v^{n+1}, before the particles move
        spread_force = 0;
        coupling.spread(force_at_points, spread_force);
        if (parameters.check_power_identity)
          evaluate_identities();
        if (tracking_solid_force)
          evaluate_solid_force(dt);
      }
    update_positions(dt);
    // the next step's tangent: it finds an inverted element now
    linearise_solid();
    old_velocity = solid.velocity;
  }



  template <int dim>
  void
  IFEMSolver<dim>::advance_explicit(const double dt)
  {
    spread_interaction_force();
    solve_fluid(dt);
    interpolate_velocity();
    if (parameters.check_power_identity)
      // F^n . (Phi v^{n+1}) and (Phi^T F^n) . v^{n+1}, before the particles move
      evaluate_identities();
    if (tracking_solid_force)
      evaluate_solid_force(dt);
    update_positions(dt);
    // step (2) of the next step: it finds an inverted element now
    compute_interaction_force(dt);
    old_velocity = solid.velocity;
  }



  template <int dim>
  typename IFEMSolver<dim>::State
  IFEMSolver<dim>::get_state() const
  {
    State state;
    state.fluid        = fluid.get_state();
    state.displacement = solid.displacement;
    state.velocity     = solid.velocity;
    state.old_velocity = old_velocity;
    state.force        = force;
    state.tangent_displacement =
      tangent_displacement.size() > 0 ? tangent_displacement : solid.displacement;
    state.power       = last_power;
    state.momentum    = last_momentum;
    state.solid_force = last_solid_force;
    return state;
  }



  template <int dim>
  void
  IFEMSolver<dim>::set_state(const State &state)
  {
    fluid.set_state(state.fluid);
    solid.displacement = state.displacement;
    solid.velocity     = state.velocity;
    old_velocity       = state.old_velocity;
    force              = state.force;
    last_power         = state.power;
    last_momentum      = state.momentum;
    last_solid_force   = state.solid_force;
    solid.time         = fluid.time();
    coupling.move(current_points());
    if (immersed_operator)
      linearise_solid_with_tangent_at(state.tangent_displacement.size() > 0 ?
                                        state.tangent_displacement :
                                        solid.displacement);
    velocity_at_points.reinit(dim * solid.n_nodes());
    force_at_points.reinit(dim * solid.n_nodes());
    for (unsigned int n = 0; n < solid.n_nodes(); ++n)
      for (unsigned int c = 0; c < dim; ++c)
        {
          velocity_at_points[dim * n + c] = solid.velocity[solid.node_dofs(n)[c]];
          force_at_points[dim * n + c]    = force[solid.node_dofs(n)[c]];
        }
  }



  template <int dim>
  void
  IFEMSolver<dim>::save(io::CheckpointData &data) const
  {
    const State state = get_state();
    // by cell: the restart's mesh has these cells, but after regrids (or a refinement on
    // resume) may number their DoFs in another order
    const auto &dofs               = fluid.get_dof_handler();
    data.texts["ifem/fluid cells"] = io::CellValues<dim>::cell_ids(dofs);
    data.arrays["ifem/fluid present by cell"] =
      io::CellValues<dim>::store(dofs, io::gather(state.fluid.present));
    data.arrays["ifem/fluid old by cell"] =
      io::CellValues<dim>::store(dofs, io::gather(state.fluid.old));
    data.arrays["ifem/fluid clock"]          = {state.fluid.time,
                                                state.fluid.last_dt,
                                                double(state.fluid.n_steps)};
    data.arrays["ifem/displacement"]         = io::to_std(state.displacement);
    data.arrays["ifem/velocity"]             = io::to_std(state.velocity);
    data.arrays["ifem/old velocity"]         = io::to_std(state.old_velocity);
    data.arrays["ifem/force"]                = io::to_std(state.force);
    data.arrays["ifem/tangent displacement"] = io::to_std(state.tangent_displacement);
    if (refinement)
      {
        data.texts["ifem/fluid mesh"] = refinement->mesh_record();
        auto &points                  = data.arrays["ifem/regrid positions"];
        for (const auto &x : refinement->remembered_points())
          for (unsigned int d = 0; d < dim; ++d)
            points.push_back(x[d]);
      }
  }



  template <int dim>
  void
  IFEMSolver<dim>::load_fluid_mesh(const io::CheckpointData &data)
  {
    const auto record = data.texts.find("ifem/fluid mesh");
    IFEM_CHECK_INPUT((record != data.texts.end()) == (refinement != nullptr),
                     std::string("Checkpoint/Resume: the checkpoint was written ") +
                       (refinement ? "without" : "with") +
                       " Mesh adaptation, this scene has it " + (refinement ? "on" : "off"));
    if (!refinement)
      return;
    const unsigned int passes = refine_fluid_mesh(
      [&](const unsigned int) { return refinement->mark_towards(record->second); },
      regrid_pass_limit());
    IFEM_CHECK_INPUT(refinement->matches(record->second),
                     "Checkpoint/Resume: the checkpoint's adapted fluid mesh is not one this "
                     "scene's fluid grid and Mesh adaptation/Levels can make");
    // the particles on the new mesh, at the checkpoint's positions
    solid.displacement = io::from_std(data.array("ifem/displacement"));
    if (passes > 0)
      attach_to_new_mesh();
    const auto             &flat = data.array("ifem/regrid positions");
    std::vector<Point<dim>> points(flat.size() / dim);
    for (unsigned int i = 0; i < points.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        points[i][d] = flat[dim * i + d];
    refinement->remember(points);
  }



  template <int dim>
  void
  IFEMSolver<dim>::load(const io::CheckpointData &data)
  {
    load_fluid_mesh(data);
    State state = get_state(); // for the vectors' layout
    IFEM_CHECK_INPUT(data.array("ifem/displacement").size() == state.displacement.size(),
                     "Checkpoint/Resume: the checkpoint's solid has another size than this "
                     "scene's");
    const auto cells = data.texts.find("ifem/fluid cells");
    if (cells != data.texts.end())
      {
        const auto &dofs = fluid.get_dof_handler();
        io::CellValues<dim>::load(dofs,
                                  cells->second,
                                  data.array("ifem/fluid present by cell"),
                                  state.fluid.present);
        io::CellValues<dim>::load(dofs,
                                  cells->second,
                                  data.array("ifem/fluid old by cell"),
                                  state.fluid.old);
      }
    else
      {
        // by DoF index (a fixed mesh, or a checkpoint of an adapted mesh written before the
        // values were stored by cell: right only if the rebuilt mesh numbers its DoFs alike)
        const auto &present = data.array("ifem/fluid present");
        const auto &old     = data.array("ifem/fluid old");
        IFEM_CHECK_INPUT(present.size() == state.fluid.present.size(),
                         "Checkpoint/Resume: the checkpoint's fluid has another size than "
                         "this scene's (" +
                           std::to_string(present.size()) + " fluid DoFs in the checkpoint, " +
                           std::to_string(state.fluid.present.size()) + " here)");
        io::scatter(present, state.fluid.present);
        io::scatter(old, state.fluid.old);
      }
    const auto &clock   = data.array("ifem/fluid clock");
    state.fluid.time    = clock[0];
    state.fluid.last_dt = clock[1];
    state.fluid.n_steps = static_cast<unsigned int>(clock[2]);
    state.displacement  = io::from_std(data.array("ifem/displacement"));
    state.velocity      = io::from_std(data.array("ifem/velocity"));
    state.old_velocity  = io::from_std(data.array("ifem/old velocity"));
    state.force         = io::from_std(data.array("ifem/force"));
    // (a checkpoint written before the tangent could be kept: K at the displacement)
    state.tangent_displacement = data.arrays.count("ifem/tangent displacement") > 0 ?
                                   io::from_std(data.array("ifem/tangent displacement")) :
                                   state.displacement;
    set_state(state);
  }



  template <int dim>
  void
  IFEMSolver<dim>::refine_checkpoint_solid(io::CheckpointData                &data,
                                           const solid::LagrangianSolid<dim> &coarse) const
  {
    const auto &from = coarse.get_dof_handler();
    const auto &to   = solid.get_dof_handler();
    {
      std::ostringstream message;
      message << "Checkpoint/Refine solid on resume: the checkpoint's solid has "
              << data.array("ifem/displacement").size() << " DoFs, the solid this many "
              << "global refinements coarser than Solid grid says has " << from.n_dofs()
              << " (set the refinements the checkpoint's run was made with)";
      IFEM_CHECK_INPUT(data.array("ifem/displacement").size() == from.n_dofs(), message.str());
    }
    const auto &fine_triangulation = to.get_triangulation();
    // every coarse cell is a (non-active) cell of the finer mesh with the same id, whose
    // values set_dof_values_by_interpolation() hands down to its children
    const auto prolongate = [&](const Vector<double> &u) {
      Vector<double> v(to.n_dofs());
      Vector<double> local(from.get_fe().n_dofs_per_cell());
      for (const auto &cell : from.active_cell_iterators()) // all: the solid is replicated
        {
          cell->get_dof_values(u, local);
          const auto same = fine_triangulation.create_cell_iterator(cell->id());
          const typename DoFHandler<dim>::cell_iterator fine(&fine_triangulation,
                                                             same->level(),
                                                             same->index(),
                                                             &to);
          fine->set_dof_values_by_interpolation(local, v);
        }
      return v;
    };
    for (const std::string name :
         {"displacement", "velocity", "old velocity", "tangent displacement"})
      if (data.arrays.count("ifem/" + name) > 0)
        data.arrays["ifem/" + name] =
          io::to_std(prolongate(io::from_std(data.array("ifem/" + name))));

    const Vector<double> coarse_mass = coarse.lumped_mass();
    Vector<double>       density     = io::from_std(data.array("ifem/force"));
    for (unsigned int i = 0; i < density.size(); ++i)
      density[i] /= coarse_mass[i];
    Vector<double> force = prolongate(density);
    for (unsigned int i = 0; i < force.size(); ++i)
      force[i] *= mass[i];
    data.arrays["ifem/force"] = io::to_std(force);
  }



  template class IFEMSolver<2>;
  template class IFEMSolver<3>;
} // namespace ifem
