"""femesh from Python: hexahedral finite element meshes of bones.

A thin layer over femesh's C++ library (the same code the ``femesh`` command
runs), with numpy arrays in and out. Names follow the command line and the
project file (docs/project_file.md)::

    import femesh
    bone = femesh.read_surface("phalanx.vtp", scale=1000)    # metres -> mm
    m = femesh.mesh(bone, element_size=1.0)                  # `femesh mesh`
    m.points, m.hexes                                        # (N, 3) float64, (M, 8) int32
    q = m.quality()                                          # every metric, per hex
    m.write("phalanx.inp")                                   # by extension

Errors are :class:`femesh.Error` (a ``ValueError``) carrying the library's
one-line message, e.g. ``"phalanx.stl: no such file"``; ``.where`` and
``.reason`` are its two halves. Long calls (meshing, building, materials)
release the GIL, so other Python threads run meanwhile; they take
``progress=`` (a callable given one message per phase start and end) and
``threads=`` (run on at most that many threads; default every core).
See docs/python.md.
"""

import os as _os

from . import _femesh
from ._femesh import Error, HexMesh, Project, Surface, read_mesh, read_surface, sample_phalanx

__all__ = [
    "Error",
    "HexMesh",
    "Project",
    "Surface",
    "materials",
    "mesh",
    "read_mesh",
    "read_surface",
    "sample_phalanx",
]

for _type in (Error, HexMesh, Project, Surface):
    _type.__module__ = "femesh"  # shown as femesh.Error, not femesh._femesh.Error


def _error(where, reason):
    """A femesh.Error as the library raises it: "where: reason"."""
    e = Error(f"{where}: {reason}")
    e.where, e.reason = where, reason
    return e


def _is_path(value):
    return isinstance(value, (str, bytes)) or hasattr(value, "__fspath__")


def _gather(element_size, divisions, options):
    """The keywords of the options table: divisions as its text ("N" or "I,J,K")."""
    values = dict(options)
    if element_size is not None:
        values["element_size"] = element_size
    if divisions is not None:
        values["divisions"] = (str(divisions) if isinstance(divisions, (int, str))
                               else ",".join(str(int(d)) for d in divisions))
    return values


def mesh(
    surface_or_path,
    element_size=None,
    divisions=None,
    method="auto",
    *,
    scale=1.0,
    progress=None,
    threads=None,
    **options,
):
    """Mesh a closed triangle surface with hexahedra, as ``femesh mesh`` does.

    surface_or_path: a :class:`Surface`, or a surface file (.stl .obj .ply
        .vtk .vtp) read with ``scale`` (``--scale``; 1000 for metres to mm).
    element_size: target element size (``--element-size``); or
    divisions: elements per block axis, N or (I, J, K) (``--divisions``).
        With neither, the size that gives about 8000 hexes.
    method: "auto" or "block" (one block fitted around the surface), or
        "ogrid" (``--ogrid``: a core and a layer of blocks).
    **options: any option of the options table, by its key (docs/options.md,
        ``femesh options``): the block's (alignment="tighter" | "principal" |
        "axes", padding, max_elements, ogrid_core, ogrid_axis) and the
        pipeline's, which are the project file's ``meshing`` keys (smooth,
        interior, interior_smooth, projection, untangle, optimize,
        boundary_layer, guarded_smooth, restore_validity, fallback). A wrong
        name or value raises :class:`Error` naming it and listing the valid
        names: the CLI's flags and the project file's keys come from the
        same table.
    progress: None, or a callable given one message (str) per phase start
        and end. threads: None (every core) or the most threads to use.

    Returns a :class:`HexMesh`. The GIL is released while meshing. A surface
    that cannot be read, bad divisions or options raise :class:`Error`.
    Invalid elements left at the end are no error: they are in
    ``HexMesh.warnings`` and ``quality()["summary"]["num_invalid"]``.
    """
    if _is_path(surface_or_path):
        path = _os.fspath(surface_or_path)
        surface = read_surface(path, scale=scale)
    elif isinstance(surface_or_path, Surface):
        if scale != 1.0:
            raise _error("scale", "applies to a surface file; a Surface is already scaled")
        surface = surface_or_path
        path = surface.path
    else:
        raise TypeError("mesh() takes a femesh.Surface or a surface file path")
    heading = "femesh mesh of " + path if path else "femesh mesh"
    return _femesh._mesh(
        surface, _gather(element_size, divisions, options), method, heading, progress, threads
    )


def _write(self, path, element_type="C3D8"):
    """Write the mesh to a file chosen by its extension, as ``femesh mesh -o``.

    .inp (Abaqus / CalculiX: nodes, elements in EALL, node sets NALL and
    NSURF), .vtu (with every quality metric per element), .feb (FEBio) or
    .msh (Gmsh). element_type: C3D8 (default), C3D8R, C3D8I, C3D20, C3D20R
    (the 20-node ones need the surface: meshes made by :func:`mesh`).
    Written to a temporary file and renamed: a failure leaves no partial
    file. The exterior as a surface mesh: :meth:`write_skin`.
    """
    self._write(_os.fspath(path), element_type)


