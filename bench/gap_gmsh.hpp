// The Gmsh side of nhmd_gap_bench runs in a process of its own, the program nhmd_gap_gmsh
// (gap_gmsh.cpp), which links Gmsh and nothing of nhmd; this header is the file format both
// sides read and write.
//
// Why a process: Debian's libgmsh 4.8 exports 151 of libtet 1.5's symbols (tetgenmesh::*, the
// class of the other TetGen inside Gmsh), and nhmd_gap_bench needs libtet (the generators'
// tet ball, the TetGen peer). In one process the dynamic linker binds every call and every
// table to whichever library comes first: linked together, TetGen ran Gmsh's
// tetgenmesh::makepoint and crashed; a dlopen'ed module with RTLD_DEEPBIND broke Gmsh's own
// std::regex (std::bad_cast in gmsh::initialize), and RTLD_LOCAL alone would bind Gmsh's
// references to libtet's copies. A separate process has one TetGen only.
//
// Files, binary, native byte order (both sides are the same machine):
//   input:  "NHMDGAP1", u64 points, 3 doubles each, u64 shells (the outer one first), per
//           shell u64 faces, per face u64 size (3 or 4) and that many u64 node indices.
//   output: "NHMDGMO1", u64 error length and its bytes (empty: success), f64 wall seconds and
//           f64 CPU seconds of the process (Gmsh's work, timed inside the program: model,
//           discrete surfaces, volume, generate(3), reading the cells back), u64 added points and 3 doubles each (Gmsh's own nodes,
//           in tag order), u64 cells, per cell u64 Gmsh type (4 tet, 5 hex, 6 prism,
//           7 pyramid), u64 node count and the node indices (input points, then added ones).
#pragma once
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace nhmd::bench::gmsh_io {

struct Input {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::vector<std::uint64_t>>> shells;  // faces of each shell, outer first
};

struct Output {
  std::string error;
  double seconds = 0, cpu_seconds = 0;
  std::vector<std::array<double, 3>> added_points;
  std::vector<std::uint64_t> types;
  std::vector<std::vector<std::uint64_t>> cells;
};

inline constexpr char kInputMagic[9] = "NHMDGAP1";
inline constexpr char kOutputMagic[9] = "NHMDGMO1";

namespace detail {
struct File {
  std::FILE* f;
  std::string path;
  File(const std::string& p, const char* mode) : f(std::fopen(p.c_str(), mode)), path(p) {
    if (!f) throw std::runtime_error("cannot open " + p);
  }
  ~File() {
    if (f) std::fclose(f);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  void put(const void* d, std::size_t n) {
    if (n && std::fwrite(d, 1, n, f) != n) throw std::runtime_error("cannot write " + path);
  }
  void get(void* d, std::size_t n) {
    if (n && std::fread(d, 1, n, f) != n) throw std::runtime_error(path + ": file ends early");
  }
  void u64(std::uint64_t v) { put(&v, sizeof v); }
  std::uint64_t u64() {
    std::uint64_t v;
    get(&v, sizeof v);
    return v;
  }
  /// A count that must not exceed what the file can hold (so a bad count is an error, not an
  /// allocation of whatever it says).
  std::uint64_t count(std::uint64_t item_bytes) {
    const std::uint64_t n = u64();
    const long at = std::ftell(f);
    std::fseek(f, 0, SEEK_END);
    const long end = std::ftell(f);
    std::fseek(f, at, SEEK_SET);
    if (item_bytes && n > static_cast<std::uint64_t>(end - at) / item_bytes)
      throw std::runtime_error(path + ": a count larger than the file");
    return n;
  }
  void magic(const char* m) {
    char b[8];
    get(b, 8);
    if (std::memcmp(b, m, 8) != 0) throw std::runtime_error(path + ": not a " + std::string(m, 8) + " file");
  }
  void close() {
    if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
    f = nullptr;
  }
};
}  // namespace detail

inline void write(const std::string& path, const Input& in) {
  detail::File f(path, "wb");
  f.put(kInputMagic, 8);
  f.u64(in.points.size());
  for (const auto& p : in.points) f.put(p.data(), sizeof p);
  f.u64(in.shells.size());
  for (const auto& s : in.shells) {
    f.u64(s.size());
    for (const auto& face : s) {
      f.u64(face.size());
      for (std::uint64_t n : face) f.u64(n);
    }
  }
  f.close();
}

inline Input read_input(const std::string& path) {
  detail::File f(path, "rb");
  f.magic(kInputMagic);
  Input in;
  in.points.resize(f.count(24));
  for (auto& p : in.points) f.get(p.data(), sizeof p);
  in.shells.resize(f.count(8));
  for (auto& s : in.shells) {
    s.resize(f.count(8));
    for (auto& face : s) {
      face.resize(f.count(8));
      if (face.size() != 3 && face.size() != 4) throw std::runtime_error(path + ": a face of neither 3 nor 4 nodes");
      for (auto& n : face) {
        n = f.u64();
        if (n >= in.points.size()) throw std::runtime_error(path + ": a face node beyond the points");
      }
    }
  }
  return in;
}

inline void write(const std::string& path, const Output& out) {
  detail::File f(path, "wb");
  f.put(kOutputMagic, 8);
  f.u64(out.error.size());
  f.put(out.error.data(), out.error.size());
  f.put(&out.seconds, sizeof out.seconds);
  f.put(&out.cpu_seconds, sizeof out.cpu_seconds);
  f.u64(out.added_points.size());
  for (const auto& p : out.added_points) f.put(p.data(), sizeof p);
  f.u64(out.cells.size());
  for (std::size_t c = 0; c < out.cells.size(); ++c) {
    f.u64(out.types[c]);
    f.u64(out.cells[c].size());
    for (std::uint64_t n : out.cells[c]) f.u64(n);
  }
  f.close();
}

inline Output read_output(const std::string& path) {
  detail::File f(path, "rb");
  f.magic(kOutputMagic);
  Output out;
  out.error.resize(f.count(1));
  f.get(out.error.data(), out.error.size());
  f.get(&out.seconds, sizeof out.seconds);
  f.get(&out.cpu_seconds, sizeof out.cpu_seconds);
  out.added_points.resize(f.count(24));
  for (auto& p : out.added_points) f.get(p.data(), sizeof p);
  const std::uint64_t cells = f.count(16);
  out.types.resize(cells);
  out.cells.resize(cells);
  for (std::uint64_t c = 0; c < cells; ++c) {
    out.types[c] = f.u64();
    out.cells[c].resize(f.count(8));
    for (auto& n : out.cells[c]) n = f.u64();
  }
  return out;
}

}  // namespace nhmd::bench::gmsh_io
