"""far_polar.read_mesh: OBJ through the OBJ reader, OFF/PLY/STL/OM through
OpenMesh::IO when the module's far_polar is built with OpenMesh.

The OFF and PLY files are written here from globe.obj's own numbers, with
coordinates that are exact in single precision (OpenMesh 9's OFF and PLY
readers read floats), so read_mesh must return exactly read_obj's mesh.
"""
import pathlib

import numpy as np
import pytest

import far_polar as fp

ROOT = pathlib.Path(__file__).resolve().parents[2]
OPENMESH = "off" in fp.mesh_file_extensions()


def rounded_globe(tmp_path):
    """globe.obj with float-exact coordinates, as OBJ, OFF and ASCII PLY."""
    globe = fp.read_obj(str(ROOT / "data" / "globe.obj"))
    points = np.asarray(globe.points, dtype=np.float32).astype(np.float64)
    sizes = list(globe.face_sizes)
    verts = list(globe.face_vertices)
    faces, at = [], 0
    for s in sizes:
        faces.append(verts[at:at + s])
        at += s
    coords = ["%.17g %.17g %.17g" % tuple(p) for p in points]
    obj = tmp_path / "globe.obj"
    obj.write_text("".join("v %s\n" % c for c in coords) +
                   "".join("f %s\n" % " ".join(str(v + 1) for v in f) for f in faces))
    off = tmp_path / "globe.off"
    off.write_text("OFF\n%d %d 0\n" % (len(points), len(faces)) +
                   "".join(c + "\n" for c in coords) +
                   "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces))
    ply = tmp_path / "globe.ply"
    ply.write_text("ply\nformat ascii 1.0\nelement vertex %d\n" % len(points) +
                   "property float x\nproperty float y\nproperty float z\n" +
                   "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(faces) +
                   "".join(c + "\n" for c in coords) +
                   "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces))
    return obj, off, ply


def test_read_mesh_reads_obj_as_read_obj():
    path = str(ROOT / "data" / "globe.obj")
    a, b = fp.read_mesh(path), fp.read_obj(path)
    assert np.array_equal(a.points, b.points)
    assert list(a.face_vertices) == list(b.face_vertices)


@pytest.mark.skipif(not OPENMESH, reason="far_polar built without OpenMesh")
def test_off_and_ply_equal_the_obj_path(tmp_path):
    obj, off, ply = rounded_globe(tmp_path)
    ref = fp.read_mesh(str(obj))
    for path in (off, ply):
        mesh = fp.read_mesh(str(path))
        assert mesh.name == str(path)
        assert np.array_equal(mesh.points, ref.points)
        assert list(mesh.face_sizes) == list(ref.face_sizes)
        assert list(mesh.face_vertices) == list(ref.face_vertices)


def test_errors_name_the_file(tmp_path):
    missing = str(tmp_path / "missing.ply")
    with pytest.raises(ValueError, match="^" + missing):
        fp.read_mesh(missing)
    bad = tmp_path / "mesh.xyz"  # any other extension is read as OBJ text
    bad.write_text("v 0 0 0\nbogus\n")
    with pytest.raises(ValueError, match="^" + str(bad) + ":2: "):
        fp.read_mesh(str(bad))
