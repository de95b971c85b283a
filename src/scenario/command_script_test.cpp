#include "tava/scenario/command_script.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tava/core/error.hpp"

namespace tava {
namespace {

TEST(CommandScript, ReadsCommandsInTimeOrder) {
  const std::vector<TimedCommand> script = parse_command_script(
      "# a hold on the way out, then home\n"
      "commands:\n"
      "  - {at: 5, command: hold}\n"
      "  - {at: 8.5, command: go}\n"
      "  - {at: 8.5, command: emergency_stop}\n"
      "  - {at: 30, command: motor_stop, confirmed: true}\n",
      "commands.yaml");
  ASSERT_EQ(script.size(), 4U);
  EXPECT_EQ(script[0].at, 5.0);
  EXPECT_EQ(script[0].command.kind, OperatorCommandKind::kHold);
  EXPECT_EQ(script[1].command.kind, OperatorCommandKind::kGo);
  EXPECT_EQ(script[2].command.kind, OperatorCommandKind::kEmergencyStop);
  EXPECT_EQ(script[3].command.kind, OperatorCommandKind::kMotorStop);
  EXPECT_TRUE(script[3].command.confirmed);
  EXPECT_TRUE(parse_command_script("commands: []\n", "empty.yaml").empty());
}

TEST(CommandScript, ReadsAssistAndTheViewpointChoices) {
  const std::vector<TimedCommand> script = parse_command_script(
      "commands:\n"
      "  - {at: 5, command: assist, task: grasp-sensor}\n"
      "  - {at: 9, command: choose_viewpoint, runner_up: 2}\n"
      "  - {at: 12, command: choose_viewpoint, viewpoint: [4.95, 2.25, 1.55]}\n",
      "commands.yaml");
  ASSERT_EQ(script.size(), 3U);
  EXPECT_EQ(script[0].command.kind, OperatorCommandKind::kAssist);
  EXPECT_EQ(script[0].command.task, "grasp-sensor");
  EXPECT_EQ(script[1].command.view.kind, ViewChoice::Kind::kRunnerUp);
  EXPECT_EQ(script[1].command.view.runner_up, 2U);
  EXPECT_EQ(script[2].command.view.kind, ViewChoice::Kind::kManual);
  EXPECT_EQ(script[2].command.view.viewpoint, Vec3(4.95, 2.25, 1.55));
}

// Each bad script names the file, the line and the key.
TEST(CommandScript, BadScriptsAreRefusedWithTheirLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"commands:\n  - {at: 5, command: hover}\n", "s.yaml:2: key 'commands[0].command': unknown"},
      {"commands:\n  - {at: -1, command: hold}\n", "s.yaml:2: key 'commands[0].at'"},
      {"commands:\n  - {at: .nan, command: hold}\n", "s.yaml:2: key 'commands[0].at'"},
      {"commands:\n  - {at: 5, command: hold}\n  - {at: 4, command: go}\n",
       "s.yaml:3: key 'commands[1].at': commands must be in time order"},
      {"commands:\n  - {at: 5, command: land, confirmed: true}\n",
       "s.yaml:2: key 'commands[0].confirmed': only motor_stop"},
      {"commands:\n  - {at: 5, command: hold, speed: 2}\n", "s.yaml:2"},
      {"commands:\n  - {at: 5, command: assist}\n", "s.yaml:2: key 'commands[0].task'"},
      {"commands:\n  - {at: 5, command: hold, task: x}\n",
       "s.yaml:2: key 'commands[0].task': only assist"},
      {"commands:\n  - {at: 5, command: choose_viewpoint}\n",
       "s.yaml:2: key 'commands[0].command': choose_viewpoint takes one of"},
      {"commands:\n  - {at: 5, command: choose_viewpoint, runner_up: 1, viewpoint: [1, 2, 3]}\n",
       "choose_viewpoint takes one of"},
      {"commands:\n  - {at: 5, command: choose_viewpoint, runner_up: 0}\n",
       "s.yaml:2: key 'commands[0].runner_up'"},
      {"commands:\n  - {at: 5, command: choose_viewpoint, viewpoint: [1, 2]}\n",
       "s.yaml:2: key 'commands[0].viewpoint'"},
      {"commands:\n  - {at: 5, command: go, runner_up: 1}\n", "only choose_viewpoint"},
      {"commands:\n  - {command: hold}\n", "s.yaml:2"},
      {"orders: []\n", "s.yaml:1"},
      {"commands: [\n", "s.yaml:"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      parse_command_script(text, "s.yaml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos)
          << "got: " << error.what() << "\nexpected: " << expected;
    }
  }
  EXPECT_THROW(load_command_script("/no/such/commands.yaml"), InputError);
}

}  // namespace
}  // namespace tava
