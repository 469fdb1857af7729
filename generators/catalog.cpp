#include "generators/catalog.hpp"

#include <algorithm>
#include <stdexcept>

#include "generators/box.hpp"
#include "generators/cylinder.hpp"
#include "generators/folded_hex.hpp"
#include "generators/rng.hpp"
#include "generators/shells.hpp"
#include "generators/surfaces.hpp"
#include "generators/tet_ball.hpp"
#include "generators/transform.hpp"
#include "generators/volume_case.hpp"

namespace nhmd::gen {
namespace {

using A3 = std::array<double, 3>;

BoxSpec box_of(const Params& p, std::array<int, 3> cells, A3 lo = {0, 0, 0}, A3 hi = {1, 1, 1}) {
  BoxSpec s;
  s.lo = p.lo.value_or(lo);
  s.hi = p.hi.value_or(hi);
  s.cells = p.cells.value_or(cells);
  s.jitter = p.jitter.value_or(0.0);
  s.seed = p.seed;
  return s;
}

// The default unit-box target of the cases (8^3 unless --cells) and its cell size.
struct UnitTarget {
  BoxSpec spec;
  A3 h;
};
UnitTarget unit_target(const Params& p, int n = 8) {
  UnitTarget t{box_of(p, {n, n, n}), {}};
  for (int a = 0; a < 3; ++a) t.h[a] = (t.spec.hi[a] - t.spec.lo[a]) / t.spec.cells[a];
  return t;
}
A3 at(const UnitTarget& t, double i, double j, double k) {
  return {t.spec.lo[0] + i * t.h[0], t.spec.lo[1] + j * t.h[1], t.spec.lo[2] + k * t.h[2]};
}

CylinderSpec cylinder_of(const Params& p, A3 base, int axis, double radius, double length) {
  CylinderSpec c;
  c.base = p.center.value_or(base);
  c.axis = p.axis.value_or(axis);
  c.radius = p.radius.value_or(radius);
  c.length = p.length.value_or(length);
  c.inner_radius = p.inner_radius.value_or(0.5 * c.radius);
  c.block = p.block.value_or(2);
  c.rings = p.rings.value_or(2);
  c.layers = p.layers.value_or(4);
  c.around = p.around.value_or(16);
  return c;
}

BallSpec ball_of(const Params& p, A3 center, double radius, int subdivisions = 2) {
  BallSpec b;
  b.center = p.center.value_or(center);
  b.radius = p.radius.value_or(radius);
  b.subdivisions = p.subdivisions.value_or(subdivisions);
  return b;
}

Generated one(MeshArrays m) { return {std::move(m), std::nullopt}; }
Generated pair(MeshArrays target, MeshArrays tool) { return {std::move(target), std::move(tool)}; }

// ---- targets ----
Generated make_hex_box(const Params& p) { return one(hex_box(box_of(p, {4, 4, 4}))); }
Generated make_tet_box(const Params& p) { return one(tet_box(box_of(p, {4, 4, 4}), p.split.value_or(6))); }
Generated make_prism_box(const Params& p) { return one(prism_box(box_of(p, {4, 4, 4}))); }
Generated make_hybrid_box(const Params& p) { return one(hybrid_box(box_of(p, {6, 4, 4}))); }
Generated make_folded_hex(const Params& p) { return one(folded_hex(p.seed)); }
Generated make_quad_plane(const Params& p) { return one(quad_plane(box_of(p, {8, 8, 8}), p.axis.value_or(2))); }
Generated make_quad_cross(const Params& p) { return one(quad_cross(box_of(p, {8, 8, 8}))); }
Generated make_quad_hull(const Params& p) {
  HullSpec h;
  h.length = p.length.value_or(h.length);
  if (p.cells) {
    h.along = (*p.cells)[0];
    h.around = (*p.cells)[1];
  }
  return one(quad_hull(h));
}
Generated make_line_network(const Params& p) { return one(line_network(box_of(p, {8, 8, 8}), p.spacing.value_or(2))); }

// ---- tools ----
Generated make_tet_ball(const Params& p) { return one(tet_ball(ball_of(p, {0.5, 0.5, 0.5}, 0.3))); }
Generated make_hex_cylinder(const Params& p) { return one(hex_cylinder(cylinder_of(p, {0.5, 0.5, 0.2}, 2, 0.25, 0.6))); }
Generated make_hex_tube(const Params& p) { return one(hex_tube(cylinder_of(p, {0.5, 0.5, 0.2}, 2, 0.25, 0.6))); }
Generated make_prism_cylinder(const Params& p) {
  return one(prism_cylinder(cylinder_of(p, {0.5, 0.5, 0.2}, 2, 0.25, 0.6)));
}
Generated make_pyramid_tet_cylinder(const Params& p) {
  return one(pyramid_tet_cylinder(cylinder_of(p, {0.5, 0.5, 0.2}, 2, 0.25, 0.6), p.seed));
}
Generated make_tri_sphere(const Params& p) {
  return one(tri_sphere(p.center.value_or(A3{0.5, 0.5, 0.5}), p.radius.value_or(0.3), p.subdivisions.value_or(2)));
}
Generated make_tri_ellipsoid(const Params& p) {
  const double r = p.radius.value_or(0.3);
  return one(tri_ellipsoid(p.center.value_or(A3{0.5, 0.5, 0.5}), {r, 0.7 * r, 0.45 * r}, p.subdivisions.value_or(2)));
}
Generated make_tri_torus(const Params& p) {
  const double r = p.radius.value_or(0.3);
  return one(tri_torus(p.center.value_or(A3{0.5, 0.5, 0.5}), r, p.inner_radius.value_or(0.3 * r),
                       p.around.value_or(24), p.rings.value_or(12)));
}
Generated make_tri_submarine(const Params& p) {
  SubmarineSpec s;
  s.nose = p.center.value_or(A3{0.5, 0.0, 0.0});
  s.length = p.length.value_or(3.0);
  s.radius = p.radius.value_or(0.35);
  s.along = p.layers.value_or(s.along);
  s.around = p.around.value_or(s.around);
  return one(tri_submarine(s));
}
Generated make_tri_cone(const Params& p) {
  return one(tri_cone(p.center.value_or(A3{0.5, 0.5, 0.2}), p.radius.value_or(0.25), p.length.value_or(0.55),
                      p.around.value_or(24)));
}

// ---- the paper's examples ----
Generated make_paper_fig11(const Params& p) {
  return pair(hex_box(box_of(p, {8, 8, 8})), tet_ball(ball_of(p, {0.5, 0.5, 0.5}, 0.3)));
}
Generated make_paper_fig8(const Params& p) {
  return pair(hex_box(box_of(p, {8, 8, 8})), hex_cylinder(cylinder_of(p, {0.5, 0.5, 0.2}, 2, 0.25, 0.6)));
}
Generated make_paper_fig4(const Params& p) {
  SubmarineSpec s;
  s.nose = p.center.value_or(A3{0.5, 0.0, 0.0});
  s.length = p.length.value_or(3.0);
  s.radius = p.radius.value_or(0.35);
  return pair(hex_box(box_of(p, {16, 8, 8}, {0, -1, -1}, {4, 1, 1})), tri_submarine(s));
}
// --jitter J (fig6 only): every tool node moved by a seeded offset in [-J r, J r] per
// coordinate (r the radius), so that its boundary quads are warped (the warped-quad rule,
// issue 11); the line network is not jittered.
Generated make_paper_fig6(const Params& p) {
  Params q = p;
  q.jitter.reset();
  MeshArrays tool = hex_cylinder(cylinder_of(q, {0.5, 0.5, 0.2}, 2, 0.3, 0.6));
  if (p.jitter && *p.jitter > 0) {
    const double h = *p.jitter * p.radius.value_or(0.3);
    Rng rng(mix64(p.seed ^ 0x6669673677617270ULL));
    for (auto& x : tool.points)
      for (double& c : x) c += rng.uniform(-h, h);
  }
  return pair(line_network(box_of(q, {8, 8, 8}), p.spacing.value_or(2)), std::move(tool));
}
Generated make_paper_fig7(const Params& p) {
  return pair(quad_cross(box_of(p, {8, 8, 8})), hex_cylinder(cylinder_of(p, {0.2, 0.5, 0.5}, 0, 0.2, 0.6)));
}
Generated make_paper_fig13(const Params& p) {
  HullSpec h;
  MeshArrays tubes;
  for (double y : {-0.3, 0.3}) {
    CylinderSpec c = cylinder_of(p, {-0.3, y, -0.3}, 0, 0.12, 1.2);
    c.base = {-0.3, y, -0.3};
    append(tubes, hex_tube(c));
  }
  return pair(quad_hull(h), std::move(tubes));
}

// ---- edge cases (target: the unit hex box, 8^3 unless --cells; h = its cell size) ----
Generated make_case_grid_planes(const Params& p) {
  const UnitTarget t = unit_target(p);
  // y, z on the target's grid planes, x halfway between them: +x rays from target nodes hit
  // tool vertices and edges and run inside the tool's y- and z-faces.
  BoxSpec tool{at(t, 2.5, 2, 2), at(t, 5.5, 6, 6), {3, 4, 4}};
  return pair(hex_box(t.spec), hex_box(tool));
}
Generated make_case_touch_boundary(const Params& p) {
  const UnitTarget t = unit_target(p);
  CylinderSpec c = cylinder_of(p, at(t, 4, 4, 0), 2, 0.25, 0.6);  // one end on the face z = lo
  return pair(hex_box(t.spec), hex_cylinder(c));
}
Generated make_case_partly_outside(const Params& p) {
  const UnitTarget t = unit_target(p);
  return pair(hex_box(t.spec), tet_ball(ball_of(p, at(t, 8, 4, 4), 0.3)));  // centre on the face x = hi
}
Generated make_case_coincident_nodes(const Params& p) {
  const UnitTarget t = unit_target(p);
  BoxSpec tool{at(t, 2, 2, 2), at(t, 6, 6, 6), {4, 4, 4}};  // every tool node is a target node
  return pair(hex_box(t.spec), hex_box(tool));
}
Generated make_case_narrow_gap(const Params& p) {
  const UnitTarget t = unit_target(p);
  MeshArrays tool = hex_box({at(t, 2, 2, 2), at(t, 3.85, 6, 6), {2, 4, 4}});
  append(tool, hex_box({at(t, 4.15, 2, 2), at(t, 6, 6, 6), {2, 4, 4}}));  // gap 0.3 h
  return pair(hex_box(t.spec), std::move(tool));
}
Generated make_case_sharp_corners(const Params& p) {
  const UnitTarget t = unit_target(p);
  MeshArrays tool = hex_box({at(t, 2.4, 2.4, 2.4), at(t, 5.6, 5.6, 5.6), {3, 3, 3}});
  rotate(tool, seeded_rotation(p.seed), at(t, 4, 4, 4));  // corners and edges in generic position
  return pair(hex_box(t.spec), std::move(tool));
}
Generated make_case_cone_tip(const Params& p) {
  const UnitTarget t = unit_target(p);
  // Apex exactly on target node (4,4,6); base inside the box.
  return pair(hex_box(t.spec), tri_cone(at(t, 4, 4, 1.6), 2 * t.h[0], 4.4 * t.h[2], p.around.value_or(24)));
}
Generated make_case_smaller_than_cell(const Params& p) {
  const UnitTarget t = unit_target(p);
  return pair(hex_box(t.spec), tri_sphere(at(t, 3.5, 3.5, 3.5), 0.3 * t.h[0], p.subdivisions.value_or(1)));
}
Generated make_case_finer_tool(const Params& p) {
  const UnitTarget t = unit_target(p, 4);
  BallSpec b = ball_of(p, {0.5, 0.5, 0.5}, 0.3, 2);
  b.max_volume = 0.3 * 0.3 * 0.3 / 1000;  // tet edges ~ 1/5 of a target cell
  return pair(hex_box(t.spec), tet_ball(b));
}
Generated make_case_coarser_tool(const Params& p) {
  const UnitTarget t = unit_target(p, 16);
  return pair(hex_box(t.spec), tri_sphere(at(t, 8, 8, 8), 0.3, p.subdivisions.value_or(0)));
}

// ---- the random volume case (generators/volume_case.hpp): --seed draws it, --param fixes fields ----
Generated make_volume_case(const Params& p) {
  const VolumeCaseSpec spec = draw_volume_case(p.seed, volume_constraints_from_params(p.case_params));
  VolumeCase c = build_volume_case(spec);
  return pair(std::move(c.target), std::move(c.tool));
}

constexpr std::string_view kBox = "--lo --hi --cells --jitter";
constexpr std::string_view kCyl = "--center --axis --radius --length --block --rings --layers";

const Kind kKinds[] = {
    {"hex-box", Role::target, "structured hex grid (node i+(nx+1)(j+(ny+1)k))", kBox, make_hex_box},
    {"tet-box", Role::target, "hex grid, each hex split into 5 (parity-mirrored) or 6 (Kuhn) tets", "--lo --hi --cells --jitter --split", make_tet_box},
    {"prism-box", Role::target, "hex grid, each hex split into two prisms along z", kBox, make_prism_box},
    {"hybrid-box", Role::target, "hex | prism columns | seeded hex+pyramid+tet thirds along x (cells x >= 3; --jitter at most 0.05, the others 0.1)", kBox, make_hybrid_box},
    {"folded-hex", Role::target, "one hex folded inside with all 8 corners positive (seeded search): corners pass, whole cell fails", "", make_folded_hex},
    {"quad-plane", Role::target, "quads of the mid plane normal to --axis", "--lo --hi --cells --axis", make_quad_plane},
    {"quad-cross", Role::target, "planes z=mid and y=mid sharing a line: non-manifold quad surface", "--lo --hi --cells", make_quad_cross},
    {"quad-hull", Role::target, "open curved quad surface shaped like a ship hull, along x", "--length --cells (along, around)", make_quad_hull},
    {"line-network", Role::target, "orthogonal lines on every --spacing-th grid line, sharing crossing nodes", "--lo --hi --cells --spacing", make_line_network},
    {"tet-ball", Role::tool, "TetGen tets of a subdivided-icosahedron sphere (surface kept)", "--center --radius --subdivisions", make_tet_ball},
    {"hex-cylinder", Role::tool, "O-grid hex cylinder", kCyl, make_hex_cylinder},
    {"hex-tube", Role::tool, "hollow hex cylinder", "--center --axis --radius --inner-radius --length --around --rings --layers", make_hex_tube},
    {"prism-cylinder", Role::tool, "O-grid disc in triangles swept into prisms", kCyl, make_prism_cylinder},
    {"pyramid-tet-cylinder", Role::tool, "hex cylinder split from cell centres into pyramids and tets (seeded)", kCyl, make_pyramid_tet_cylinder},
    {"tri-sphere", Role::tool, "closed triangle sphere (subdivided icosahedron)", "--center --radius --subdivisions", make_tri_sphere},
    {"tri-ellipsoid", Role::tool, "closed triangle ellipsoid, radii r, 0.7r, 0.45r", "--center --radius --subdivisions", make_tri_ellipsoid},
    {"tri-torus", Role::tool, "closed triangle torus around z (genus 1)", "--center --radius --inner-radius --around --rings", make_tri_torus},
    {"tri-submarine", Role::tool, "closed elongated body of revolution along x, pointed stern", "--center (nose) --radius --length --layers --around", make_tri_submarine},
    {"tri-cone", Role::tool, "closed triangle cone along z (sharp tip)", "--center (base) --radius --length --around", make_tri_cone},
    {"paper-fig11", Role::insertion_case, "tet sphere in a hex box (paper Fig. 11)", "--cells --radius --subdivisions --lo --hi --jitter --center", make_paper_fig11},
    {"paper-fig8", Role::insertion_case, "hex cylinder in a hex box (paper Fig. 8)", "--cells --radius --length --block --rings --layers --lo --hi --jitter --center --axis", make_paper_fig8},
    {"paper-fig4", Role::insertion_case, "triangle submarine shell in a hex ocean (paper Figs. 4, 10, 14)", "--cells --radius --length --lo --hi --jitter --center", make_paper_fig4},
    {"paper-fig6", Role::insertion_case, "hex cylinder in a line network (paper Fig. 6); --jitter J moves the tool's nodes by up to J radius (warped quads)", "--cells --spacing --radius --jitter --lo --hi --length --center --axis --block --rings --layers", make_paper_fig6},
    {"paper-fig7", Role::insertion_case, "hex cylinder through two perpendicular quad planes (paper Fig. 7)", "--cells --radius --length --lo --hi --center --axis --block --rings --layers", make_paper_fig7},
    {"paper-fig13", Role::insertion_case, "two hex stern tubes through a quad hull (paper Fig. 13)", "--radius --inner-radius --around --rings --layers --length --axis", make_paper_fig13},
    {"case-grid-planes", Role::insertion_case, "tool nodes on the target's grid planes (+x rays hit tool vertices/edges, run in face planes)", "--cells --lo --hi --jitter", make_case_grid_planes},
    {"case-touch-boundary", Role::insertion_case, "hex cylinder whose end disc lies on the target's boundary face z=lo", "--cells --lo --hi --jitter --radius --length --center --axis --block --rings --layers" , make_case_touch_boundary, InsertSupport::part3},
    {"case-partly-outside", Role::insertion_case, "tet ball centred on the target's face x=hi (half outside)", "--cells --radius --subdivisions --lo --hi --jitter --center", make_case_partly_outside, InsertSupport::part3},
    {"case-coincident-nodes", Role::insertion_case, "hex block whose every node is a target node", "--cells --lo --hi --jitter", make_case_coincident_nodes},
    {"case-narrow-gap", Role::insertion_case, "two hex blocks 0.3 target cells apart", "--cells --lo --hi --jitter", make_case_narrow_gap},
    {"case-sharp-corners", Role::insertion_case, "hex block rotated into generic position (seeded): sharp corners and edges", "--cells --lo --hi --jitter", make_case_sharp_corners, InsertSupport::part3},
    {"case-cone-tip", Role::insertion_case, "triangle cone whose tip is exactly a target node", "--cells --around --lo --hi --jitter", make_case_cone_tip},
    {"case-smaller-than-cell", Role::insertion_case, "sphere inside one target cell: no target node inside, cell overlaps", "--cells --subdivisions --lo --hi --jitter", make_case_smaller_than_cell},
    {"case-finer-tool", Role::insertion_case, "4^3 hex box, fine tet ball (cells ~ 1/10 of a target cell)", "--cells --radius --lo --hi --jitter --center --subdivisions", make_case_finer_tool, InsertSupport::part3},
    {"case-coarser-tool", Role::insertion_case, "16^3 hex box, icosahedron of 20 big triangles", "--cells --subdivisions --lo --hi --jitter", make_case_coarser_tool},
    {"volume-case", Role::insertion_case, "random volume case (issue 13): hex/tet/prism/hybrid box, one of 8 tools strictly inside, drawn from --seed (distribution: generators/volume_case.hpp)", "--param target= tool= cells=a,b,c split= jitter= res= elongation= rotation=a,b,c,d size= at=x,y,z (any subset; the rest drawn)", make_volume_case},
};

}  // namespace

std::span<const Kind> all_kinds() { return kKinds; }

std::vector<std::string_view> option_names(const Kind& kind) {
  std::vector<std::string_view> names;
  std::string_view s = kind.options;
  while (!s.empty()) {
    const std::size_t start = s.find_first_not_of(' ');
    if (start == std::string_view::npos) break;
    s.remove_prefix(start);
    const std::size_t end = std::min(s.find(' '), s.size());
    const std::string_view word = s.substr(0, end);
    if (word.starts_with("--")) names.push_back(word);
    s.remove_prefix(end);
  }
  return names;
}

std::span<const std::string_view> shape_options() {
  static constexpr std::string_view kAll[] = {"--lo",     "--hi",           "--cells",  "--jitter",       "--split",
                                              "--radius", "--inner-radius", "--length", "--center",       "--axis",
                                              "--subdivisions", "--block",  "--rings",  "--layers",       "--around",
                                              "--spacing",      "--param"};
  return kAll;
}

const Kind* find_kind(std::string_view name) {
  for (const Kind& k : kKinds)
    if (k.name == name) return &k;
  return nullptr;
}

Generated generate(const Kind& kind, const Params& p) {
  Generated g = kind.make(p);
  if (p.transform == "none") return g;
  const Box3 box = bounding_box(g.mesh);
  if (p.transform == "rotate") {
    const Rotation r = seeded_rotation(p.seed);
    rotate(g.mesh, r, box.center());
    if (g.tool) rotate(*g.tool, r, box.center());
  } else if (p.transform == "translate") {
    Rng rng(mix64(p.seed ^ 0x7472616e736c6174ULL));
    Vec3 t{};
    for (int a = 0; a < 3; ++a) t[a] = (0.1 + 0.3 * rng.unit()) * std::max(box.hi[a] - box.lo[a], 1.0);
    translate(g.mesh, t);
    if (g.tool) translate(*g.tool, t);
  } else {
    throw std::invalid_argument("transform must be none, rotate or translate, not '" + p.transform + "'");
  }
  return g;
}

}  // namespace nhmd::gen
