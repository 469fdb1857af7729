// Index types of nhmd: one strong id per entity kind, 32-bit by default (NHMD_INDEX64 for 64).
// Raw index_t is used inside the NHMD arrays (CI, CJ, CK); the public queries speak in ids.
#pragma once
#include <cstdint>
#include <functional>
#include <limits>

namespace nhmd {

#if defined(NHMD_INDEX64)
using index_t = std::uint64_t;
#else
using index_t = std::uint32_t;
#endif
inline constexpr index_t invalid_index = std::numeric_limits<index_t>::max();

/// A strong id: an index_t that cannot be mixed with ids of another kind.
template <class Tag>
struct Id {
  index_t value = invalid_index;
  constexpr Id() = default;
  constexpr explicit Id(index_t v) : value(v) {}
  [[nodiscard]] constexpr bool valid() const { return value != invalid_index; }
  friend constexpr bool operator==(Id, Id) = default;
  friend constexpr auto operator<=>(Id, Id) = default;
};

struct NodeTag {};
struct CellTag {};
using NodeId = Id<NodeTag>;
using CellId = Id<CellTag>;

/// Edges and faces have no storage of their own (paper section 2): a global id is the parent
/// cell and the local index of the edge/face in that cell's descriptor table.
struct EdgeId {
  CellId cell;
  std::uint8_t local = 0;
  friend constexpr bool operator==(EdgeId, EdgeId) = default;
  friend constexpr auto operator<=>(EdgeId, EdgeId) = default;
};
struct FaceId {
  CellId cell;
  std::uint8_t local = 0;
  friend constexpr bool operator==(FaceId, FaceId) = default;
  friend constexpr auto operator<=>(FaceId, FaceId) = default;
};

}  // namespace nhmd

template <class Tag>
struct std::hash<nhmd::Id<Tag>> {
  std::size_t operator()(nhmd::Id<Tag> id) const noexcept { return std::hash<nhmd::index_t>{}(id.value); }
};
