// Helpers every reader and writer shares: whole-file reading, bounds-checked text and binary
// cursors that report file:line or byte offsets, and atomic output (temp file + rename).
#pragma once
#include <cstdint>
#include <cstring>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>

#include "mesh/error.hpp"

namespace nhmd::io {

/// Reads a whole file into memory; throws InputError if it cannot be opened.
[[nodiscard]] std::string read_file_bytes(const std::string& path);

/// Writes `path` through `write` into a temporary file in the same folder, then renames it.
/// If `write` throws, the temporary is removed and nothing is left at `path`.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);
/// The same for writers that need a path (libraries that open the file themselves: Exodus,
/// CGNS): `write` gets a temporary path beside `path`, renamed to `path` once it returns; if it
/// throws, the temporary file is removed and nothing is left at `path`.
void write_path_atomically(const std::string& path, const std::function<void(const std::string&)>& write);

/// The whole token `t` as an integer or a finite number (an optional leading '+'), as the text
/// readers take them; false with the reason in `error` ("expected an integer, found 'x'", ...).
[[nodiscard]] bool parse_integer(std::string_view t, std::int64_t& v, std::string& error);
[[nodiscard]] bool parse_real(std::string_view t, double& v, std::string& error);

/// Lower-cased extension without the dot ("vtk", "msh", ...); "" if none.
[[nodiscard]] std::string extension_of(const std::string& path);

/// A cursor over text: whitespace-separated tokens (spaces, tabs, CR, LF), with line numbers.
class TextCursor {
 public:
  TextCursor(std::string_view text, std::string file, std::size_t offset = 0);

  [[nodiscard]] bool at_end();                 // true if only whitespace remains
  [[nodiscard]] std::string_view token();      // next token; InputError at end of file
  [[nodiscard]] std::string_view peek_token(); // next token without consuming ("" at end)
  /// The rest of the current line (without CR/LF and trailing blanks); moves to the next line.
  [[nodiscard]] std::string_view rest_of_line();
  /// Skips to the start of the next line.
  void skip_line();
  [[nodiscard]] std::int64_t integer();        // InputError unless a whole integer token
  [[nodiscard]] double real();                 // InputError unless a finite number
  /// An integer in [lo, hi]; `what` names it in the error.
  [[nodiscard]] std::int64_t integer_in(std::int64_t lo, std::int64_t hi, std::string_view what);
  void expect(std::string_view keyword);       // InputError unless the next token equals keyword

  [[nodiscard]] std::uint64_t line() const { return line_; }
  [[nodiscard]] std::size_t offset() const { return pos_; }
  [[nodiscard]] std::size_t remaining() const { return text_.size() - pos_; }
  [[nodiscard]] std::string_view text() const { return text_; }
  void seek(std::size_t offset);               // recounts nothing: for binary blocks in text files
  [[nodiscard]] const std::string& file() const { return file_; }
  [[noreturn]] void fail(std::string_view message) const;

 private:
  void skip_space();
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  std::uint64_t line_ = 1;
};

/// A cursor over binary data with bounds checks and optional byte swapping.
class ByteCursor {
 public:
  ByteCursor(std::string_view data, std::string file, std::size_t offset = 0, bool swap = false)
      : data_(data), file_(std::move(file)), pos_(offset), swap_(swap) {}

  template <class T>
  [[nodiscard]] T read() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T), "value");
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    if (swap_ && sizeof(T) > 1) {
      unsigned char* b = reinterpret_cast<unsigned char*>(&v);
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    }
    return v;
  }
  [[nodiscard]] std::string_view bytes(std::size_t n);
  /// InputError unless `count` items of at least `bytes_each` bytes fit in what remains: call it
  /// before allocating anything from a count read from a file.
  void check_count(std::uint64_t count, std::uint64_t bytes_each, std::string_view what) const;
  void need(std::size_t n, std::string_view what) const;
  [[nodiscard]] std::size_t offset() const { return pos_; }
  /// 0 when the cursor stands at or past the end (a header that ends without its newline
  /// leaves the data offset one past the end; found by fuzz/surface_fuzzer).
  [[nodiscard]] std::size_t remaining() const { return pos_ < data_.size() ? data_.size() - pos_ : 0; }
  void seek(std::size_t offset) { pos_ = offset; }
  [[noreturn]] void fail(std::string_view message) const;

 private:
  std::string_view data_;
  std::string file_;
  std::size_t pos_ = 0;
  bool swap_ = false;
};

/// Shortest decimal form that reads back to the same double ("%.17g" is not needed: uses fmt).
[[nodiscard]] std::string format_double(double v);

}  // namespace nhmd::io
