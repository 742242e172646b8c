"""A fixed head camera over the table: RGB, camera-space positions and segmentation.

Only imported when rendering is available. Pictures: "Color" (float RGBA), "Position"
(OpenGL camera-space xyz, depth = -z, w < 1 on geometry), "Segmentation" (uint32;
channel 1 = per-scene entity id). Points are returned in the world (= robot base) frame.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sapien

CAM_POS = (1.10, 0.0, 0.95)
CAM_LOOK_AT = (0.40, 0.0, 0.0)
WIDTH, HEIGHT, FOVY = 640, 480, math.radians(55)


def look_at(eye, target, up=(0.0, 0.0, 1.0)) -> sapien.Pose:
    """SAPIEN camera pose (x forward, y left, z up) at eye looking at target."""
    eye, target, up = (np.asarray(v, dtype=float) for v in (eye, target, up))
    fwd = target - eye
    fwd /= np.linalg.norm(fwd)
    left = np.cross(up, fwd)
    if np.linalg.norm(left) < 1e-6:
        left = np.cross([0.0, 1.0, 0.0], fwd)
    left /= np.linalg.norm(left)
    upv = np.cross(fwd, left)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = fwd, left, upv, eye
    return sapien.Pose(m)


@dataclass
class Frame:
    rgb: np.ndarray        # HxWx3 uint8
    points: np.ndarray     # HxWx3 float32, world frame
    valid: np.ndarray      # HxW bool (hit geometry)
    seg: np.ndarray        # HxW int64 entity per-scene id
    render_s: float


class HeadCamera:
    def __init__(self, scene: sapien.Scene, eye=CAM_POS, target=CAM_LOOK_AT,
                 width=WIDTH, height=HEIGHT, fovy=FOVY):
        self.scene = scene
        self.camera = scene.add_camera("head_camera", width, height, fovy, 0.05, 5.0)
        self.camera.entity.set_pose(look_at(eye, target))
        self.frames = 0
        self.render_times: list[float] = []

    def capture(self) -> Frame:
        t0 = time.perf_counter()
        self.scene.update_render()
        self.camera.take_picture()
        rgba = self.camera.get_picture("Color")
        pos = self.camera.get_picture("Position")
        seg = self.camera.get_picture("Segmentation")
        dt = time.perf_counter() - t0
        self.frames += 1
        self.render_times.append(dt)
        model = self.camera.get_model_matrix()
        valid = pos[..., 3] < 1.0
        xyz = pos[..., :3].reshape(-1, 3) @ model[:3, :3].T + model[:3, 3]
        rgb = (np.clip(rgba[..., :3], 0, 1) * 255).astype(np.uint8)
        return Frame(rgb, xyz.reshape(pos.shape[0], pos.shape[1], 3).astype(np.float32), valid,
                     seg[..., 1].astype(np.int64), dt)

    def save_png(self, path: Path, frame: Frame | None = None) -> Path:
        import cv2
        frame = frame or self.capture()
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        cv2.imwrite(str(path), cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2BGR))
        return path
