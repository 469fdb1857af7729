// Gmsh MSH reader: versions 2.x (2.0-2.2), 4.0 and 4.1, ASCII and binary (either byte order,
// size_t of 4 or 8 bytes in 4.1). MSH 1 ($NOD/$ELM, no $MeshFormat) is refused, naming it.
// MSH 4.0 (Gmsh 4.0; `gmsh -format msh40` still writes it, in ASCII only) differs from 4.1 in
// its $Entities (points have a 6-value bounding box), $Nodes and $Elements (headers without
// the min/max tags, block headers entity tag first, then dimension; each node's tag beside its
// coordinates) and, in binary, in its integer widths (the Gmsh 4.0 manual's layout: node and
// element tags int32, counts "unsigned long", read as 8 bytes, so data-size must be 8).
// What is kept and what is not:
// - $Nodes: node tags may be sparse and in any order; they become dense indices in file order.
//   The tags are kept as the mesh's file ids (MeshArrays::file_ids, mesh/file_ids.hpp), and so
//   are the element tags of the kept cells: messages name nodes and elements by them.
//   Parametric coordinates (4.1) are read and dropped.
// - $Elements: the seven linear types (Gmsh ids 1-7) become cells in file order; point elements
//   (type 15) are dropped (their node stays, possibly isolated); the second-order types 8-14 and
//   16-19 become the linear cell of their corners with ReadOptions::linear (io/high_order.hpp:
//   their other nodes are dropped where no cell uses them) and are rejected without it, naming
//   the element, its type and --linear; any other type (third order, unknown) is rejected with
//   the line or byte offset and the type.
// - Tags: cell data "gmsh:geometrical" (the elementary entity) and "gmsh:physical" (2.x: the
//   element's first two tags; 4.1: the entity tag of the block and the first physical tag of that
//   entity in $Entities; 0 where there is none).
// - $PhysicalNames: kept (MeshArrays::physical_names).
// - $NodeData, $ElementData (2.2 and 4.1, ASCII and binary): point_data / cell_fields under the
//   view's name (its first string tag), one tuple of `components` values per node or element
//   (0 where the section has no entry; a later section of the same name, e.g. a later time
//   step, replaces an earlier one). $ElementNodeData: a cell field of components x nodes per
//   element values when every entry has the same node count, else parsed and dropped. Entries
//   of dropped point elements are dropped with them.
// - Every other section ($Periodic, $InterpolationScheme, $Comments, ...) is skipped.
// Counts are checked against the bytes left before anything is allocated, node references are
// resolved and range-checked, non-finite coordinates are rejected.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <span>

#include "io/file_util.hpp"
#include "io/high_order.hpp"
#include "io/mesh_io.hpp"
#include "io/msh_common.hpp"

