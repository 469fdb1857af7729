#include "io/file_util.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace nhmd::io {

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open file for reading", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: read error", path));
  return std::move(ss).str();
}

void write_path_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path tmp = target;
  tmp += fmt::format(".nhmd-tmp-{}", static_cast<long>(::getpid()));
  try {
    write(tmp.string());
    fs::rename(tmp, target);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  write_path_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(fmt::format("{}: cannot open file for writing", path));
    write(out);
    out.flush();
    if (!out) throw InputError(fmt::format("{}: write error", path));
  });
}

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

TextCursor::TextCursor(std::string_view text, std::string file, std::size_t offset)
    : text_(text), file_(std::move(file)), pos_(offset) {
  line_ = 1 + static_cast<std::uint64_t>(std::count(text_.begin(), text_.begin() + std::min(offset, text_.size()), '\n'));
}

void TextCursor::fail(std::string_view message) const { throw InputError(at_line(file_, line_) + std::string(message)); }

void TextCursor::skip_space() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == '\n') ++line_;
    else if (c != ' ' && c != '\t' && c != '\r' && c != '\f' && c != '\v') break;
    ++pos_;
  }
}

bool TextCursor::at_end() {
  skip_space();
  return pos_ >= text_.size();
}

std::string_view TextCursor::token() {
  skip_space();
  if (pos_ >= text_.size()) fail("unexpected end of file");
  std::size_t b = pos_;
  while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  return text_.substr(b, pos_ - b);
}

std::string_view TextCursor::peek_token() {
  auto save_pos = pos_;
  auto save_line = line_;
  skip_space();
  std::string_view t;
  if (pos_ < text_.size()) t = token();
  pos_ = save_pos;
  line_ = save_line;
  return t;
}

std::string_view TextCursor::rest_of_line() {
  std::size_t b = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::size_t e = pos_;
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
  while (e > b && (text_[e - 1] == '\r' || text_[e - 1] == ' ' || text_[e - 1] == '\t')) --e;
  while (b < e && (text_[b] == ' ' || text_[b] == '\t')) ++b;
  return text_.substr(b, e - b);
}

void TextCursor::skip_line() { (void)rest_of_line(); }

bool parse_integer(std::string_view t, std::int64_t& v, std::string& error) {
  v = 0;
  const char* b = t.data();
  if (!t.empty() && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size()) {
    error = fmt::format("expected an integer, found '{}'", t);
    return false;
  }
  return true;
}

bool parse_real(std::string_view t, double& v, std::string& error) {
  v = 0;
  const char* b = t.data();
  if (!t.empty() && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range)
    error = fmt::format("number out of range: '{}'", t);
  else if (ec != std::errc() || p != t.data() + t.size())
    error = fmt::format("expected a number, found '{}'", t);
  else if (!std::isfinite(v))
    error = fmt::format("coordinate is not finite: '{}'", t);
  else
    return true;
  return false;
}

std::int64_t TextCursor::integer() {
  std::int64_t v = 0;
  if (std::string error; !parse_integer(token(), v, error)) fail(error);
  return v;
}

double TextCursor::real() {
  double v = 0;
  if (std::string error; !parse_real(token(), v, error)) fail(error);
  return v;
}

std::int64_t TextCursor::integer_in(std::int64_t lo, std::int64_t hi, std::string_view what) {
  std::int64_t v = integer();
  if (v < lo || v > hi) fail(fmt::format("{} {} out of range [{}, {}]", what, v, lo, hi));
  return v;
}

void TextCursor::expect(std::string_view keyword) {
  std::string_view t = token();
  if (t != keyword) fail(fmt::format("expected '{}', found '{}'", keyword, t));
}

void TextCursor::seek(std::size_t offset) {
  if (offset > text_.size()) fail("seek past end of file");
  line_ += static_cast<std::uint64_t>(std::count(text_.begin() + std::min(pos_, offset), text_.begin() + std::max(pos_, offset), '\n')) *
           (offset >= pos_ ? 1 : 0);
  pos_ = offset;
}

std::string_view ByteCursor::bytes(std::size_t n) {
  need(n, "data block");
  auto s = data_.substr(pos_, n);
  pos_ += n;
  return s;
}

void ByteCursor::need(std::size_t n, std::string_view what) const {
  if (n > remaining()) fail(fmt::format("truncated {}: needs {} bytes, {} remain", what, n, remaining()));
}

void ByteCursor::check_count(std::uint64_t count, std::uint64_t bytes_each, std::string_view what) const {
  const std::uint64_t rem = remaining();
  if (bytes_each != 0 && count > rem / bytes_each)
    fail(fmt::format("declared {} {} cannot fit in the {} bytes that remain", count, what, rem));
}

void ByteCursor::fail(std::string_view message) const { throw InputError(at_byte(file_, pos_) + std::string(message)); }

std::string format_double(double v) { return fmt::format("{}", v); }

}  // namespace nhmd::io
