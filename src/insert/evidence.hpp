// Evidence of a failed connection: the first few violations in words (capped, with the count),
// and the target nodes blamed for them, where the hole may grow (make_room).
#pragma once
#include <fmt/format.h>

#include <set>
#include <span>
#include <string>
#include <vector>

#include "insert/context.hpp"
#include "insert/ids.hpp"

namespace nhmd::insert {

class Evidence {
 public:
  static constexpr std::size_t kMaxLines = 40;
  Evidence(const InsertionContext& ctx, std::vector<std::string>& out) : ctx_(ctx), out_(out) {}
  template <class... A>
  void add(fmt::format_string<A...> f, A&&... a) {
    ++count_;
    if (out_.size() < kMaxLines) out_.push_back(fmt::format(f, std::forward<A>(a)...));
  }
  /// Appends "... N violations in all" when lines were left out.
  void close() {
    if (count_ > out_.size()) out_.push_back(fmt::format("... {} violations in all", count_));
  }
  /// Names a target node where the connection failed (a tool node or added point is ignored).
  void blame(WorkNode w) {
    if (ctx_.work.is_target(w)) stuck_.insert(ctx_.work.target_id(w));
  }
  /// The same for raw work values (a geo::IdSimplex's ids).
  void blame_raw(std::span<const index_t> raw) {
    for (index_t r : raw) blame(ctx_.work.from_raw(r));
  }
  /// The blamed target nodes, ascending.
  [[nodiscard]] std::vector<index_t> stuck() const { return {stuck_.begin(), stuck_.end()}; }
  [[nodiscard]] std::size_t count() const { return count_; }

 private:
  const InsertionContext& ctx_;
  std::vector<std::string>& out_;
  std::size_t count_ = 0;
  std::set<index_t> stuck_;
};

}  // namespace nhmd::insert
