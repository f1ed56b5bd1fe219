"""Writes the seed corpora of the fuzz targets; see scripts/fuzz-seeds.sh."""
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
from pathlib import Path

seeds, shared = Path(sys.argv[1]), Path(sys.argv[2])
femesh = os.path.abspath(sys.argv[3])  # run from the projects' temporary folders
MAX_SHARED = 512 * 1024


def put(target, name, data):
    d = seeds / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


# A tetrahedron, the smallest closed surface, and a cube of quads.
TET_P = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_F = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
CUBE_P = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
CUBE_F = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def tris(faces):
    out = []
    for f in faces:
        out += [(f[0], f[k], f[k + 1]) for k in range(1, len(f) - 1)]
    return out


def stl_ascii(p, f):
    s = "solid s\n"
    for t in tris(f):
        s += " facet normal 0 0 0\n  outer loop\n"
        s += "".join("   vertex %g %g %g\n" % p[i] for i in t)
        s += "  endloop\n endfacet\n"
    return s + "endsolid s\n"


def stl_binary(p, f):
    t = tris(f)
    b = b"\0" * 80 + struct.pack("<I", len(t))
    for tri in t:
        b += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p[i]) for i in tri) + b"\0\0"
    return b


def obj(p, f):
    return "".join("v %g %g %g\n" % q for q in p) + "".join(
        "f " + " ".join(str(i + 1) for i in face) + "\n" for face in f)


def ply(p, f, fmt):
    head = "ply\nformat %s 1.0\ncomment fuzz seed\nelement vertex %d\nproperty float x\n" \
           "property float y\nproperty float z\nelement face %d\n" \
           "property list uchar int vertex_indices\nend_header\n" % (fmt, len(p), len(f))
    if fmt == "ascii":
        return (head + "".join("%g %g %g\n" % q for q in p) +
                "".join("%d %s\n" % (len(x), " ".join(map(str, x))) for x in f)).encode()
    e = "<" if fmt == "binary_little_endian" else ">"
    b = head.encode() + b"".join(struct.pack(e + "3f", *q) for q in p)
    return b + b"".join(struct.pack(e + "B%di" % len(x), len(x), *x) for x in f)


def vtk_poly(p, f, binary, version="3.0"):
    s = "# vtk DataFile Version %s\nseed\n%s\nDATASET POLYDATA\nPOINTS %d float\n" % (
        version, "BINARY" if binary else "ASCII", len(p))
    size = sum(len(x) + 1 for x in f)
    if binary:
        b = s.encode() + b"".join(struct.pack(">3f", *q) for q in p)
        b += ("\nPOLYGONS %d %d\n" % (len(f), size)).encode()
        b += b"".join(struct.pack(">%di" % (len(x) + 1), len(x), *x) for x in f)
        return b + ("\nCELL_DATA %d\nSCALARS id int 1\nLOOKUP_TABLE default\n" % len(f)).encode() + \
            b"".join(struct.pack(">i", i) for i in range(len(f))) + b"\n"
    s += "".join("%g %g %g\n" % q for q in p)
    s += "POLYGONS %d %d\n" % (len(f), size) + "".join(
        "%d %s\n" % (len(x), " ".join(map(str, x))) for x in f)
    s += "POINT_DATA %d\nNORMALS n float\n" % len(p) + "0 0 1\n" * len(p)
    return s.encode()


def vtk_ugrid_51(p, f):
    off = [0]
    for x in f:
        off.append(off[-1] + len(x))
    s = "# vtk DataFile Version 5.1\nseed\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS %d float\n" % len(p)
    s += "".join("%g %g %g\n" % q for q in p)
    s += "CELLS %d %d\nOFFSETS vtktypeint64\n%s\nCONNECTIVITY vtktypeint64\n%s\n" % (
        len(off), off[-1], " ".join(map(str, off)), " ".join(str(i) for x in f for i in x))
    s += "CELL_TYPES %d\n%s\n" % (len(f), "\n".join("5" if len(x) == 3 else "9" for x in f))
    return s.encode()


