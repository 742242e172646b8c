"""Glue: the scene's head camera (or its ground truth) -> grounding.perception objects."""
from __future__ import annotations

from grounding.perception import DetectedObject, from_ground_truth, segment_objects
from sim.layout import TABLE_X, TABLE_Y
from sim.scene import TableScene


def perceive(scene: TableScene, use_camera: bool | None = None) -> list[DetectedObject]:
    """Camera perception when the scene renders, simulator ground truth otherwise."""
    if use_camera is None:
        use_camera = scene.camera is not None
    if not use_camera:
        return from_ground_truth(scene.ground_truth())
    if scene.camera is None:
        raise RuntimeError("camera perception needs rendering")
    frame = scene.camera.capture()
    mask = frame.valid
    return segment_objects(frame.points[mask], frame.rgb[mask], frame.seg[mask],
                           labels=scene.entity_labels(), exclude_ids=scene.robot_entity_ids,
                           bounds=((TABLE_X[0] + 0.02, TABLE_X[1] - 0.02),
                                   (TABLE_Y[0] + 0.02, TABLE_Y[1] - 0.02)))
