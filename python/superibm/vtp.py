"""Read the arrays of a VTK XML PolyData file in raw appended binary
(UInt64 headers), as libsuperDEM's VtkWriter writes them."""

import re
from pathlib import Path

import numpy as np

_TYPES = {"Float32": np.float32, "Float64": np.float64,
          "Int32": np.int32, "Int64": np.int64}


def read_vtp(path):
    """dict: array name -> numpy array (n, components); the points are
    under 'Points'."""
    raw = Path(path).read_bytes()
    start = raw.index(b"<AppendedData")
    data = raw[raw.index(b"_", start) + 1:]
    head = raw[:start].decode()
    if 'header_type="UInt64"' not in head:
        raise ValueError(f"{path}: expected header_type UInt64")
    out = {}
    points_section = head[head.index("<Points>"):head.index("</Points>")] \
        if "<Points>" in head else ""
    for m in re.finditer(r"<DataArray([^>]*)/>", head):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        offset = int(attrs["offset"])
        nbytes = int(np.frombuffer(data, np.uint64, 1, offset)[0])
        values = np.frombuffer(data, _TYPES[attrs["type"]],
                               nbytes // np.dtype(_TYPES[attrs["type"]]).itemsize,
                               offset + 8)
        name = "Points" if m.group(0) in points_section else attrs.get("Name", "")
        ncomp = int(attrs.get("NumberOfComponents", 1))
        out[name] = values.reshape(-1, ncomp) if ncomp > 1 else values
    return out
