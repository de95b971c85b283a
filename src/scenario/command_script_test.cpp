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
