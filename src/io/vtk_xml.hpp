// A small XML tag scanner for VTK XML files (.vtu): enough XML for what VTK writes (tags,
// attributes, comments, processing instructions, text); no DTDs, no namespaces. It walks the
// tags in order and leaves element text to the caller (VTK data arrays are text or raw bytes).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace nhmd::io {

struct XmlTag {
  std::string_view name;
  bool closing = false;       // </name>
  bool self_closing = false;  // <name ... />
  std::vector<std::pair<std::string_view, std::string>> attributes;  // values entity-decoded
  std::size_t begin = 0;      // offset of '<'
  std::size_t end = 0;        // offset just after '>'
  /// The value of attribute `key`, or nullptr.
  [[nodiscard]] const std::string* attribute(std::string_view key) const;
};

class XmlScanner {
 public:
  XmlScanner(std::string_view data, std::string file) : data_(data), file_(std::move(file)) {}

  /// Reads the next tag at or after position(), skipping text, comments, <?...?> and <!...>.
  /// Returns false at the end of the data. Malformed markup throws InputError with file:line.
  bool next(XmlTag& tag);
  [[nodiscard]] std::size_t position() const { return pos_; }
  void seek(std::size_t offset) { pos_ = offset; }
  /// 1-based line of a byte offset (counts newlines; linear, for messages only).
  [[nodiscard]] std::uint64_t line_of(std::size_t offset) const;
  [[noreturn]] void fail(std::size_t offset, const std::string& message) const;

 private:
  std::string_view data_;
  std::string file_;
  std::size_t pos_ = 0;
};

/// Escapes &, <, >, " and ' for an attribute value.
[[nodiscard]] std::string xml_escape(std::string_view s);

}  // namespace nhmd::io
