#pragma once

#include <deal.II/base/function.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <ifem/coupling/coupling_operator.h>
#include <ifem/fluid/navier_stokes.h>
#include <ifem/ifem/ifem_parameters.h>
#include <ifem/ifem/immersed_solid_operator.h>
#include <ifem/ifem/solid_following_refinement.h>
#include <ifem/io/checkpoint.h>
#include <ifem/solid/lagrangian_solid.h>

#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace ifem
{
  /**
   * The time loop of the immersed finite element method (Section 2.6 of the paper): the
   * fluid fills the whole box, the solid computes its interaction force and moves with the
   * fluid's velocity. One step n -> n+1 is
   *
   *   (2) compute_interaction_force()  Eq. 23a, at the solid's nodes (doc/ifem.md for signs)
   *   (3) spread_interaction_force()   Eq. 23b, onto the fluid's velocity nodes
   *   (4) solve_fluid()                Eq. 23c, 23d
   *   (5) interpolate_velocity()       Eq. 23e, to the solid's nodes
   *   (6) update_positions()           Eq. 23f, and the particles re-sorted
   *
   * advance() takes one step. It computes the force of the next step right after the
   * update, so that an inverted element or a solid node outside the fluid is found in the
   * step that caused it (RunAborted). A step that throws leaves a partial state behind:
   * the caller undoes it with set_state() of the state get_state() gave before the step,
   * on every rank at once (IFEMScene runs each step through a StepAgreement, so that
   * a failure on one rank does not leave the others waiting), and then writes the last
   * good state.
   *
   * With IFEM/Coupling scheme = semi-implicit the step is instead (doc/ifem.md)
   *
   *   (2') linearise the force about the step's start: F = F_rem - C Phi v^{n+1},
   *        C = (1 - rho/rho_s) M / dt + dt K + tethers (ImmersedSolidOperator)
   *   (3') spread F_rem, and hand L = Phi^T C Phi to the fluid as an added operator
   *   (4)-(6) as above; F of the step is then F_rem - C v_s^{n+1}, and the tangent K of
   *        the next step is assembled at x^{n+1} (which finds an inverted element).
   *
   * The solid points of the coupling are the solid's nodes, in node order; the solid's
   * nodal vectors are indexed by DoF, the coupling's by dim * node + component.
   */
  template <int dim>
  class IFEMSolver
  {
  public:
    /** What the solver needs of the physics that is not in IFEMParameters. */
    struct Physics
    {
      double                    fluid_density   = 1;
      double                    fluid_viscosity = 1;
      std::vector<double>       gravity;        ///< empty: no gravity term
      std::vector<unsigned int> tethered_nodes; ///< held by tether springs
    };

    /** The objects must outlive the solver. */
    IFEMSolver(fluid::NavierStokes<dim>        &fluid,
               solid::LagrangianSolid<dim>     &solid,
               coupling::CouplingOperator<dim> &coupling,
               const IFEMParameters            &parameters,
               const Physics                   &physics,
               TimerOutput                     &timer);

    /** Detaches the spread force from the fluid (which may outlive the solver). */
    ~IFEMSolver();

    /**
     * Step (1): puts the solid's nodes as particles on the fluid mesh, takes the solid's
     * velocity from the fluid (Eq. 23e) and computes the first interaction force. With
     * @p refinement (which must outlive the solver), the fluid mesh is first adapted to the
     * solid's start position, follow_solid() adapts it as the solid moves, and checkpoints
     * hold the adapted mesh.
     */
    void
    initialise(SolidFollowingRefinement<dim> *refinement = nullptr);

    /**
     * Between steps of a solver initialised with a SolidFollowingRefinement: when the solid
     * has moved far enough since the last adaptation (regrid_due), adapts the fluid mesh to
     * it (the fluid's state transferred, the coupling and the semi-implicit operator
     * rebuilt) and returns the number of refine/coarsen passes; 0 when the mesh stayed. The
     * power identity of the next step holds on the new mesh (Phi and its transpose are
     * rebuilt together).
     */
    unsigned int
    follow_solid();

    /**
     * One step of length @p dt (steps 2-6). After an exception (RunAborted, or a solver's)
     * the state is partial: undo the step with set_state().
     */
    void
    advance(const double dt);

    double
    time() const
    {
      return fluid.time();
    }

    /** The interaction force F_I of the next step, dim * node + component. */
    const Vector<double> &
    point_force() const
    {
      return force_at_points;
    }
    /** The solid's nodal velocity, dim * node + component. */
    const Vector<double> &
    point_velocity() const
    {
      return velocity_at_points;
    }
    /**
     * How the semi-implicit coupling's tangent stiffness was used: the number of times it
     * was computed, and of steps that kept the previous one.
     */
    std::pair<unsigned int, unsigned int>
    tangent_counts() const
    {
      return {n_tangents, n_tangents_kept};
    }

    /**
     * The solid's strain change from @p u_K to the current displacement: the largest over
     * the solid's cells and the components of (max - min of u - u_K over the cell's nodes)
     * / the cell's reference diameter. Zero for a rigid translation, about theta for a
     * rotation by theta.
     */
    double
    strain_change(const Vector<double> &u_K) const;

    /**
     * The coupling points' map whose mass matrix carries the excess inertia, or nullptr when
     * the lumped masses do.
     */
    const coupling::PointMap<dim> *
    consistent_inertia_map() const
    {
      return consistent_inertia ? coupling.get_point_map() : nullptr;
    }

    /** The nodes' lumped masses, per DoF of the solid. */
    const Vector<double> &
    lumped_mass() const
    {
      return mass;
    }

    /**
     * The power of the last step's coupling: sum_I F_I . v_I (what the solid gives) and
     * b . v^{n+1} with b the spread force as the fluid's equations receive it (condensed:
     * a hanging node's share moved to its masters, the share of a DoF with prescribed
     * velocity dropped); computed when IFEM/Check power identity is set, otherwise zeros.
     * The two agree when no kernel reaches a node of prescribed nonzero velocity.
     */
    std::pair<double, double>
    power() const
    {
      return last_power;
    }

    /**
     * The momentum of the last step's coupling: per component c, sum_I F_I,c (what the
     * solid gives) and sum_J b_J,c over the received (condensed) spread force; they agree
     * when no kernel reaches a node of prescribed velocity (the kernels reproduce
     * constants). Computed with power().
     */
    std::pair<Tensor<1, dim>, Tensor<1, dim>>
    momentum() const
    {
      return last_momentum;
    }

    /**
     * From now on every step computes fluid_force_on_solid() (one spread of the step's force
     * and a sum over the fluid nodes more per step).
     */
    void
    track_fluid_force_on_solid()
    {
      tracking_solid_force = true;
    }

    /**
     * The force of the fluid on the immersed solid in the last step (zero unless
     * track_fluid_force_on_solid() was called before it): with the whole box's momentum
     * balance (doc/ifem.md, "Forces on an immersed body"),
     *
     *   F = -sum_J b_J + rho sum_I (m_I / rho_s) (v_I^{n+1} - v_I^n) / dt,
     *
     * b the step's spread force as the fluid's equations receive it (the shares of nodes of
     * prescribed velocity go straight into those boundaries' reactions) and the second term
     * the rate of change of the momentum of the artificial fluid the solid covers. Added to
     * the reaction of a boundary the solid is attached to, it is the force on the body
     * (Turek-Hron's cylinder and flag together).
     */
    Tensor<1, dim>
    fluid_force_on_solid() const
    {
      return last_solid_force;
    }

    /** Everything a step starts from (for undoing a step, or a restart). */
    struct State
    {
      typename fluid::NavierStokes<dim>::State fluid;
      Vector<double>                           displacement;
      Vector<double>                           velocity;
      Vector<double>                           old_velocity;
      Vector<double>                           force; ///< F_I of the next step, per DoF
      /** The displacement the semi-implicit coupling's tangent K belongs to. */
      Vector<double>                            tangent_displacement;
      std::pair<double, double>                 power;    ///< of the step that led here
      std::pair<Tensor<1, dim>, Tensor<1, dim>> momentum; ///< of the step that led here
      Tensor<1, dim> solid_force; ///< fluid_force_on_solid() of the step that led here
    };
    State
    get_state() const;
    void
    set_state(const State &state);

    /** Adds the state to @p data (a checkpoint), under keys starting with "ifem/". */
    void
    save(io::CheckpointData &data) const;
    /**
     * Returns to the state saved in @p data (same meshes, same number of ranks). With mesh
     * adaptation the fluid mesh is first brought to the checkpoint's, cell for cell.
     */
    void
    load(const io::CheckpointData &data);
    /**
     * Converts the solid's vectors in @p data, a checkpoint of a scene whose solid was
     * @p coarse, to this solver's solid, which must be @p coarse refined globally
     * (Checkpoint/Refine solid on resume; call before load()). Displacements and velocities
     * are interpolated: exact where the cells are straight-sided, as the finer space holds
     * the coarser. The nodal force, an integral against the shape functions, is converted
     * as a density per lumped mass, which keeps its sum (both lumped masses integrate the
     * shape functions exactly).
     */
    void
    refine_checkpoint_solid(io::CheckpointData                &data,
                            const solid::LagrangianSolid<dim> &coarse) const;

    /**
     * Refines a fixed fluid mesh (no mesh adaptation) once per indicator, in turn, where the
     * indicator is positive at a cell's centre, as `Fluid grid/Local refinement` does when
     * the grid is made; the fluid's state is carried over (interpolated into the finer
     * space, which contains the coarser one where the cells are straight-sided: exact
     * there) and the coupling attached to the new mesh. For a finer run started from a coarser
     * one's developed state. Collective; returns the number of passes that refined cells.
     */
    unsigned int
    refine_fluid_where(const std::vector<std::shared_ptr<const Function<dim>>> &indicators);

  private:
    /** Eq. 23a (step 2) with the tethers, at the current configuration; @p dt is the
     * step that led to it (for the acceleration; 0: none yet). */
    void
    compute_interaction_force(const double dt);
    /** Eq. 23b (step 3): b = Phi^T F, handed to the fluid as its nodal force. */
    void
    spread_interaction_force();
    /** The explicit step (the paper's Section 2.6). */
    void
    advance_explicit(const double dt);
    /** The semi-implicit step. */
    void
    advance_semi_implicit(const double dt);
    /**
     * The internal force at the current displacement and, unless the tangent is kept
     * (IFEMParameters::tangent_update_tolerance), K there too (semi-implicit coupling).
     */
    void
    linearise_solid();
    /** K at @p u_K and the internal force at the current displacement. */
    void
    linearise_solid_with_tangent_at(const Vector<double> &u_K);
    /**
     * Step (2') of the semi-implicit coupling: C in the added operator and
     * F_rem = (1 - rho/rho_s) m (v^n / dt + g) - f_int(u^n) - k u^n on the tethered nodes
     * (+ the artificial fluid's viscous force), into force_at_points.
     */
    void
    linearise_interaction_force(const double dt);
    /** Eq. 23c, 23d (step 4). */
    void
    solve_fluid(const double dt);
    /** Eq. 23e (step 5). */
    void
    interpolate_velocity();
    /** Eq. 23f (step 6): x^{n+1} = x^n + dt v^{n+1}, the particles moved. */
    void
    update_positions(const double dt);

    std::vector<Point<dim>>
    current_points() const;

    /**
     * Refines and coarsens the fluid mesh as @p mark flags it (its argument: the number of
     * passes made) until it flags nothing or a pass changes nothing, and rebuilds what
     * refers to the fluid mesh (the coupling's node table, the fluid-sized vectors; not the
     * particles: reinit() them). At most @p max_passes passes; returns their number.
     */
    unsigned int
    refine_fluid_mesh(
      const std::function<typename SolidFollowingRefinement<dim>::Flagged(unsigned int)> &mark,
      const unsigned int max_passes);
    /** The most passes a regrid of the mesh adaptation makes: two per level added, and two. */
    unsigned int
    regrid_pass_limit() const;
    /** Adapts the fluid mesh to the solid's current position (the refinement's criterion). */
    unsigned int
    adapt_to_solid();
    /** With mesh adaptation: the fluid mesh of a checkpoint, the positions of its last
     * regrid. */
    void
    load_fluid_mesh(const io::CheckpointData &data);
    /** After refine_fluid_mesh: the particles and the semi-implicit operator anew. */
    void
    attach_to_new_mesh();

    /** The fluid mesh's adaptation; nullptr: none. */
    SolidFollowingRefinement<dim> *refinement = nullptr;

    fluid::NavierStokes<dim>        &fluid;
    solid::LagrangianSolid<dim>     &solid;
    coupling::CouplingOperator<dim> &coupling;
    const IFEMParameters            &parameters;
    const Physics                    physics;
    TimerOutput                     &timer;

    Vector<double>                            mass;               ///< lumped, per DoF
    Vector<double>                            old_velocity;       ///< v^{n-1}, per DoF
    Vector<double>                            force;              ///< F_I, per DoF
    Vector<double>                            force_at_points;    ///< F_I, per point
    Vector<double>                            velocity_at_points; ///< v_I, per point
    TrilinosWrappers::MPI::Vector             spread_force;       ///< b, owned fluid vector
    TrilinosWrappers::MPI::Vector             owned_solution;     ///< v^{n+1} without ghosts
    TrilinosWrappers::MPI::Vector             received_force; ///< b condensed (the identities)
    std::pair<double, double>                 last_power = {0, 0};
    std::pair<Tensor<1, dim>, Tensor<1, dim>> last_momentum;

    /** The excess inertia with the coupling points' mass matrix (IFEM/Inertia mass). */
    bool consistent_inertia = false;

    bool           tracking_solid_force = false;
    Tensor<1, dim> last_solid_force;

    /** last_power and last_momentum of F at the points and v^{n+1} (owned_solution). */
    void
    evaluate_identities();
    /**
     * received_force: spread_force condensed as the fluid's equations take it; returns its
     * sum over the fluid nodes per component (collective).
     */
    Tensor<1, dim>
    condense_received_force();
    /** last_solid_force of the step of length @p dt, from spread_force and the velocities. */
    void
    evaluate_solid_force(const double dt);

    // the semi-implicit coupling
    std::unique_ptr<ImmersedSolidOperator<dim>> immersed_operator;
    SparseMatrix<double>                        stiffness; ///< K at tangent_displacement
    Vector<double>                              tangent_displacement;
    unsigned int                                n_tangents      = 0; ///< K computed
    unsigned int                                n_tangents_kept = 0; ///< K kept for a step
    Vector<double>                              internal_force;      ///< f_int(u^n)
    Vector<double>                              remainder;           ///< F_rem, per DoF
  };
} // namespace ifem
