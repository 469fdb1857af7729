// The working state of the volume front (front.hpp), shared by its steps: front_sides.cpp
// (step 1, the side faces) and front_pockets.cpp (steps 2 and 3, the pockets). Internal to
// src/insert.
#pragma once
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "insert/context.hpp"
#include "insert/filler_guard.hpp"
#include "insert/front.hpp"
#include "insert/polygon_surface.hpp"

namespace nhmd::insert::detail {

/// S''' as a polygon surface of its own (local node ids), for closest nodes and shortest paths;
/// general over the given faces (part 3's cut S''' fits).
struct S3Surface {
  PolygonSurface surface;
  std::vector<WorkNode> work;           // local id -> work node
  std::map<WorkNode, index_t> local;    // work node -> local id
  /// Per directed S''' edge (local ids, as in its face), the S''' face that has it.
  std::map<std::pair<index_t, index_t>, std::size_t> face_of_edge;
};

/// The side faces of one S'' edge (step 1), oriented for the pocket of the S'' face in which
/// the edge runs from p to q: (p, q, m(q), m(p)) for a quad, a fan otherwise.
struct SideFaces {
  WorkNode p, q;
  std::vector<index_t> path;      // local S''' ids from m(p) to m(q)
  std::vector<FrontFace> faces;
  bool ok = true;                 // every face passed the guard
  std::vector<FillerGuard::Handle> handles;  // of the faces in the guard (when ok)
};

class FrontBuilder {
 public:
  FrontBuilder(InsertionContext& ctx, const std::vector<FrontFace>& s2, const std::vector<FrontFace>& s3,
               bool paper_only, bool split_pockets, bool merge_pockets, VolumeConnection& out);
  void run();

 private:
  // Step 1 (front_sides.cpp).
  void map_nodes();
  void make_sides();
  [[nodiscard]] std::vector<FrontFace> fan(WorkNode p, WorkNode q, const std::vector<index_t>& path,
                                           std::size_t split) const;
  [[nodiscard]] bool try_sides(SideFaces& s, const std::vector<FrontFace>& faces);
  void build_side(SideFaces& s, bool split_quad);
  void remap_nodes();
  /// The side faces of S'' edge p -> q, oriented for the face in which it runs p -> q, and the
  /// S''' walk m(p) .. m(q) (local ids).
  [[nodiscard]] std::pair<std::vector<FrontFace>, std::vector<index_t>> side(WorkNode p, WorkNode q) const;
  // Steps 2 and 3 (front_pockets.cpp).
  /// How a pocket was filled: not, by one cell, by the star from the kernel point (the
  /// paper's), or (remedies) the star from a pocket node or from another point, or cell by cell
  /// by a local front (front_fill.cpp).
  enum class Filled : std::uint8_t { no, cell, star, node_star, other_point, split };
  struct Pocket {  // step 2, per S'' face
    Filled how = Filled::no;
    std::vector<FrontFace> faces;            // outward
    std::vector<FillerGuard::Handle> cells;  // its cells in the guard
    std::vector<std::size_t> region;         // the S''' faces it encloses
    std::string why;                         // why not, when not
    /// Beyond the paper (remedy_merge): the S'' faces filled as one pocket with this one (its
    /// lead, which holds the cells and the region); the others point to the lead.
    std::vector<std::size_t> group;
    std::size_t lead = static_cast<std::size_t>(-1);
  };
  void fill_s2_pockets();
  /// The pocket over the S'' faces `group` (one face: the paper's; more: remedy_merge, the
  /// edges two of them share have no side faces), recorded at group[0].
  [[nodiscard]] bool fill_s2_pocket(const std::vector<std::size_t>& group);
  /// Beyond the paper (remedy_merge): failed S'' faces joined across their failed edges, then
  /// with their neighbours, each group filled as one pocket.
  void merge_failed_pockets(const std::map<std::pair<WorkNode, WorkNode>, std::vector<std::size_t>>& faces_at);
  void withdraw(std::size_t index);
  [[nodiscard]] bool split_side_quad(SideFaces& s);
  void fill_s3_pockets();
  /// Fills a closed pocket (faces outward): how, or Filled::no and why not.
  [[nodiscard]] Filled fill(const std::vector<FrontFace>& pocket, std::string& why);
  void count(Filled how);
  /// The pocket (faces outward) filled cell by cell by a local advancing front (front_fill.cpp,
  /// remedy_split); false, with nothing left in the guard, where it stalls.
  [[nodiscard]] bool fill_by_front(const std::vector<FrontFace>& pocket);
  void compact_added_points();
  [[nodiscard]] bool accept_all(const std::vector<FillerCell>& cells);
  /// Records a failure at `where` (an S'' face; for a void of step 3, an S''' face of it); the
  /// stuck nodes are where's target nodes, or with whole_pocket every target node of the pocket.
  void fail(const FrontFace& where, const std::vector<FrontFace>& pocket, const std::string& why,
            bool whole_pocket = false);
  [[nodiscard]] std::string describe(const FrontFace& f) const;

  InsertionContext& ctx_;
  const std::vector<FrontFace>& s2_;
  const std::vector<FrontFace>& s3_;
  bool paper_only_;
  bool split_;  // the local front for pockets no star fills (front_fill.cpp)
  bool merge_;  // failed pockets filled with their neighbours (remedy_merge)
  VolumeConnection& out_;
  FillerGuard guard_;
  S3Surface s3s_;
  std::map<WorkNode, index_t> m_;  // S'' node -> closest S''' node (local id)
  std::map<std::pair<WorkNode, WorkNode>, SideFaces> sides_;  // key (min, max)
  std::vector<char> s3_claimed_;   // per S''' face: in a pocket of step 2
  std::vector<FillerGuard::Handle> cells_;  // accepted 3D cells, in order
  std::vector<Pocket> pockets_;            // per S'' face
};

}  // namespace nhmd::insert::detail
