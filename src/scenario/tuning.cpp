#include "tava/scenario/tuning.hpp"

#include <fmt/format.h>

#include <functional>
#include <optional>
#include <vector>

#include "scenario/yaml_document.hpp"
#include "scenario/yaml_reader.hpp"
#include "tava/io/file_bytes.hpp"

namespace tava {
namespace {

enum class Range { kAny, kPositive, kNonNegative };

// What the tuning's keys are visited with: the reader fills them from a file, the reference
// lists them. One list of keys (visit_tuning) serves both, so the documentation cannot drift.
class TuningFields {
 public:
  virtual ~TuningFields() = default;
  virtual void section(const char* key, const std::function<void()>& body) = 0;
  virtual void number(const char* key, double& value, Range range, const char* meaning) = 0;
  virtual void integer(const char* key, int& value, int min, int max, const char* meaning) = 0;
  virtual void count(const char* key, std::size_t& value, int min, int max,
                     const char* meaning) = 0;
  virtual void flag(const char* key, bool& value, const char* meaning) = 0;
};

void visit_pid(TuningFields& f, const char* key, PidGains& gains, const char* what) {
  f.section(key, [&] {
    f.number("proportional", gains.proportional, Range::kNonNegative,
             fmt::format("{}: proportional gain, per second", what).c_str());
    f.number("integral", gains.integral, Range::kNonNegative,
             fmt::format("{}: integral gain, per second squared", what).c_str());
    f.number("derivative", gains.derivative, Range::kNonNegative,
             fmt::format("{}: derivative gain", what).c_str());
  });
}

void visit_follower(TuningFields& f, PathFollowerConfig& c) {
  f.number("acceptance_radius", c.acceptance_radius, Range::kPositive,
           "m: a waypoint is reached within this distance");
  f.flag("require_view_on_target", c.require_view_on_target,
         "a waypoint is reached only with yaw and gimbal within their tolerances");
  f.flag("check_wrap_side", c.check_wrap_side,
         "localize with only the planned contacts the tether wraps (the side test)");
  f.number("unwrapped_side", c.unwrapped_side, Range::kAny,
           "sine past straight at which a contact counts as wrapped");
  f.number("release_side", c.release_side, Range::kAny,
           "sine back past straight at which a wrapped contact counts as released");
  f.section("position", [&] {
    visit_pid(f, "length", c.position.length, "reel loop, (m/s) per m");
    visit_pid(f, "elevation", c.position.elevation, "elevation loop, (rad/s) per rad");
    visit_pid(f, "azimuth", c.position.azimuth, "azimuth loop, (rad/s) per rad");
    f.number("integral_limit", c.position.integral_limit, Range::kNonNegative,
             "anti-windup bound on each integrated error");
    f.number("zenith_cos", c.position.zenith_cos, Range::kNonNegative,
             "below this |cos(elevation)| the azimuth loop commands nothing");
  });
  f.section("velocity", [&] {
    f.number("speed", c.velocity.speed, Range::kPositive, "m/s toward the waypoint");
    f.number("singularity_cone", c.velocity.singularity_cone, Range::kNonNegative,
             "rad around the vertical at the anchor where position control takes over");
    f.number("slow_down_radius", c.velocity.slow_down_radius, Range::kNonNegative,
             "m: inside, speed scales with distance; 0: off");
  });
  f.section("view", [&] {
    f.number("yaw_gain", c.view.yaw_gain, Range::kNonNegative, "(rad/s) per rad of yaw error");
    f.number("pitch_gain", c.view.pitch_gain, Range::kNonNegative,
             "(rad/s) per rad of gimbal error");
    f.number("yaw_tolerance", c.view.yaw_tolerance, Range::kPositive,
             "rad: within it the view counts as on target");
    f.number("pitch_tolerance", c.view.pitch_tolerance, Range::kPositive, "rad, likewise");
    f.number("min_horizontal_distance", c.view.min_horizontal_distance, Range::kNonNegative,
             "m: a target this close to the camera's vertical needs no yaw");
  });
  f.section("contact_feedback", [&] {
    f.integer("max_sweeps", c.contact_feedback.max_sweeps, 1, 100000,
              "Gauss-Seidel sweeps over the contacts, at most");
    f.number("tolerance", c.contact_feedback.tolerance, Range::kPositive,
             "m: the sweeps stop once no contact moves farther");
    f.number("min_edge_sine", c.contact_feedback.min_edge_sine, Range::kNonNegative,
             "a free segment closer to parallel with its edge gives no fix");
  });
}

void visit_sim(TuningFields& f, SimConfig& c) {
  const auto positive = [&](const char* key, double& value, const char* meaning) {
    f.number(key, value, Range::kPositive, meaning);
  };
  const auto non_negative = [&](const char* key, double& value, const char* meaning) {
    f.number(key, value, Range::kNonNegative, meaning);
  };
  positive("time_step", c.time_step, "physics step, s");
  positive("telemetry_period", c.telemetry_period, "telemetry and control period, s");
  positive("response_time", c.response_time, "first-order lag of the rate response, s");
  positive("wander_time", c.wander_time, "correlation time of the hover disturbance, s");
  non_negative("wander_smoothing", c.wander_smoothing, "low-pass of the wander, s");
  non_negative("gust_rate", c.gust_rate, "gusts per second (Poisson); 0: none");
  non_negative("gust_strength", c.gust_strength, "peak displacement of a gust, m");
  positive("gust_duration", c.gust_duration, "s");
  non_negative("tether_density", c.tether_density, "kg/m");
  positive("uav_weight", c.uav_weight, "N");
  non_negative("length_noise", c.length_noise, "tether encoder noise, m");
  non_negative("angle_noise", c.angle_noise, "tether angle sensor noise, rad");
  non_negative("attitude_noise", c.attitude_noise, "rad");
  positive("climb_speed", c.climb_speed, "take-off and landing speed, m/s");
  non_negative("contact_offset", c.contact_offset, "a new contact sits this far outside, m");
  non_negative("anchor_clearance", c.anchor_clearance, "segments are not tested this near, m");
  non_negative("slip_speed", c.slip_speed, "fastest a contact slides along its edge, m/s");
  non_negative("min_free_length", c.min_free_length, "the free segment is not reeled below, m");
  non_negative("release_angle", c.release_angle, "a contact releases this far past straight, rad");
  non_negative("min_wrap_time", c.min_wrap_time, "and only after it was wrapped this long, s");
  non_negative("max_length_release", c.max_length_release,
               "an at-max-length episode ends this far below the reel's length, m");
  f.number("gimbal_min_pitch", c.gimbal_min_pitch, Range::kAny, "lowest gimbal pitch, rad");
  f.number("gimbal_max_pitch", c.gimbal_max_pitch, Range::kAny, "highest gimbal pitch, rad");
}

void visit_tuning(TuningFields& f, Tuning& t) {
  // The loop ticks at the vehicle's telemetry period (the simulator's `sim.telemetry_period`).
  f.section("loop", [&] {
    f.integer("realtime_priority", t.loop.realtime_priority, 0, 99,
              "SCHED_FIFO priority of the loop's thread where allowed; 0: leave it");
  });
  f.section("recorder", [&] {
    f.count("queue", t.recorder.queue, 1, 10000000,
            "messages each topic keeps for the recorder (the oldest dropped beyond)");
    f.number("drain_period", t.recorder.drain_period, Range::kPositive,
             "seconds between the recorder's writes");
    f.count("chunk_size", t.recorder.mcap.chunk_size, 1024, 1 << 30,
            "uncompressed bytes of messages that close an MCAP chunk");
    f.integer("zstd_level", t.recorder.mcap.zstd_level, 1, 19, "zstd compression level");
  });
  f.section("mission", [&] {
    MissionConfig& m = t.mission;
    f.number("fault_hold_seconds", m.fault_hold_seconds, Range::kNonNegative,
             "hold after a fault, before returning");
    f.number("tether_limit_margin", m.tether_limit_margin, Range::kNonNegative,
             "m: outbound, the tether this close to the reel's length is a fault");
    f.number("collision_risk_clearance", m.collision_risk_clearance, Range::kAny,
             "m: the estimate's clearance below this ...");
    f.number("collision_risk_seconds", m.collision_risk_seconds, Range::kNonNegative,
             "... for this many seconds is a fault");
    f.number("plan_deadline", m.plan_deadline, Range::kPositive,
             "seconds of wall time a plan may take before it is given up");
  });
  f.section("executor", [&] {
    ExecutorConfig& e = t.mission.executor;
    f.number("take_off_timeout", e.take_off_timeout, Range::kPositive, "s to reach the hover");
    f.number("path_timeout", e.path_timeout, Range::kPositive, "s for a whole path");
    f.number("bad_input_limit", e.bad_input_limit, Range::kPositive,
             "s of holding on bad inputs before aborting");
    f.number("telemetry_timeout", e.telemetry_timeout, Range::kPositive,
             "s: an older sample is no telemetry (zero rates)");
    f.number("land_timeout", e.land_timeout, Range::kPositive, "s to perch after landing");
  });
  f.section("follower", [&] { visit_follower(f, t.mission.executor.follower); });
  f.section("sim", [&] { visit_sim(f, t.sim); });
}

// Fills the fields from a YAML document; keys it does not know are errors at their line.
class TuningReader final : public TuningFields {
 public:
  explicit TuningReader(const YamlReader& root) { scopes_.push_back({root, {}}); }
  void finish() { close(scopes_.back()); }

