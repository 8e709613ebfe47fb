#!/usr/bin/env python3
"""Checks on a page rendered by headless Chromium, for tests/browser/player_browser_test.sh.

  page_check.py state DOM_FILE EXPR...     every Python expression EXPR holds for `s`, the page's
                                           state (the JSON in <pre id="hanav-state">)
  page_check.py rect DOM_FILE KEY          prints the page rectangle s[KEY] as X0,Y0,X1,Y1
  page_check.py box DOM_FILE KEY MARGIN   prints the page rectangle around the disc s[KEY] (canvas
                                           x, y, r in the map view s['view_rect']) grown by MARGIN
  page_check.py png PNG W H X0,Y0,X1,Y1 R,G,B:MIN...
                                           the screenshot is W x H pixels and, inside the
                                           rectangle, at least MIN pixels have the colour R,G,B
                                           (within 12 per channel), for each R,G,B:MIN
Exit 0 when all hold; 1 with a message naming what failed.
"""
import json
import re
import struct
import sys
import zlib


def page_state(path):
    text = open(path, encoding="utf-8", errors="replace").read()
    m = re.search(r'<pre id="hanav-state">([^<]*)</pre>', text)
    if not m:
        sys.exit(f"{path}: no hanav-state element (the page did not run)")
    raw = m.group(1).replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&")
    if not raw:
        sys.exit(f"{path}: the page's state is empty (the player did not start)")
    return json.loads(raw)


def png_pixels(path):
    """Width, height, channels and unfiltered rows of an 8-bit RGB/RGBA PNG (PNG spec, 2003, §9)."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG file")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                sys.exit(f"{path}: expected 8-bit RGB or RGBA, got depth {depth} colour type {colour}")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, channels, rows


def main(argv):
    if len(argv) >= 3 and argv[1] == "state":
        s = page_state(argv[2])
        failed = [e for e in argv[3:] if not eval(e, {}, {"s": s})]
        if failed:
            sys.exit(f"{argv[2]}: state {json.dumps(s)}\n  does not satisfy: " + "; ".join(failed))
        return 0
    if len(argv) == 4 and argv[1] == "rect":
        r = page_state(argv[2])[argv[3]]
        print(f"{int(r['left'])},{int(r['top'])},{int(r['right'])},{int(r['bottom'])}")
        return 0
    if len(argv) == 5 and argv[1] == "box":
        s = page_state(argv[2])
        d, v, m = s[argv[3]], s["view_rect"], float(argv[4])
        if d is None:
            sys.exit(f"{argv[2]}: {argv[3]} was not drawn")
        # The canvas is drawn at its own size (860 x 620) inside the view rectangle's 1 px border.
        x, y, r = v["left"] + 1 + d["x"], v["top"] + 1 + d["y"], d["r"] + m
        print(f"{int(x - r)},{int(y - r)},{int(x + r) + 1},{int(y + r) + 1}")
        return 0
    if len(argv) >= 7 and argv[1] == "png":
        width, height, channels, rows = png_pixels(argv[2])
        if (width, height) != (int(argv[3]), int(argv[4])):
            sys.exit(f"{argv[2]}: {width} x {height} pixels, expected {argv[3]} x {argv[4]}")
        x0, y0, x1, y1 = (int(v) for v in argv[5].split(","))
        for spec in argv[6:]:
            colour, minimum = spec.split(":")
            want = [int(v) for v in colour.split(",")]
            hits = 0
            for line in rows[max(0, y0):min(height, y1)]:
                for x in range(max(0, x0) * channels, min(width, x1) * channels, channels):
                    if all(abs(line[x + k] - want[k]) <= 12 for k in range(3)):
                        hits += 1
            if hits < int(minimum):
                sys.exit(f"{argv[2]}: {hits} pixels of colour {colour} in {argv[5]}, expected at least {minimum}")
        return 0
    sys.exit(__doc__)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
