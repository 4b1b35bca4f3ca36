"""A small reader of the VTK XML PolyData files wetFlowSolver writes (ascii, or appended raw with
UInt64 headers and zlib or no compression), for the robustness scripts: read(path) gives
{'field': {name: [values]}, 'point': {name: [values]}, 'cell': {...}, 'Points': [...], 'n': N}.
Values are Python floats/ints decoded from the file's own bytes (bit-exact); it raises ValueError
on anything it cannot read whole."""
import re
import struct
import zlib

_types = {"Float64": "d", "Float32": "f", "Int64": "q", "Int32": "i", "UInt8": "B", "UInt64": "Q", "Int8": "b"}


def _decode(blob, offset, fmt, compressed):
    if compressed:
        nblocks, blocksize, last = struct.unpack_from("<QQQ", blob, offset)
        sizes = struct.unpack_from("<%dQ" % nblocks, blob, offset + 24)
        at = offset + 24 + 8 * nblocks
        raw = b""
        for s in sizes:
            chunk = blob[at:at + s]
            if len(chunk) != s:
                raise ValueError("truncated appended data")
            raw += zlib.decompress(chunk)
            at += s
        expected = blocksize * (nblocks - 1) + (last if last else blocksize) if nblocks else 0
        if len(raw) != expected:
            raise ValueError("block sizes disagree")
    else:
        (size,) = struct.unpack_from("<Q", blob, offset)
        raw = blob[offset + 8:offset + 8 + size]
        if len(raw) != size:
            raise ValueError("truncated appended data")
    width = struct.calcsize(fmt)
    if len(raw) % width:
        raise ValueError("array bytes not a whole number of values")
    return list(struct.unpack("<%d%s" % (len(raw) // width, fmt), raw))


def read(path):
    data = open(path, "rb").read()
    split = data.find(b"<AppendedData")
    head = data[:split if split >= 0 else len(data)].decode()
    if "</VTKFile>" not in data[-200:].decode(errors="replace"):
        raise ValueError("no closing </VTKFile>")
    compressed = 'compressor="vtkZLibDataCompressor"' in head
    blob = b""
    if split >= 0:
        start = data.index(b"_", split) + 1
        end = data.rfind(b"</AppendedData>")
        blob = data[start:end]
    out = {"field": {}, "point": {}, "cell": {}, "Points": None, "n": None}
    m = re.search(r'NumberOfPoints="\s*(\d+)', head)
    out["n"] = int(m.group(1)) if m else 0
    section = None
    for m in re.finditer(r"<(/?)(FieldData|PointData|CellData|Points|Lines|Verts)\b|<DataArray([^>]*)>", head):
        if m.group(2):
            section = None if m.group(1) else m.group(2)
            continue
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(3)))
        fmt = _types[attrs["type"]]
        if attrs.get("format") == "appended":
            values = _decode(blob, int(attrs["offset"]), fmt, compressed)
        else:
            body = head[m.end():head.index("</DataArray>", m.end())]
            conv = float if fmt in "fd" else int
            values = [conv(x) for x in body.split()]
        name = attrs.get("Name", "")
        if section == "Points":
            out["Points"] = values
        elif section == "FieldData":
            out["field"][name] = values
        elif section == "PointData":
            out["point"][name] = values
        elif section == "CellData":
            out["cell"][name] = values
    return out
