#!/usr/bin/env python3
# pictures.py: writes image.png (8-bit RGB, no gAMA), image_linear.png (gAMA 1), image_alpha.png
# (RGBA), image_palette.png (4 colours, index 3 half transparent by tRNS) and image.ppm, the
# 8x6 pictures of image_map.pov: a colour ramp crossed by a white row and column.
import zlib, struct, sys
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
def png(path, w, h, px, alpha=False, gama=None):
    ct = 6 if alpha else 2
    raw = b''.join(b'\0' + bytes(sum((list(px(x, y)) for x in range(w)), [])) for y in range(h))
    d = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, ct, 0, 0, 0))
    if gama: d += chunk(b'gAMA', struct.pack('>I', int(round(gama * 100000))))
    d += chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
    open(path, 'wb').write(d)
def palette_png(path, w, h, idx, plte, trns):
    raw = b''.join(b'\0' + bytes(idx(x, y) for x in range(w)) for y in range(h))
    d = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 3, 0, 0, 0))
    d += chunk(b'PLTE', bytes(sum((list(c) for c in plte), [])))
    d += chunk(b'tRNS', bytes(trns))
    d += chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
    open(path, 'wb').write(d)
# 8x6 picture: a colour ramp with a white cross and a dark corner; alpha varies in the RGBA one
def pix(x, y):
    if x == 3 or y == 2: return (250, 250, 250)
    return (30 + 28 * x, 40 + 35 * y, 200 - 20 * x)
png('image.png', 8, 6, pix)
png('image_linear.png', 8, 6, pix, gama=1.0)
png('image_alpha.png', 8, 6, lambda x, y: pix(x, y) + (255 - 30 * x,), alpha=True)
with open('image.ppm', 'wb') as f:
    f.write(b'P6\n8 6\n255\n' + bytes(sum((list(pix(x, y)) for y in range(6) for x in range(8)), [])))
palette_png('image_palette.png', 8, 6, lambda x, y: (x + y) % 4,
            [(200, 40, 30), (30, 160, 60), (40, 60, 220), (240, 220, 40)], [255, 255, 255, 128])
