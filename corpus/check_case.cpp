// nhmd_corpus_case: checks one corpus case (one row of corpus/manifest or of
// corpus/regressions/manifest) and exits 0 if it passes.
//   nhmd_corpus_case --corpus DIR --data DIR --nhmd BINARY ID
// (--data: the repository's data/ folder, where rows' data/... files live)
// A case passes when its files exist (gen/ files are made twice by the provenance command and
// must be byte-identical), read back, pass the reference oracles (when built) and our own
// validity checks, the tool is closed exactly when the expectation says it must be, and the
// real `nhmd insert` does what the row's expect says (check_insertion() below): the error exit
// code and no output, or exit 0 and every listed property of its output. Volume targets are
// refused today (insertion part 2): see volume_targets_refused.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "generators/transform.hpp"
#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "mesh/cell_type.hpp"
#include "tests/generators/mesh_checks.hpp"
#include "tests/insert/insert_cases.hpp"
#if defined(NHMD_HAVE_REFERENCE)
#include "reference/check.hpp"
#endif

namespace fs = std::filesystem;
using namespace nhmd;

namespace {

struct CaseRow {
  std::string id, category, target, tool, expect, labels, provenance;
  [[nodiscard]] bool expects_error() const { return expect.rfind("error", 0) == 0; }
  [[nodiscard]] bool has_label(const std::string& l) const {
    std::istringstream s(labels);
    for (std::string w; std::getline(s, w, ',');)
      if (trim_label(w) == l) return true;
    return false;
  }
  static std::string trim_label(const std::string& w) {
    const auto b = w.find_first_not_of(" \t"), e = w.find_last_not_of(" \t");
    return b == std::string::npos ? "" : w.substr(b, e - b + 1);
  }
  [[nodiscard]] bool expects(const std::string& word) const {
    std::istringstream s(expect);
    for (std::string w; s >> w;)
      if (w == word) return true;
    return false;
  }
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::optional<CaseRow> find_row_in(const std::string& manifest, const std::string& id) {
  std::ifstream in(manifest);
  if (!in) throw InputError(manifest + ": cannot open");
  std::string line;
  for (std::uint64_t n = 1; std::getline(in, line); ++n) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> f;
    for (std::size_t pos = 0;;) {
      const auto bar = line.find('|', pos);
      f.push_back(trim(line.substr(pos, bar == std::string::npos ? std::string::npos : bar - pos)));
      if (bar == std::string::npos) break;
      pos = bar + 1;
    }
    if (f.size() != 7) throw InputError(fmt::format("{}: {} fields, expected 7", at_line(manifest, n), f.size()));
    if (f[0] == id) return CaseRow{f[0], f[1], f[2], f[3], f[4], f[5], f[6]};
  }
  return std::nullopt;
}

// A case is a row of corpus/manifest or of corpus/regressions/manifest.
CaseRow find_row(const std::string& corpus, const std::string& id) {
  for (const std::string& m : {corpus + "/manifest", corpus + "/regressions/manifest"})
    if (auto row = find_row_in(m, id)) return *row;
  throw InputError(fmt::format("{}/manifest, {}/regressions/manifest: no case '{}'", corpus, corpus, id));
}

struct Failures {
  int count = 0;
  void check(bool ok, const std::string& what, const std::string& detail = "") {
    std::cout << (ok ? "PASS " : "FAIL ") << what << (detail.empty() ? "" : ": " + detail) << "\n";
    if (!ok) ++count;
  }
};

// Runs the provenance command in `dir` (created), with 'nhmd' the binary under test.
void run_provenance(const CaseRow& row, const std::string& nhmd_bin, const fs::path& dir) {
  if (row.provenance.rfind("nhmd generate ", 0) != 0)
    throw InputError(fmt::format("case {}: provenance is not an nhmd generate command", row.id));
  fs::create_directories(dir);
  const std::string cmd = fmt::format("cd '{}' && '{}' {} > /dev/null", dir.string(), nhmd_bin, row.provenance.substr(5));
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error(fmt::format("case {}: command failed: {}", row.id, cmd));
}

// Where a manifest file name points; gen/ files come from the scratch folder.
std::string resolve(const std::string& f, const std::string& corpus, const std::string& data, const fs::path& scratch) {
  if (f.rfind("cases/", 0) == 0 || f.rfind("regressions/", 0) == 0) return (fs::path(corpus) / f).string();
  if (f.rfind("gen/", 0) == 0) return (scratch / "a" / f.substr(4)).string();
  if (f.rfind("data/", 0) == 0) return (fs::path(data) / f.substr(5)).string();
  throw InputError("manifest file '" + f + "' must start with cases/, regressions/, gen/ or data/");
}

// The mesh checks of today: the reference oracles (when built) and our own.
void check_mesh(Failures& fail, const std::string& role, const MeshArrays& m) {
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

bool box_inside(const gen::Box3& in, const gen::Box3& out) {
  for (int a = 0; a < 3; ++a)
    if (in.lo[a] < out.lo[a] || in.hi[a] > out.hi[a]) return false;
  return true;
}

// --- the insertion checks ------------------------------------------------------------------

// Volume targets (3D cells) are refused by `nhmd insert` with exit 3 until "insertion part 2"
// lands. While this is true, a volume-target row asserts exactly that refusal (exit 3, no
// output file, no temporary left behind) and prints one SKIP line per listed property. The day
// part 2 lands, the refusal check fails on purpose ("no longer refuses"): set this to false in
// the same commit, and every volume row is then checked in full, like the line and surface rows.
constexpr bool volume_targets_refused = true;

// The properties a row may list after "ok" (corpus/README.md).
const std::vector<std::string> known_properties = {"tool-kept", "outside",  "conforming", "valid",
                                                   "volume=target", "volume=target-enclosed",
                                                   "volume=union", "deterministic"};

struct InsertRun {
  int exit_code = -1;
  std::string stderr_text;
  fs::path dir, out, report;
  std::vector<std::string> stray;  // files in dir other than the output, the report, stdout, stderr
};

// Runs the real binary: nhmd insert TARGET TOOL -o DIR/out.vtk --report DIR/report.json --quiet.
InsertRun run_insert(const std::string& nhmd_bin, const std::string& target, const std::string& tool,
                     const fs::path& dir, const std::string& extra_args = "") {
  fs::create_directories(dir);
  InsertRun r;
  r.dir = dir;
  r.out = dir / "out.vtk";
  r.report = dir / "report.json";
  const std::string cmd =
      fmt::format("'{}' insert '{}' '{}' -o '{}' --report '{}' --quiet{} > '{}' 2> '{}'", nhmd_bin, target, tool,
                  r.out.string(), r.report.string(), extra_args, (dir / "stdout").string(), (dir / "stderr").string());
  const int st = std::system(cmd.c_str());
  r.exit_code = st == -1 ? -1 : WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  r.stderr_text = io::read_file_bytes((dir / "stderr").string());
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n != "out.vtk" && n != "report.json" && n != "stdout" && n != "stderr") r.stray.push_back(n);
  }
  return r;
}

