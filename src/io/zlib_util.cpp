#include "io/zlib_util.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "mesh/error.hpp"

namespace nhmd::io {

void zlib_inflate_exact(std::string_view in, std::size_t expected_size, std::string& out, const std::string& where) {
  if (expected_size > zlib_max_ratio * in.size() + 64)
    throw InputError(where + fmt::format("compressed block of {} bytes cannot inflate to the {} bytes its header states",
                                         in.size(), expected_size));
  if (in.size() > std::numeric_limits<uInt>::max() || expected_size > std::numeric_limits<uInt>::max())
    throw InputError(where + "compressed block too large");
  const std::size_t start = out.size();
  out.resize(start + expected_size);
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) throw InputError(where + "zlib initialisation failed");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  zs.avail_in = static_cast<uInt>(in.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data() + start);
  zs.avail_out = static_cast<uInt>(expected_size);
  int rc = inflate(&zs, Z_FINISH);
  const std::size_t produced = expected_size - zs.avail_out;
  // Output full but no stream end yet: one more byte of room tells a stream that holds more
  // than it should from one whose end marker had not been read yet.
  if (rc != Z_STREAM_END && zs.avail_out == 0) {
    unsigned char probe = 0;
    zs.next_out = &probe;
    zs.avail_out = 1;
    rc = inflate(&zs, Z_FINISH);
    if (zs.avail_out == 0) {
      inflateEnd(&zs);
      out.resize(start);
      throw InputError(where + fmt::format("compressed block inflates to more than the {} bytes its header states",
                                           expected_size));
    }
  }
  const char* msg = zs.msg;
  inflateEnd(&zs);
  if (rc != Z_STREAM_END) {
    out.resize(start);
    if (rc == Z_BUF_ERROR || (rc == Z_OK && produced < expected_size))
      throw InputError(where + fmt::format("compressed block is truncated: inflated {} of {} bytes", produced, expected_size));
    throw InputError(where + fmt::format("corrupt zlib data ({})", msg != nullptr ? msg : zError(rc)));
  }
  if (produced != expected_size) {
    out.resize(start);
    throw InputError(where + fmt::format("compressed block inflates to {} bytes, its header states {}", produced,
                                         expected_size));
  }
}

std::string gunzip(std::string_view in, const std::string& name, std::size_t max_ratio) {
  const std::size_t limit = max_ratio * in.size() + 65536;
  std::string out;
  std::size_t pos = 0;  // start of the current member in `in`
  const auto is_member = [&](std::size_t at) {
    return in.size() - at >= 2 && static_cast<unsigned char>(in[at]) == 0x1f && static_cast<unsigned char>(in[at + 1]) == 0x8b;
  };
  if (!is_member(0)) throw InputError(name + ": not gzip data (no 1f 8b magic at byte 0)");
  while (pos < in.size()) {
    if (!is_member(pos))
      throw InputError(fmt::format("{}: byte {}: {} bytes after the gzip data that are no gzip member", name, pos,
                                   in.size() - pos));
    z_stream zs{};
    if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) throw InputError(name + ": zlib initialisation failed");
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data() + pos));
    const std::size_t avail = in.size() - pos;
    zs.avail_in = static_cast<uInt>(std::min<std::size_t>(avail, std::numeric_limits<uInt>::max()));
    int rc = Z_OK;
    while (rc != Z_STREAM_END) {
      if (out.size() >= limit) {
        inflateEnd(&zs);
        throw InputError(fmt::format("{}: inflates to more than {} bytes, {} times its {} compressed bytes: refused "
                                     "(a decompression bomb, or not data deflate made)",
                                     name, limit, max_ratio, in.size()));
      }
      const std::size_t start = out.size();
      const std::size_t chunk = std::min<std::size_t>(std::max<std::size_t>(start, 1 << 16), limit - start);
      out.resize(start + chunk);
      zs.next_out = reinterpret_cast<Bytef*>(out.data() + start);
      zs.avail_out = static_cast<uInt>(chunk);
      rc = inflate(&zs, Z_NO_FLUSH);
      out.resize(start + chunk - zs.avail_out);
      if (zs.avail_in == 0 && zs.total_in < avail && rc == Z_OK)  // more than one uInt of input
        zs.avail_in = static_cast<uInt>(std::min<std::size_t>(avail - zs.total_in, std::numeric_limits<uInt>::max()));
      if (rc == Z_BUF_ERROR && zs.avail_in == 0) {
        inflateEnd(&zs);
        throw InputError(fmt::format("{}: byte {}: gzip data truncated (the stream does not end)", name, in.size()));
      }
      if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) {
        const char* msg = zs.msg;
        const std::size_t at = pos + zs.total_in;
        inflateEnd(&zs);
        throw InputError(fmt::format("{}: byte {}: corrupt gzip data ({})", name, at, msg != nullptr ? msg : zError(rc)));
      }
    }
    pos += zs.total_in;
    inflateEnd(&zs);
  }
  return out;
}

std::string zlib_deflate(std::string_view in) {
  uLongf n = compressBound(static_cast<uLong>(in.size()));
  std::string out(n, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &n, reinterpret_cast<const Bytef*>(in.data()),
                static_cast<uLong>(in.size()), Z_DEFAULT_COMPRESSION) != Z_OK)
    throw std::runtime_error("zlib compress2 failed");
  out.resize(n);
  return out;
}

}  // namespace nhmd::io
