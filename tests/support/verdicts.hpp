// Test helpers for the reference oracles' results (reference/verdict.hpp, check.hpp): the
// count of one kind of violation, the evidence as text for a failure message, and one
// oracle's verdict out of a report. Only for test programs that link nhmd::reference.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

#include "reference/check.hpp"
#include "reference/verdict.hpp"

namespace nhmd::test {

/// How many violations of `kind` the verdict counted (0 if none).
[[nodiscard]] inline std::size_t count(const ref::Verdict& v, const std::string& kind) {
  const auto it = v.counts.find(kind);
  return it == v.counts.end() ? 0 : it->second;
}

/// The oracle's name and every offender's detail, for failure messages.
[[nodiscard]] inline std::string why(const ref::Verdict& v) {
  std::string s = v.oracle + ":";
  for (const auto& o : v.offenders) s += " [" + o.detail + "]";
  return s;
}

/// The report's summary (one line per oracle and the first offenders), for failure messages.
[[nodiscard]] inline std::string why(const ref::CheckReport& r) { return ref::summary_text(r); }

/// The verdict of `oracle` in the report; throws std::logic_error if it has none.
[[nodiscard]] inline const ref::Verdict& verdict(const ref::CheckReport& r, const std::string& oracle) {
  for (const auto& v : r.verdicts)
    if (v.oracle == oracle) return v;
  throw std::logic_error("no oracle " + oracle);
}

}  // namespace nhmd::test