namespace nhmd::io {
namespace {

// A token as it may appear in a message: short and printable.
std::string shown(std::string_view t) {
  std::string s(t.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return t.size() > 40 ? s + "..." : s;
}

constexpr std::size_t at_cursor = std::numeric_limits<std::size_t>::max();

class MshReader {
 public:
  MshReader(std::string_view data, const std::string& name, const ReadOptions& options)
      : data_(data), name_(name), tc_(data, name), linearizer_(options) {}
  MeshArrays read(ReadReport* report);

 private:
  // Where: at_cursor = the text cursor (line in ASCII files, byte offset in binary ones).
  [[noreturn]] void fail(std::string_view message, std::size_t byte = at_cursor) const;
  void read_format();
  void read_nodes_v2();
  void read_elements_v2();
  void read_entities_v4();
  void read_nodes_v4();
  void read_elements_v4();
  void skip_section(std::string_view name);
  void expect_end(std::string_view section);
  ByteCursor binary_block();
  std::uint64_t size_value(ByteCursor& bc);
  double coordinate(ByteCursor& bc);
  std::uint64_t text_count(std::uint64_t min_bytes_each, std::string_view what);
  std::uint64_t positive_tag(std::int64_t v, std::string_view what, std::size_t byte = at_cursor) const;
  void finish_nodes(const std::vector<std::uint64_t>& tags);
  index_t node_index(std::uint64_t tag, std::int64_t element, std::size_t byte) const;
  void add_cell(std::int64_t tag, int gmsh_type, std::span<const index_t> nodes, std::int64_t geometrical,
                std::int64_t physical, int entity_dim, std::size_t byte);
  // Nodes an element of Gmsh type `type` lists in the file (linear, point or second order);
  // fails for other types, and for second order without --linear naming element `tag`.
  int file_type_nodes(std::int64_t type, std::int64_t tag, std::size_t byte) const;
  void read_physical_names();
  void read_data(std::string_view section);

  std::string_view data_;
  std::string name_;
  TextCursor tc_;
  int major_ = 0;
  bool binary_ = false;
  bool v40_ = false;    // MSH 4.0 (major_ == 4)
  int size_bytes_ = 8;  // sizeof(size_t) in 4.1 binary files; unsigned long (8) in 4.0
  bool swap_ = false;
  bool have_nodes_ = false;
  bool have_elements_ = false;
  bool have_entities_ = false;
  msh::NodeTagMap tags_;
  Linearizer linearizer_;
  MeshArrays mesh_;
  std::vector<std::int64_t> physical_;
  std::vector<std::uint64_t> element_tags_;  // of the kept cells, in cell order
  std::uint64_t dropped_points_ = 0;
  std::vector<std::int64_t> geometrical_;
  std::vector<std::int8_t> entity_dim_;                          // 4.1: dimension of the block's entity
  std::map<std::pair<int, std::int64_t>, std::int64_t> entity_physical_;  // 4.1: (dim, tag) -> physical
};

void MshReader::fail(std::string_view message, std::size_t byte) const {
  if (byte == at_cursor && !binary_) tc_.fail(message);
  throw InputError(at_byte(name_, byte == at_cursor ? tc_.offset() : byte) + std::string(message));
}

std::uint64_t MshReader::text_count(std::uint64_t min_bytes_each, std::string_view what) {
  const std::int64_t n = tc_.integer();
  if (n < 0) fail(fmt::format("negative number of {}: {}", what, n));
  if (min_bytes_each != 0 && static_cast<std::uint64_t>(n) > tc_.remaining() / min_bytes_each)
    fail(fmt::format("declared {} {} cannot fit in the {} bytes that remain", n, what, tc_.remaining()));
  return static_cast<std::uint64_t>(n);
}

std::uint64_t MshReader::positive_tag(std::int64_t v, std::string_view what, std::size_t byte) const {
  if (v <= 0) fail(fmt::format("{} {} is not a positive tag", what, v), byte);
  return static_cast<std::uint64_t>(v);
}

ByteCursor MshReader::binary_block() {
  tc_.skip_line();  // binary data starts on the line after the header or count line
  return ByteCursor(data_, name_, tc_.offset(), swap_);
}

std::uint64_t MshReader::size_value(ByteCursor& bc) {
  return size_bytes_ == 8 ? bc.read<std::uint64_t>() : bc.read<std::uint32_t>();
}

double MshReader::coordinate(ByteCursor& bc) {
  const std::size_t at = bc.offset();
  const double v = bc.read<double>();
  if (!std::isfinite(v)) fail(fmt::format("coordinate is not finite ({})", v), at);
  return v;
}

void MshReader::expect_end(std::string_view section) {
  const std::string end = fmt::format("$End{}", section);
  if (tc_.at_end()) fail(fmt::format("missing {} (file truncated?)", end));
  const std::string_view t = tc_.token();
  if (t != end) fail(fmt::format("expected {}, found '{}'", end, shown(t)));
}

void MshReader::skip_section(std::string_view name) {
  const std::string end = fmt::format("$End{}", name);
  std::size_t from = tc_.offset();
  for (;;) {
    const std::size_t p = data_.find(end, from);
    if (p == std::string_view::npos) fail(fmt::format("section ${} has no {} (file truncated?)", name, end));
    const std::size_t after = p + end.size();
    const bool starts_line = p == 0 || data_[p - 1] == '\n';
    const bool ends_word = after == data_.size() || std::isspace(static_cast<unsigned char>(data_[after]));
    if (starts_line && ends_word) {
      tc_.seek(after);
      return;
    }
    from = p + 1;
  }
}

void MshReader::read_format() {
  const std::string_view version = tc_.token();
  const std::int64_t file_type = tc_.integer_in(0, 1, "file-type");
  const std::int64_t data_size = tc_.integer();
  if (version == "4.1") {
    major_ = 4;
  } else if (version == "2" || version == "2.0" || version == "2.1" || version == "2.2") {
    major_ = 2;
  } else if (version == "4" || version == "4.0") {
    major_ = 4;
    v40_ = true;
  } else {
    fail(fmt::format("unsupported MSH version '{}' (nhmd reads 2.2, 4.0 and 4.1)", shown(version)));
  }
  if (major_ == 2 && data_size != 8)
    fail(fmt::format("data-size {} is not supported (MSH 2 files store 8-byte doubles)", data_size));
  if (v40_ && data_size != 8)
    fail(fmt::format("data-size {} is not supported (MSH 4.0 files store 8-byte doubles and unsigned longs)", data_size));
  if (major_ == 4 && data_size != 4 && data_size != 8)
    fail(fmt::format("data-size {} is not supported (sizeof(size_t) must be 4 or 8)", data_size));
  size_bytes_ = static_cast<int>(data_size);
  if (file_type == 1) {
    ByteCursor bc = binary_block();
    const std::size_t at = bc.offset();
    const auto one = bc.read<std::uint32_t>();
    if (one == 0x01000000u) swap_ = true;
    else if (one != 1u) fail(fmt::format("binary MSH: the endianness check integer is {}, not 1", one), at);
    binary_ = true;
    tc_.seek(bc.offset());
  }
  expect_end("MeshFormat");
}

void MshReader::finish_nodes(const std::vector<std::uint64_t>& tags) {
  if (auto dup = tags_.build(tags)) fail(fmt::format("node tag {} is defined twice in $Nodes", *dup));
  mesh_.file_ids.nodes = Numbering::from_ids("node", std::vector<std::int64_t>(tags.begin(), tags.end()));
  have_nodes_ = true;
}

index_t MshReader::node_index(std::uint64_t tag, std::int64_t element, std::size_t byte) const {
  const index_t i = tags_.find(tag);
  if (i == invalid_index)
    fail(fmt::format("element {} refers to node {}, which $Nodes does not define", element, tag), byte);
  return i;
}

void MshReader::add_cell(std::int64_t tag, int gmsh_type, std::span<const index_t> nodes, std::int64_t geometrical,
                         std::int64_t physical, int entity_dim, std::size_t byte) {
  if (gmsh_type == msh::gmsh_point_type) {  // points are dropped (documented above)
    ++dropped_points_;
    return;
  }
  element_tags_.push_back(static_cast<std::uint64_t>(tag));
  if (mesh_.connectivity.size() + nodes.size() >= invalid_index)
    fail("too many cell nodes for 32-bit indices (build with NHMD_INDEX64)", byte);
  if (const auto ho = msh::high_order_type(gmsh_type)) {  // file_type_nodes() allowed it: --linear
    const CellType t = *cell_type_from_gmsh(ho->linear);
    const auto corners = static_cast<std::size_t>(num_nodes(t));
    mesh_.add_cell(t, nodes.first(corners));
    linearizer_.add(nodes.subspan(corners));
  } else {
    mesh_.add_cell(*cell_type_from_gmsh(gmsh_type), nodes);
  }
  geometrical_.push_back(geometrical);
  physical_.push_back(physical);
  entity_dim_.push_back(static_cast<std::int8_t>(entity_dim));
}

int MshReader::file_type_nodes(std::int64_t type, std::int64_t tag, std::size_t byte) const {
  const auto named = [tag](const std::string& m) { return tag > 0 ? fmt::format("element {}: {}", tag, m) : m; };
  if (type > 0 && type < 1000)
    if (const int nn = msh::supported_type_nodes(static_cast<int>(type)); nn > 0) return nn;
  if (const auto ho = msh::high_order_type(type)) {
    if (!linearizer_.enabled()) fail(named(msh::second_order_message(type)), byte);
    return ho->nodes;
  }
  fail(named(msh::unsupported_type_message(type)), byte);
}

// ---- MSH 2.x ----------------------------------------------------------------------------

void MshReader::read_nodes_v2() {
  const std::uint64_t n = text_count(binary_ ? 28 : 8, "nodes");
  if (n >= invalid_index) fail(fmt::format("{} nodes do not fit 32-bit indices", n));
  std::vector<std::uint64_t> tags;
  tags.reserve(n);
  mesh_.points.reserve(n);
  if (!binary_) {
    for (std::uint64_t i = 0; i < n; ++i) {
      tags.push_back(positive_tag(tc_.integer(), "node tag"));
      const double x = tc_.real(), y = tc_.real(), z = tc_.real();
      mesh_.points.push_back({x, y, z});
    }
  } else {
    ByteCursor bc = binary_block();
    bc.check_count(n, 28, "nodes");
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::size_t at = bc.offset();
      tags.push_back(positive_tag(bc.read<std::int32_t>(), "node tag", at));
      const double x = coordinate(bc), y = coordinate(bc), z = coordinate(bc);
      mesh_.points.push_back({x, y, z});
    }
    tc_.seek(bc.offset());
  }
  finish_nodes(tags);
}

void MshReader::read_elements_v2() {
  const std::uint64_t n = text_count(8, "elements");
  std::array<index_t, 27> nodes{};  // hex27 at most
  if (!binary_) {
    for (std::uint64_t e = 0; e < n; ++e) {
      const std::int64_t tag = tc_.integer();
      const std::int64_t type = tc_.integer();
      const int nn = file_type_nodes(type, tag, at_cursor);
      const std::uint64_t ntags = text_count(2, "element tags");
      std::int64_t physical = 0, geometrical = 0;
      for (std::uint64_t k = 0; k < ntags; ++k) {
        const std::int64_t v = tc_.integer();
        if (k == 0) physical = v;
        if (k == 1) geometrical = v;
      }
      for (int j = 0; j < nn; ++j) {
        const std::int64_t t = tc_.integer();
        if (t <= 0) fail(fmt::format("element {} refers to node {}, which is not a positive tag", tag, t));
        nodes[j] = node_index(static_cast<std::uint64_t>(t), tag, at_cursor);
      }
      add_cell(tag, static_cast<int>(type), std::span<const index_t>(nodes.data(), nn), geometrical, physical, 0,
               at_cursor);
    }
    return;
  }
  ByteCursor bc = binary_block();
  std::uint64_t done = 0;
  while (done < n) {
    const std::size_t at = bc.offset();
    const std::int32_t type = bc.read<std::int32_t>();
    const std::int32_t count = bc.read<std::int32_t>();
    const std::int32_t ntags = bc.read<std::int32_t>();
    // The block's first element names it in a message (its tag follows the header).
    const std::int64_t first_tag = bc.remaining() >= 4 ? ByteCursor(bc).read<std::int32_t>() : 0;
    const int nn = file_type_nodes(type, first_tag, at);
    if (count <= 0 || static_cast<std::uint64_t>(count) > n - done)
      fail(fmt::format("element block of {} elements: {} of the {} declared remain", count, n - done, n), at);
    if (ntags < 0) fail(fmt::format("negative number of element tags: {}", ntags), at);
    bc.check_count(static_cast<std::uint64_t>(count), 4 * (1 + static_cast<std::uint64_t>(ntags) + nn), "elements");
    for (std::int32_t e = 0; e < count; ++e) {
      const std::size_t eat = bc.offset();
      const std::int32_t tag = bc.read<std::int32_t>();
      std::int64_t physical = 0, geometrical = 0;
      for (std::int32_t k = 0; k < ntags; ++k) {
        const std::int32_t v = bc.read<std::int32_t>();
        if (k == 0) physical = v;
        if (k == 1) geometrical = v;
      }
      for (int j = 0; j < nn; ++j) {
        const std::int32_t t = bc.read<std::int32_t>();
        if (t <= 0) fail(fmt::format("element {} refers to node {}, which is not a positive tag", tag, t), eat);
        nodes[j] = node_index(static_cast<std::uint64_t>(t), tag, eat);
      }
      add_cell(tag, type, std::span<const index_t>(nodes.data(), nn), geometrical, physical, 0, eat);
    }
    done += static_cast<std::uint64_t>(count);
  }
  tc_.seek(bc.offset());
}

// ---- MSH 4.0 and 4.1 -----------------------------------------------------------------------

void MshReader::read_entities_v4() {
  std::array<std::uint64_t, 4> counts{};
  if (!binary_) {
    for (auto& c : counts) c = text_count(10, "entities");
    for (int d = 0; d < 4; ++d) {
      for (std::uint64_t i = 0; i < counts[d]; ++i) {
        const std::int64_t tag = tc_.integer();
        for (int k = 0; k < (d == 0 && !v40_ ? 3 : 6); ++k) (void)tc_.token();  // bounding box: unused
        const std::uint64_t np = text_count(2, "physical tags");
        std::int64_t first = 0;
        for (std::uint64_t k = 0; k < np; ++k) {
          const std::int64_t v = tc_.integer();
          if (k == 0) first = v;
        }
        if (d > 0) {
          const std::uint64_t nb = text_count(2, "bounding entities");
          for (std::uint64_t k = 0; k < nb; ++k) (void)tc_.integer();
        }
        entity_physical_[{d, tag}] = first;
      }
    }
  } else {
    ByteCursor bc = binary_block();
    for (auto& c : counts) c = size_value(bc);
    for (int d = 0; d < 4; ++d) {
      bc.check_count(counts[d], 4 + 24 + static_cast<std::uint64_t>(size_bytes_), "entities");
      for (std::uint64_t i = 0; i < counts[d]; ++i) {
        const std::int32_t tag = bc.read<std::int32_t>();
        (void)bc.bytes(d == 0 && !v40_ ? 24 : 48);
        const std::uint64_t np = size_value(bc);
        bc.check_count(np, 4, "physical tags");
        std::int64_t first = 0;
        for (std::uint64_t k = 0; k < np; ++k) {
          const std::int32_t v = bc.read<std::int32_t>();
          if (k == 0) first = v;
        }
        if (d > 0) {
          const std::uint64_t nb = size_value(bc);
          bc.check_count(nb, 4, "bounding entities");
          (void)bc.bytes(static_cast<std::size_t>(nb) * 4);
        }
        entity_physical_[{d, tag}] = first;
      }
    }
    tc_.seek(bc.offset());
  }
  have_entities_ = true;
}

void MshReader::read_nodes_v4() {
  std::vector<std::uint64_t> tags;
  const auto start_nodes = [&](std::uint64_t total) {
    if (total >= invalid_index) fail(fmt::format("{} nodes do not fit 32-bit indices", total));
    tags.reserve(total);
    mesh_.points.reserve(total);
  };
  const auto check_block = [&](std::uint64_t n, std::uint64_t total, std::size_t at) {
    if (n > total - tags.size())
      fail(fmt::format("node blocks hold more nodes than the {} the $Nodes header declares", total), at);
  };
  std::uint64_t total = 0;
  if (!binary_) {
    const std::uint64_t blocks = text_count(8, "node blocks");
    total = text_count(8, "nodes");
    if (!v40_) {
      (void)tc_.integer();  // min and max node tags: not needed
      (void)tc_.integer();
    }
    start_nodes(total);
    for (std::uint64_t b = 0; b < blocks; ++b) {
      if (v40_) (void)tc_.integer();  // 4.0: the entity tag comes first
      const int dim = static_cast<int>(tc_.integer_in(0, 3, "entity dimension"));
      if (!v40_) (void)tc_.integer();  // entity tag
      const bool parametric = tc_.integer_in(0, 1, "parametric flag") == 1;
      const std::uint64_t n = text_count(8, "nodes in block");
      check_block(n, total, at_cursor);
      const int extra = parametric ? dim : 0;
      if (v40_) {  // each node's tag beside its coordinates
        for (std::uint64_t i = 0; i < n; ++i) {
          tags.push_back(positive_tag(tc_.integer(), "node tag"));
          const double x = tc_.real(), y = tc_.real(), z = tc_.real();
          mesh_.points.push_back({x, y, z});
          for (int k = 0; k < extra; ++k) (void)tc_.real();
        }
        continue;
      }
      const std::size_t first = tags.size();
      for (std::uint64_t i = 0; i < n; ++i) tags.push_back(positive_tag(tc_.integer(), "node tag"));
      for (std::uint64_t i = first; i < tags.size(); ++i) {
        const double x = tc_.real(), y = tc_.real(), z = tc_.real();
        mesh_.points.push_back({x, y, z});
        for (int k = 0; k < extra; ++k) (void)tc_.real();
      }
    }
  } else {
    ByteCursor bc = binary_block();
    const std::uint64_t sz = static_cast<std::uint64_t>(size_bytes_);
    const std::uint64_t blocks = size_value(bc);
    total = size_value(bc);
    if (!v40_) {
      (void)size_value(bc);
      (void)size_value(bc);
    }
    const std::uint64_t tag_bytes = v40_ ? 4 : sz;  // 4.0: int node tags
    bc.check_count(blocks, 12 + sz, "node blocks");
    bc.check_count(total, tag_bytes + 24, "nodes");
    start_nodes(total);
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::size_t at = bc.offset();
      const std::int32_t first_int = bc.read<std::int32_t>();
      const std::int32_t second_int = bc.read<std::int32_t>();
      const std::int32_t dim = v40_ ? second_int : first_int;  // 4.0: entity tag, then dimension
      const std::int32_t parametric = bc.read<std::int32_t>();
      const std::uint64_t n = size_value(bc);
      if (dim < 0 || dim > 3) fail(fmt::format("entity dimension {} out of range [0, 3]", dim), at);
      if (parametric != 0 && parametric != 1) fail(fmt::format("parametric flag {} is not 0 or 1", parametric), at);
      check_block(n, total, at);
      const int extra = parametric ? dim : 0;
      bc.check_count(n, tag_bytes + 8 * (3 + static_cast<std::uint64_t>(extra)), "nodes in block");
      if (v40_) {  // each node: int tag, then its coordinates
        for (std::uint64_t i = 0; i < n; ++i) {
          const std::size_t tat = bc.offset();
          tags.push_back(positive_tag(bc.read<std::int32_t>(), "node tag", tat));
          const double x = coordinate(bc), y = coordinate(bc), z = coordinate(bc);
          mesh_.points.push_back({x, y, z});
          (void)bc.bytes(8 * static_cast<std::size_t>(extra));
        }
        continue;
      }
      for (std::uint64_t i = 0; i < n; ++i) {
        const std::size_t tat = bc.offset();
        const std::uint64_t t = size_value(bc);
        if (t == 0 || t > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
          fail(fmt::format("node tag {} is not a positive tag", t), tat);
        tags.push_back(t);
      }
      for (std::uint64_t i = 0; i < n; ++i) {
        const double x = coordinate(bc), y = coordinate(bc), z = coordinate(bc);
        mesh_.points.push_back({x, y, z});
        (void)bc.bytes(8 * static_cast<std::size_t>(extra));
      }
    }
    tc_.seek(bc.offset());
  }
  if (tags.size() != total)
    fail(fmt::format("the $Nodes header declares {} nodes, its blocks hold {}", total, tags.size()));
  finish_nodes(tags);
}

void MshReader::read_elements_v4() {
  std::array<index_t, 27> nodes{};  // hex27 at most
  std::uint64_t done = 0, total = 0;
  if (!binary_) {
    const std::uint64_t blocks = text_count(8, "element blocks");
    total = text_count(4, "elements");
    if (!v40_) {
      (void)tc_.integer();  // min and max element tags: not needed
      (void)tc_.integer();
    }
    for (std::uint64_t b = 0; b < blocks; ++b) {
      std::int64_t entity = v40_ ? tc_.integer() : 0;  // 4.0: the entity tag comes first
      const int dim = static_cast<int>(tc_.integer_in(0, 3, "entity dimension"));
      if (!v40_) entity = tc_.integer();
      const std::int64_t type = tc_.integer();
      int nn = (type > 0 && type < 1000) ? msh::supported_type_nodes(static_cast<int>(type)) : 0;
      if (const auto ho = msh::high_order_type(type); ho && linearizer_.enabled()) nn = ho->nodes;
      if (nn == 0) {  // refused: the block's first element names it in the message
        const std::uint64_t count = text_count(0, "elements in block");
        std::int64_t first = 0;
        if (count > 0) {
          const std::string_view t = tc_.peek_token();
          (void)std::from_chars(t.data(), t.data() + t.size(), first);
        }
        (void)file_type_nodes(type, first, at_cursor);
      }
      const std::uint64_t n = text_count(2 * (1 + static_cast<std::uint64_t>(nn)), "elements in block");
      if (n > total - done)
        fail(fmt::format("element blocks hold more elements than the {} the $Elements header declares", total));
      for (std::uint64_t e = 0; e < n; ++e) {
        const std::int64_t tag = tc_.integer();
        for (int j = 0; j < nn; ++j) {
          const std::int64_t t = tc_.integer();
          if (t <= 0) fail(fmt::format("element {} refers to node {}, which is not a positive tag", tag, t));
          nodes[j] = node_index(static_cast<std::uint64_t>(t), tag, at_cursor);
        }
        add_cell(tag, static_cast<int>(type), std::span<const index_t>(nodes.data(), nn), entity, 0, dim, at_cursor);
      }
      done += n;
    }
  } else {
    ByteCursor bc = binary_block();
    const std::uint64_t sz = static_cast<std::uint64_t>(size_bytes_);
    const std::uint64_t blocks = size_value(bc);
    total = size_value(bc);
    if (!v40_) {
      (void)size_value(bc);
      (void)size_value(bc);
    }
    // 4.0: int element and node tags; 4.1: size_t.
    const auto tag_value = [&](ByteCursor& c) -> std::int64_t {
      if (v40_) return c.read<std::int32_t>();
      return static_cast<std::int64_t>(size_value(c));
    };
    const std::uint64_t tag_bytes = v40_ ? 4 : sz;
    bc.check_count(blocks, 12 + sz, "element blocks");
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::size_t at = bc.offset();
      const std::int32_t first_int = bc.read<std::int32_t>();
      const std::int32_t second_int = bc.read<std::int32_t>();
      const std::int32_t dim = v40_ ? second_int : first_int;  // 4.0: entity tag, then dimension
      const std::int32_t entity = v40_ ? first_int : second_int;
      const std::int32_t type = bc.read<std::int32_t>();
      const std::uint64_t n = size_value(bc);
      if (dim < 0 || dim > 3) fail(fmt::format("entity dimension {} out of range [0, 3]", dim), at);
      std::int64_t first_tag = 0;  // the block's first element names it in a message
      if (n > 0 && bc.remaining() >= tag_bytes) {
        ByteCursor peek = bc;
        first_tag = tag_value(peek);
      }
      const int nn = file_type_nodes(type, first_tag, at);
      if (n > total - done)
        fail(fmt::format("element blocks hold more elements than the {} the $Elements header declares", total), at);
      bc.check_count(n, tag_bytes * (1 + static_cast<std::uint64_t>(nn)), "elements in block");
      for (std::uint64_t e = 0; e < n; ++e) {
        const std::size_t eat = bc.offset();
        const std::int64_t tag = tag_value(bc);
        for (int j = 0; j < nn; ++j) {
          const std::int64_t t = tag_value(bc);
          if (t <= 0) fail(fmt::format("element {} refers to node {}, which is not a positive tag", tag, t), eat);
          nodes[j] = node_index(static_cast<std::uint64_t>(t), tag, eat);
        }
        add_cell(tag, type, std::span<const index_t>(nodes.data(), nn), entity, 0, dim, eat);
      }
      done += n;
    }
    tc_.seek(bc.offset());
  }
  if (done != total) fail(fmt::format("the $Elements header declares {} elements, its blocks hold {}", total, done));
}

// ---- $PhysicalNames and the data sections (same layout in 2.2 and 4.1) ------------------

// A string tag or physical name: the quoted text (quotes removed), or the bare token.
std::string unquoted(std::string_view line) {
  const std::size_t a = line.find('"'), b = line.rfind('"');
  if (a != std::string_view::npos && b > a) return std::string(line.substr(a + 1, b - a - 1));
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) line.remove_prefix(1);
  return std::string(line);
}

