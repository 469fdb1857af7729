// How `nhmd check`'s options become the oracles' options (reference/check.hpp): the validity
// rule, the offender cap (--max-offenders N|all) and the progress on stderr (--quiet).
#pragma once
#include <optional>
#include <string>

#include "reference/check.hpp"

namespace nhmd::cli {

/// `validity` is "whole-cell" or "corners"; `max_offenders` not given (text 5, JSON 100), a count N
/// (text and JSON N) or "all" (every offender), else UsageError. Progress: once the command has
/// run for a second (counted from this call, before reading), each oracle's name as it starts,
/// "nhmd check: 1.3 s: overlap" on stderr, as `nhmd insert` prints its phases, and inside each
/// oracle at most one heartbeat line a second ("nhmd check: 4.2 s: validity: cells 37%"); none if `quiet`.
/// `timings`: seconds per oracle in the JSON.
[[nodiscard]] ref::CheckOptions check_options(const std::string& validity, const std::optional<std::string>& max_offenders,
                                              bool quiet, bool timings);

}  // namespace nhmd::cli
