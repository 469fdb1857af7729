// Base64 (RFC 4648, standard alphabet) for VTU binary data. The decoder is a stream: it skips
// whitespace and accepts '=' padding in the middle, because VTK writers encode a block's header
// and its data as separate base64 runs (each padded) that follow each other in one text.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace nhmd::io {

/// Encodes `bytes` in one base64 run (padded at the end only).
[[nodiscard]] std::string base64_encode(std::string_view bytes);

/// Decodes base64 text on demand. Errors (bad character, text ending too early) throw InputError
/// naming `file` and the byte offset in the file (`file_offset` is where `text` starts in it).
class Base64Reader {
 public:
  Base64Reader(std::string_view text, std::string file, std::size_t file_offset)
      : text_(text), file_(std::move(file)), file_offset_(file_offset) {}

  /// Appends the next `n` decoded bytes to `out`. Check `n` against max_decoded() before
  /// calling with a count read from a file.
  void read(std::size_t n, std::string& out);
  /// Upper bound on the bytes still decodable (3 per 4 remaining characters, plus what is
  /// buffered); used to reject declared sizes that the text cannot hold.
  [[nodiscard]] std::size_t max_decoded() const { return (text_.size() - pos_) / 4 * 3 + 3 + buffered_; }
  /// Offset in the file of the next undecoded character.
  [[nodiscard]] std::size_t file_offset() const { return file_offset_ + pos_; }

 private:
  bool decode_group();  // decodes the next 4-character group into buf_; false at end of text
  std::string_view text_;
  std::string file_;
  std::size_t file_offset_ = 0;
  std::size_t pos_ = 0;
  unsigned char buf_[3] = {0, 0, 0};
  std::size_t buffered_ = 0;  // bytes of buf_ not yet handed out (they are the last ones)
};

}  // namespace nhmd::io