  void section(const char* key, const std::function<void()>& body) override {
    Scope& scope = scopes_.back();
    scope.keys.emplace_back(key);
    if (!scope.node) return;
    std::optional<YamlReader> inner = scope.node->optional(key);
    scopes_.push_back({inner, {}});
    body();
    close(scopes_.back());
    scopes_.pop_back();
  }
  void number(const char* key, double& value, Range range, const char*) override {
    if (const std::optional<YamlReader> node = value_of(key)) {
      value = range == Range::kPositive      ? node->positive_number()
              : range == Range::kNonNegative ? node->non_negative_number()
                                             : node->number();
    }
  }
  void integer(const char* key, int& value, int min, int max, const char*) override {
    if (const std::optional<YamlReader> node = value_of(key)) value = node->integer(min, max);
  }
  void count(const char* key, std::size_t& value, int min, int max, const char*) override {
    if (const std::optional<YamlReader> node = value_of(key)) {
      value = static_cast<std::size_t>(node->integer(min, max));
    }
  }
  void flag(const char* key, bool& value, const char*) override {
    if (const std::optional<YamlReader> node = value_of(key)) value = node->boolean();
  }

 private:
  struct Scope {
    std::optional<YamlReader> node;  // absent: the section is not in the file
    std::vector<std::string> keys;   // the keys it may have, as visited
  };
  std::optional<YamlReader> value_of(const char* key) {
    Scope& scope = scopes_.back();
    scope.keys.emplace_back(key);
    return scope.node ? scope.node->optional(key) : std::nullopt;
  }
  static void close(const Scope& scope) {
    if (scope.node) scope.node->expect_keys(scope.keys);
  }
  std::vector<Scope> scopes_;
};

// Lists every key with its default and meaning.
class TuningDocumenter final : public TuningFields {
 public:
  std::string table = "| key | default | meaning |\n|---|---|---|\n";

