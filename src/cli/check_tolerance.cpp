#include "cli/check_tolerance.hpp"

#include <fmt/format.h>

#include <cmath>

#include "io/file_util.hpp"
#include "mesh/error.hpp"

namespace nhmd::cli {
namespace {

double parse(const std::string& option, const std::string& text) {
  double v = 0;
  std::string error;
  if (!io::parse_real(text, v, error) || !std::isfinite(v) || v < 0)
    throw UsageError(fmt::format("check: {} '{}': expected a finite real >= 0", option, text));
  return v;
}

}  // namespace

void add_tolerance_options(CLI::App& app, ToleranceArgs& t) {
  app.add_option("--tolerance", t.absolute,
                 "Nodes at most D apart are duplicates (reported as coincident_nodes, not as hanging); default 0: "
                 "exact");
  app.add_option("--tolerance-rel", t.relative,
                 "As --tolerance, with D = R times the diagonal of the mesh's bounding box");
}

void apply_tolerance(const ToleranceArgs& t, ref::CheckOptions& o) {
  if (!t.absolute.empty() && !t.relative.empty())
    throw UsageError("check: --tolerance and --tolerance-rel: give one of the two");
  if (!t.absolute.empty()) o.tolerance = parse("--tolerance", t.absolute);
  if (!t.relative.empty()) o.tolerance_rel = parse("--tolerance-rel", t.relative);
}

}  // namespace nhmd::cli
