// Tether localization and the path follower's control tick (docs/architecture.md). Names are those
// scripts/bench_report.py reads. One iteration is one sample or one tick, cycling through
// 1,024 random readings (fixed seed) so that no branch sees the same input twice in a row.
//
//   BM_LocalizeCatenary            localize() with the catenary model, one reading
//   BM_LocalizeStraight            the same readings, straight-tether model
//   BM_LocalizeCatenaryNumerical   the slow reference (bisection on the curve's tangent and
//                                  Simpson's rule for the arc), one reading
//   BM_LocalizeTwoEnded            localize() with the two-ended catenary (a = 3.2 m)
//   BM_LocalizeTwoEndedNumerical   its slow reference (RK4 along the curve), one reading
//   BM_PathFollowerTick            one PathFollower::tick: stack sync (2 contacts), catenary
//                                  localization, position primitive, view control
//   BM_PathFollowerTickVelocity    the same with the velocity primitive (inverse Jacobian and
//                                  the chord-to-sensor rate conversion)

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "tava/core/random.hpp"
#include "tava/tether/contact_planner.hpp"
#include "tava/tether/localization.hpp"
#include "tava/tether/path_follower.hpp"
#include "tether/localization_reference.hpp"

namespace tava {
namespace {

constexpr std::uint64_t kReadingSeed = 44;
constexpr std::size_t kReadingCount = 1024;  // a power of two: the index wraps by a mask
constexpr double kTick = 0.05;

// The reel, and two contacts the tether wraps (as a plan around a shaft would have them).
ContactStack two_contact_stack() {
  ContactStack stack(Vec3::Zero());
  stack.push(Vec3(2.0, 0.0, 1.5), 1);
  stack.push(Vec3(2.0, 2.0, 1.8), 2);
  return stack;
}

// Readings of UAVs 1 to 4 m beyond the active anchor, between 0 and 70 degrees up.
const std::vector<TetherReading>& readings() {
  static const std::vector<TetherReading> made = [] {
    const ContactStack stack = two_contact_stack();
    Rng rng = make_rng(kReadingSeed);
    std::uniform_real_distribution<double> length(1.0, 4.0);
    std::uniform_real_distribution<double> elevation(0.0, 70.0 * std::numbers::pi / 180.0);
    std::uniform_real_distribution<double> azimuth(-std::numbers::pi, std::numbers::pi);
    std::vector<TetherReading> samples;
    for (std::size_t index = 0; index < kReadingCount; ++index) {
      samples.push_back({stack.static_length() + length(rng), elevation(rng), azimuth(rng)});
    }
    return samples;
  }();
  return made;
}

// The simulator's default tether: 0.19 N over 0.0061 kg/m.
constexpr double kCatenaryParameter = 3.18;

void run_localize(benchmark::State& state, LocalizationModel model) {
  const ContactStack stack = two_contact_stack();
  std::vector<TetherReading> samples = readings();
  for (TetherReading& reading : samples) {
    reading.catenary_parameter = kCatenaryParameter;
  }
  std::size_t index = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(localize(stack, samples[index], model));
    index = (index + 1) & (kReadingCount - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_LocalizeCatenary(benchmark::State& state) {
  run_localize(state, LocalizationModel::kCatenary);
}
BENCHMARK(BM_LocalizeCatenary);

void BM_LocalizeStraight(benchmark::State& state) {
  run_localize(state, LocalizationModel::kStraight);
}
BENCHMARK(BM_LocalizeStraight);

// A slow reference on the same readings: `chord_of` maps a free segment's reading to its chord.
template <typename ChordOf>
void run_numerical(benchmark::State& state, ChordOf chord_of) {
  const ContactStack stack = two_contact_stack();
  const std::vector<TetherReading>& samples = readings();
  std::size_t index = 0;
  for (auto _ : state) {
    const TetherReading& reading = samples[index];
    const TetherCoordinates chord =
        chord_of({reading.arc_length - stack.static_length(), reading.elevation, reading.azimuth});
    benchmark::DoNotOptimize(Vec3(stack.active().point + to_cartesian(chord)));
    index = (index + 1) & (kReadingCount - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_LocalizeCatenaryNumerical(benchmark::State& state) {
  run_numerical(state, [](const TetherCoordinates& free) {
    return reference::catenary_chord_numerical(free);
  });
}
BENCHMARK(BM_LocalizeCatenaryNumerical)->Unit(benchmark::kMicrosecond);

void BM_LocalizeTwoEnded(benchmark::State& state) {
  run_localize(state, LocalizationModel::kTwoEndedCatenary);
}
BENCHMARK(BM_LocalizeTwoEnded);

void BM_LocalizeTwoEndedNumerical(benchmark::State& state) {
  run_numerical(state, [](const TetherCoordinates& free) {
    return reference::two_ended_chord_numerical(free, kCatenaryParameter);
  });
}
BENCHMARK(BM_LocalizeTwoEndedNumerical)->Unit(benchmark::kMicrosecond);

// A path whose waypoints all lie beyond the two contacts and far from every reading's
// position, so that the follower keeps flying to waypoint 0 through every tick.
void run_tick(benchmark::State& state, PrimitiveKind primitive) {
  const ContactStack stack = two_contact_stack();
  const std::vector<PlannedWaypoint> path =
      waypoints_with_stack(stack, {Vec3(2.0, 2.0, 12.0), Vec3(3.0, 2.0, 12.0)});
  PathFollowerConfig config;
  config.primitive = primitive;
  config.localization = LocalizationModel::kCatenary;
  PathFollower follower(path, Vec3(5.0, 5.0, 0.0), RateLimits{}, config);
  const std::vector<TetherReading>& samples = readings();
  const ViewAngles view{0.3, -0.2};
  std::size_t index = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(follower.tick(samples[index], view, kTick));
    index = (index + 1) & (kReadingCount - 1);
  }
  if (follower.status().waypoint != 0 || follower.status().holding) {
    state.SkipWithError("the follower left waypoint 0 or held: the benchmark measured else");
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PathFollowerTick(benchmark::State& state) { run_tick(state, PrimitiveKind::kPosition); }
BENCHMARK(BM_PathFollowerTick);

void BM_PathFollowerTickVelocity(benchmark::State& state) {
  run_tick(state, PrimitiveKind::kVelocity);
}
BENCHMARK(BM_PathFollowerTickVelocity);

}  // namespace
}  // namespace tava
