#include "judge.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "boundary_cells.hpp"
#include "gate.hpp"
#include "geometry/cell_validity.hpp"
#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "support/mesh_checks.hpp"
#include "support/insert_cases.hpp"
#if defined(NHMD_HAVE_REFERENCE)
#include "reference/check.hpp"
#include "reference/volume.hpp"
#endif

namespace nhmd::corpus {

namespace fs = std::filesystem;

void Failures::check(bool ok, const std::string& what, const std::string& detail) {
  std::cout << (ok ? "PASS " : "FAIL ") << what << (detail.empty() ? "" : ": " + detail) << "\n";
  if (!ok) ++count;
}

void judge_mesh(Failures& fail, const std::string& role, const MeshArrays& m) {
#if defined(NHMD_HAVE_REFERENCE)
  const ref::CheckReport r = ref::check_mesh(m);
  fail.check(r.passed(), role + ": reference oracles", r.passed() ? "" : ref::summary_text(r));
#else
  std::cout << "NOTE " << role << ": reference oracles not built (NHMD_BUILD_REFERENCE=OFF)\n";
#endif
  using namespace nhmd::gen_test;
  if (m.dimension() == 3) {
    fail.check(check_positive_cells(m).empty(), role + ": positive cells", check_positive_cells(m));
    fail.check(check_conforming_volume(m).empty(), role + ": conforming faces", check_conforming_volume(m));
  } else if (m.dimension() == 2) {
    fail.check(check_surface(m, 4).empty(), role + ": surface edges consistent", check_surface(m, 4));
  }
}

bool is_closed(const MeshArrays& m) {
  using namespace nhmd::gen_test;
  return m.dimension() == 3 ? check_closed_boundary(m).empty() : check_closed_shell(m).empty();
}

bool box_inside(const std::array<double, 3>& in_lo, const std::array<double, 3>& in_hi,
                const std::array<double, 3>& out_lo, const std::array<double, 3>& out_hi) {
  for (int a = 0; a < 3; ++a)
    if (in_lo[a] < out_lo[a] || in_hi[a] > out_hi[a]) return false;
  return true;
}

namespace {

// Until volume insertion (issue 13, part 2) lands, `nhmd insert` refuses every volume target
// with exit 3 and this message; a judged volume row then fails, and says why.
bool refused_as_volume_target(const InsertRun& run) {
  return run.exit_code == 3 && run.stderr_text.find("volume targets") != std::string::npos;
}
const char* const volume_not_landed =
    "nhmd insert refuses volume targets (exit 3): volume insertion (issue 13, part 2) has not landed. This "
    "volume row is not pending: it is judged on everything its expect lists, and fails until "
    "part 2 lands (these rows: ctest -L volume -LE pending)";

std::string first_lines(const std::string& text, int n = 6) {
  std::string s;
  std::istringstream in(text);
  for (std::string line; n-- > 0 && std::getline(in, line);) s += "\n    " + line;
  return s;
}

std::vector<geo::Vec3> cell_points(const MeshArrays& m, std::size_t c) {
  std::vector<geo::Vec3> p;
  for (index_t n : m.cell(c)) p.push_back(m.points[n]);
  return p;
}

std::string joined(const std::vector<std::string>& v, std::size_t max = 5) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < max; ++i) s += "\n    " + v[i];
  if (v.size() > max) s += fmt::format("\n    ... ({} in all)", v.size());
  return s;
}

// Which property a violation of the reference oracles breaks, by oracle and kind (the tests'
// own checks name theirs: test::Violation::property).
#if defined(NHMD_HAVE_REFERENCE)
std::string property_of_reference(const std::string& oracle, const std::string& kind) {
  if (oracle == "validity") return "valid";
  if (oracle == "conformity") return "conforming";
  if (oracle == "overlap") return "outside";
  if (kind == "tool_cell_missing") return "tool-kept";
  if (kind == "node_inside_tool" || kind == "overlaps_tool") return "outside";
  if (kind == "open_surface_edge" || kind == "loose_line_end" || kind == "surface_orientation_inconsistent")
    return "conforming";
  if (kind == "volume_mismatch") return "volume";
  if (kind == "unexpected_boundary_face" || kind == "missing_boundary_face" || kind.rfind("gap_", 0) == 0)
    return "conforming";
  return "";
}
#endif