def vtk_hex(binary):
    p = CUBE_P
    s = "# vtk DataFile Version 3.0\nhex\n%s\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n" % (
        "BINARY" if binary else "ASCII")
    conn = [8, 0, 1, 3, 2, 4, 5, 7, 6]
    if binary:
        return s.encode() + b"".join(struct.pack(">3f", *q) for q in p) + \
            b"\nCELLS 1 9\n" + struct.pack(">9i", *conn) + b"\nCELL_TYPES 1\n" + struct.pack(">i", 12) + b"\n"
    return (s + "".join("%g %g %g\n" % q for q in p) + "CELLS 1 9\n" + " ".join(map(str, conn)) +
            "\nCELL_TYPES 1\n12\n").encode()


def vtp(p, f):
    conn = " ".join(str(i) for x in f for i in x)
    off, o = [], 0
    for x in f:
        o += len(x)
        off.append(o)
    return ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n'
            '<PolyData><Piece NumberOfPoints="%d" NumberOfPolys="%d">\n'
            '<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">%s</DataArray></Points>\n'
            '<Polys><DataArray type="Int32" Name="connectivity" format="ascii">%s</DataArray>\n'
            '<DataArray type="Int32" Name="offsets" format="ascii">%s</DataArray></Polys>\n'
            '</Piece></PolyData></VTKFile>\n') % (
        len(p), len(f), " ".join("%g" % c for q in p for c in q), conn, " ".join(map(str, off)))


VOX = bytes(struct.pack("<64h", *range(-1000, -1000 + 64 * 30, 30)))


def nifti():
    h = bytearray(352)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, 4, 4, 4, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, 4, 16)  # int16
    struct.pack_into("<8f", h, 76, 1, 1, 1, 1, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, 352.0)
    struct.pack_into("<f", h, 112, 1.0)  # scl_slope
    struct.pack_into("<B", h, 123, 2)  # xyzt_units: mm
    struct.pack_into("<hh", h, 252, 1, 1)  # qform, sform codes
    struct.pack_into("<4f", h, 280, 1, 0, 0, 0)
    struct.pack_into("<4f", h, 296, 0, 1, 0, 0)
    struct.pack_into("<4f", h, 312, 0, 0, 1, 0)
    h[344:348] = b"n+1\0"
    return bytes(h) + VOX


def mha():
    return (b"ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementSpacing = 1 1 1\n"
            b"Offset = 0 0 0\nTransformMatrix = 1 0 0 0 1 0 0 0 1\nElementType = MET_SHORT\n"
            b"ElementDataFile = LOCAL\n") + VOX


def nrrd(encoding):
    head = ("NRRD0004\ntype: short\ndimension: 3\nsizes: 4 4 4\nencoding: %s\nendian: little\n"
            "space: left-posterior-superior\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n"
            "space origin: (0,0,0)\n\n" % encoding).encode()
    if encoding == "ascii":
        return head + " ".join(str(v) for v in struct.unpack("<64h", VOX)).encode() + b"\n"
    return head + VOX


for name, p, f in (("tet", TET_P, TET_F), ("cube", CUBE_P, CUBE_F)):
    put("stl", name + "_ascii.stl", stl_ascii(p, f))
    put("stl", name + "_binary.stl", stl_binary(p, f))
    put("obj", name + ".obj", obj(p, f))
    for fmt in ("ascii", "binary_little_endian", "binary_big_endian"):
        put("ply", "%s_%s.ply" % (name, fmt), ply(p, f, fmt))
    put("vtk", name + "_ascii.vtk", vtk_poly(p, f, False))
    put("vtk", name + "_binary.vtk", vtk_poly(p, f, True))
    put("vtk", name + "_51.vtk", vtk_ugrid_51(p, f))
    put("vtp", name + ".vtp", vtp(p, f))
put("mesh_vtk", "hex_ascii.vtk", vtk_hex(False))
put("mesh_vtk", "hex_binary.vtk", vtk_hex(True))