  void section(const char* key, const std::function<void()>& body) override {
    path_.emplace_back(key);
    body();
    path_.pop_back();
  }
  void number(const char* key, double& value, Range, const char* meaning) override {
    row(key, fmt::format("{}", value), meaning);
  }
  void integer(const char* key, int& value, int, int, const char* meaning) override {
    row(key, fmt::format("{}", value), meaning);
  }
  void count(const char* key, std::size_t& value, int, int, const char* meaning) override {
    row(key, fmt::format("{}", value), meaning);
  }
  void flag(const char* key, bool& value, const char* meaning) override {
    row(key, value ? "true" : "false", meaning);
  }

 private:
  void row(const char* key, const std::string& value, const char* meaning) {
    std::string name;
    for (const std::string& part : path_) name += part + ".";
    table += fmt::format("| `{}{}` | {} | {} |\n", name, key, value, meaning);
  }
  std::vector<std::string> path_;
};

}  // namespace

Tuning parse_tuning(const std::string& text, const std::string& source) {
  const YAML::Node document = load_yaml_document(text, source);
  Tuning tuning;
  if (document.IsNull()) return tuning;  // an empty file: every default
  TuningReader reader(YamlReader(document, source));
  visit_tuning(reader, tuning);
  reader.finish();
  return tuning;
}

Tuning load_tuning(const std::string& path) {
  return parse_tuning(read_file_bytes(path, YamlLimits{}.max_bytes), path);
}

std::string tuning_reference() {
  Tuning defaults;
  TuningDocumenter documenter;
  visit_tuning(documenter, defaults);
  return documenter.table;
}

}  // namespace tava
