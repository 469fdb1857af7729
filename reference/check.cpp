// check.hpp: runs the oracles and formats their verdicts. Plain C++.
#include "reference/check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "reference/conformity.hpp"
#include "reference/insertion.hpp"
#include "reference/overlap.hpp"
#include "reference/validity.hpp"

namespace nhmd::ref {
namespace {
template <class F>
void timed(CheckReport& r, const CheckOptions& opt, const char* oracle, F&& f) {
  if (opt.progress) opt.progress(oracle);
  const auto t0 = std::chrono::steady_clock::now();
  const ScopedHeartbeat beat(oracle, opt.heartbeat);
  r.verdicts.push_back(f());
  r.seconds[r.verdicts.back().oracle] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The file's numbers of each offender's cells and nodes, from the checked mesh's file ids
// (plain data: the oracles decide nothing by them).
void name_offenders(CheckReport& r, const MeshArrays& m) {
  r.numbering = m.numbering_line();
  r.id_format = m.file_ids.format;
  for (Verdict& v : r.verdicts)
    for (auto* list : {&v.offenders, &v.warnings})
      for (Offender& o : *list) {
        if (o.cell_names.size() == o.cells.size() && !o.cells.empty()) continue;  // named already
        o.cell_ids.clear();
        o.cell_names.clear();
        o.node_ids.clear();
        o.face_ids.clear();
        for (index_t c : o.cells) {
          if (c >= m.num_cells()) continue;
          o.cell_ids.push_back(m.cell_file_id(c));
          o.cell_names.push_back(m.cell_name(c));
        }
        for (index_t n : o.nodes)
          if (n < m.num_points()) o.node_ids.push_back(m.node_file_id(n));
        for (index_t n : o.face)
          if (n < m.num_points()) o.face_ids.push_back(m.node_file_id(n));
      }
}
}  // namespace

double tolerance_of(const MeshArrays& m, const CheckOptions& opt) {
  double d = opt.tolerance;
  if (opt.tolerance_rel > 0 && !m.points.empty()) {
    std::array<double, 3> lo = m.points[0], hi = lo;
    for (const auto& p : m.points)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    d = std::max(d, opt.tolerance_rel * std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  return d;
}

CheckReport check_mesh(const MeshArrays& m, const CheckOptions& opt) {
  validate_arrays(m, "mesh to check");
  CheckReport r;
  r.max_offenders = opt.max_offenders;
  r.text_offenders = opt.text_offenders;
  r.timings = opt.timings;
  const std::size_t keep = opt.max_offenders;
  timed(r, opt, "validity", [&] { return check_validity(m, opt.rule, keep); });
  timed(r, opt, "conformity", [&] { return check_conformity(m, keep, tolerance_of(m, opt)); });
  timed(r, opt, "overlap", [&] { return check_overlap(m, keep); });
  name_offenders(r, m);
  return r;
}

CheckReport check_mesh(const MeshArrays& m, ValidityRule rule) {
  CheckOptions opt;
  opt.rule = rule;
  return check_mesh(m, opt);
}

CheckReport check_insertion_output(const MeshArrays& out, const MeshArrays& target, const MeshArrays& tool,
                                   const CheckOptions& opt) {
  validate_arrays(target, "target");
  validate_arrays(tool, "tool");
  CheckReport r = check_mesh(out, opt);
  timed(r, opt, "insertion", [&] { return check_insertion(out, target, tool, opt.max_offenders); });
  name_offenders(r, out);
  return r;
}

CheckReport check_insertion_output(const MeshArrays& out, const MeshArrays& target, const MeshArrays& tool,
                                   ValidityRule rule) {
  CheckOptions opt;
  opt.rule = rule;
  return check_insertion_output(out, target, tool, opt);
}

CheckInput describe_input(std::string role, std::string path, const MeshArrays& m) {
  CheckInput in{std::move(role), std::move(path), m.num_points(), {}};
  const auto n = m.count_by_type();
  for (std::size_t t = 0; t < n.size(); ++t)
    if (n[t] > 0) in.cells[std::string(name(static_cast<CellType>(t)))] = n[t];
  return in;
}

std::string nhmd_version() { return NHMD_VERSION; }

std::string summary_text(const CheckReport& r) {
  std::string s;
  if (!r.passed() && !r.numbering.empty()) s += r.numbering + "\n";
  for (const Verdict& v : r.verdicts) {
    s += fmt::format("{:<11} {}  {} violation(s)", v.oracle + ":", v.passed() ? "PASS" : "FAIL", v.violations);
    for (const auto& [k, n] : v.counts) s += fmt::format(", {} {}", k, n);
    for (const auto& [k, n] : v.tallies) s += fmt::format("; {} {}", k, n);
    for (const auto& [k, x] : v.measures) s += fmt::format("; {} {:.6g}", k, x);
    const auto t = r.seconds.find(v.oracle);
    if (t != r.seconds.end()) s += fmt::format("  ({:.2f} s)", t->second);
    s += "\n";
    for (const auto& n : v.notes) s += fmt::format("  note: {}\n", n);
    const std::size_t shown = std::min(v.offenders.size(), r.text_offenders);
    for (std::size_t i = 0; i < shown; ++i) {
      const Offender& o = v.offenders[i];
      s += o.hint.empty() ? fmt::format("  {}\n", o.detail) : fmt::format("  {}; hint: {}\n", o.detail, o.hint);
    }
    if (v.violations > shown)
      s += fmt::format("  ... and {} more (--max-offenders all to see them)\n", v.violations - shown);
    const std::size_t warned = std::min(v.warnings.size(), r.text_offenders);
    for (std::size_t i = 0; i < warned; ++i) s += fmt::format("  warning: {}\n", v.warnings[i].detail);
    if (v.warnings_total > warned)
      s += fmt::format("  ... and {} more warning(s) (--max-offenders all to see them)\n", v.warnings_total - warned);
  }
  s += r.passed() ? "check: PASS\n" : "check: FAIL\n";
  return s;
}

namespace {
nlohmann::json offender_json(const Offender& f) {
  return {{"kind", f.kind},     {"cells", f.cells},         {"nodes", f.nodes},
          {"face", f.face},     {"points", f.points},       {"detail", f.detail}, {"hint", f.hint},
          {"cell_ids", f.cell_ids}, {"cell_names", f.cell_names}, {"node_ids", f.node_ids},
          {"face_ids", f.face_ids}};
}
}  // namespace

nlohmann::json to_json(const CheckReport& r) {
  nlohmann::json j;
  j["schema"] = "nhmd-check";
  j["schema_version"] = check_schema_version;
  j["nhmd_version"] = nhmd_version();
  j["verdict"] = r.passed() ? "pass" : "fail";
  j["passed"] = r.passed();
  j["inputs"] = nlohmann::json::array();
  for (const CheckInput& in : r.inputs)
    j["inputs"].push_back({{"role", in.role}, {"path", in.path}, {"nodes", in.nodes}, {"cells", in.cells}});
  j["oracles"] = nlohmann::json::array();
  for (const Verdict& v : r.verdicts) {
    nlohmann::json o;
    o["oracle"] = v.oracle;
    o["passed"] = v.passed();
    o["violations"] = v.violations;
    o["counts"] = v.counts;
    o["tallies"] = v.tallies;
    o["measures"] = v.measures;
    o["notes"] = v.notes;
    if (r.timings) {
      const auto t = r.seconds.find(v.oracle);
      o["seconds"] = t == r.seconds.end() ? 0.0 : t->second;
    }
    o["truncated"] = v.offenders.size() < v.violations;
    o["offenders_total"] = v.violations;
    o["offenders"] = nlohmann::json::array();
    for (const Offender& f : v.offenders) o["offenders"].push_back(offender_json(f));
    o["warnings_total"] = v.warnings_total;
    o["warnings"] = nlohmann::json::array();
    for (const Offender& f : v.warnings) o["warnings"].push_back(offender_json(f));
    j["oracles"].push_back(o);
  }
  j["ids"] = {{"format", r.id_format}, {"numbering", r.numbering}};
  if (r.max_offenders == all_offenders)
    j["max_offenders"] = "all";
  else
    j["max_offenders"] = r.max_offenders;
  return j;
}

}  // namespace nhmd::ref
