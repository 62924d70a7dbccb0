#!/usr/bin/env python3
"""Writes the PNG fixtures of the brush tip decoder tests, and next to each the pixels it must
decode to, worked out here from the samples written (never by decoding).

Covers every colour type and bit depth, palettes with tRNS, grey and RGB colour keys, Adam7,
all five filter types (each row picks one in turn), stored, fixed- and dynamic-Huffman deflate
(the first block's type is checked), image data split over many IDAT chunks, and a skipped
ancillary chunk. fixtures.txt lists: name width height fnv1a64-of-expected-RGBA; small images
also get <name>.rgba (straight RGBA8, rows top to bottom). Run from anywhere:
    python3 native_tests/data/tips/make_tips.py
"""
import os
import random
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}
ADAM7 = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def pack_row(samples, depth):
    if depth == 16:
        return b"".join(struct.pack(">H", s) for s in samples)
    if depth == 8:
        return bytes(samples)
    out, acc, bits = bytearray(), 0, 0
    for s in samples:
        acc = (acc << depth) | s
        bits += depth
        if bits == 8:
            out.append(acc)
            acc, bits = 0, 0
    if bits:
        out.append(acc << (8 - bits))
    return bytes(out)


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def filter_row(kind, row, prior, bpp):
    out = bytearray()
    for i, x in enumerate(row):
        a = row[i - bpp] if i >= bpp else 0
        b = prior[i]
        c = prior[i - bpp] if i >= bpp else 0
        pred = [0, a, b, (a + b) // 2, paeth(a, b, c)][kind]
        out.append((x - pred) & 0xFF)
    return bytes([kind]) + bytes(out)


def image_data(pixels, w, h, colour, depth, interlaced):
    """Filtered scanlines; `pixels[y][x]` is a tuple of samples. Row n of the data uses filter n % 5."""
    bpp = max(1, CHANNELS[colour] * depth // 8)
    passes = ADAM7 if interlaced else [(0, 0, 1, 1)]
    out, n = bytearray(), 0
    for x0, y0, dx, dy in passes:
        xs, ys = range(x0, w, dx), range(y0, h, dy)
        if not xs or not ys:
            continue
        prior = None
        for y in ys:
            row = pack_row([s for x in xs for s in pixels[y][x]], depth)
            prior = prior or bytes(len(row))
            out += filter_row(n % 5, row, prior, bpp)
            prior, n = row, n + 1
    return bytes(out)


def compress(data, mode):
    if mode == "stored":
        z = zlib.compressobj(0)
    elif mode == "fixed":
        z = zlib.compressobj(9, zlib.DEFLATED, 15, 9, zlib.Z_FIXED)
    else:
        z = zlib.compressobj(9)
    out = z.compress(data) + z.flush()
    block_type = (out[2] >> 1) & 3
    assert block_type == {"stored": 0, "fixed": 1, "dynamic": 2}[mode], (mode, block_type)
    return out


def to8(v, depth):
    if depth == 16:
        return (v * 255 + 32767) // 65535
    return v * 255 // ((1 << depth) - 1)


def samples(w, h, colour, depth, seed, noise):
    """Smooth ramps with some noise: compressible enough for Huffman codes, varied enough to test."""
    rng = random.Random(seed)
    top = (1 << depth) - 1
    n = CHANNELS[colour]
    levels = top + 1
    return [[tuple(((x * (3 + c) + y * (5 + 2 * c)) * max(1, levels // 37) + rng.randrange(noise)) % levels
                   for c in range(n)) for x in range(w)] for y in range(h)]


def expected_rgba(pixels, colour, depth, palette, trns):
    out = bytearray()
    for row in pixels:
        for p in row:
            if colour == 3:
                r, g, b = palette[p[0]]
                a = trns[p[0]] if trns and p[0] < len(trns) else 255
                out += bytes([r, g, b, a])
            elif colour == 0:
                v = to8(p[0], depth)
                out += bytes([v, v, v, 0 if trns is not None and p[0] == trns[0] else 255])
            elif colour == 2:
                out += bytes([to8(s, depth) for s in p] + [0 if trns is not None and tuple(p) == tuple(trns) else 255])
            elif colour == 4:
                v = to8(p[0], depth)
                out += bytes([v, v, v, to8(p[1], depth)])
            else:
                out += bytes(to8(s, depth) for s in p)
    return bytes(out)


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return "%016x" % h


def write(name, w, h, colour, depth, mode, interlaced=False, trns=False, split=False, pixels=None, sidecar=True):
    seed = sum(map(ord, name))
    # Fixed codes beat stored ones only on repetitive data, so those images get no noise.
    pixels = pixels or samples(w, h, colour, depth, seed, 1 if mode == "fixed" else 3)
    palette, key, trns_bytes = None, None, None
    chunks = [chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, 1 if interlaced else 0))]
    if split:
        chunks.append(chunk(b"tEXt", b"Comment\0skipped by the decoder"))
    if colour == 3:
        rng = random.Random(seed)
        palette = [(rng.randrange(256), rng.randrange(256), rng.randrange(256)) for _ in range(1 << depth)]
        chunks.append(chunk(b"PLTE", b"".join(bytes(c) for c in palette)))
        if trns:  # shorter than PLTE: the entries after it are opaque
            trns_bytes = bytes(rng.randrange(256) for _ in range(max(1, len(palette) * 2 // 3)))
            chunks.append(chunk(b"tRNS", trns_bytes))
            key = trns_bytes
    elif trns and colour in (0, 2):
        key = pixels[h // 2][w // 2]  # a colour the image really uses
        chunks.append(chunk(b"tRNS", b"".join(struct.pack(">H", s) for s in key)))
    z = compress(image_data(pixels, w, h, colour, depth, interlaced), mode)
    parts = [z[i:i + 97] for i in range(0, len(z), 97)] if split else [z]
    chunks += [chunk(b"IDAT", p) for p in parts]
    chunks.append(chunk(b"IEND", b""))
    with open(os.path.join(HERE, name + ".png"), "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + b"".join(chunks))
    rgba = expected_rgba(pixels, colour, depth, palette, key)
    if sidecar:
        with open(os.path.join(HERE, name + ".rgba"), "wb") as f:
            f.write(rgba)
    return "%s %d %d %s" % (name, w, h, fnv1a64(rgba))


def soft_tip(size):
    """A 512 px textured round tip: a soft disc with grain, the largest tip allowed."""
    rng = random.Random(512)
    r = size / 2
    rows = []
    for y in range(size):
        row = []
        for x in range(size):
            d = (((x + 0.5 - r) ** 2 + (y + 0.5 - r) ** 2) ** 0.5) / r
            a = max(0.0, 1.0 - d) ** 0.7
            grain = rng.randrange(4) * 8 if a > 0 else 0
            row.append((200, 120 + (x * 64) // size, 60, max(0, min(255, int(a * 255) - grain))))
        rows.append(row)
    return rows


def main():
    lines = [
        write("grey1", 13, 11, 0, 1, "stored"),
        write("grey2", 13, 11, 0, 2, "fixed"),
        write("grey4", 40, 40, 0, 4, "dynamic"),
        write("grey8_trns", 40, 40, 0, 8, "dynamic", trns=True),
        write("grey16_trns", 13, 11, 0, 16, "fixed", trns=True),
        write("rgb8", 40, 40, 2, 8, "dynamic"),
        write("rgb8_trns", 13, 11, 2, 8, "stored", trns=True),
        write("rgb16_trns", 40, 40, 2, 16, "dynamic", trns=True),
        write("palette1", 13, 11, 3, 1, "stored"),
        write("palette2_trns", 13, 11, 3, 2, "fixed", trns=True),
        write("palette4_trns", 40, 40, 3, 4, "dynamic", trns=True),
        write("palette8_trns", 40, 40, 3, 8, "dynamic", trns=True),
        write("greyalpha8", 13, 11, 4, 8, "fixed"),
        write("greyalpha16", 40, 40, 4, 16, "dynamic"),
        write("rgba8_stored", 40, 40, 6, 8, "stored"),
        write("rgba8_fixed", 40, 40, 6, 8, "fixed"),
        write("rgba8_dynamic", 40, 40, 6, 8, "dynamic"),
        write("rgba16", 40, 40, 6, 16, "dynamic"),
        write("rgba8_adam7", 13, 11, 6, 8, "fixed", interlaced=True),
        write("grey2_adam7", 13, 11, 0, 2, "stored", interlaced=True),
        write("palette4_adam7", 40, 40, 3, 4, "dynamic", interlaced=True, trns=True),
        write("rgb16_adam7", 13, 11, 2, 16, "fixed", interlaced=True),
        write("grey1_adam7_3x2", 3, 2, 0, 1, "stored", interlaced=True),
        write("rgba8_adam7_1x1", 1, 1, 6, 8, "fixed", interlaced=True),
        write("rgba8_split_idat", 40, 40, 6, 8, "dynamic", split=True),
        write("soft_tip_512", 512, 512, 6, 8, "dynamic", pixels=soft_tip(512), sidecar=False),
    ]
    with open(os.path.join(HERE, "fixtures.txt"), "w") as f:
        f.write("# name width height fnv1a64(expected RGBA); written by make_tips.py\n")
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