struct Evidence {
  std::map<std::string, std::vector<std::string>> by_property;  // "" = not classified
  void add(const std::string& property, std::string what) { by_property[property].push_back(std::move(what)); }
};

// The volume properties (volume targets only), decided exactly by the reference's volume
// oracle (reference/volume.hpp); without it they are skipped, said so.
void judge_volumes(Failures& fail, const std::vector<std::string>& props, bool volume_target, const MeshArrays& out,
                   const MeshArrays& target, const MeshArrays& tool) {
  for (const std::string& p : props) {
    if (p.rfind("volume=", 0) != 0) continue;
    if (!volume_target) {
      fail.check(false, p, "a volume property on a line or surface target");
      continue;
    }
    std::string why;
    if (p == "volume=target" && tool.dimension() != 3) why = "the tool is not a volume";
    if (p == "volume=target-enclosed" && tool.dimension() != 2) why = "the tool is not a closed shell";
#if defined(NHMD_HAVE_REFERENCE)
    const ref::VolumeRule rule = p == "volume=target"            ? ref::VolumeRule::target
                                 : p == "volume=target-enclosed" ? ref::VolumeRule::target_enclosed
                                                                 : ref::VolumeRule::union_with_tool;
    const ref::VolumeDecision d = ref::decide_volume(out, target, tool, rule);
    fail.check(why.empty() && d.decided && d.equal, p, why.empty() ? d.summary() : why);
#else
    (void)out, (void)target, (void)tool;
    std::cout << "SKIP " << p << ": " << (why.empty() ? "" : why + "; ")
              << "the exact volume oracle is in nhmd::reference (NHMD_BUILD_REFERENCE=OFF)\n";
#endif
  }
}

}  // namespace

