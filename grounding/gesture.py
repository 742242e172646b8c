"""Pointing (Kulecki et al. 3.8-3.9): which object a pointing ray indicates, where it meets the table.

A pointing gesture is a ray from the speaker's fingertip along the finger (Kulecki's index finger
MCP-to-tip vector, W = TIP in Eq. 2): the arm reaches out towards the object, and the finger's
direction carries the angular error. An object's probability of being the one pointed at falls
off as a Gaussian in the angle between the ray and the direction to the object's centre, the
angle whose sine is Kulecki's Eq. 1 distance over the distance to the object (an angle, not a
distance, because pointing errors are angular: a far object lies further from the ray than a
near one for the same error). The Gaussian is as wide as the ray is uncertain: a tracker states
its angular error, and a fixed width would trust a 10-degree ray as much as an exact one. The
pointed spot on the table is the ray-plane intersection of Eq. 2-5. People's positions are
passed in (grounding never imports the simulator).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from grounding.fusion import Evidence
from grounding.perception import DetectedObject

ARM_LENGTH = 0.62  # shoulder to fingertip, metres
HAND_NOISE_M = 0.01  # where the hand is seen (a hand tracker's landmark error), per axis
Vector = tuple[float, float, float]


@dataclass(frozen=True)
class Width:
    """The likelihood's width for a ray: hypot(base, scale * the ray's stated error), degrees."""
    base_deg: float
    scale: float = 0.0  # 0: one width whatever the ray's error

    def of(self, noise_deg: float) -> float:
        return math.hypot(self.base_deg, self.scale * noise_deg)

    def __str__(self) -> str:
        return f"{self.base_deg:g}°" if self.scale == 0 else f"√({self.base_deg:g}² + ({self.scale:g}·noise)²)°"


# Calibrated with fusion.EPSILON on corpora/dev/gesture_tune.jsonl (`handover eval
# corpora/dev/gesture_tune.jsonl --calibrate --draws 20`: best expected fused top-1 over 0, 5 and
# 10 degrees of noise, 0.927; the base is flat from 2 to 6; the old fixed 10 degrees: 0.921).
WIDTH = Width(5.0, 1.5)


def _unit(v: np.ndarray) -> np.ndarray:
    norm = float(np.linalg.norm(v))
    if norm < 1e-9:
        raise ValueError("a pointing direction needs a length")
    return v / norm


@dataclass(frozen=True)
class Pointing:
    origin: Vector     # the fingertip
    direction: Vector  # unit vector along the finger
    noise_deg: float = 0.0  # the direction's stated root-mean-square error (the tracker's)

    def offsets(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(distance along the ray, distance from the ray: Eq. 1) of each point (N x 3)."""
        p = np.asarray(self.direction)
        m = np.asarray(points, dtype=float).reshape(-1, 3) - np.asarray(self.origin)
        return m @ p, np.linalg.norm(np.cross(p, m), axis=1)

    def angles(self, points: np.ndarray) -> np.ndarray:
        """The angle (radians) between the ray and the direction to each point; pi behind it."""
        along, across = self.offsets(points)
        return np.where(along > 0, np.arctan2(across, along), math.pi)

    def table_spot(self, height: float = 0.0) -> tuple[float, float] | None:
        """Where the ray meets the table plane z = height (Eq. 3-5), or None if it never does."""
        wx, wy, wz = self.origin
        px, py, pz = self.direction
        if pz >= -1e-6:
            return None
        t = (height - wz) / pz  # Eq. 4
        if t <= 0:
            return None
        return float(px * t + wx), float(py * t + wy)  # Eq. 5


def point_towards(shoulder: Sequence[float], target: Sequence[float], noise_deg: float,
                  rng: np.random.Generator) -> Pointing:
    """A person pointing at target: the arm reaches out from the shoulder towards it, and the
    finger is off by a random angle whose root mean square is noise_deg (a 2-D Gaussian on the
    two axes across the true direction); the hand is seen within about a centimetre."""
    s, t = np.asarray(shoulder, dtype=float), np.asarray(target, dtype=float)
    d = _unit(t - s)
    o = s + d * min(ARM_LENGTH, 0.8 * float(np.linalg.norm(t - s))) + rng.normal(0.0, HAND_NOISE_M, 3)
    d = _unit(t - o)
    across = np.cross(d, [0.0, 0.0, 1.0])
    u = _unit(across if np.linalg.norm(across) > 1e-6 else np.cross(d, [1.0, 0.0, 0.0]))
    v = np.cross(d, u)
    a, b = rng.normal(0.0, math.radians(noise_deg) / math.sqrt(2), size=2)
    angle = math.hypot(a, b)
    if angle > 0:
        d = math.cos(angle) * d + math.sin(angle) * (a * u + b * v) / angle
    return Pointing(tuple(float(x) for x in o), tuple(float(x) for x in _unit(d)), float(noise_deg))


def likelihood(angles: np.ndarray, width: float) -> np.ndarray:
    """Per object, how well the ray fits pointing at it: 1 on the ray, exp(-1/2) at one width (degrees)."""
    return np.exp(-0.5 * (np.asarray(angles) / math.radians(width)) ** 2)


def pointed(pointing: Pointing, objects: Sequence[DetectedObject]) -> Evidence:
    """The gesture's evidence: each perceived object's probability of being the one pointed at."""
    if not objects:
        return Evidence("gesture", (), ())
    angles = pointing.angles(np.array([o.centroid for o in objects]))
    return Evidence("gesture", tuple(o.name for o in objects),
                    tuple(float(h) for h in likelihood(angles, WIDTH.of(pointing.noise_deg))))
