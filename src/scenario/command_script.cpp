#include "tava/scenario/command_script.hpp"

#include <array>
#include <utility>

#include "scenario/yaml_document.hpp"
#include "scenario/yaml_reader.hpp"
#include "tava/io/file_bytes.hpp"

namespace tava {
namespace {

constexpr std::array kCommands = {
    OperatorCommandKind::kHold,          OperatorCommandKind::kGo,
    OperatorCommandKind::kReturn,        OperatorCommandKind::kLand,
    OperatorCommandKind::kEmergencyStop, OperatorCommandKind::kClearEmergencyStop,
    OperatorCommandKind::kMotorStop,
};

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
    item.expect_keys({"at", "command", "confirmed"});
    TimedCommand timed;
    const YamlReader at = item.required("at");
    timed.at = at.non_negative_number();
    if (!script.empty() && timed.at < script.back().at) {
      at.fail("commands must be in time order; this one comes before the one above it");
    }
    timed.command.kind = command_named(item.required("command"));
    if (const std::optional<YamlReader> confirmed = item.optional("confirmed")) {
      if (timed.command.kind != OperatorCommandKind::kMotorStop) {
        confirmed->fail("only motor_stop takes 'confirmed'");
      }
      timed.command.confirmed = confirmed->boolean();
    }
    script.push_back(timed);
  }
  return script;
}

std::vector<TimedCommand> load_command_script(const std::string& path) {
  return parse_command_script(read_file_bytes(path, YamlLimits{}.max_bytes), path);
}

}  // namespace tava
