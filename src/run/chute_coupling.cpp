// SPDX-License-Identifier: MIT
#include "run/chute_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "core/error.hpp"
#include "fem/fem_run.hpp"
#include "io/json_units.hpp"
#include "io/run_outputs.hpp"
#include "run/chute_answer.hpp"

namespace chutewear {

namespace {

constexpr const char* kCouplingHeader =
    "interval,step,time_start,time_end,iterations,converged,force_x,force_y,force_z,"
    "max_displacement,max_von_mises,displacement_change\n";
// Absolute floor of the convergence test [m]: a displacement change of a nanometre is noise.
constexpr double kDisplacementFloor = 1e-9;

double max_norm(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& x : v) m = std::max(m, norm(x));
  return m;
}

}  // namespace

ChuteCoupling::ChuteCoupling(const Case& c, double dt, const std::string& out_dir)
    : settings_(*c.chute),
      out_dir_(out_dir),
      window_start_(wear_fit_start(c)),
      fem_(make_chute_structure(c.world.meshes[c.chute->mesh_index].mesh(), c.chute->fem, c.file)),
      world_mesh_(fem_->world_mesh()),
      fem_pvd_(out_dir + "/fem.pvd") {
  const MeshWall& wall = c.world.meshes[settings_.mesh_index];
  const Vec3 v = wall.motion().velocity;
  if (norm(v) > 0.0 || wall.motion().angular_speed != 0.0) {
    std::ostringstream msg;
    msg << c.file << ": chute.mesh: '" << wall.name() << "' moves (velocity (" << v.x << ", " << v.y
        << ", " << v.z << ") m/s, angular speed " << wall.motion().angular_speed
        << " rad/s); the coupled chute must be a fixed wall";
    throw InputError(msg.str());
  }
  interval_steps_ =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(settings_.interval / dt)));
}

void ChuteCoupling::continue_from(const CouplingState& state) {
  state_ = state;
  last_solution_ = state.ramp_to;
}

void ChuteCoupling::open_outputs(const CouplingState& state, bool resume) {
  continue_from(state);
  writes_ = true;
  fem_pvd_ = PvdSeries(out_dir_ + "/fem.pvd", state.fem_frames);
  open_run_csv(csv_, out_dir_ + "/coupling.csv", kCouplingHeader,
               resume ? std::optional(state.interval_start_step) : std::nullopt);
}

bool ChuteCoupling::pass_ends(const Solver& solver, std::uint64_t total_steps) const {
  if (settings_.mode == CouplingMode::none) return false;
  // The last interval takes up a remainder shorter than half an interval.
  const std::uint64_t s = solver.step_count();
  return s == total_steps || (s - state_.interval_start_step >= interval_steps_ &&
                              total_steps - s >= interval_steps_ / 2);
}

void ChuteCoupling::begin_interval(const Solver& solver) {
  const TriangleFields& f = solver.mesh_fields(settings_.mesh_index);
  state_.interval_start_step = solver.step_count();
  state_.iteration = 1;
  state_.impulse_at_start = f.impulse;
  // The interval that starts nearest the window's start (interval starts drift from whole
  // multiples of the interval by the rounding of its step count).
  mark_window_start(solver, 0.5 * static_cast<double>(interval_steps_) * solver.settings().dt);
  // Before the first solve both are empty: the mesh keeps its rest shape.
  state_.ramp_from = state_.ramp_to;
  state_.ramp_to = settings_.mode == CouplingMode::two_way ? last_solution_ : state_.ramp_from;
  state_.ramp_t0 = solver.time();
  state_.ramp_t1 = solver.time() + static_cast<double>(interval_steps_) * solver.settings().dt;
}

void ChuteCoupling::mark_window_start(const Solver& solver, double within) {
  if (state_.window_start_time >= 0.0 || solver.time() < window_start_ - within) return;
  state_.impulse_at_window_start = solver.mesh_fields(settings_.mesh_index).impulse;
  state_.window_start_time = solver.time();
}

void ChuteCoupling::start_pass(Solver& solver, World& world) const {
  if (settings_.mode != CouplingMode::two_way || state_.ramp_to.empty()) return;
  MeshWall& wall = world.meshes[settings_.mesh_index];
  std::vector<Vec3> from = state_.ramp_from;
  if (from.empty()) from.assign(state_.ramp_to.size(), Vec3{});
  wall.set_deformation({std::move(from), state_.ramp_to, state_.ramp_t0, state_.ramp_t1});
  wall.deform_to(solver.time());
  solver.on_walls_deformed();
}

std::vector<Vec3> ChuteCoupling::mean_triangle_forces(const Solver& solver,
                                                      const std::vector<Vec3>& start,
                                                      double duration) const {
  const TriangleFields& f = solver.mesh_fields(settings_.mesh_index);
  std::vector<Vec3> force(f.size());
  for (std::size_t t = 0; t < f.size(); ++t)
    force[t] = (f.impulse[t] - (start.empty() ? Vec3{} : start[t])) / duration;
  return force;
}