void judge_insertion(Failures& fail, const CaseRow& row, const CaseInputs& in, const InsertRun& run,
                     const std::function<InsertRun()>& again) {
  const MeshArrays& target = *in.target;
  const MeshArrays& tool = *in.tool;
  const std::vector<std::string> props = row.properties();
  auto no_output = [&](const InsertRun& r, const std::string& why) {
    fail.check(!fs::exists(r.out), "no output file written (" + why + ")", fs::exists(r.out) ? r.out.string() + " exists" : "");
    fail.check(r.stray.empty(), "no temporary file left behind", fmt::format("{}", fmt::join(r.stray, " ")));
  };

  const bool volume_target = target.dimension() == 3;
  const bool label_ok = row.has_label("volume") == volume_target;
  fail.check(label_ok, "manifest: the label 'volume' is on exactly the volume-target rows",
             label_ok        ? ""
             : volume_target ? "this row's target has 3D cells: add 'volume' to its labels"
                             : "this row's target has no 3D cells: drop 'volume' from its labels");
  if (volume_target && !row.expects_error()) {
    // The per-row gate (gate.hpp): pending rows are those whose tool meets or leaves the
    // target's boundary (issue 14); the boxes decide soundly in one direction each.
    const Clearance cl = clearance(target, tool);
    if (row.has_label("pending") && row.has_label("narrow"))
      fail.check(true, "gate: pending, a narrow region (part 3, issue 14)", cl.detail);
    else if (row.has_label("pending"))
      fail.check(!cl.clear, "gate: pending, the tool is not clear of the target's boundary cells (part 3, issue 14)",
                 cl.clear ? cl.detail + ": the tool lies inside, one cell from the boundary; this row belongs to "
                                        "part 2: drop 'pending' from its labels"
                          : cl.detail);
    else if (!cl.tool_box_inside)
      fail.check(false, "gate: judged, the tool lies inside the target",
                 cl.detail + ": the tool leaves the target's box, so it meets the boundary: label the row 'pending' "
                             "(part 3, issue 14)");
    else if (cl.clear)
      fail.check(true, "gate: judged, the tool lies inside, clear of the target's boundary cells", cl.detail);
    else
      std::cout << "NOTE gate: judged; the boxes cannot confirm that the tool is clear of the boundary cells ("
                << cl.detail << "; a rotated row follows its unrotated case)\n";
    if (!row.has_label("pending") && cl.clear && !cl.offset_clear)
      std::cout << "NOTE gate: the tool is clear of the boundary cells, but S' (0.5 d_m) may reach them by the "
                   "boxes: the paper's removal by S' may open the hole to the boundary here\n";
  }

  if (row.expects_error()) {
    std::istringstream s(row.expect);
    std::string word, exit_word;
    s >> word >> exit_word;
    if (exit_word.rfind("exit=", 0) != 0) {
      fail.check(false, "manifest: an error expectation names its exit code", row.expect);
      return;
    }
    const int expected = std::stoi(exit_word.substr(5));
    fail.check(run.exit_code == expected, fmt::format("nhmd insert exits {}", expected),
               volume_target && refused_as_volume_target(run)
                   ? std::string(volume_not_landed)
                   : fmt::format("exit {}{}", run.exit_code, first_lines(run.stderr_text)));
    no_output(run, "error");
    if (row.expect.find("tool-not-closed") != std::string::npos)
      fail.check(run.stderr_text.find("open") != std::string::npos, "the message says the tool is open",
                 first_lines(run.stderr_text, 2));
    return;
  }

  for (const std::string& p : props)
    if (std::find(known_properties().begin(), known_properties().end(), p) == known_properties().end())
      fail.check(false, "manifest: known property", p);
  if (row.has_label("unfilled")) {
    // A part-2 gap (issue 13): the tool lies inside, clear of the boundary (the gate above
    // judged it so), and the volume front cannot fill every pocket yet. What must hold today:
    // the failure is reported (exit 1, the pockets named) and nothing is written. The day the
    // insertion succeeds this fails, and the fixing commit drops the label; the row is then
    // judged on everything its expect lists.
    fail.check(volume_target && !row.has_label("pending"), "manifest: 'unfilled' is on judged volume rows only",
               volume_target ? "a pending row waits for part 3: drop 'unfilled'" : "not a volume target");
    const bool reported = run.exit_code == 1 && run.stderr_text.find("breaks a guarantee") != std::string::npos;
    fail.check(reported, "unfilled (part 2's open gap): nhmd insert reports the pockets it cannot fill and exits 1",
               reported ? first_lines(run.stderr_text, 2)
                        : fmt::format("exit {}: if the insertion now succeeds, drop 'unfilled' from this row{}",
                                      run.exit_code, first_lines(run.stderr_text, 4)));
    no_output(run, "known failure");
    for (const std::string& p : props) std::cout << "SKIP " << p << ": unfilled (part 2's open gap, reported, not written)\n";
    return;
  }
  if (row.has_label("pending")) {
    // A known failure: the row's expect is the correct behaviour, which nhmd does not reach
    // yet. What must hold today is that the failure is reported and nothing is written; the
    // day the insertion succeeds this check fails, and the fixing commit drops the label. A
    // volume row is pending on part 3 (issue 14): refused (exit 3) or reported (exit 1).
    const bool reported =
        volume_target ? (run.exit_code == 1 || run.exit_code == 3) && !run.stderr_text.empty()
                      : run.exit_code == 1 && run.stderr_text.find("breaks a guarantee") != std::string::npos;
    fail.check(reported,
               volume_target ? "pending (part 3, issue 14): nhmd insert refuses (exit 3) or reports (exit 1), with a message"
                             : "pending (known failure): nhmd insert reports the broken guarantee and exits 1",
               reported ? first_lines(run.stderr_text, 1)
                        : fmt::format("exit {}: if the insertion now succeeds, drop 'pending' from this row{}",
                                      run.exit_code, first_lines(run.stderr_text, 4)));
    no_output(run, "known failure");
    for (const std::string& p : props) std::cout << "SKIP " << p << ": pending (known failure, reported, not written)\n";
    return;
  }
  const bool not_landed = volume_target && refused_as_volume_target(run);
  fail.check(run.exit_code == 0, "nhmd insert exits 0",
             run.exit_code == 0 ? ""
             : not_landed       ? std::string(volume_not_landed)
                                : fmt::format("exit {}; evidence:{}", run.exit_code, first_lines(run.stderr_text, 12)));
  if (run.exit_code != 0) {
    no_output(run, "failed");
    for (const std::string& p : props)
      std::cout << "FAIL " << p << ": no output to check ("
                << (not_landed ? "volume insertion has not landed" : "nhmd insert failed") << ")\n";
    fail.count += static_cast<int>(props.size());
    return;
  }
  fail.check(fs::exists(run.out) && run.stray.empty(), "output written, nothing else left behind",
             fmt::format("{}", fmt::join(run.stray, " ")));
  {
    const auto report = nlohmann::json::parse(io::read_file_bytes(run.report.string()));
    fail.check(report.at("ok").get<bool>() && report.at("failures").empty(), "report: ok, no failures");
  }
  const MeshArrays out = io::read_mesh(run.out.string());
  std::cout << fmt::format("NOTE output: {} nodes, {} cells (target {}, tool {})\n", out.num_points(), out.num_cells(),
                           target.num_cells(), tool.num_cells());

  Evidence ev;
  std::map<std::string, std::string> measured;  // volume numbers, for the volume lines
#if defined(NHMD_HAVE_REFERENCE)
  const ref::CheckReport rep = ref::check_insertion_output(out, target, tool);
  for (const ref::Verdict& v : rep.verdicts)
    for (const ref::Offender& o : v.offenders) ev.add(property_of_reference(v.oracle, o.kind), v.oracle + ": " + o.detail);
  std::cout << "NOTE reference oracles:\n" << ref::summary_text(rep);
#else
  std::cout << "NOTE reference oracles not built (NHMD_BUILD_REFERENCE=OFF): our own checks only\n";
#endif
  for (const test::Violation& v : test::insertion_violations(target, tool, out)) ev.add(v.property, "own: " + v.text);
  if (out.dimension() == 3) {
    const std::string pos = gen_test::check_positive_cells(out), conf = gen_test::check_conforming_volume(out);
    if (!pos.empty()) ev.add("valid", "own: " + pos);
    if (!conf.empty()) ev.add("conforming", "own: " + conf);
    // `valid` is whole-cell: src's exact check on every 3D cell (undecided is not valid either:
    // the insertion's guard treats it as invalid).
    for (std::size_t c = 0; c < out.num_cells(); ++c) {
      if (dimension(out.cell_types[c]) != 3) continue;
      const geo::CellValidity v = geo::whole_cell_validity(out.cell_types[c], cell_points(out, c));
      if (v != geo::CellValidity::valid)
        ev.add("valid", fmt::format("own: cell {} ({}) is {} over its whole extent", c, name(out.cell_types[c]),
                                    v == geo::CellValidity::invalid ? "invalid" : "undecided"));
    }
  }

  judge_volumes(fail, props, volume_target, out, target, tool);
  ev.by_property.erase("volume");  // the reference's volume_mismatch: judged per expectation above

  // The boundary cells of a volume target's file (boundary_cells.hpp): judged where the row
  // lists the property, reported as INFO where it does not; listed without any, it is an error
  // of the manifest (a property that cannot fail).
  const bool lists_boundary = std::find(props.begin(), props.end(), "boundary-cells") != props.end();
  if (has_boundary_cells(target)) {
    const BoundaryCellVerdict bc = check_boundary_cells(target, out);
    const std::string counts = fmt::format("{} target boundary cells, {} required in the output, {} output cells from the "
                                           "target",
                                           bc.target_cells, bc.required, bc.output_cells);
    if (lists_boundary)
      fail.check(bc.violations.empty(), "boundary-cells", counts + joined(bc.violations));
    else if (!bc.violations.empty())
      std::cout << "INFO boundary-cells (not in this row's expect) broken: " << counts << joined(bc.violations) << "\n";
  } else if (lists_boundary) {
    fail.check(false, "boundary-cells", "the target's file holds no 2D or 1D cells beside its 3D cells: drop the property");
  }

  for (const std::string& p : std::vector<std::string>{"tool-kept", "outside", "conforming", "valid"}) {
    const auto it = ev.by_property.find(p);
    const std::vector<std::string> bad = it == ev.by_property.end() ? std::vector<std::string>{} : it->second;
    if (std::find(props.begin(), props.end(), p) != props.end())
      fail.check(bad.empty(), p, bad.empty() ? "" : joined(bad));
    else if (!bad.empty())
      std::cout << "INFO " << p << " (not in this row's expect) broken:" << joined(bad) << "\n";
  }
  if (ev.by_property.count(""))
    fail.check(false, "every violation found is one of the listed kinds", joined(ev.by_property.at("")));

  if (std::find(props.begin(), props.end(), "deterministic") != props.end()) {
    // The same inputs again (with 2 threads: the output must not depend on them), same bytes.
    const InsertRun second = again();
    const bool same = second.exit_code == 0 && fs::exists(second.out) &&
                      io::read_file_bytes(second.out.string()) == io::read_file_bytes(run.out.string());
    fail.check(same, "deterministic", same ? "second run (--threads 2): byte-identical output"
                                           : fmt::format("second run: exit {}, output differs", second.exit_code));
  }
}

