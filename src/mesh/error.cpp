#include "mesh/error.hpp"

#include <fmt/format.h>

namespace nhmd {
std::string at_line(const std::string& file, std::uint64_t line) { return fmt::format("{}:{}: ", file, line); }
std::string at_byte(const std::string& file, std::uint64_t offset) {
  return fmt::format("{}: byte {}: ", file, offset);
}
}  // namespace nhmd
