// The cells of one pocket of the volume front (paper 3.3, step 2): a closed pocket whose faces
// form one of NHMD's 3D cells is that cell (tet, pyramid, prism, hex, nodes in nhmd's order,
// checked face by face against the pocket); otherwise it is filled from one point with a
// pyramid on each quad and a tet on each triangle (the star). Faces are given outward from the
// pocket (right-hand rule). Pure combinatorics: validity is the filler guard's job.
#pragma once
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "insert/front.hpp"

namespace nhmd::insert {

/// The face's node set as a key: its nodes sorted, a triangle's fourth WorkNode{} (equal for a
/// face and its reverse).
[[nodiscard]] std::array<WorkNode, 4> face_key(const FrontFace& f);

/// The face with its orientation reversed (first node kept).
[[nodiscard]] FrontFace reversed(const FrontFace& f);

/// Removes each pair of faces that are one another's reverse (a fin of zero thickness: two
/// side faces along a path that goes and comes back); faces twice the same way stay.
void cancel_opposite(std::vector<FrontFace>& faces);

/// "" if the faces form a closed 2-manifold: every edge (quads' diagonals are not edges) in
/// exactly two faces, once in each direction, and no face twice. Else what is wrong.
[[nodiscard]] std::string closed_manifold(std::span<const FrontFace> faces);

/// The cell whose faces (outward, cell_type.hpp) are exactly `faces` as oriented polygons, if
/// there is one: 4 triangles on 4 nodes (tet), a quad and 4 triangles on 5 (pyramid), 2
/// triangles and 3 quads on 6 (prism), 6 quads on 8 (hex).
[[nodiscard]] std::optional<FillerCell> primitive_cell(std::span<const FrontFace> faces);

/// The star of the faces from `apex`: per quad a pyramid on it, per triangle a tet, each with
/// the face as its outward base face. A positive cell has apex on the inner side of its face.
[[nodiscard]] std::vector<FillerCell> star_cells(std::span<const FrontFace> faces, WorkNode apex);

/// The star from a node v of the pocket: a cell on every face that does not hold v. Empty if
/// v is a corner of a quad face (the quad would be met by two triangles).
[[nodiscard]] std::vector<FillerCell> node_star_cells(std::span<const FrontFace> faces, WorkNode v);

}  // namespace nhmd::insert
