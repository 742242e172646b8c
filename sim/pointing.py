"""The speaker's pointing arm in the simulation, as a visual (the shoulder is in sim/layout.py).

The arm is a capsule ending at the fingertip along the (noisy) pointing ray, with a thin line on
to a small marker where the ray meets the table (Kulecki et al. Fig. 8). All are visual only:
no collision, so physics, planning and perception (which drops unlabelled clusters) ignore them.
"""
from __future__ import annotations

import math

import numpy as np
import sapien

from grounding.gesture import ARM_LENGTH, Pointing
from sim.layout import TABLE_X, TABLE_Y

ARM_RADIUS = 0.03
SKIN = [0.85, 0.7, 0.6]
MARKER = [0.1, 0.8, 0.2]


def _x_to(direction: np.ndarray) -> list[float]:
    """The quaternion (w, x, y, z) turning the x axis (SAPIEN's capsule axis) onto direction."""
    axis = np.cross([1.0, 0.0, 0.0], direction)
    sin, cos = float(np.linalg.norm(axis)), float(direction[0])
    if sin < 1e-9:
        return [1.0, 0.0, 0.0, 0.0] if cos > 0 else [0.0, 0.0, 0.0, 1.0]
    half = math.atan2(sin, cos) / 2
    axis = axis / sin
    return [math.cos(half), *(math.sin(half) * axis)]


class PointingArm:
    """The arm and its table marker in one rendered scene; show() moves them, hide() removes them."""

    def __init__(self, scene: sapien.Scene):
        self.scene = scene
        self.entities: list[sapien.Entity] = []

    def _visual(self, pose: sapien.Pose, add) -> None:
        builder = self.scene.create_actor_builder()
        add(builder)
        entity = sapien.Entity()
        entity.add_component(builder.build_render_component())
        entity.set_pose(pose)
        self.scene.add_entity(entity)
        self.entities.append(entity)

    def show(self, pointing: Pointing) -> None:
        self.hide()
        d = np.asarray(pointing.direction)
        centre = np.asarray(pointing.origin) - d * ARM_LENGTH / 2  # the arm ends at the fingertip
        half = ARM_LENGTH / 2 - ARM_RADIUS
        self._visual(sapien.Pose(centre, _x_to(d)),
                     lambda b: b.add_capsule_visual(radius=ARM_RADIUS, half_length=half, material=SKIN))
        spot = pointing.table_spot()
        if spot is not None and TABLE_X[0] < spot[0] < TABLE_X[1] and TABLE_Y[0] < spot[1] < TABLE_Y[1]:
            self._visual(sapien.Pose([spot[0], spot[1], 0.004]),
                         lambda b: b.add_sphere_visual(radius=0.012, material=MARKER))
            # a thin line from the fingertip to the spot, so the ray shows in the head camera
            reach = float(np.linalg.norm(np.array([*spot, 0.0]) - pointing.origin))
            self._visual(sapien.Pose(np.asarray(pointing.origin) + d * reach / 2, _x_to(d)),
                         lambda b: b.add_capsule_visual(radius=0.002, half_length=reach / 2, material=MARKER))

    def hide(self) -> None:
        for entity in self.entities:
            self.scene.remove_entity(entity)
        self.entities = []
