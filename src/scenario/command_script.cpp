#include "tava/scenario/command_script.hpp"

#include <array>
#include <utility>

#include "scenario/yaml_document.hpp"
#include "scenario/yaml_reader.hpp"
#include "tava/io/file_bytes.hpp"

namespace tava {
namespace {

constexpr std::array kCommands = {
    OperatorCommandKind::kHold,
    OperatorCommandKind::kGo,
    OperatorCommandKind::kReturn,
    OperatorCommandKind::kLand,
    OperatorCommandKind::kEmergencyStop,
    OperatorCommandKind::kClearEmergencyStop,
    OperatorCommandKind::kMotorStop,
    OperatorCommandKind::kAssist,
    OperatorCommandKind::kChooseViewpoint,
};

// The keys only some commands take, and which.
void check_arguments(const YamlReader& item, OperatorCommandKind kind) {
  const auto only = [&](const char* key, OperatorCommandKind owner) {
    if (const std::optional<YamlReader> value = item.optional(key)) {
      if (kind != owner)
        value->fail(std::string("only ") + to_string(owner) + " takes '" + key + "'");
    }
  };
  only("confirmed", OperatorCommandKind::kMotorStop);
  only("task", OperatorCommandKind::kAssist);
  only("runner_up", OperatorCommandKind::kChooseViewpoint);
  only("viewpoint", OperatorCommandKind::kChooseViewpoint);
}

OperatorCommandKind command_named(const YamlReader& value) {
  const std::string name = value.text();
  std::string names;
  for (const OperatorCommandKind kind : kCommands) {
    if (name == to_string(kind)) return kind;
    names += (names.empty() ? "" : ", ") + std::string(to_string(kind));
  }
  value.fail("unknown command '" + name + "'; the commands are: " + names);
}

}  // namespace

std::vector<TimedCommand> parse_command_script(const std::string& text, const std::string& source) {
  const YAML::Node document = load_yaml_document(text, source);
  const YamlReader root(document, source);
  root.expect_keys({"commands"});
  std::vector<TimedCommand> script;
  for (const YamlReader& item : root.required("commands").items()) {
    item.expect_keys({"at", "command", "confirmed", "task", "runner_up", "viewpoint"});
    TimedCommand timed;
    const YamlReader at = item.required("at");
    timed.at = at.non_negative_number();
    if (!script.empty() && timed.at < script.back().at) {
      at.fail("commands must be in time order; this one comes before the one above it");
    }
    const YamlReader command = item.required("command");
    timed.command.kind = command_named(command);
    check_arguments(item, timed.command.kind);
    if (const std::optional<YamlReader> confirmed = item.optional("confirmed")) {
      timed.command.confirmed = confirmed->boolean();
    }
    if (timed.command.kind == OperatorCommandKind::kAssist) {
      timed.command.task = item.required("task").text();
    }
    if (timed.command.kind == OperatorCommandKind::kChooseViewpoint) {
      const std::optional<YamlReader> runner_up = item.optional("runner_up");
      const std::optional<YamlReader> viewpoint = item.optional("viewpoint");
      if (runner_up.has_value() == viewpoint.has_value()) {
        command.fail(
            "choose_viewpoint takes one of 'runner_up' (1, 2, ...) and 'viewpoint' ([x, y, z])");
      }
      if (runner_up) {
        timed.command.view.kind = ViewChoice::Kind::kRunnerUp;
        timed.command.view.runner_up = static_cast<std::size_t>(runner_up->integer(1, 1000));
      } else {
        timed.command.view.kind = ViewChoice::Kind::kManual;
        timed.command.view.viewpoint = viewpoint->vec3();
      }
    }
    script.push_back(timed);
  }
  return script;
}

std::vector<TimedCommand> load_command_script(const std::string& path) {
  return parse_command_script(read_file_bytes(path, YamlLimits{}.max_bytes), path);
}

}  // namespace tava
