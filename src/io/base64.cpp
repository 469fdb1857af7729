#include "io/base64.hpp"

#include <fmt/format.h>

#include "mesh/error.hpp"

namespace nhmd::io {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

std::string base64_encode(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const auto b0 = static_cast<unsigned char>(bytes[i]), b1 = static_cast<unsigned char>(bytes[i + 1]),
               b2 = static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[b0 >> 2];
    out += kAlphabet[((b0 & 3) << 4) | (b1 >> 4)];
    out += kAlphabet[((b1 & 15) << 2) | (b2 >> 6)];
    out += kAlphabet[b2 & 63];
  }
  if (i < bytes.size()) {
    const auto b0 = static_cast<unsigned char>(bytes[i]);
    const unsigned b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0u;
    out += kAlphabet[b0 >> 2];
    out += kAlphabet[((b0 & 3) << 4) | (b1 >> 4)];
    out += i + 1 < bytes.size() ? kAlphabet[(b1 & 15) << 2] : '=';
    out += '=';
  }
  return out;
}

bool Base64Reader::decode_group() {
  int v[4];
  int n = 0;       // characters collected
  int pads = 0;
  std::size_t group_start = pos_;
  while (n < 4) {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    if (pos_ >= text_.size()) {
      if (n == 0) return false;
      throw InputError(at_byte(file_, file_offset_ + group_start) + "base64 text ends inside a 4-character group");
    }
    const char c = text_[pos_];
    if (c == '=') {
      if (n < 2) throw InputError(at_byte(file_, file_offset_ + pos_) + "misplaced '=' in base64 text");
      v[n++] = 0;
      ++pads;
    } else {
      const int s = sextet(c);
      if (s < 0 || pads > 0)
        throw InputError(at_byte(file_, file_offset_ + pos_) +
                         fmt::format("invalid character '{}' in base64 text", s < 0 ? std::string(1, c) : "after '='"));
      v[n++] = s;
    }
    ++pos_;
  }
  const unsigned word = (static_cast<unsigned>(v[0]) << 18) | (static_cast<unsigned>(v[1]) << 12) |
                        (static_cast<unsigned>(v[2]) << 6) | static_cast<unsigned>(v[3]);
  buffered_ = static_cast<std::size_t>(3 - pads);
  // Keep the group's bytes at the end of buf_ so that buf_[3 - buffered_] is the next one.
  unsigned char bytes[3] = {static_cast<unsigned char>(word >> 16), static_cast<unsigned char>(word >> 8),
                            static_cast<unsigned char>(word)};
  for (std::size_t k = 0; k < buffered_; ++k) buf_[3 - buffered_ + k] = bytes[k];
  return true;
}

void Base64Reader::read(std::size_t n, std::string& out) {
  if (n > max_decoded())
    throw InputError(at_byte(file_, file_offset()) +
                     fmt::format("base64 data too short: {} bytes needed, at most {} remain", n, max_decoded()));
  out.reserve(out.size() + n);
  while (n > 0) {
    if (buffered_ == 0 && !decode_group())
      throw InputError(at_byte(file_, file_offset()) + fmt::format("base64 data ends {} bytes early", n));
    while (buffered_ > 0 && n > 0) {
      out += static_cast<char>(buf_[3 - buffered_]);
      --buffered_;
      --n;
    }
  }
}

}  // namespace nhmd::io
