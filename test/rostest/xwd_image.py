"""Reads an X window dump (Xvfb -fbdir writes the screen as XWD, version 7) into RGB rows."""
import struct


def read_xwd(path):
    """Returns (width, height, rows): rows[y] is a list of (r, g, b) tuples."""
    with open(path, 'rb') as f:
        data = f.read()
    h = struct.unpack('>25I', data[:100])
    header_size, version = h[0], h[1]
    if version != 7:
        raise ValueError('%s: XWD version %d, expected 7' % (path, version))
    width, height, byte_order = h[4], h[5], h[7]
    bpp, bpl = h[11], h[12]
    masks = h[14:17]
    ncolors = h[19]
    if bpp != 32:
        raise ValueError('%s: %d bits per pixel, expected 32' % (path, bpp))
    off = header_size + 12 * ncolors
    fmt = '<I' if byte_order == 0 else '>I'
    shifts = [(m & -m).bit_length() - 1 for m in masks]
    rows = []
    for y in range(height):
        base = off + y * bpl
        row = []
        for x in range(width):
            (p,) = struct.unpack_from(fmt, data, base + 4 * x)
            row.append(tuple((p & m) >> s for m, s in zip(masks, shifts)))
        rows.append(row)
    return width, height, rows


def save_png(path, width, height, rows):
    from PIL import Image  # python3-pil
    img = Image.new('RGB', (width, height))
    img.putdata([px for row in rows for px in row])
    img.save(path)
