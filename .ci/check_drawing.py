#!/usr/bin/env python3
"""Checks that a PNG written by `hfsketch render` is a drawing: an 8-bit grey image of the
expected size with both ink and paper in it (not blank, not a black box).

Usage: check_drawing.py FILE WIDTH HEIGHT
Prints the ink fraction; exits 1 with the reason when the file is not such a drawing.
Only the standard library: it runs before any of the project's code is built.
"""
import struct
import sys
import zlib


def grey_rows(path):
    """Yields the rows of an 8-bit greyscale, non-interlaced PNG as bytes, with its size."""
    with open(path, "rb") as file:
        data = file.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG file")
    offset, header, compressed = 8, None, b""
    while offset < len(data):
        length, kind = struct.unpack(">I4s", data[offset:offset + 8])
        body = data[offset + 8:offset + 8 + length]
        offset += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            compressed += body
    if header is None:
        raise ValueError("no IHDR chunk")
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour != 0 or interlace != 0:
        raise ValueError(f"not 8-bit grey: depth {depth}, colour type {colour}")
    raw = zlib.decompress(compressed)
    previous = bytearray(width)
    rows = []
    for y in range(height):
        start = y * (width + 1)
        kind, row = raw[start], bytearray(raw[start + 1:start + 1 + width])
        for x in range(width):
            left = row[x - 1] if x else 0
            up = previous[x]
            corner = previous[x - 1] if x else 0
            if kind == 1:
                row[x] = (row[x] + left) & 255
            elif kind == 2:
                row[x] = (row[x] + up) & 255
            elif kind == 3:
                row[x] = (row[x] + (left + up) // 2) & 255
            elif kind == 4:
                estimate = left + up - corner
                pa, pb, pc = abs(estimate - left), abs(estimate - up), abs(estimate - corner)
                nearest = left if pa <= pb and pa <= pc else up if pb <= pc else corner
                row[x] = (row[x] + nearest) & 255
            elif kind != 0:
                raise ValueError(f"row {y}: unknown filter {kind}")
        rows.append(bytes(row))
        previous = row
    return width, height, rows


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: check_drawing.py FILE WIDTH HEIGHT")
    path, want_width, want_height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    try:
        width, height, rows = grey_rows(path)
    except (OSError, ValueError, zlib.error) as error:
        sys.exit(f"{path}: not a drawing: {error}")
    if (width, height) != (want_width, want_height):
        sys.exit(f"{path}: {width}x{height}, expected {want_width}x{want_height}")
    ink = sum(value < 128 for row in rows for value in row) / (width * height)
    print(f"{path}: {width}x{height}, ink on {ink:.1%} of the pixels")
    # A drawing has lines and shading on paper: some ink, and mostly paper.
    if not 0.01 <= ink <= 0.6:
        sys.exit(f"{path}: not a drawing: ink on {ink:.1%} of the pixels (expected 1% to 60%)")


if __name__ == "__main__":
    main()
