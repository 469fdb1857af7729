#!/usr/bin/env python3
"""An independent PNG reader for the render tests (Python's zlib, no nhmd code): checks the
signature, every chunk's CRC-32 and the IHDR of an 8-bit RGB image, inflates the IDAT data,
undoes the five row filters, and prints "W H" and then "r g b" for each pixel "x,y" asked.
Exit 1 with a message on anything that is not such a PNG."""
import struct
import sys
import zlib


def fail(msg):
    print(f"png_pixels: {msg}", file=sys.stderr)
    sys.exit(1)


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def main():
    data = open(sys.argv[1], "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("bad signature")
    pos, idat, ihdr, ended = 8, b"", None, False
    while pos < len(data):
        if pos + 8 > len(data):
            fail(f"truncated chunk header at byte {pos}")
        length, ctype = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(ctype + body) & 0xFFFFFFFF != crc:
            fail(f"CRC mismatch in chunk {ctype!r} at byte {pos}")
        if ctype == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif ctype == b"IDAT":
            idat += body
        elif ctype == b"IEND":
            ended = True
            pos += 12 + length
            break
        pos += 12 + length
    if not ended or pos != len(data):
        fail("no IEND at the end")
    if ihdr is None:
        fail("no IHDR")
    w, h, depth, ctype, comp, filt, interlace = ihdr
    if (depth, ctype, comp, filt, interlace) != (8, 2, 0, 0, 0):
        fail(f"not 8-bit RGB without interlace: {ihdr}")
    raw = zlib.decompress(idat)
    stride = 3 * w
    if len(raw) != h * (stride + 1):
        fail(f"inflated {len(raw)} bytes, expected {h * (stride + 1)}")
    rows, prev = [], bytearray(stride)
    for j in range(h):
        f = raw[j * (stride + 1)]
        line = bytearray(raw[j * (stride + 1) + 1:(j + 1) * (stride + 1)])
        for i in range(stride if f != 0 else 0):
            a = line[i - 3] if i >= 3 else 0
            b = prev[i]
            c = prev[i - 3] if i >= 3 else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                line[i] = (line[i] + paeth(a, b, c)) & 255
            elif f != 0:
                fail(f"row {j}: unknown filter {f}")
        rows.append(line)
        prev = line
    print(w, h)
    for arg in sys.argv[2:]:
        x, y = (int(t) for t in arg.split(","))
        print(rows[y][3 * x], rows[y][3 * x + 1], rows[y][3 * x + 2])


if __name__ == "__main__":
    main()
