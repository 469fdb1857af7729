// The readers that need a file path (Exodus II through netCDF, CGNS through HDF5/ADF): the input
// bytes are written to a file of this process, read with io::read_mesh, written back through
// io::write_mesh and read again; the same mesh must come back (roundtrip.hpp's check). The
// writers keep the cell order of a mesh they have just read (Exodus: blocks in the order of
// their first cell; CGNS: the top-dimension cells first, in their order) -- a file whose cells
// of the top dimension follow lower-dimension ones is compared grouped by dimension.
#pragma once
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>

#include "io/mesh_io.hpp"
#include "roundtrip.hpp"

namespace nhmd::fuzz {

inline std::string scratch_path(const char* ext, int k) {
  return (std::filesystem::temp_directory_path() /
          ("nhmd-fuzz-" + std::to_string(::getpid()) + "-" + std::to_string(k) + "." + ext))
      .string();
}

inline void file_read_write_read(const std::uint8_t* data, std::size_t size, const char* ext, bool top_first) {
  const std::string in = scratch_path(ext, 0), out = scratch_path(ext, 1);
  {
    std::ofstream f(in, std::ios::binary);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  MeshArrays first;
  try {
    first = io::read_mesh(in);
  } catch (const InputError&) {
    std::remove(in.c_str());
    return;
  }
  std::remove(in.c_str());
  try {
    io::write_mesh(out, first);
  } catch (const UsageError&) {
    return;  // a mesh the format cannot hold (a documented refusal)
  }
  MeshArrays second;
  try {
    second = io::read_mesh(out);
  } catch (const InputError& e) {
    std::remove(out.c_str());
    fail(std::string("nhmd cannot read what it wrote as .") + ext + ": " + e.what());
  }
  std::remove(out.c_str());
  if (top_first) {
    // CGNS writes the cells of the top dimension first: compare in that order.
    const int dim = first.dimension();
    MeshArrays sorted;
    sorted.points = first.points;
    for (std::size_t c = 0; c < first.num_cells(); ++c)
      if (descriptor(first.cell_types[c]).dimension == dim) sorted.add_cell(first.cell_types[c], first.cell(c));
    // ... then the lower-dimension cells grouped by type, in the paper's type order.
    for (CellType t : all_cell_types)
      if (descriptor(t).dimension != dim)
        for (std::size_t c = 0; c < first.num_cells(); ++c)
          if (first.cell_types[c] == t) sorted.add_cell(t, first.cell(c));
    check_same_mesh(sorted, second, false, ext);
    return;
  }
  check_same_mesh(first, second, false, ext);
}

}  // namespace nhmd::fuzz