void MshReader::read_physical_names() {
  const std::uint64_t n = text_count(6, "physical names");
  for (std::uint64_t i = 0; i < n; ++i) {
    const int dim = static_cast<int>(tc_.integer_in(0, 3, "physical name dimension"));
    const std::int64_t tag = tc_.integer();
    mesh_.physical_names[{dim, tag}] = unquoted(tc_.rest_of_line());
  }
}

void MshReader::read_data(std::string_view section) {
  const bool on_nodes = section == "NodeData", per_node = section == "ElementNodeData";
  const std::uint64_t nstrings = text_count(2, "string tags");
  (void)tc_.rest_of_line();
  std::string name;
  for (std::uint64_t k = 0; k < nstrings; ++k) {
    std::string s = unquoted(tc_.rest_of_line());
    if (k == 0) name = std::move(s);
  }
  const std::uint64_t nreals = text_count(2, "real tags");
  for (std::uint64_t k = 0; k < nreals; ++k) (void)tc_.real();
  const std::uint64_t nints = text_count(2, "integer tags");
  if (nints < 3) fail(fmt::format("${} has {} integer tags; needs 3 (time step, components, entries)", section, nints));
  std::array<std::int64_t, 3> ints{};
  for (std::uint64_t k = 0; k < nints; ++k) {
    const std::int64_t v = tc_.integer();
    if (k < 3) ints[k] = v;
  }
  const std::int64_t components = ints[1], entries = ints[2];
  if (components < 1 || components > 1024)
    fail(fmt::format("${}: {} components per entry (expected 1 to 1024)", section, components));
  if (entries < 0) fail(fmt::format("${}: negative number of entries {}", section, entries));
  if (name.empty()) name = fmt::format("{}{}", section, on_nodes ? mesh_.point_data.size() : mesh_.cell_fields.size());
  const auto nc = static_cast<std::size_t>(components);
  const std::size_t min_entry = binary_ ? 4 + 8 * nc : 2 * (1 + nc);
  if (static_cast<std::uint64_t>(entries) > tc_.remaining() / min_entry)
    fail(fmt::format("${} declares {} entries, which cannot fit in the {} bytes that remain", section, entries,
                     tc_.remaining()));

  msh::NodeTagMap cells;  // element tag -> cell index
  if (!on_nodes && cells.build(element_tags_)) fail("an element tag is defined twice in $Elements");
  const std::size_t count = on_nodes ? mesh_.points.size() : mesh_.num_cells();
  std::vector<double> values;
  std::vector<double> entry;
  std::int64_t width = per_node ? -1 : 1;  // nodes per element of every entry; -1 not yet known
  bool uniform = true;
  ByteCursor bc(data_, name_, 0, swap_);
  if (binary_) bc = binary_block();
  for (std::int64_t e = 0; e < entries; ++e) {
    const std::size_t at = binary_ ? bc.offset() : tc_.offset();
    const std::int64_t tag = binary_ ? bc.read<std::int32_t>() : tc_.integer();
    std::int64_t nn = 1;
    if (per_node) {
      nn = binary_ ? bc.read<std::int32_t>() : tc_.integer();
      if (nn < 1 || nn > 1000) fail(fmt::format("${} entry {}: {} nodes per element", section, e, nn), binary_ ? at : at_cursor);
      if (width == -1) width = nn;
      uniform = uniform && nn == width;
    }
    const std::size_t n = nc * static_cast<std::size_t>(nn);
    if (binary_) bc.check_count(n, 8, "values");
    entry.resize(n);
    for (double& v : entry) v = binary_ ? bc.read<double>() : tc_.real();
    index_t i = invalid_index;
    if (tag > 0) i = on_nodes ? tags_.find(static_cast<std::uint64_t>(tag)) : cells.find(static_cast<std::uint64_t>(tag));
    if (i == invalid_index) {
      if (!on_nodes && dropped_points_ > 0 && tag > 0) continue;  // the entry of a dropped point element
      fail(fmt::format("${} entry {} refers to {} {}, which the mesh does not define", section, e,
                       on_nodes ? "node" : "element", tag), binary_ ? at : at_cursor);
    }
    if (!uniform) continue;
    if (values.empty()) values.assign(count * n, std::numeric_limits<double>::quiet_NaN());
    std::copy(entry.begin(), entry.end(), values.begin() + static_cast<std::ptrdiff_t>(i * n));
  }
  if (binary_) tc_.seek(bc.offset());
  if (!uniform) return;  // $ElementNodeData over cells of different node counts: dropped (above)
  const int comps = static_cast<int>(nc * static_cast<std::size_t>(width < 1 ? 1 : width));
  // Entities without an entry have no value: NaN (a view may cover only some of them).
  if (values.empty()) values.assign(count * static_cast<std::size_t>(comps), std::numeric_limits<double>::quiet_NaN());
  // One integral component per element (what nhmd writes for "origin" and other integer cell
  // data): back into cell_data, so an integer array survives a round trip as one.
  const auto integral = [](double v) { return v == std::floor(v) && std::fabs(v) < 9.0e15; };
  if (section == "ElementData" && comps == 1 && std::all_of(values.begin(), values.end(), integral)) {
    std::vector<std::int64_t> ints(values.begin(), values.end());
    mesh_.cell_fields.erase(name);
    mesh_.cell_data[name] = std::move(ints);
    return;
  }
  if (!on_nodes) mesh_.cell_data.erase(name);
  (on_nodes ? mesh_.point_data : mesh_.cell_fields)[name] = DataArray{comps, std::move(values)};
}

