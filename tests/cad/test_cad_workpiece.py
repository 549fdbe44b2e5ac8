"""The workpiece gets its triangulation and box from its reader (a mesher), and imports no reader."""

from __future__ import annotations

import ast

import numpy as np
import pytest

from _paths import ROOT
from robsim.cad.workpiece import Workpiece
from robsim.errors import InputError

SRC = ROOT / "src" / "robsim" / "cad"


def test_workpiece_imports_no_reader():
    tree = ast.parse((SRC / "workpiece.py").read_text())
    imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    imported |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    assert not {m for m in imported if m and m.startswith("robsim.cad")}


def test_the_mesher_is_called_once_per_deflection():
    V = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    calls: list[float] = []

    def mesher(d: float):
        calls.append(d)
        return V * d, np.array([[0, 1, 2]]), np.array([0])

    wp = Workpiece([], [], source="plate.step", mesher=mesher, bounds=lambda: np.array([[0.0, 0, 0], [1, 2, 3]]))
    V1, T1 = wp.mesh(0.001)
    wp.mesh(0.001)
    V2, _ = wp.mesh(0.002)
    assert calls == [0.001, 0.002]
    assert np.array_equal(V1, V * 0.001) and np.array_equal(V2, V * 0.002) and T1.tolist() == [[0, 1, 2]]
    assert wp.mesh_face_ids(0.001).tolist() == [0]
    assert wp.bbox.tolist() == [[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]]
    with pytest.raises(InputError, match="deflection"):
        wp.mesh(-1.0)
    empty = Workpiece([], [], source="drawing.dxf")
    assert empty.mesh(0.001)[0].shape == (0, 3)


def test_a_kernel_box_is_meshed_and_bounded_by_the_kernel():
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox

    from robsim.cad.occ import from_shape

    wp = from_shape(BRepPrimAPI_MakeBox(0.2, 0.1, 0.05).Shape(), source="box.brep")
    assert len(wp.faces) == 6 and len(wp.edges) == 12
    V, T = wp.mesh(0.0005)
    fid = wp.mesh_face_ids(0.0005)
    assert len(T) == 12 and sorted(np.bincount(fid).tolist()) == [2] * 6  # two triangles per face
    assert np.allclose(V.min(axis=0), 0.0) and np.allclose(V.max(axis=0), [0.2, 0.1, 0.05])
    assert np.allclose(wp.bbox, [[0.0, 0.0, 0.0], [0.2, 0.1, 0.05]], atol=1e-6)