void judge_check_row(Failures& fail, const CaseRow& row, const std::string& nhmd_bin, const std::string& file,
                     const MeshArrays& m, const std::filesystem::path& scratch) {
  std::string kind;
  std::istringstream words(row.expect);
  for (std::string w; words >> w;)
    if (w.rfind("invalid=", 0) == 0) kind = w.substr(8);
  fail.check(!kind.empty(), "manifest: a check expectation names the violation (invalid=KIND)", row.expect);
  const CheckRun whole = run_check(nhmd_bin, file, scratch, "whole");
  fail.check(whole.exit_code == 1 && whole.text.find(kind) != std::string::npos, "nhmd check exits 1 naming " + kind,
             fmt::format("exit {}{}", whole.exit_code, first_lines(whole.text)));
  if (row.expects("corners-pass")) {
    const CheckRun corners = run_check(nhmd_bin, file, scratch, "corners", " --validity corners");
    fail.check(corners.exit_code == 0, "nhmd check --validity corners exits 0 (Verdict's rule passes it)",
               fmt::format("exit {}{}", corners.exit_code, first_lines(corners.text)));
  }
#if defined(NHMD_HAVE_REFERENCE)
  const ref::CheckReport r = ref::check_mesh(m);
  const auto it = r.verdicts.front().counts.find(kind);
  fail.check(it != r.verdicts.front().counts.end() && it->second > 0, "reference counts " + kind,
             ref::summary_text(r));
#endif
  std::size_t whole_invalid = 0, corners_invalid = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (dimension(m.cell_types[c]) != 3) continue;
    const std::vector<geo::Vec3> p = cell_points(m, c);
    whole_invalid += geo::whole_cell_validity(m.cell_types[c], p) != geo::CellValidity::valid;
    corners_invalid += geo::corner_validity(m.cell_types[c], p) != geo::CellValidity::valid;
  }
  fail.check(whole_invalid > 0, "own: src whole_cell_validity rejects a cell", fmt::format("{} rejected", whole_invalid));
  if (row.expects("corners-pass"))
    fail.check(corners_invalid == 0, "own: src corner_validity accepts every cell",
               fmt::format("{} rejected", corners_invalid));
}

}  // namespace nhmd::corpus
