// SPDX-License-Identifier: MIT
// Particle factories: insert particles into a region by count or at a target mass-flow rate,
// at random non-overlapping positions with random orientations (docs/factories.md).
// Solver-independent: the caller passes the particles that exist and a wall test, and adds
// what comes back to its own store.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/ids.hpp"
#include "core/vec3.hpp"
#include "dem/insertion_region.hpp"
#include "dem/particles.hpp"
#include "dem/size_distribution.hpp"

namespace chutewear {

/// What a factory inserts, where, and how fast. A case file maps onto this one to one.
struct FactorySpec {
  std::string name;        ///< for messages ("factory 'feed' ...")
  InsertionRegion region;  ///< every inserted (bounding) sphere lies wholly inside
  SizeDistribution sizes;  ///< the particle template(s)
  double density = 0.0;    ///< kg/m³, for masses the size distribution does not give
  MaterialId material{};   ///< passed through to every insertion
  Vec3 velocity;           ///< initial velocity [m/s]
  Vec3 velocity_spread;    ///< each component gets a uniform offset in [−s, s] [m/s]
  std::uint64_t seed = 1;  ///< same seed, same inputs: same insertions, bit for bit
  /// Total number of particles. Alone: all of them at start_time (what does not fit is retried
  /// at later insertion events). With mass_rate: the factory stops once it has placed them.
  std::optional<std::uint64_t> count;
  std::optional<double> mass_rate;  ///< target mass-flow rate [kg/s], from start_time to end_time
  double start_time = 0.0;          ///< s
  std::optional<double> end_time;   ///< s; absent: no end
  /// Insertion events happen at start_time + k·insert_every [s] (and once at end_time); 0: at
  /// every call. The cell grid over the existing particles is built once per event, so a few
  /// hundred events per second of simulated time cost little even for large particle counts.
  double insert_every = 0.0;
  double clearance = 0.0;  ///< minimum surface gap to other particles and walls [m]
  /// Random positions tried for one particle before the event gives up and records a shortfall.
  std::uint32_t max_attempts = 1000;
};

/// One particle to add. For a sphere, sphere_spec() gives the solver's ParticleSpec.
struct Insertion {
  Vec3 position;  ///< centre (of the bounding sphere) [m]
  Vec3 velocity;  ///< m/s
  /// Unit quaternion (w, x, y, z), uniform on SO(3).
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};
  double radius = 0.0;               ///< (bounding) radius [m]
  double mass = 0.0;                 ///< kg
  std::uint32_t template_index = 0;  ///< from the size class, opaque to the factory
  MaterialId material{};
};

/// What one call of ParticleFactory::insert produced.
struct InsertionBatch {
  std::vector<Insertion> particles;  ///< in the order they were placed
  double mass = 0.0;                 ///< sum of their masses [kg]
  std::uint64_t attempts = 0;        ///< random positions tried
  /// True when the event ended with particles still due (attempts exhausted): the deficit is
  /// carried to the next event and counted in FactoryState::shortfall_events.
  bool shortfall = false;
  /// True when a stop request ended the event: the batch is empty and the factory's state is
  /// the one before the call, so the event reruns in full when called again (a resumed run).
  bool cancelled = false;
};

