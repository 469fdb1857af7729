#include "io/vtk_xml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>

#include "mesh/error.hpp"

namespace nhmd::io {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':';
}

}  // namespace

const std::string* XmlTag::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

std::uint64_t XmlScanner::line_of(std::size_t offset) const {
  offset = std::min(offset, data_.size());
  return 1 + static_cast<std::uint64_t>(std::count(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

void XmlScanner::fail(std::size_t offset, const std::string& message) const {
  throw InputError(at_line(file_, line_of(offset)) + message);
}

bool XmlScanner::next(XmlTag& tag) {
  for (;;) {
    const std::size_t lt = data_.find('<', pos_);
    if (lt == std::string_view::npos) {
      pos_ = data_.size();
      return false;
    }
    const std::string_view rest = data_.substr(lt);
    auto skip_to = [&](std::string_view close, std::string_view what) {
      const std::size_t e = data_.find(close, lt + 2);
      if (e == std::string_view::npos) fail(lt, fmt::format("unterminated {}", what));
      pos_ = e + close.size();
    };
    if (rest.starts_with("<!--")) { skip_to("-->", "comment"); continue; }
    if (rest.starts_with("<![CDATA[")) { skip_to("]]>", "CDATA section"); continue; }
    if (rest.starts_with("<?")) { skip_to("?>", "processing instruction"); continue; }
    if (rest.starts_with("<!")) { skip_to(">", "declaration"); continue; }

    tag = XmlTag{};
    tag.begin = lt;
    std::size_t p = lt + 1;
    if (p < data_.size() && data_[p] == '/') {
      tag.closing = true;
      ++p;
    }
    const std::size_t nb = p;
    while (p < data_.size() && is_name_char(data_[p])) ++p;
    if (p == nb) fail(lt, "malformed tag (no element name after '<')");
    tag.name = data_.substr(nb, p - nb);
    for (;;) {
      while (p < data_.size() && is_space(data_[p])) ++p;
      if (p >= data_.size()) fail(lt, fmt::format("unterminated tag <{}", tag.name));
      if (data_[p] == '>') { ++p; break; }
      if (data_[p] == '/' && p + 1 < data_.size() && data_[p + 1] == '>') {
        if (tag.closing) fail(lt, "malformed closing tag");
        tag.self_closing = true;
        p += 2;
        break;
      }
      if (tag.closing) fail(p, fmt::format("unexpected text in closing tag </{}>", tag.name));
      const std::size_t ab = p;
      while (p < data_.size() && is_name_char(data_[p])) ++p;
      if (p == ab) fail(p, fmt::format("malformed attribute in <{}>", tag.name));
      const std::string_view key = data_.substr(ab, p - ab);
      while (p < data_.size() && is_space(data_[p])) ++p;
      if (p >= data_.size() || data_[p] != '=') fail(p, fmt::format("attribute '{}' of <{}> has no value", key, tag.name));
      ++p;
      while (p < data_.size() && is_space(data_[p])) ++p;
      if (p >= data_.size() || (data_[p] != '"' && data_[p] != '\''))
        fail(p, fmt::format("attribute '{}' of <{}>: value must be quoted", key, tag.name));
      const char q = data_[p++];
      const std::size_t ve = data_.find(q, p);
      if (ve == std::string_view::npos) fail(p, fmt::format("attribute '{}' of <{}>: unterminated value", key, tag.name));
      const std::string_view raw = data_.substr(p, ve - p);
      if (raw.find('<') != std::string_view::npos) fail(p, fmt::format("attribute '{}' of <{}>: '<' in value", key, tag.name));
      std::string value;
      for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] != '&') { value += raw[i]; continue; }
        const std::size_t semi = raw.find(';', i);
        if (semi == std::string_view::npos) fail(p + i, "unterminated entity in attribute value");
        const std::string_view ent = raw.substr(i + 1, semi - i - 1);
        if (ent == "lt") value += '<';
        else if (ent == "gt") value += '>';
        else if (ent == "amp") value += '&';
        else if (ent == "quot") value += '"';
        else if (ent == "apos") value += '\'';
        else if (ent.size() > 1 && ent[0] == '#') {
          unsigned code = 0;
          const bool hex = ent[1] == 'x' || ent[1] == 'X';
          const auto digits = ent.substr(hex ? 2 : 1);
          auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), code, hex ? 16 : 10);
          if (ec != std::errc() || ptr != digits.data() + digits.size() || code == 0 || code > 0x7f)
            fail(p + i, fmt::format("unsupported character reference '&{};'", ent));
          value += static_cast<char>(code);
        } else {
          fail(p + i, fmt::format("unknown entity '&{};'", ent));
        }
        i = semi;
      }
      tag.attributes.emplace_back(key, std::move(value));
      p = ve + 1;
      if (p < data_.size() && !is_space(data_[p]) && data_[p] != '>' && data_[p] != '/')
        fail(p, fmt::format("attributes of <{}> must be separated by blanks", tag.name));
    }
    tag.end = p;
    pos_ = p;
    return true;
  }
}

std::string xml_escape(std::string_view s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&apos;"; break;
      default: r += c;
    }
  }
  return r;
}

}  // namespace nhmd::io