MeshArrays MshReader::read(ReadReport* report) {
  if (tc_.at_end()) fail("empty file: expected $MeshFormat");
  const std::string_view first = tc_.token();
  if (first == "$NOD" || first == "$ELM")
    fail("MSH 1 file ($NOD/$ELM sections, no $MeshFormat): nhmd reads MSH 2.2, 4.0 and 4.1; re-save it as 2.2 "
         "or 4.1 with Gmsh (gmsh FILE -save -format msh41 -o NEW.msh)");
  if (first != "$MeshFormat") fail("not a Gmsh MSH file: expected $MeshFormat first");
  read_format();
  while (!tc_.at_end()) {
    const std::string_view t = tc_.token();
    if (t.size() < 2 || t[0] != '$') fail(fmt::format("expected a section header ($Name), found '{}'", shown(t)));
    const std::string_view section = t.substr(1);
    if (section.starts_with("End")) fail(fmt::format("'{}' without its opening section", shown(t)));
    if (section == "MeshFormat") fail("second $MeshFormat section");
    if (section == "Nodes") {
      if (have_nodes_) fail("second $Nodes section");
      if (major_ == 2) read_nodes_v2();
      else read_nodes_v4();
      expect_end(section);
    } else if (section == "Elements") {
      if (have_elements_) fail("second $Elements section");
      if (!have_nodes_) fail("$Elements before $Nodes");
      if (major_ == 2) read_elements_v2();
      else read_elements_v4();
      have_elements_ = true;
      expect_end(section);
    } else if (section == "Entities" && major_ == 4) {
      if (have_entities_) fail("second $Entities section");
      read_entities_v4();
      expect_end(section);
    } else if (section == "PhysicalNames") {
      read_physical_names();
      expect_end(section);
    } else if (section == "NodeData" || section == "ElementData" || section == "ElementNodeData") {
      if (!have_elements_) fail(fmt::format("${} before $Nodes and $Elements", section));
      read_data(section);
      expect_end(section);
    } else {
      skip_section(section);
    }
  }
  if (major_ == 4) {
    for (std::size_t c = 0; c < physical_.size(); ++c) {
      auto it = entity_physical_.find({entity_dim_[c], geometrical_[c]});
      physical_[c] = it == entity_physical_.end() ? 0 : it->second;
    }
  }
  mesh_.file_ids.format = "Gmsh MSH";
  mesh_.file_ids.cells_are = "Gmsh element tags";
  mesh_.file_ids.nodes_are = "Gmsh node tags";
  mesh_.file_ids.cells = Numbering::from_ids("element", std::vector<std::int64_t>(element_tags_.begin(), element_tags_.end()));
  mesh_.cell_data["gmsh:geometrical"] = std::move(geometrical_);
  mesh_.cell_data["gmsh:physical"] = std::move(physical_);
  const ReadReport r = linearizer_.finish(mesh_);  // after $NodeData: it is indexed by file node
  if (report != nullptr) *report = r;
  return std::move(mesh_);
}

}  // namespace

MeshArrays parse_msh(std::string_view data, const std::string& name, const ReadOptions& options, ReadReport* report) {
  return MshReader(data, name, options).read(report);
}

}  // namespace nhmd::io