/// The complete mutable state of a factory, plain data for checkpoints: restoring it with
/// ParticleFactory::set_state on a factory built from the same spec continues bit for bit.
/// The mass budget is not stored: it is mass_due(time) − placed_mass, so it cannot drift.
struct FactoryState {
  std::uint64_t rng = 0;               ///< splitmix64 state (dem/fill.hpp uniform01)
  double placed_mass = 0.0;            ///< kg placed so far
  std::uint64_t placed_count = 0;      ///< particles placed so far
  ParticleDraw next;                   ///< the next particle to place, drawn ahead (no size bias)
  std::uint64_t next_event = 0;        ///< k of the next event time start_time + k·insert_every
  std::uint64_t events = 0;            ///< insertion events run
  std::uint64_t attempts = 0;          ///< random positions tried, all events
  std::uint64_t shortfall_events = 0;  ///< events that ended with particles still due
  double first_shortfall_time = 0.0;   ///< s, meaningful when shortfall_events > 0
  bool finished = false;               ///< past end_time, or count placed: inserts nothing more
  /// The bytes the compiler would pad with, zero: checkpoints write this struct as it lies in
  /// memory, and two identical runs must write identical files.
  std::uint8_t unused[7] = {};
};
static_assert(sizeof(FactoryState) == 8 * 8 + sizeof(ParticleDraw) + 1 + 7,
              "FactoryState has no padding bytes");

/// Tells whether a sphere (centre [m], radius [m]) would overlap a wall. Empty: no walls.
using WallOverlapTest = std::function<bool(const Vec3& centre, double radius)>;
/// Tells whether the user asked the run to stop (Ctrl-C). Empty: never.
using StopTest = std::function<bool()>;

/// A stateful factory. Call insert() as often as convenient (every step is fine): it works only
/// at insertion events and otherwise returns an empty batch at once.
class ParticleFactory {
 public:
  /// Validates the spec; throws InputError naming the factory for a bad one (docs/factories.md).
  explicit ParticleFactory(FactorySpec spec);

  /// True when insert(time, ...) would run an insertion event.
  bool is_due(double time) const;

  /// Runs the insertion event due at `time` [s], if any: places as many particles as the mass
  /// budget (or the count) asks for, each at a random position inside the region that overlaps
  /// neither the existing spheres (centres existing_x [m], radii existing_r [m], same length),
  /// nor the ones placed in this call, nor a wall (overlaps_walls). Positions are tried up to
  /// max_attempts times per particle; if one cannot be placed, the event stops and reports a
  /// shortfall. The spans are read during the call only. `stop_requested` is asked before
  /// every attempt: a long first event (thousands of particles, each tried against the walls)
  /// then still honours Ctrl-C, returning a cancelled batch.
  InsertionBatch insert(double time, std::span<const Vec3> existing_x,
                        std::span<const double> existing_r,
                        const WallOverlapTest& overlaps_walls = {},
                        const StopTest& stop_requested = {});

  /// Mass the rate asks for up to `time`: mass_rate · (min(time, end) − start)⁺ [kg]; 0 without
  /// a rate.
  double mass_due(double time) const;
  /// mass_due(time) − placed mass [kg]: what is owed (negative: up to half a particle ahead).
  double mass_budget(double time) const { return mass_due(time) - state_.placed_mass; }
  /// Placed mass over the elapsed active time [kg/s]; 0 before start_time.
  double achieved_rate(double time) const;
  /// True once any event has fallen short.
  bool has_shortfall() const { return state_.shortfall_events > 0; }
  /// A warning for the user when has_shortfall(), empty otherwise. While mass (or count) is
  /// still owed at `time` it names achieved and target rate (or count), e.g. "factory 'feed'
  /// placed 1.63 kg/s of the requested 2 kg/s over 0–1.5 s (...): region full — enlarge it or
  /// lower the rate"; once the backlog has been placed it says the feed was uneven.
  std::string shortfall_message(double time) const;

  const FactorySpec& spec() const { return spec_; }
  const SizeSampler& sizes() const { return sampler_; }
  const FactoryState& state() const { return state_; }
  /// Restores a checkpointed state (from a factory with the same spec).
  void set_state(const FactoryState& state) { state_ = state; }

 private:
  bool wants_more(double due_mass) const;
  bool reached(double time, double t_event) const;
  FactorySpec spec_;
  SizeSampler sampler_;
  FactoryState state_;
};

/// The solver's sphere spec of an insertion (orientation and template dropped).
ParticleSpec sphere_spec(const Insertion& insertion);

}  // namespace chutewear
