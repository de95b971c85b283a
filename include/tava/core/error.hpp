// Errors that cross module boundaries and the command line's exit codes.
#pragma once

#include <stdexcept>
#include <string>

namespace tava {

// Exit codes of the `tava` command (docs/architecture.md).
enum class ExitCode : int {
  kOk = 0,
  kUsage = 2,       // bad command line
  kBadInput = 3,    // a malformed or out-of-range input file
  kInfeasible = 4,  // the input is fine but no safe answer exists
  kUnsafe = 5,      // it flew (in the simulator) but touched an obstacle or a forbidden object
};

// A problem with an input file. what() reads "file:line: message" when the line is known,
// "file: message" otherwise, so every reader reports errors the same way.
class InputError : public std::runtime_error {
 public:
  InputError(std::string source, int line, const std::string& message);
  InputError(std::string source, const std::string& message);

  const std::string& source() const { return source_; }
  int line() const { return line_; }  // 1-based; 0 when unknown
  const std::string& message() const { return message_; }

 private:
  std::string source_;
  int line_;
  std::string message_;
};

// A request that parsed but asks for something impossible, e.g. an output file that cannot be
// written (exit code 2, as a bad command line).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The input is valid but asks for something no safe answer satisfies (exit code 4).
class InfeasibleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tava
