// `nhmd check --tolerance D` and `--tolerance-rel R` (README "Tolerance"): nodes at most D apart
// (or R times the bounding box's diagonal) are reported as duplicates, not as hanging on each
// other's edges. Without them (the default) the check is exact.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "reference/check.hpp"

namespace nhmd::cli {

struct ToleranceArgs {
  std::string absolute, relative;  // as given ("" not given)
};

/// Declares --tolerance and --tolerance-rel on `app`, stored in `t`.
void add_tolerance_options(CLI::App& app, ToleranceArgs& t);

/// Sets o.tolerance and o.tolerance_rel from `t`; UsageError (exit 3) unless each given value is
/// a finite real >= 0 and at most one of the two is given.
void apply_tolerance(const ToleranceArgs& t, ref::CheckOptions& o);

}  // namespace nhmd::cli
