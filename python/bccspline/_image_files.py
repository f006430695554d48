"""PNG and EXR files in Python (numpy and zlib), for an extension built without OpenImageIO.

The package's wheel is built with BCCSPLINE_WITH_IMAGE_IO=OFF: OpenImageIO brings some 250
shared libraries that a portable wheel could not carry. read_image() and write_image() then come
here, and write what the library's own writer does:

- ``.png``: 8 bits per channel (grey, grey+alpha, RGB, RGBA), values clamped to [0, 1] and
  rounded, NaN as 0; grey+alpha and RGBA taken as premultiplied and stored with PNG's straight
  alpha. Any non-interlaced PNG is read (1 to 16 bits, palettes included), scaled to [0, 1],
  colours multiplied by alpha where there is one. Both byte for byte as OpenImageIO does it.
- ``.exr``: 32-bit float scanlines, ZIP-compressed, channels named as OpenImageIO names them
  (Y; R, G; R, G, B; R, G, B, A), NaN kept. Scanline files with no, RLE, ZIPS or ZIP
  compression of UINT, HALF or FLOAT channels are read, channels in R, G, B, A order.

A file is written under a temporary name in its folder and renamed onto its name when complete,
so a failed or interrupted write leaves nothing behind.
"""

import os
import secrets
import struct
import zlib

import numpy as np

from . import _core

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_EXR_MAGIC = 20000630


def _extension(path):
    base = os.path.basename(path)
    dot = base.rfind(".")
    return base[dot:].lower() if dot >= 0 else ""


def _image_shape(pixels):
    if pixels.ndim not in (2, 3):
        raise _core.InvalidArgument("an image is an array of shape (height, width) or (height, width, channels)")
    channels = pixels.shape[2] if pixels.ndim == 3 else 1
    if not 1 <= channels <= 4:
        raise _core.InvalidArgument(f"an image has 1 to 4 channels, got {channels}")
    return pixels.shape[0], pixels.shape[1], channels


# --- writing -----------------------------------------------------------------------------------

def write_image(path, pixels):
    """Writes a float32 C-order image array to ``path`` (.png or .exr by its extension)."""
    ext = _extension(path)
    if ext not in (".png", ".exr"):
        raise _core.InvalidArgument(f"cannot write image '{path}': unknown extension '{ext}' (expected .png or .exr)")
    height, width, channels = _image_shape(pixels)
    if height <= 0 or width <= 0:
        raise _core.InvalidArgument(f"cannot write image '{path}': the image is empty or malformed")
    pixels = pixels.reshape(height, width, channels)
    data = _png_bytes(pixels) if ext == ".png" else _exr_bytes(pixels)
    _write_atomically(path, data)


def _write_atomically(path, data):
    folder = os.path.dirname(path) or "."
    base = os.path.basename(path)
    while True:
        temp = os.path.join(folder, f".{base}.{secrets.token_hex(4)}.tmp{_extension(path)}")
        try:
            fd = os.open(temp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
            break
        except FileExistsError:
            continue
        except OSError as e:
            raise _core.FileError(f"cannot write image '{path}': {e.strerror}") from None
    try:
        try:
            with os.fdopen(fd, "wb") as out:
                out.write(data)
                out.flush()
                os.fsync(out.fileno())
            os.replace(temp, path)
        except OSError as e:
            raise _core.FileError(f"cannot write image '{path}': {e.strerror}") from None
    except BaseException:
        try:
            os.unlink(temp)
        except OSError:
            pass
        raise


def _png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def _png_bytes(pixels):
    height, width, channels = pixels.shape
    # As the library's writer: clamp to [0, 1], NaN as 0, v·255 rounded half away from zero.
    v = np.nan_to_num(pixels, nan=0.0, posinf=1.0, neginf=0.0)
    v = np.clip(v, np.float32(0), np.float32(1)) * np.float32(255)
    bytes_ = np.floor(v.astype(np.float64) + 0.5).astype(np.uint8)
    if channels in (2, 4):
        # OpenImageIO takes grey+alpha and RGBA as associated (premultiplied) alpha and stores
        # PNG's straight alpha: each colour byte c becomes min(255, c·255 / alpha) where alpha is
        # not 0. _associate() multiplies back on reading.
        alpha = bytes_[:, :, -1:].astype(np.uint32)
        colour = bytes_[:, :, :-1].astype(np.uint32)
        straight = np.minimum(255, colour * 255 // np.maximum(alpha, 1))
        bytes_[:, :, :-1] = np.where(alpha > 0, straight, colour).astype(np.uint8)
    bytes_ = bytes_.reshape(height, width * channels)
    rows = np.zeros((height, width * channels + 1), np.uint8)  # filter type 0 (None) on each row
    rows[:, 1:] = bytes_
    colour_type = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return (_PNG_SIGNATURE + _png_chunk(b"IHDR", header) + _png_chunk(b"IDAT", zlib.compress(rows.tobytes(), 6)) +
            _png_chunk(b"IEND", b""))


def _exr_attribute(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def _exr_names(channels):
    return {1: ["Y"], 2: ["R", "G"], 3: ["R", "G", "B"], 4: ["R", "G", "B", "A"]}[channels]


def _exr_bytes(pixels, lines_per_block=16):
    height, width, channels = pixels.shape
    names = _exr_names(channels)
    order = sorted(range(channels), key=lambda c: names[c])  # channels are stored by name
    chlist = b"".join(names[c].encode() + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1) for c in order) + b"\0"
    box = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    header = (struct.pack("<ii", _EXR_MAGIC, 2) +
              _exr_attribute("channels", "chlist", chlist) +
              _exr_attribute("compression", "compression", b"\x03") +  # ZIP, 16 scanlines a block
              _exr_attribute("dataWindow", "box2i", box) +
              _exr_attribute("displayWindow", "box2i", box) +
              _exr_attribute("lineOrder", "lineOrder", b"\x00") +
              _exr_attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0)) +
              _exr_attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0)) +
              _exr_attribute("screenWindowWidth", "float", struct.pack("<f", 1.0)) + b"\0")
    # Per scanline: each channel's row in turn, little-endian float32.
    planar = np.ascontiguousarray(pixels[:, :, order].transpose(0, 2, 1), dtype="<f4")
    blocks = []
    for y in range(0, height, lines_per_block):
        raw = planar[y:y + lines_per_block].tobytes()
        packed = _exr_zip(raw)
        if len(packed) >= len(raw):
            packed = raw  # stored as it is, as OpenEXR does when compression does not pay
        blocks.append(struct.pack("<ii", y, len(packed)) + packed)
    table_size = 8 * len(blocks)
    offsets, position = [], len(header) + table_size
    for block in blocks:
        offsets.append(position)
        position += len(block)
    return header + struct.pack(f"<{len(offsets)}Q", *offsets) + b"".join(blocks)