def _to_meshio(self):
    """The mesh as a ``meshio.Mesh``: one "hexahedron" block (VTK's corner
    order, which is meshio's), every quality metric as cell data, and
    ``on_surface`` as point data where known. Raises ImportError without meshio.
    """
    import meshio

    q = self.quality()
    # meshio writes no bool arrays: validity as 0 / 1.
    cell_data = {k: [v.astype("uint8") if v.dtype == bool else v] for k, v in q.items()
                 if k != "summary"}
    if len(self.hex_block):
        cell_data["block_id"] = [self.hex_block]
    point_data = {}
    if len(self.node_on_surface):
        point_data["on_surface"] = self.node_on_surface
    return meshio.Mesh(
        self.points, [("hexahedron", self.hexes)], point_data=point_data, cell_data=cell_data
    )


def _to_pyvista(self):
    """The mesh as a ``pyvista.UnstructuredGrid`` with the quality metrics as
    cell data. Raises ImportError without pyvista."""
    import numpy as np
    import pyvista

    grid = pyvista.UnstructuredGrid(
        {pyvista.CellType.HEXAHEDRON: np.asarray(self.hexes)}, np.asarray(self.points)
    )
    for k, v in self.quality().items():
        if k != "summary":
            grid.cell_data[k] = np.asarray(v)
    return grid


HexMesh.write = _write
HexMesh.to_meshio = _to_meshio
HexMesh.to_pyvista = _to_pyvista

# `femesh project edit` verbs -> the edit types of the project file.
_EDIT_TYPES = {
    "move-vertex": "move_vertex",
    "move-edge": "move_edge",
    "move-face": "move_face",
    "lock": "lock_vertex",
    "unlock": "unlock_vertex",
    "split": "split_block",
    "extrude": "extrude_face",
    "delete": "delete_block",
    "mirror": "mirror",
    "ogrid": "ogrid",
    "divisions": "set_divisions",
    "grading": "set_grading",
}
_AXES = {"u": 0, "v": 1, "w": 2, "i": 0, "j": 1, "k": 2}


def _project_new(
    surface, path=None, *, scale=None, element_size=None, divisions=None, **options
):
    """A new project of one block around a surface, as ``femesh project new``.

    surface: a surface file, or a :class:`Surface` read from one (its file and
    scale are taken). path: the project file it will be saved to (the surface
    is stored relative to it); without one, save(path) later. scale,
    element_size, divisions and **options as :func:`mesh`: the block's options
    shape the block, the pipeline's are kept in the project's ``meshing``.
    Nothing is written until :meth:`Project.save`.
    """
    if isinstance(surface, Surface):
        if not surface.path:
            raise _error("surface", "a project needs a surface file; this Surface was made in code")
        scale = surface.scale if scale is None else scale
        surface = surface.path
    return Project._new(
        _os.fspath(surface),
        None if path is None else _os.fspath(path),
        1.0 if scale is None else scale,
        _gather(element_size, divisions, options),
    )


def _project_edit(self, verb, *, gesture="", part=None, **fields):
    """Apply one edit to the blocks, as ``femesh project edit`` does.

    verb: a ``project edit`` verb ("split", "move-vertex", "extrude",
    "divisions", ...) or an edit type of the project file ("split_block",
    ...); fields: that edit's fields (docs/project_file.md, "Edits"), e.g.
    ``p.edit("split", block=0, axis="v", t=0.33)``, ``p.edit("move-vertex",
    vertex=3, by=(1, 0, 0))``, ``p.edit("divisions", all=True, count=8)``.
    Axes may be "u", "v", "w" or 0, 1, 2. gesture: consecutive edits with the
    same id undo as one step. part: the part's name (default the first).
    A failed edit changes nothing and raises :class:`Error`. The project is
    changed in memory; :meth:`save` writes it.
    """
    edit = {"type": _EDIT_TYPES.get(verb, verb)}
    for key, value in fields.items():
        if key == "axis" and isinstance(value, str) and value in _AXES:
            value = _AXES[value]
        edit[key] = value
    self._edit(edit, gesture, part)


Project.new = staticmethod(_project_new)
Project.edit = _project_edit


def materials(
    mesh, image, alpha, beta, *, min_density=None, progress=None, threads=None, **settings
):
    """Bone materials from CT, per element, as ``femesh materials``.

    mesh: a :class:`HexMesh` (in the image's frame, LPS by default); image: a
    CT file (.nii.gz .nii .mha .mhd .nrrd) or DICOM folder. The calibration
    rho = max(min_density, alpha + beta * HU) (g/cm^3) has no default: alpha
    and beta come from your phantom. **settings: the other keys of the
    "materials" object of docs/materials.md (method, gauss_points,
    power_law, min_modulus, binning={...}, poisson_ratio, poisson_ratios,
    density, metal_threshold, image_frame, surface_frame); a wrong one raises
    :class:`Error` naming it.

    Returns a dict: per element numpy arrays "hu", "density" (g/cm^3),
    "modulus" (MPa), "num_voxels" and "material" (its bin), then "bins" (a
    list of dicts: lo, hi, modulus, density, poisson_ratio, num_elements, by
    increasing modulus), "warnings" (metal, elements without a voxel) and
    "summary" (what ``femesh materials --json`` prints).
    """
    calibration = {"alpha": alpha, "beta": beta}
    if min_density is not None:
        calibration["min_density"] = min_density
    s = {"image": _os.fspath(image), "calibration": calibration}
    s.update(settings)
    return _femesh._materials(mesh, s, progress, threads)
