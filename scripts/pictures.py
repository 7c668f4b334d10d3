"""Greyscale pictures of depth frames as PNG, with the standard library only (zlib, struct)."""

import struct
import zlib


def _png(width, height, bit_depth, raw_rows):
    """A greyscale PNG of `bit_depth` from rows already packed big-endian, filter type 0."""
    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body
                + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    raw = b"".join(b"\x00" + row for row in raw_rows)
    return (b"\x89PNG\r\n\x1a\n"
            + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def png_grey(width, height, rows):
    """An 8-bit greyscale PNG of `rows` (height rows of width values 0..255)."""
    return _png(width, height, 8, (bytes(row) for row in rows))


def png_grey16(width, height, values):
    """A 16-bit greyscale PNG of `values` (width x height integers 0..65535, row-major)."""
    if len(values) != width * height:
        raise ValueError("png_grey16: %d values for %d x %d pixels" % (len(values), width, height))
    return _png(width, height, 16, (struct.pack(">%dH" % width, *values[v * width:(v + 1) * width])
                                    for v in range(height)))


def depth_rows(depth, width, height, near=None, far=None):
    """Rows of grey values for a depth image: near bright, far dim, invalid (0 or NaN) black."""
    valid = [z for z in depth if z > 0.0]
    if not valid:
        return [[0] * width for _ in range(height)]
    near = min(valid) if near is None else near
    far = max(valid) if far is None else far
    span = max(far - near, 1e-6)
    rows = []
    for v in range(height):
        row = depth[v * width:(v + 1) * width]
        rows.append([0 if not z > 0.0 else max(1, min(255, int(round(255 - 215 * (z - near) / span))))
                     for z in row])
    return rows
