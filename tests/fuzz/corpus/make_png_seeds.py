#!/usr/bin/env python3
"""Writes small PNG seeds of the colour types facet's own writer never makes
(grey, grey+alpha, palette with transparency, 16-bit RGB) into png/, for the PNG
fuzz target. Run once; the files are committed."""
import struct
import zlib
from pathlib import Path


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png(width, height, bit_depth, colour_type, rows, extra=b""):
    header = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    raw = b"".join(b"\x00" + row for row in rows)  # filter type 0 per row
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + extra +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


out = Path(__file__).parent / "png"
w, h = 7, 5
out.joinpath("grey8.png").write_bytes(png(w, h, 8, 0, [bytes((x * 37 + y * 11) & 255 for x in range(w)) for y in range(h)]))
out.joinpath("grey_alpha.png").write_bytes(
    png(w, h, 8, 4, [bytes(v for x in range(w) for v in ((x * 40) & 255, (y * 60) & 255)) for y in range(h)]))
palette = chunk(b"PLTE", bytes([255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255])) + chunk(b"tRNS", bytes([255, 128]))
out.joinpath("palette8_trns.png").write_bytes(png(w, h, 8, 3, [bytes((x + y) % 4 for x in range(w)) for y in range(h)], palette))
out.joinpath("rgb16.png").write_bytes(
    png(w, h, 16, 2, [b"".join(struct.pack(">HHH", x * 9000, y * 12000, 65535 - x * 5000) for x in range(w)) for y in range(h)]))
