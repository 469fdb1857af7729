// Errors and the documented exit codes of nhmd (README "Exit codes").
// Library code throws; only the CLI turns an exception into an exit code.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace nhmd {

enum class ExitCode : int { ok = 0, check_failed = 1, bad_input = 2, usage = 3, internal = 4 };

/// Bad input: the file, the place in it (line or byte offset) and what is wrong. Exit code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

/// Wrong use of a command (bad option, unsupported combination). Exit code 3.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

/// Where in a file something went wrong, for InputError messages: "file:line: " or
/// "file: byte N: ".
std::string at_line(const std::string& file, std::uint64_t line);
std::string at_byte(const std::string& file, std::uint64_t offset);

}  // namespace nhmd