def vtu_appended(header64, point_type, id_type, cells):
    """A raw-appended .vtu as femesh (UInt64 headers, Int32 ids) or VTK
    (UInt32 headers, Int64 ids) writes it: the cube's 8 points, `cells` (VTK
    type, point ids), on_surface per point, block_id and block_ijk per cell."""
    fmt = {"Float32": "f", "Float64": "d", "Int32": "i", "Int64": "q", "UInt8": "B"}
    pts = [c for p in CUBE_P for c in p]
    conn = [i for _, ids in cells for i in ids]
    offs, o = [], 0
    for _, ids in cells:
        o += len(ids)
        offs.append(o)
    arrays = [  # (parent, name, type, components, values)
        ("PointData", "on_surface", "UInt8", 1, [1] * 8),
        ("CellData", "block_id", "Int32", 1, [0] * len(cells)),
        ("CellData", "block_ijk", "Int32", 3, [0] * (3 * len(cells))),
        ("Points", "Points", point_type, 3, pts),
        ("Cells", "connectivity", id_type, 1, conn),
        ("Cells", "offsets", id_type, 1, offs),
        ("Cells", "types", "UInt8", 1, [t for t, _ in cells])]
    data, tags = b"", {}
    for parent, name, typ, comps, values in arrays:
        block = struct.pack("<%d%s" % (len(values), fmt[typ]), *values)
        tags.setdefault(parent, []).append(
            '<DataArray type="%s" Name="%s" NumberOfComponents="%d" format="appended" '
            'offset="%d"/>' % (typ, name, comps, len(data)))
        data += struct.pack("<Q" if header64 else "<I", len(block)) + block
    xml = ('<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" '
           'byte_order="LittleEndian" header_type="%s">\n<UnstructuredGrid>\n'
           '<Piece NumberOfPoints="8" NumberOfCells="%d">\n' % (
               "UInt64" if header64 else "UInt32", len(cells)))
    for parent in ("PointData", "CellData", "Points", "Cells"):
        xml += "<%s>%s</%s>\n" % (parent, "".join(tags[parent]), parent)
    xml += '</Piece>\n</UnstructuredGrid>\n<AppendedData encoding="raw">\n_'
    return xml.encode() + data + b"\n</AppendedData>\n</VTKFile>\n"


HEX = (12, list(range(8)))
VOXEL = (11, [0, 1, 2, 3, 4, 5, 6, 7])
TET = (10, [0, 1, 2, 4])
put("vtu", "femesh_layout.vtu", vtu_appended(True, "Float64", "Int32", [HEX]))
put("vtu", "vtk_layout.vtu", vtu_appended(False, "Float32", "Int64", [HEX, VOXEL, TET]))
put("nii", "tiny.nii", nifti())
put("mha", "tiny.mha", mha())
put("nrrd", "tiny_raw.nrrd", nrrd("raw"))
put("nrrd", "tiny_ascii.nrrd", nrrd("ascii"))

# The shared data, by extension, where small enough to fuzz from.
by_ext = {".stl": ["stl"], ".obj": ["obj"], ".ply": ["ply"], ".vtk": ["vtk", "mesh_vtk"],
          ".vtp": ["vtp"], ".mha": ["mha"], ".nrrd": ["nrrd"], ".nii": ["nii"]}
if shared.is_dir():
    for f in sorted(shared.rglob("*")):
        if f.is_file() and f.suffix.lower() in by_ext and f.stat().st_size <= MAX_SHARED:
            for target in by_ext[f.suffix.lower()]:
                put(target, "shared_" + f.name, f.read_bytes())

# DICOM: a small slice made by GDCM's gdcmimg from a PGM, where it is installed.
if shutil.which("gdcmimg"):
    with tempfile.TemporaryDirectory() as tmp:
        pgm = Path(tmp) / "s.pgm"
        pgm.write_bytes(b"P5\n4 4\n255\n" + bytes(range(0, 256, 16)))
        dcm = Path(tmp) / "s.dcm"
        if subprocess.run(["gdcmimg", str(pgm), str(dcm)], capture_output=True).returncode == 0:
            put("dicom", "slice.dcm", dcm.read_bytes())
put("dicom", "not_dicom.dcm", b"DICM")

