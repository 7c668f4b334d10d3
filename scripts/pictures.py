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


def cloud_rows(points, normals=None, width=480, height=480, azimuth=-0.6, elevation=0.5, margin=0.08,
               splat=3):
    """Rows of grey values for a point cloud (flat x y z) seen orthographically from a direction
    `azimuth` / `elevation` radians (z up): a z-buffer of `splat` x `splat` pixel splats, shaded by the angle between
    each normal and the view (flat grey where a normal is NaN), far points dimmer; background black."""
    import math
    count = len(points) // 3
    if count == 0:
        return [[0] * width for _ in range(height)]
    ca, sa, ce, se = math.cos(azimuth), math.sin(azimuth), math.cos(elevation), math.sin(elevation)
    toward_viewer = (ca * ce, sa * ce, se)       # unit vector from the object to the viewer
    right = (-sa, ca, 0.0)
    up = (-ca * se, -sa * se, ce)
    us, vs, ds = [], [], []
    for i in range(count):
        p = points[3 * i:3 * i + 3]
        us.append(sum(a * b for a, b in zip(p, right)))
        vs.append(sum(a * b for a, b in zip(p, up)))
        ds.append(sum(a * b for a, b in zip(p, toward_viewer)))
    span = max(max(us) - min(us), max(vs) - min(vs), 1e-6)
    scale = (1.0 - 2 * margin) * min(width, height) / span
    cu, cv = (max(us) + min(us)) / 2, (max(vs) + min(vs)) / 2
    near, far = max(ds), min(ds)
    depth_span = max(near - far, 1e-6)
    zbuffer = [[-math.inf] * width for _ in range(height)]
    rows = [[0] * width for _ in range(height)]
    for i in range(count):
        col0 = int(round(width / 2 + (us[i] - cu) * scale)) - splat // 2
        row0 = int(round(height / 2 - (vs[i] - cv) * scale)) - splat // 2
        shade = 0.6
        if normals is not None:
            n = normals[3 * i:3 * i + 3]
            if all(math.isfinite(v) for v in n):
                shade = 0.25 + 0.75 * abs(sum(a * b for a, b in zip(n, toward_viewer)))
        fade = 0.55 + 0.45 * (ds[i] - far) / depth_span
        grey = max(1, min(255, int(round(255 * shade * fade))))
        for row in range(max(0, row0), min(height, row0 + splat)):
            for col in range(max(0, col0), min(width, col0 + splat)):
                if ds[i] > zbuffer[row][col]:
                    zbuffer[row][col] = ds[i]
                    rows[row][col] = grey
    return rows