std::string first_lines(const std::string& text, int n = 6) {
  std::string s;
  std::istringstream in(text);
  for (std::string line; n-- > 0 && std::getline(in, line);) s += "\n    " + line;
  return s;
}

std::string joined(const std::vector<std::string>& v, std::size_t max = 5) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < max; ++i) s += "\n    " + v[i];
  if (v.size() > max) s += fmt::format("\n    ... ({} in all)", v.size());
  return s;
}

bool relative_equal(double a, double b, double scale) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(scale), 1e-300); }

// Which property a violation breaks. Reference oracles: by oracle and kind; our own checks
// (tests/insert/insert_cases.cpp, tests/generators/mesh_checks.cpp): by their message.
#if defined(NHMD_HAVE_REFERENCE)
std::string property_of_reference(const std::string& oracle, const std::string& kind) {
  if (oracle == "validity") return "valid";
  if (oracle == "conformity") return "conforming";
  if (oracle == "overlap") return "outside";
  if (kind == "tool_cell_missing") return "tool-kept";
  if (kind == "node_inside_tool" || kind == "overlaps_tool") return "outside";
  if (kind == "open_surface_edge" || kind == "loose_line_end") return "conforming";
  if (kind == "volume_mismatch") return "volume";
  if (kind == "unexpected_boundary_face" || kind == "missing_boundary_face" || kind.rfind("gap_", 0) == 0)
    return "conforming";
  return "";
}
#endif
std::string property_of_own(const std::string& line) {
  auto has = [&](const char* w) { return line.find(w) != std::string::npos; };
  if (has("output smaller than the tool") || has("tool points changed") || has("tool cell") || has(": origin "))
    return "tool-kept";
  if (has("degenerate filler")) return "valid";
  if (has("open edge") || has("loose line end")) return "conforming";
  if (has("the tool") || has("overlap")) return "outside";
  return "";
}

