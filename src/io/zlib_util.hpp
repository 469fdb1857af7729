// zlib inflate for VTU data compressed by vtkZLibDataCompressor: each block is one zlib stream
// whose inflated size the block header states. Bounded: never inflates more than it was told.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace nhmd::io {

/// deflate cannot shrink data by more than about 1032:1; a header claiming more is corrupt.
inline constexpr std::size_t zlib_max_ratio = 1032;

/// Inflates one zlib stream `in` that must yield exactly `expected_size` bytes, appended to
/// `out`. Throws InputError with `where` (e.g. "file: byte N: ") on corrupt or wrong-sized data.
void zlib_inflate_exact(std::string_view in, std::size_t expected_size, std::string& out, const std::string& where);

/// Inflates a whole gzip file (RFC 1952; one or more members, as `cat a.gz b.gz` makes), for
/// the readers of FILE.msh.gz, .vtk.gz, ... Never yields more than `max_ratio` times the
/// compressed size (plus 64 KiB): a decompression bomb, or data that deflate cannot have made
/// (it cannot shrink by more than zlib_max_ratio), is an InputError naming `name`, as are
/// corrupt data ("name: byte N: corrupt gzip data (...)", N in the compressed file), a truncated
/// stream and trailing bytes that are no gzip member.
[[nodiscard]] std::string gunzip(std::string_view in, const std::string& name, std::size_t max_ratio = zlib_max_ratio);

/// Compresses `in` into one zlib stream (used by tests that write compressed VTU by hand).
[[nodiscard]] std::string zlib_deflate(std::string_view in);

}  // namespace nhmd::io