# Projects: made by femesh from the seed surfaces and the IA-FEMesh blocks.
with tempfile.TemporaryDirectory() as tmp:
    surface = Path(tmp) / "cube.stl"
    surface.write_text(stl_ascii(CUBE_P, CUBE_F))
    runs = [["project", "new", str(surface), "--divisions", "2", "-o", "a.femesh.json"]]
    blocks = shared / "blocks" / "iafemesh_BBox2.vtk"
    if blocks.is_file():
        runs.append(["project", "new", "--blocks", str(blocks), "-o", "b.femesh.json"])
    for i, args in enumerate(runs):
        out = Path(tmp) / args[-1]
        if os.access(femesh, os.X_OK) and subprocess.run([femesh] + args, cwd=tmp,
                                                         capture_output=True).returncode == 0:
            put("project_json", "project_%d.json" % i, out.read_bytes())
    # A project with a model (node sets, a material, a section, a fixed set,
    # a step with a load) and an edit history, kept after each command.
    model = "c.femesh.json"
    steps = [["project", "new", str(surface), "--divisions", "2", "-o", model],
             ["project", "nset", model, "--name", "fixed", "--box", "-1", "-1", "-1", "2", "2", "0.1"],
             ["project", "nset", model, "--name", "top", "--box", "-1", "-1", "0.9", "2", "2", "2"],
             ["project", "material", model, "--name", "bone", "--E", "17000", "--nu", "0.3"],
             ["project", "section", model, "--elset", "elements", "--material", "bone"],
             ["project", "bc", model, "--nset", "fixed", "--dofs", "1-3"],
             ["project", "step", model, "--name", "load"],
             ["project", "load", model, "--nset", "top", "--force", "0", "0", "-100"],
             ["project", "edit", model, "divisions", "--all", "--count", "3"]]
    for i, args in enumerate(steps):
        if not os.access(femesh, os.X_OK) or subprocess.run(
                [femesh] + args, cwd=tmp, capture_output=True).returncode != 0:
            break
        put("project_json", "model_%d.json" % i, (Path(tmp) / model).read_bytes())
put("project_json", "empty_object.json", "{}")

# vtu: femesh's own .vtu of a meshed cube (hexes, linear and quadratic, with
# its quality arrays), as `femesh mesh` writes it.
with tempfile.TemporaryDirectory() as tmp:
    surface = Path(tmp) / "cube.stl"
    surface.write_text(stl_ascii(CUBE_P, CUBE_F))
    for name, extra in (("cube_c3d8.vtu", []), ("cube_c3d20.vtu", ["--element-type", "C3D20"])):
        out = Path(tmp) / name
        if os.access(femesh, os.X_OK) and subprocess.run(
                [femesh, "mesh", str(surface), "--divisions", "2", "--no-boundary-layer",
                 "-o", str(out)] + extra, cwd=tmp, capture_output=True).returncode == 0:
            put("vtu", name, out.read_bytes())

# handle_api: one request per endpoint, and one edit of each kind.
edits = [
    {"type": "move_vertex", "vertex": 0, "by": [-0.1, 0, 0]},
    {"type": "move_edge", "edge": [4, 7], "by": [0, 0, 0.1]},
    {"type": "move_face", "block": 1, "side": 1, "by": [0.1, 0, 0]},
    {"type": "lock_vertex", "vertex": 3, "gesture": "drag", "part": "blocks"},
    {"type": "set_divisions", "all": True, "count": 3},
    {"type": "split_block", "block": 0, "axis": 2},
]
reqs = ["GET /api\n", "GET /api/project\n", "GET /api/history?part=blocks\n", "GET /api/blocks\n",
        "GET /api/model\n", "PUT /api/model\n{}", "GET /api/build/status\n",
        "POST /api/build\n{\"draft\": true}", "GET /api/quality/summary?draft=1\n",
        "GET /api/quality?metric=scaled_jacobian&draft=1\n", "GET /api/mesh?draft=1\n",
        "GET /api/sets\n", "GET /api/materials\n", "PUT /api/materials\n{\"materials\": null}",
        "POST /api/undo\n{}", "POST /api/redo\n{\"part\": \"blocks\"}",
        "POST /api/save\n{\"path\": \"copy.femesh.json\"}", "GET /api/export?format=vtu\n",
        "POST /api/load\n{\"path\": \"blocks.femesh.json\"}"]
reqs += ["POST /api/edit\n" + json.dumps(e) for e in edits]
for i, r in enumerate(reqs):
    put("handle_api", "request_%02d" % i, r)
