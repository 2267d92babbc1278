#!/usr/bin/env python3
"""Compares two main-job output folders (scripts/demo.sh OUT), for changes that
must not change behaviour: every file byte for byte; where two differ, PNGs pixel
by pixel with the rows and columns the differences span, and binary STL meshes by
triangle count and enclosed volume. Standard library only.

Usage: scripts/compare-outputs.py BEFORE_DIR AFTER_DIR
Run both jobs into the same folder name (move the first away before the second):
the viewer's status line shows the scene file's path.
"""
import filecmp
import os
import struct
import sys
import zlib


def png_pixels(path):
    data = open(path, 'rb').read()
    pos, idat, width, height, colour = 8, b'', 0, 0, 2
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b'IHDR':
            width, height, _, colour = struct.unpack('>IIBB', body[:10])
        elif kind == b'IDAT':
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    bpp = {0: 1, 2: 3, 4: 2, 6: 4}[colour]
    stride = width * bpp
    out, prev = bytearray(), bytearray(stride)
    for r in range(height):
        kind = raw[r * (stride + 1)]
        line = bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - bpp] if i >= bpp else 0
            up, up_left = prev[i], prev[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - up_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - up_left)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else up_left)) & 255
        out += line
        prev = line
    return width, height, bpp, bytes(out)


def differing_regions(a, b):
    wa, ha, bpp, xa = png_pixels(a)
    wb, hb, _, xb = png_pixels(b)
    if (wa, ha) != (wb, hb):
        return f'sizes differ: {wa}x{ha} and {wb}x{hb}'
    rows = {}
    for i in range(0, len(xa), bpp):
        if xa[i:i + bpp] != xb[i:i + bpp]:
            rows.setdefault(i // bpp // wa, []).append(i // bpp % wa)
    groups, start, prev, cols = [], None, None, []
    for y in sorted(rows):
        if prev is not None and y > prev + 1:
            groups.append((start, prev, min(cols), max(cols), len(cols)))
            start, cols = None, []
        start = y if start is None else start
        cols += rows[y]
        prev = y
    if start is not None:
        groups.append((start, prev, min(cols), max(cols), len(cols)))
    return '; '.join(f'rows {g[0]}-{g[1]}, columns {g[2]}-{g[3]}: {g[4]} pixels' for g in groups)


def stl_summary(path):
    data = open(path, 'rb').read()
    count = struct.unpack('<I', data[80:84])[0]
    volume = 0.0
    for t in range(count):
        v = struct.unpack('<12f', data[84 + 50 * t:84 + 50 * t + 48])[3:]
        p, q, r = v[0:3], v[3:6], v[6:9]
        volume += (p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
                   p[2] * (q[0] * r[1] - q[1] * r[0])) / 6
    return f'{count} triangles, {volume / 1000:.3f} mL'


def main(before, after):
    same = differ = 0
    for root, _, files in os.walk(before):
        for name in sorted(files):
            a = os.path.join(root, name)
            rel = os.path.relpath(a, before)
            b = os.path.join(after, rel)
            if not os.path.exists(b):
                print(f'missing   {rel}')
                differ += 1
            elif filecmp.cmp(a, b, shallow=False):
                print(f'identical {rel}')
                same += 1
            else:
                differ += 1
                if name.endswith('.png'):
                    print(f'differs   {rel}: {differing_regions(a, b)}')
                elif name.endswith('.stl'):
                    print(f'differs   {rel}: {stl_summary(a)} / {stl_summary(b)}')
                else:
                    print(f'differs   {rel}')
    print(f'{same} identical, {differ} differ')


if __name__ == '__main__':
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
