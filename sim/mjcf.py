"""A mesh assembled from a MuJoCo model's parts: binary STL files placed by an MJCF body tree.

Only what an object model's include files use is read: bodies (`pos`, `euler`), hinge joints
(`axis`, `pos`), mesh geoms (`mesh`, `pos`, `euler`) and the `<mesh name file scale>`
declarations with the `<compiler angle>` they are written in. Every hinge is turned to one
angle (a laptop's lid shut); box and other primitive geoms (collision proxies) are skipped.
"""
from __future__ import annotations

import math
import posixpath
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

STL_TRIANGLE = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attribute", "<u2")])


@dataclass(frozen=True)
class MeshDeclaration:
    file: str                  # the STL file's path inside the wheel
    scale: tuple[float, float, float]


def read_stl(data: bytes) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (n, 3) and triangles (m, 3) of a binary STL file, shared corners merged."""
    count = int(np.frombuffer(data[80:84], "<u4")[0]) if len(data) >= 84 else -1
    if len(data) != 84 + count * STL_TRIANGLE.itemsize:
        raise ValueError("not a binary STL file (ASCII STL is not read)")
    corners = np.frombuffer(data, STL_TRIANGLE, count, 84)["corners"].reshape(-1, 3).astype(float)
    vertices, faces = np.unique(corners.round(7), axis=0, return_inverse=True)
    return vertices, faces.reshape(-1, 3)


def _vector(element: ET.Element, name: str, default: tuple[float, ...]) -> np.ndarray:
    text = element.get(name)
    return np.array([float(x) for x in text.split()] if text else default, dtype=float)


def _turn(axis: np.ndarray, angle: float) -> np.ndarray:
    """The rotation by angle about axis (Rodrigues)."""
    x, y, z = axis / np.linalg.norm(axis)
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def _pose(element: ET.Element, degrees: bool) -> np.ndarray:
    """The 4x4 pose of a body or geom in its parent's frame (euler: MuJoCo's default intrinsic
    x-y-z sequence)."""
    pose = np.eye(4)
    angles = _vector(element, "euler", (0.0, 0.0, 0.0))
    if degrees:
        angles = np.radians(angles)
    x, y, z = np.eye(3)
    pose[:3, :3] = _turn(x, angles[0]) @ _turn(y, angles[1]) @ _turn(z, angles[2])
    pose[:3, 3] = _vector(element, "pos", (0.0, 0.0, 0.0))
    return pose


def _hinged(body: ET.Element, hinge: float) -> np.ndarray:
    """The body's hinge joints (if any) turned by hinge about their axes through their points."""
    pose = np.eye(4)
    for joint in body.findall("joint"):
        if joint.get("type", "hinge") != "hinge":
            continue
        point = _vector(joint, "pos", (0.0, 0.0, 0.0))
        turn = np.eye(4)
        turn[:3, :3] = _turn(_vector(joint, "axis", (0.0, 0.0, 1.0)), hinge)
        turn[:3, 3] = point - turn[:3, :3] @ point
        pose = pose @ turn
    return pose


def declarations(assets: bytes, model_dir: str) -> tuple[dict[str, MeshDeclaration], bool]:
    """The assets include's meshes by name (files resolved against the main model's folder, as
    MuJoCo does) and whether its angles are in degrees (MuJoCo's default)."""
    root = ET.fromstring(assets)
    compiler = root.find("compiler")
    degrees = compiler is None or compiler.get("angle", "degree") == "degree"
    meshes = {}
    for mesh in root.iter("mesh"):
        file = mesh.get("file")
        name = mesh.get("name") or posixpath.splitext(posixpath.basename(file))[0]
        meshes[name] = MeshDeclaration(posixpath.normpath(posixpath.join(model_dir, file)),
                                       tuple(_vector(mesh, "scale", (1.0, 1.0, 1.0))))
    return meshes, degrees


def assemble(bodies: bytes, assets: bytes, model_dir: str, read: Callable[[str], bytes],
             hinge: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """Every mesh geom of the body tree as (vertices, triangles) in the tree's frame, with its
    hinges at `hinge` radians; read(path) gives a file of the wheel."""
    meshes, degrees = declarations(assets, model_dir)
    parts = []

    def walk(body: ET.Element, frame: np.ndarray) -> None:
        frame = frame @ _hinged(body, hinge)
        for geom in body.findall("geom"):
            name = geom.get("mesh")
            if name is None:
                continue
            if name not in meshes:
                raise ValueError(f"mesh {name!r} is not declared in the assets")
            vertices, faces = read_stl(read(meshes[name].file))
            pose = frame @ _pose(geom, degrees)
            scaled = vertices * meshes[name].scale
            parts.append((scaled @ pose[:3, :3].T + pose[:3, 3], faces))
        for child in body.findall("body"):
            walk(child, frame @ _pose(child, degrees))

    for top in ET.fromstring(bodies).findall("body"):
        walk(top, _pose(top, degrees))
    return parts
