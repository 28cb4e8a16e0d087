"""Checks that a screenshot (PNG, 8-bit RGB or RGBA) is not blank: enough pixels differ from the
background, spread over enough rows. Standard library only. Prints what it measured."""
import struct
import sys
import zlib


def pixels(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + n
    width, height, depth, color, _, _, interlace = header
    assert depth == 8 and color in (2, 6) and interlace == 0, f"unsupported PNG format {header}"
    bpp = 3 if color == 2 else 4
    raw, stride, rows, prev = zlib.decompress(idat), width * bpp, [], bytearray(width * bpp)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):  # undo the PNG filters
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, bpp, rows


width, height, bpp, rows = pixels(sys.argv[1])
background = bytes(rows[0][:3])
inked_rows, inked = 0, 0
for line in rows:
    n = sum(1 for x in range(0, width * bpp, bpp) if bytes(line[x:x + 3]) != background)
    inked += n
    inked_rows += n > 0
fraction = inked / (width * height)
print(f"{width}x{height}, {fraction:.1%} of the pixels differ from the background, in {inked_rows} rows")
# A page of text and formulas inks a few percent of its pixels over hundreds of rows; a blank or
# error page (white, or one line of text) does not.
sys.exit(0 if fraction > 0.01 and inked_rows > 200 else 1)
