#include "tava/core/error.hpp"

#include <utility>

namespace tava {
namespace {

std::string format_input_error(const std::string& source, int line, const std::string& message) {
  if (line > 0) {
    return source + ":" + std::to_string(line) + ": " + message;
  }
  return source + ": " + message;
}

}  // namespace

InputError::InputError(std::string source, int line, const std::string& message)
    : std::runtime_error(format_input_error(source, line, message)),
      source_(std::move(source)),
      line_(line),
      message_(message) {}

InputError::InputError(std::string source, const std::string& message)
    : InputError(std::move(source), 0, message) {}

}  // namespace tava