def _exr_zip(raw):
    a = np.frombuffer(raw, np.uint8)
    t = np.concatenate([a[0::2], a[1::2]])  # even bytes, then odd ones
    d = t.copy()
    d[1:] = (t[1:].astype(np.int16) - t[:-1] + 128).astype(np.uint8)  # the byte predictor
    return zlib.compress(d.tobytes(), 6)


# --- reading -----------------------------------------------------------------------------------

def read_image(path):
    """A PNG or EXR file as float32 (h, w) or (h, w, channels)."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise _core.FileError(f"cannot read image '{path}': {e.strerror}") from None
    try:
        if data.startswith(_PNG_SIGNATURE):
            image = _read_png(data)
        elif data[:4] == struct.pack("<i", _EXR_MAGIC):
            image = _read_exr(data)
        else:
            raise ValueError("not a PNG or EXR file (this build of bccspline reads only those)")
    except (ValueError, struct.error, zlib.error, IndexError, KeyError) as e:
        raise _core.FileError(f"cannot read image '{path}': {e}") from None
    return image[:, :, 0] if image.shape[2] == 1 else image


def _read_png(data):
    pos, header, palette, transparency, idat = 8, None, None, None, []
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if len(body) != length:
            raise ValueError("truncated PNG")
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = np.frombuffer(body, np.uint8).reshape(-1, 3)
        elif kind == b"tRNS":
            transparency = np.frombuffer(body, np.uint8)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if header is None:
        raise ValueError("PNG without IHDR")
    width, height, depth, colour_type, _, _, interlace = header
    if interlace:
        raise ValueError("interlaced PNG files are not read by this build")
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour_type]
    bits = channels * depth
    stride, bpp = (width * bits + 7) // 8, max(1, bits // 8)
    raw = np.frombuffer(zlib.decompress(b"".join(idat)), np.uint8)
    if raw.size < height * (stride + 1):
        raise ValueError("truncated PNG image data")
    rows = raw[:height * (stride + 1)].reshape(height, stride + 1)
    out = np.zeros((height, stride), np.uint8)
    previous = np.zeros(stride, np.uint8)
    for y in range(height):
        out[y] = _png_unfilter(int(rows[y, 0]), rows[y, 1:], previous, bpp)
        previous = out[y]
    if depth == 16:
        samples = out.view(">u2").reshape(height, width, channels)
    elif depth == 8:
        samples = out.reshape(height, width, channels)
    else:
        bits_ = np.unpackbits(out, axis=1).reshape(height, stride * 8 // depth, depth)[:, :width]
        samples = (bits_ * (1 << np.arange(depth - 1, -1, -1, dtype=np.uint8))).sum(axis=2, dtype=np.uint8)
        samples = samples.reshape(height, width, 1)
    if colour_type == 3:
        if palette is None:
            raise ValueError("palette PNG without PLTE")
        index = samples[:, :, 0]
        rgb = palette[index]
        if transparency is not None:
            alpha = np.full(256, 255, np.uint8)
            alpha[:transparency.size] = transparency[:256]
            rgb = np.concatenate([rgb, alpha[index][:, :, None]], axis=2)
        return _associate(rgb, 255)
    return _associate(samples, (1 << depth) - 1)


def _associate(samples, top):
    """Samples scaled to [0, 1] as float32; with alpha (grey+alpha, RGBA), the colours multiplied
    by it first, c·alpha / top in integers, as OpenImageIO reads PNG files (associated alpha)."""
    if samples.shape[2] in (2, 4):
        wide = samples.astype(np.uint64)
        colour = wide[:, :, :-1] * wide[:, :, -1:] // top
        samples = np.concatenate([colour, wide[:, :, -1:]], axis=2)
    return samples.astype(np.float32) * np.float32(1.0 / top)


def _png_unfilter(kind, line, previous, bpp):
    if kind == 0:
        return line
    if kind == 2:
        return line + previous  # uint8: wraps mod 256
    if kind == 1 and line.size % bpp == 0:
        return np.cumsum(line.reshape(-1, bpp), axis=0, dtype=np.uint8).reshape(-1)
    if kind not in (1, 3, 4):
        raise ValueError(f"unknown PNG filter type {kind}")
    out, up = bytearray(line.tobytes()), previous.tobytes()
    for i in range(len(out)):
        a = out[i - bpp] if i >= bpp else 0
        if kind == 1:
            predicted = a
        elif kind == 3:
            predicted = (a + up[i]) >> 1
        else:
            b, c = up[i], (up[i - bpp] if i >= bpp else 0)
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            predicted = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
        out[i] = (out[i] + predicted) & 255
    return np.frombuffer(bytes(out), np.uint8)


def _read_exr(data):
    version = struct.unpack("<i", data[4:8])[0]
    if version & 0xFF != 2 or version & 0x1A00:
        raise ValueError("only single-part scanline EXR files are read by this build (not tiled, deep or multi-part)")
    pos, attributes = 8, {}
    while data[pos] != 0:
        end = data.index(b"\0", pos)
        name = data[pos:end].decode()
        kind_end = data.index(b"\0", end + 1)
        size = struct.unpack("<i", data[kind_end + 1:kind_end + 5])[0]
        attributes[name] = data[kind_end + 5:kind_end + 5 + size]
        pos = kind_end + 5 + size
    pos += 1
    channels, chlist = [], attributes["channels"]
    i = 0
    while chlist[i] != 0:
        end = chlist.index(b"\0", i)
        pixel_type, _, xs, ys = struct.unpack("<iB3xii", chlist[end + 1:end + 17])
        if (xs, ys) != (1, 1):
            raise ValueError("subsampled EXR channels are not read by this build")
        channels.append((chlist[i:end].decode(), pixel_type))
        i = end + 17
    compression = attributes["compression"][0]
    lines = {0: 1, 1: 1, 2: 1, 3: 16}.get(compression)
    if lines is None:
        raise ValueError(f"EXR compression {compression} is not read by this build (only none, RLE, ZIPS, ZIP)")
    x0, y0, x1, y1 = struct.unpack("<iiii", attributes["dataWindow"])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    types = {0: "<u4", 1: "<f2", 2: "<f4"}
    sizes = [np.dtype(types[t]).itemsize for _, t in channels]
    line_size = width * sum(sizes)
    blocks = (height + lines - 1) // lines
    offsets = struct.unpack(f"<{blocks}Q", data[pos:pos + 8 * blocks])
    planes = [np.empty((height, width), np.float32) for _ in channels]
    for offset in offsets:
        y, size = struct.unpack("<ii", data[offset:offset + 8])
        block = data[offset + 8:offset + 8 + size]
        first = y - y0
        count = min(lines, height - first)
        expected = count * line_size
        raw = block if size == expected else _exr_unpack(block, compression, expected)
        start = 0
        for row in range(first, first + count):
            for c, (_, t) in enumerate(channels):
                n = width * sizes[c]
                planes[c][row] = np.frombuffer(raw[start:start + n], types[t])
                start += n
    rank = {"R": 0, "Y": 0, "G": 1, "B": 2, "A": 3}
    order = sorted(range(len(channels)), key=lambda c: (rank.get(channels[c][0].rsplit(".", 1)[-1], 4),
                                                        channels[c][0]))
    return np.stack([planes[c] for c in order], axis=2)


def _exr_unpack(block, compression, expected):
    if compression in (2, 3):
        d = np.frombuffer(zlib.decompress(block), np.uint8)
    elif compression == 1:
        out, i = bytearray(), 0
        while i < len(block):
            count = struct.unpack("b", block[i:i + 1])[0]
            if count < 0:
                out += block[i + 1:i + 1 - count]
                i += 1 - count
            else:
                out += block[i + 1:i + 2] * (count + 1)
                i += 2
        d = np.frombuffer(bytes(out), np.uint8)
    else:
        raise ValueError("an EXR block of the wrong size")
    if d.size != expected:
        raise ValueError("an EXR block of the wrong size")
    t = d.copy()
    t[1:] = d[1:] - np.uint8(128)
    t = np.cumsum(t, dtype=np.uint8)  # undoes the byte predictor (mod 256)
    raw = np.empty_like(t)
    half = (t.size + 1) // 2
    raw[0::2], raw[1::2] = t[:half], t[half:]
    return raw.tobytes()