bool ChuteCoupling::end_pass(const Solver& solver, Diagnostics& diag, bool last) {
  ++state_.passes;
  const double duration = solver.time() - state_.ramp_t0;
  const ChuteFemSolution s =
      fem_->solve(mean_triangle_forces(solver, state_.impulse_at_start, duration));
  const std::vector<Vec3>& u = s.vertex_displacement;
  const std::vector<Vec3> guess =
      state_.ramp_to.empty() ? std::vector<Vec3>(u.size()) : state_.ramp_to;
  double change = 0.0;
  for (std::size_t v = 0; v < u.size(); ++v) change = std::max(change, norm(u[v] - guess[v]));
  last_change_ = change;
  const bool two_way = settings_.mode == CouplingMode::two_way;
  const bool converged =
      !two_way || change <= settings_.tolerance * max_norm(u) + kDisplacementFloor;
  if (!converged && state_.iteration < settings_.max_iterations) {
    pending_guess_.resize(u.size());
    for (std::size_t v = 0; v < u.size(); ++v)
      pending_guess_[v] = guess[v] + settings_.relaxation * (u[v] - guess[v]);
    return false;
  }
  if (!converged) {
    ++state_.unconverged;
    std::ostringstream msg;
    msg << "coupling interval " << state_.interval + 1 << " (t = " << state_.ramp_t0 << " to "
        << solver.time() << " s) did not converge in " << settings_.max_iterations
        << " passes: displacement change " << change << " m against a tolerance of "
        << settings_.tolerance * max_norm(u) + kDisplacementFloor << " m";
    diag.warn(msg.str());
  }
  ++state_.interval;
  state_.max_displacement = std::max(state_.max_displacement, s.extremes.displacement.value);
  state_.max_von_mises = std::max(state_.max_von_mises, s.extremes.von_mises.value);
  last_displacement_ = s.extremes.displacement.value;
  last_von_mises_ = s.extremes.von_mises.value;
  last_solution_ = u;
  if (!writes_) return true;
  std::ostringstream row;  // one write, flushed: a killed run leaves whole rows only
  row << std::setprecision(10) << state_.interval << ',' << solver.step_count() << ','
      << state_.ramp_t0 << ',' << solver.time() << ',' << state_.iteration << ','
      << (converged ? 1 : 0) << ',' << s.applied_force.x << ',' << s.applied_force.y << ','
      << s.applied_force.z << ',' << s.extremes.displacement.value << ','
      << s.extremes.von_mises.value << ',' << change << '\n';
  csv_ << row.str() << std::flush;
  if (state_.interval % frame_every_ == 0 || last) write_fem_frame(solver.time(), s);
  return true;
}

void ChuteCoupling::next_iteration() {
  ++state_.iteration;
  state_.ramp_to = pending_guess_;
}

void ChuteCoupling::solve_run_average(const Solver& solver) {
  if (solver.time() <= 0.0) return;
  const ChuteFemSolution s = fem_->solve(mean_triangle_forces(solver, {}, solver.time()));
  state_.max_displacement = s.extremes.displacement.value;
  state_.max_von_mises = s.extremes.von_mises.value;
  if (writes_) write_fem_frame(solver.time(), s);
}

void ChuteCoupling::thin_liner(std::span<const double> vertex_depth) {
  fem_->set_worn_depth(vertex_depth);
  world_mesh_ = fem_->world_mesh();
}

void ChuteCoupling::write_fem_frame(double time, const ChuteFemSolution& s) {
  char name[32];
  std::snprintf(name, sizeof name, "fem_%05llu.vtu",
                static_cast<unsigned long long>(fem_pvd_.frames().size()));
  write_file_atomically(out_dir_ + "/" + name,
                        fem::fem_vtu(world_mesh_, fem_->world_fields(s.fields)));
  fem_pvd_.add(time, name);
  state_.fem_frames = fem_pvd_.frames();
}

nlohmann::json ChuteCoupling::summary() const {
  static const char* kModes[] = {"none", "one_way", "two_way"};
  return {{"mode", kModes[static_cast<int>(settings_.mode)]},
          {"interval", with_unit(settings_.interval, "s")},
          {"interval_steps", interval_steps_},
          {"intervals", state_.interval},
          {"passes", state_.passes},
          {"all_converged", state_.unconverged == 0},
          {"unconverged_intervals", state_.unconverged},
          {"max_iterations", settings_.max_iterations},
          {"tolerance", settings_.tolerance},
          {"fem_elements", fem_->element_counts()},
          {"dem_vertices_on_fem_nodes", fem_->nodes_coincide()},
          {"last_displacement_change", with_unit(last_change_, "m")}};
}

}  // namespace chutewear