struct Evidence {
  std::map<std::string, std::vector<std::string>> by_property;  // "" = not classified
  void add(const std::string& property, std::string what) { by_property[property].push_back(std::move(what)); }
};

// The faces of the 3D cells as polygons (outward for positive cells): all of them, or only
// the boundary ones (a face whose sorted node set appears once).
std::vector<std::vector<std::array<double, 3>>> cell_faces(const MeshArrays& m, bool boundary_only) {
  std::map<std::vector<index_t>, std::vector<std::vector<index_t>>> by_key;
  std::vector<std::vector<index_t>> all;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (dimension(m.cell_types[c]) != 3) continue;
    const CellDescriptor& d = descriptor(m.cell_types[c]);
    const auto n = m.cell(c);
    for (int f = 0; f < d.num_faces; ++f) {
      std::vector<index_t> face;
      for (int i = 0; i < d.faces[f].size; ++i) face.push_back(n[d.faces[f].nodes[i]]);
      all.push_back(face);
      std::sort(face.begin(), face.end());
      by_key[face].push_back(all.back());
    }
  }
  std::vector<std::vector<std::array<double, 3>>> polys;
  auto emit = [&](const std::vector<index_t>& face) {
    std::vector<std::array<double, 3>> p;
    for (index_t v : face) p.push_back(m.points[v]);
    polys.push_back(std::move(p));
  };
  if (boundary_only) {
    for (const auto& [k, faces] : by_key)
      if (faces.size() == 1) emit(faces[0]);
  } else {
    for (const auto& f : all) emit(f);
  }
  return polys;
}

