"""Glue: the scene's head camera (or its ground truth) -> grounding.perception objects."""
from __future__ import annotations

import numpy as np

from grounding.perception import DetectedObject, from_ground_truth, segment_objects
from sim.layout import TABLE_X, TABLE_Y
from sim.scene import TableScene

BACKGROUND_STRIDE = 3


def perceive(scene: TableScene, use_camera: bool | None = None) -> list[DetectedObject]:
    """Camera perception when the scene renders, simulator ground truth otherwise."""
    if use_camera is None:
        use_camera = scene.camera is not None
    if not use_camera:
        return from_ground_truth(scene.ground_truth())
    if scene.camera is None:
        raise RuntimeError("camera perception needs rendering")
    frame = scene.camera.capture()
    labels = scene.entity_labels()
    # the background is thinned out (every third pixel each way): the table plane's fit needs
    # far fewer points than the camera gives, and it took half of perception's time
    sparse = np.zeros_like(frame.valid)
    sparse[::BACKGROUND_STRIDE, ::BACKGROUND_STRIDE] = True
    mask = frame.valid & (sparse | np.isin(frame.seg, list(labels)))
    return segment_objects(frame.points[mask], frame.rgb[mask], frame.seg[mask],
                           labels=labels, exclude_ids=scene.robot_entity_ids,
                           bounds=((TABLE_X[0] + 0.02, TABLE_X[1] - 0.02),
                                   (TABLE_Y[0] + 0.02, TABLE_Y[1] - 0.02)))
