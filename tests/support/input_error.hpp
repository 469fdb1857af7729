// Test helper for bad-input tests: the message of the InputError a call throws, or "" if it
// throws none (any other exception propagates and fails the test).
#pragma once
#include <string>

#include "mesh/error.hpp"

namespace nhmd::test {

template <class F>
[[nodiscard]] std::string input_error_of(F&& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace nhmd::test