// Volume of T union S for a convex target T: vol(T) + vol(S) - vol(S inside T), each tool cell
// (cut into tets from its first node over its triangulated faces) clipped by the planes of
// T's boundary faces. Returns nullopt if T is not convex (a node strictly outside a face plane).
std::optional<double> union_volume_convex_target(const MeshArrays& target, const MeshArrays& tool) {
  using P = std::array<double, 3>;
  auto sub = [](const P& a, const P& b) { return P{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  auto cross = [](const P& a, const P& b) { return P{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; };
  auto dot = [](const P& a, const P& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  struct Plane { P n; double d; };  // inside: dot(n, x) <= d
  std::vector<Plane> planes;
  double size = 0;
  for (const auto& p : target.points) size = std::max({size, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  for (const auto& poly : cell_faces(target, true)) {
    P nn{0, 0, 0};
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const P x = cross(poly[i], poly[(i + 1) % poly.size()]);
      for (int k = 0; k < 3; ++k) nn[k] += x[k];
    }
    const double len = std::sqrt(dot(nn, nn));
    if (len == 0) continue;
    for (double& x : nn) x /= len;
    const Plane pl{nn, dot(nn, poly[0])};
    bool known = false;  // the faces of a structured box lie on few planes: keep each once
    for (const Plane& q : planes)
      known = known || (dot(q.n, pl.n) > 1 - 1e-12 && std::abs(q.d - pl.d) <= 1e-12 * std::max(size, 1.0));
    if (!known) planes.push_back(pl);
  }
  for (const Plane& pl : planes)
    for (const auto& p : target.points)
      if (dot(pl.n, p) > pl.d + 1e-9 * std::max(size, 1.0)) return std::nullopt;
  // Clip a convex polyhedron given as triangles (outward) by a plane: polygons, then re-fan.
  using Poly = std::vector<std::vector<P>>;  // faces as polygons, outward
  auto volume = [&](const Poly& f) {
    double v = 0;
    if (f.empty()) return 0.0;
    const P o = f[0][0];
    for (const auto& poly : f)
      for (std::size_t i = 1; i + 1 < poly.size(); ++i) v += dot(sub(poly[0], o), cross(sub(poly[i], o), sub(poly[i + 1], o)));
    return v / 6;
  };
  auto clip = [&](const Poly& faces, const Plane& pl) {
    bool cuts = false;
    for (const auto& poly : faces)
      for (const P& x : poly) cuts = cuts || dot(pl.n, x) - pl.d > 0;
    if (!cuts) return faces;
    Poly out;
    std::vector<P> cut;  // points on the plane, for the cap
    for (const auto& poly : faces) {
      std::vector<P> r;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const P& a = poly[i];
        const P& b = poly[(i + 1) % poly.size()];
        const double da = dot(pl.n, a) - pl.d, db = dot(pl.n, b) - pl.d;
        if (da <= 0) r.push_back(a);
        if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
          const double t = da / (da - db);
          const P x{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
          r.push_back(x);
          cut.push_back(x);
        }
        if (da == 0) cut.push_back(a);
      }
      if (r.size() >= 3) out.push_back(r);
    }
    if (cut.size() >= 3) {  // the cap: the cut points sorted by angle around their centroid
      P c{0, 0, 0};
      for (const P& x : cut)
        for (int k = 0; k < 3; ++k) c[k] += x[k] / static_cast<double>(cut.size());
      const P u0 = std::abs(pl.n[0]) < 0.9 ? P{1, 0, 0} : P{0, 1, 0};
      const P u = cross(pl.n, u0), w = cross(pl.n, u);
      std::sort(cut.begin(), cut.end(), [&](const P& a, const P& b) {
        return std::atan2(dot(sub(a, c), w), dot(sub(a, c), u)) < std::atan2(dot(sub(b, c), w), dot(sub(b, c), u));
      });
      out.push_back(cut);
    }
    return out;
  };
  double inside = 0, tool_volume = 0;
  for (std::size_t c = 0; c < tool.num_cells(); ++c) {
    if (dimension(tool.cell_types[c]) != 3) continue;
    MeshArrays one;
    one.points = tool.points;
    one.add_cell(tool.cell_types[c], tool.cell(c));
    Poly faces = cell_faces(one, false);
    tool_volume += volume(faces);
    for (const Plane& pl : planes) {
      faces = clip(faces, pl);
      if (faces.empty()) break;
    }
    inside += volume(faces);
  }
  return gen_test::volume_3d(target) + tool_volume - inside;
}

struct CaseFiles {
  std::string target_path, tool_path;
  const MeshArrays* target = nullptr;
  const MeshArrays* tool = nullptr;
};

// Runs `nhmd insert` on the case and checks row.expect: for "error exit=N ...", the exit code
// and that no output was written; for "ok ...", exit 0 and each listed property, with the
// reference oracles (when built) and our own checks (always).
void check_insertion(Failures& fail, const CaseRow& row, const std::string& nhmd_bin, const CaseFiles& files,
                     const fs::path& scratch) {
  const MeshArrays& target = *files.target;
  const MeshArrays& tool = *files.tool;
  std::vector<std::string> props;
  {
    std::istringstream s(row.expect);
    std::string w;
    s >> w;
    for (; s >> w;) props.push_back(w);
  }
  const InsertRun run = run_insert(nhmd_bin, files.target_path, files.tool_path, scratch / "insert-1");
  auto no_output = [&](const InsertRun& r, const std::string& why) {
    fail.check(!fs::exists(r.out), "no output file written (" + why + ")", fs::exists(r.out) ? r.out.string() + " exists" : "");
    fail.check(r.stray.empty(), "no temporary file left behind", fmt::format("{}", fmt::join(r.stray, " ")));
  };

  const bool volume_target = target.dimension() == 3;
  if (volume_target && volume_targets_refused) {
    // What is true today: the refusal, exactly. The properties wait for insertion part 2.
    const bool refused = run.exit_code == 3 && run.stderr_text.find("volume targets") != std::string::npos;
    fail.check(refused, "insertion into a volume target is refused today (exit 3, insertion part 2)",
               refused ? "" : fmt::format("exit {}: nhmd insert no longer refuses volume targets: if part 2 has "
                                          "landed, set volume_targets_refused = false in corpus/check_case.cpp so "
                                          "that the row's properties are checked{}",
                                          run.exit_code, first_lines(run.stderr_text)));
    no_output(run, "refused");
    if (row.expects_error())
      std::cout << "SKIP " << row.expect << ": insertion into a volume target is refused today (exit 3) before "
                << "the tool is read as a surface; checked when insertion part 2 lands\n";
    else
      for (const std::string& p : props)
        std::cout << "SKIP " << p << ": insertion into a volume target is refused today (exit 3, no output); "
                  << "checked when insertion part 2 lands\n";
    return;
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
               fmt::format("exit {}{}", run.exit_code, first_lines(run.stderr_text)));
    no_output(run, "error");
    if (row.expect.find("tool-not-closed") != std::string::npos)
      fail.check(run.stderr_text.find("open") != std::string::npos, "the message says the tool is open",
                 first_lines(run.stderr_text, 2));
    return;
  }

  for (const std::string& p : props)
    if (std::find(known_properties.begin(), known_properties.end(), p) == known_properties.end())
      fail.check(false, "manifest: known property", p);
  if (row.has_label("pending")) {
    // A known failure: the row's expect is the correct behaviour, which nhmd does not reach
    // yet. What must hold today is that the failure is reported and nothing is written; the
    // day the insertion succeeds this check fails, and the fixing commit drops the label.
    const bool reported = run.exit_code == 1 && run.stderr_text.find("breaks a guarantee") != std::string::npos;
    fail.check(reported, "pending (known failure): nhmd insert reports the broken guarantee and exits 1",
               reported ? std::string()
                        : fmt::format("exit {}: if the insertion now succeeds, drop 'pending' from this row{}",
                                      run.exit_code, first_lines(run.stderr_text, 4)));
    no_output(run, "known failure");
    for (const std::string& p : props) std::cout << "SKIP " << p << ": pending (known failure, reported, not written)\n";
    return;
  }
  fail.check(run.exit_code == 0, "nhmd insert exits 0",
             run.exit_code == 0 ? "" : fmt::format("exit {}; evidence:{}", run.exit_code, first_lines(run.stderr_text, 12)));
  if (run.exit_code != 0) {
    for (const std::string& p : props) std::cout << "FAIL " << p << ": no output to check (nhmd insert failed)\n";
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
  double ref_vo = 0, ref_vt = 0, ref_expected = 0;
  for (const ref::Verdict& v : rep.verdicts)
    if (v.oracle == "insertion" && v.measures.count("volume_output")) {
      ref_vo = v.measures.at("volume_output");
      ref_vt = v.measures.at("volume_target");
      ref_expected = v.measures.at("volume_expected");
    }
#else
  std::cout << "NOTE reference oracles not built (NHMD_BUILD_REFERENCE=OFF): our own checks only\n";
#endif
  for (const std::string& line : test::check_insertion(target, tool, out)) ev.add(property_of_own(line), "own: " + line);
  if (out.dimension() == 3) {
    const std::string pos = gen_test::check_positive_cells(out), conf = gen_test::check_conforming_volume(out);
    if (!pos.empty()) ev.add("valid", "own: " + pos);
    if (!conf.empty()) ev.add("conforming", "own: " + conf);
  }

  // Volume balance (volume targets only).
  const double vo = gen_test::volume_3d(out), vt = gen_test::volume_3d(target);
  for (const std::string& p : props) {
    if (p.rfind("volume=", 0) != 0) continue;
    if (!volume_target) {
      fail.check(false, p, "a volume property on a line or surface target");
      continue;
    }
    std::optional<double> expected;
    std::string why;
    if (p == "volume=target") {
      if (tool.dimension() != 3) why = "the tool is not a volume";
      expected = vt;
    } else if (p == "volume=target-enclosed") {
      if (tool.dimension() != 2) why = "the tool is not a closed shell";
      expected = vt - std::abs(gen_test::enclosed_volume(tool));
    } else if (p == "volume=union") {
      expected = union_volume_convex_target(target, tool);
      if (!expected) why = "no oracle for vol(T union S) with a non-convex target";
    }
    bool ok = why.empty() && expected && relative_equal(vo, *expected, vt);
    std::string detail = why.empty() && expected ? fmt::format("own: vol(O) {} expected {}", vo, *expected) : why;
#if defined(NHMD_HAVE_REFERENCE)
    // The reference computes vol(T) - enclosed(S): it applies to the first two expectations.
    if (p != "volume=union") {
      ok = ok && relative_equal(ref_vo, ref_expected, ref_vt);
      detail += fmt::format("; reference: vol(O) {} expected {}", ref_vo, ref_expected);
    }
#endif
    fail.check(ok, p, detail);
  }
  ev.by_property.erase("volume");  // the reference's volume_mismatch: judged per expectation above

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
    const InsertRun again = run_insert(nhmd_bin, files.target_path, files.tool_path, scratch / "insert-2", " --threads 2");
    const bool same = again.exit_code == 0 && fs::exists(again.out) &&
                      io::read_file_bytes(again.out.string()) == io::read_file_bytes(run.out.string());
    fail.check(same, "deterministic", same ? "second run (--threads 2): byte-identical output"
                                           : fmt::format("second run: exit {}, output differs", again.exit_code));
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string corpus, data, nhmd_bin, id;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--corpus") corpus = next();
    else if (a == "--data") data = next();
    else if (a == "--nhmd") nhmd_bin = fs::absolute(next()).string();
    else id = a;
  }
  try {
    if (corpus.empty() || data.empty() || nhmd_bin.empty() || id.empty())
      throw UsageError("usage: nhmd_corpus_case --corpus DIR --data DIR --nhmd BINARY ID");
    const CaseRow row = find_row(corpus, id);
    std::cout << "case " << row.id << " [" << row.labels << "]: " << row.expect << "\n";
    const fs::path scratch = fs::temp_directory_path() / fmt::format("nhmd-corpus-{}-{}", row.id, ::getpid());
    struct Cleanup {
      fs::path dir;
      ~Cleanup() {
        std::error_code ec;
        fs::remove_all(dir, ec);
      }
    } cleanup{scratch};
    Failures fail;
    const bool generated = row.target.rfind("gen/", 0) == 0 || row.tool.rfind("gen/", 0) == 0;
    if (generated) {
      run_provenance(row, nhmd_bin, scratch / "a");
      run_provenance(row, nhmd_bin, scratch / "b");
      for (const std::string& f : {row.target, row.tool})
        if (f.rfind("gen/", 0) == 0) {
          const std::string name = f.substr(4);
          const bool same = io::read_file_bytes((scratch / "a" / name).string()) == io::read_file_bytes((scratch / "b" / name).string());
          fail.check(same, "same command, same bytes: " + name);
        }
    }
    const MeshArrays target = io::read_mesh(resolve(row.target, corpus, data, scratch));
    const MeshArrays tool = io::read_mesh(resolve(row.tool, corpus, data, scratch));
    fail.check(target.num_cells() > 0 && tool.num_cells() > 0, "files read back",
               fmt::format("target {} cells, tool {} cells", target.num_cells(), tool.num_cells()));
    check_mesh(fail, "target", target);
    if (row.expects_error()) {
      if (row.expect.find("tool-not-closed") != std::string::npos)
        fail.check(!is_closed(tool), "tool is open, as the expected error says");
    } else {
      check_mesh(fail, "tool", tool);
      fail.check(is_closed(tool), "tool is closed");
      const gen::Box3 tb = gen::bounding_box(tool), Tb = gen::bounding_box(target);
      if (row.expects("volume=target") || row.expects("volume=target-enclosed"))
        fail.check(box_inside(tb, Tb), "tool's box inside the target's (volume expectation holds)");
      // A rotated target's bounding box is larger than the target: the test is then inconclusive.
      if (row.expects("volume=union") && row.provenance.find("--transform rotate") == std::string::npos)
        fail.check(!box_inside(tb, Tb), "tool reaches outside the target's box");
    }
    CaseFiles files;
    files.target_path = resolve(row.target, corpus, data, scratch);
    files.tool_path = resolve(row.tool, corpus, data, scratch);
    files.target = &target;
    files.tool = &tool;
    check_insertion(fail, row, nhmd_bin, files, scratch);
    std::cout << (fail.count == 0 ? "case passed\n" : fmt::format("case FAILED ({} checks)\n", fail.count));
    return fail.count == 0 ? 0 : 1;
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "nhmd_corpus_case: " << e.what() << "\n";
    return 2;
  }
}
