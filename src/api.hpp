// nhmd's public C++ API, installed as <nhmd/api.hpp> (library nhmd::core; no CGAL or TetGen):
// read and write a mesh, build the NHMD structure (paper section 2), run an insertion (paper
// section 3). The checks are the independent oracles of nhmd::reference, declared in
// <nhmd/reference/check.hpp>: ref::check_mesh / ref::check_insertion_output return a
// ref::CheckReport, ref::to_json gives it as `nhmd check --json` writes it (schema version 1),
// ref::summary_text as `nhmd check` prints it.
//
// Errors are exceptions (nhmd/mesh/error.hpp): InputError for bad input (the message names the
// file and the line or byte offset), UsageError for a request nhmd cannot do (an unsupported
// output format, a volume target). Nothing here calls exit or writes to stdout.
//
//   nhmd::MeshArrays m = nhmd::api::read_mesh("part.msh");
//   nhmd::Nhmd n = nhmd::api::build(m);                    // queries: n.boundary_faces(), ...
//   auto r = nhmd::api::insert(target, tool);              // r.report.ok(), r.mesh
//   nhmd::ref::CheckReport c = nhmd::ref::check_mesh(r.mesh);  // needs nhmd::reference
#pragma once
#include <string>

#include "insert/insert.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "mesh/mesh_arrays.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd::api {

/// The mesh in `path`, format chosen by extension (.vtk .vtu .msh .mesh .off .obj .stl .ply;
/// README "File formats"): points, cells in file order with nhmd's node order (Gmsh's), cell
/// data (physical and elementary tags, MEDIT references). Throws InputError on bad input.
[[nodiscard]] inline MeshArrays read_mesh(const std::string& path) { return io::read_mesh(path); }

/// The same with the read options of the command line: `options.linear` (--linear) reads
/// second-order cells (tri6, tet10, hex20/27, ...) as the linear cells of their corners instead
/// of refusing them; `options.format` (--format) names the format of a path without a known
/// extension, and of "-" (stdin). `report` (optional) receives what --linear changed: the cells
/// kept as their corners and the nodes dropped.
[[nodiscard]] inline MeshArrays read_mesh(const std::string& path, const io::ReadOptions& options,
                                          io::ReadReport* report = nullptr) {
  return io::read_mesh(path, options, report);
}

/// Writes `mesh` to `path` (format by extension) atomically: a temporary file renamed at the
/// end, so a failure leaves no half-written file. Throws UsageError for a format that cannot
/// hold the mesh (e.g. a volume mesh to .off).
inline void write_mesh(const std::string& path, const MeshArrays& mesh, const io::WriteOptions& options = {}) {
  io::write_mesh(path, mesh, options);
}

/// The NHMD structure of `mesh` (CI, CJ, CK; 2nnz + N + 7 integers) with its queries: node ->
/// cells, edge -> faces and cells, face neighbours, boundary faces and edges, non-manifold
/// entities, isolated nodes. Throws InputError on inconsistent arrays.
[[nodiscard]] inline Nhmd build(const MeshArrays& mesh) { return Nhmd(mesh); }

/// Inserts `tool` (a closed, consistently oriented surface, or a volume whose boundary is used)
/// into a line or surface `target` (paper 3.1-3.2). The result's mesh holds the tool's cells
/// first, unchanged, then the kept target cells and the fillers, with cell data "origin"
/// (0 target kept, 2 tool, 3 filler). A failed self-check is not an exception: result.report
/// .failures holds the evidence and result.mesh must not be used. Throws InputError for an
/// open tool, UsageError for a volume target (not implemented yet). Deterministic.
[[nodiscard]] inline insert::InsertResult insert(const MeshArrays& target, const MeshArrays& tool,
                                                 const insert::InsertOptions& options = {}) {
  return insert::insert_mesh(target, tool, options);
}

}  // namespace nhmd::api
