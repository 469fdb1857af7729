#include "cli/check_options.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>

#include "io/file_util.hpp"
#include "mesh/error.hpp"

namespace nhmd::cli {

ref::CheckOptions check_options(const std::string& validity, const std::optional<std::string>& max_offenders,
                                bool quiet, bool timings) {
  ref::CheckOptions o;
  o.timings = timings;
  if (validity == "corners")
    o.rule = ref::ValidityRule::corners;
  else if (validity == "whole-cell")
    o.rule = ref::ValidityRule::whole_cell;
  else
    throw UsageError(fmt::format("check: --validity {}: expected whole-cell or corners", validity));
  if (max_offenders && *max_offenders == "all") {
    o.max_offenders = o.text_offenders = ref::all_offenders;
  } else if (max_offenders) {
    std::int64_t n = 0;
    std::string error;
    if (!io::parse_integer(*max_offenders, n, error) || n < 0)
      throw UsageError(fmt::format("check: --max-offenders '{}': expected a count >= 0 or 'all'", *max_offenders));
    o.max_offenders = o.text_offenders = static_cast<std::size_t>(n);
  }
  if (!quiet) {
    const auto t0 = std::chrono::steady_clock::now();
    o.progress = [t0](std::string_view oracle) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (s >= 1.0) fmt::print(stderr, "nhmd check: {:.1f} s: {}\n", s, oracle);
    };
    // Inside an oracle: at most one line a second, "nhmd check: 4.2 s: overlap: candidate pairs decided 3145728".
    o.heartbeat = [t0, last = 0.0](std::string_view oracle, std::string_view stage, std::size_t done,
                                   std::size_t total) mutable {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (s < 1.0 || s - last < 1.0) return;
      last = s;
      if (total > 0)
        fmt::print(stderr, "nhmd check: {:.1f} s: {}: {} {}%\n", s, oracle, stage, 100 * done / total);
      else if (done > 0)
        fmt::print(stderr, "nhmd check: {:.1f} s: {}: {} {}\n", s, oracle, stage, done);
      else
        fmt::print(stderr, "nhmd check: {:.1f} s: {}: {}\n", s, oracle, stage);
    };
  }
  return o;
}

}  // namespace nhmd::cli
