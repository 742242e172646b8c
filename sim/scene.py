"""The table scene: a Panda at the table edge, catalog items as physical proxies, people.

World frame = robot base frame (sim/layout.py). Items are laid out by a seeded sampler
(sim/layout.py) inside an annular sector in front of the robot that the arm reaches
comfortably. Users stand around the table (default: host on the left, Furong on the
right); each holds out a palm: a small static plate with a low rim at hand height.

Rendering is optional: `render_available()` probes for a Vulkan device with
`sapien.render.RenderSystem()` (never with a failing `sapien.Scene`, which leaves
state that segfaults the next one). Without it the scene has no visual at all.
"""
from __future__ import annotations

import math
import os
import sys
from functools import lru_cache

import numpy as np
import sapien

from grounding.catalog import Item, load_catalog
from sim.assets import panda_paths
from sim.meshes import Body, SOURCES, load_body
from sim.layout import (
    TABLE_X,
    TABLE_Y,
    ObjectTruth,
    Placement,
    User,
    body_xy,
    rest_height,
    sample_layout,
    user_layout,
)

TIMESTEP = 1.0 / 250.0
TABLE_THICK = 0.05
FLOOR_Z = -0.75                  # ground plane (table height 75 cm)
FINGER_PATCH_RADIUS = 0.008       # torsional friction radius of the finger pads
PALM_SIZE = (0.16, 0.16, 0.01)   # palm plate (x, y, thickness)
PALM_RIM = 0.02                  # rim height above the plate
PALM_RIM_T = 0.004              # rim wall thickness
HOME_QPOS = np.array([0.0, -1.05, 0.0, -2.75, 0.0, 1.75, math.pi / 4, 0.04, 0.04])
OBJECT_DENSITY = 400.0           # toy-scale proxies: 10-250 g
OBJECT_FRICTION = 1.0
FINGER_FRICTION = 2.0
ROBOT_LINK_PREFIX = "panda_"


@lru_cache(maxsize=1)
def render_available() -> bool:
    """True if SAPIEN can create a render system (a Vulkan device exists)."""
    if os.environ.get("HANDOVER_NO_RENDER"):
        return False
    try:
        sapien.render.RenderSystem()
    except Exception:  # RuntimeError: failed to find a rendering device
        return False
    return True


def _physics_only_urdf(urdf):
    """A copy of the URDF without <visual> records (no render objects may be created)."""
    import re
    from pathlib import Path
    out = Path(urdf).with_name(Path(urdf).stem + "_novisual.urdf")
    if not out.is_file() or out.stat().st_mtime < Path(urdf).stat().st_mtime:
        text = Path(urdf).read_text()
        stripped = re.sub(r"<visual\b.*?</visual>", "", text, flags=re.S)
        from grounding.store import write_atomic
        write_atomic(out, stripped.encode())
    return out


def _quat_z(yaw: float) -> list[float]:
    return [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]


# rotation taking SAPIEN's x-axis primitives (capsule, cylinder) to the z axis
_X_TO_Z = sapien.Pose(q=[math.sqrt(0.5), 0.0, -math.sqrt(0.5), 0.0])


class TableScene:
    """Builds and owns one SAPIEN scene: table, Panda, items, users and (maybe) a camera.

    Build once and keep it alive; `reset(seed=..., items=...)` restores or re-lays out the
    items and sends the robot home without rebuilding the robot or the renderer.
    """

    def __init__(self, items: list[str], users=("host", "Furong"), seed: int = 0,
                 render: bool | None = None, quiet: bool = False):
        self.catalog = load_catalog()
        unknown = self.catalog.unknown(list(items))
        if unknown:
            raise KeyError(f"unknown item(s): {', '.join(unknown)}")
        if len(set(items)) != len(items):
            raise ValueError("scene items must be distinct")
        if len(set(users)) != len(users):
            raise ValueError("user names must be distinct")
        self.urdf, self.srdf = panda_paths()
        want_render = render_available() if render is None else bool(render)
        if want_render and not render_available():
            raise RuntimeError("rendering requested but no Vulkan device was found "
                               "(run .ci/install-render.sh)")
        self.render = want_render
        if not self.render and not quiet:
            print("sim: no Vulkan rendering device; physics-only mode (ground-truth perception)",
                  file=sys.stderr)
        systems = [sapien.physx.PhysxCpuSystem()]
        if self.render:
            systems.append(sapien.render.RenderSystem())
        self.scene = sapien.Scene(systems)
        self.scene.set_timestep(TIMESTEP)
        self.users = user_layout(tuple(users))
        self.object_material = self.scene.create_physical_material(
            OBJECT_FRICTION, OBJECT_FRICTION, 0.0)
        self.static_material = self.scene.create_physical_material(0.8, 0.8, 0.0)
        self._build_static()
        self._build_robot()
        self._load_bodies(quiet)
        self.camera = None
        if self.render:
            self._build_lights()
            from sim.camera import HeadCamera
            self.camera = HeadCamera(self.scene)
        self._steps = 0
        self.actors: dict[str, sapien.Entity] = {}
        self.item_names: list[str] = []
        self.layout: list[Placement] = []
        self.seed = seed
        self.reset(seed=seed, items=list(items))

    # ---- building -------------------------------------------------------------------
    def _box(self, name, half, pose, rgb, kind="static"):
        b = self.scene.create_actor_builder()
        b.add_box_collision(half_size=half, material=self.static_material)
        if self.render:
            b.add_box_visual(half_size=half, material=rgb)
        b.set_initial_pose(pose)
        return b.build_static(name=name) if kind == "static" else b.build_kinematic(name=name)

    def _build_static(self):
        ground = self.scene.add_ground(FLOOR_Z, render=self.render,
                                       render_material=[0.55, 0.55, 0.55] if self.render else None)
        self.ground = ground
        cx, cy = sum(TABLE_X) / 2, sum(TABLE_Y) / 2
        hx, hy = (TABLE_X[1] - TABLE_X[0]) / 2, (TABLE_Y[1] - TABLE_Y[0]) / 2
        self.table = self._box("table", [hx, hy, TABLE_THICK / 2],
                               sapien.Pose([cx, cy, -TABLE_THICK / 2]), [0.62, 0.48, 0.33])
        # legs only for looks (and to keep things honest when something falls)
        self.static_boxes: list[tuple[str, np.ndarray, sapien.Pose]] = [
            ("table", np.array([hx, hy, TABLE_THICK / 2]), sapien.Pose([cx, cy, -TABLE_THICK / 2]))]
        self.palms: dict[str, sapien.Entity] = {}
        for user in self.users:
            yaw = user.angle
            px, py, pz = user.palm
            bx, by = body_xy(user)
            body_half = np.array([0.11, 0.20, 0.80])
            body_pose = sapien.Pose([bx, by, FLOOR_Z + 0.80], _quat_z(yaw))
            self._box(f"{user.name}_body", body_half, body_pose, [0.35, 0.38, 0.55])
            self.static_boxes.append((f"{user.name}_body", body_half, body_pose))
            # forearm from the body to under the palm
            arm_len = math.hypot(bx - px, by - py)
            ax, ay = (bx + px) / 2, (by + py) / 2
            arm_half = np.array([arm_len / 2, 0.03, 0.025])
            arm_pose = sapien.Pose([ax, ay, pz - PALM_SIZE[2] - 0.03], _quat_z(yaw))
            self._box(f"{user.name}_arm", arm_half, arm_pose, [0.85, 0.7, 0.6])
            self.static_boxes.append((f"{user.name}_arm", arm_half, arm_pose))
            # palm plate with a low rim: objects are delivered here
            b = self.scene.create_actor_builder()
            hx_, hy_, hz_ = PALM_SIZE[0] / 2, PALM_SIZE[1] / 2, PALM_SIZE[2] / 2
            skin = [0.9, 0.75, 0.65]
            parts = [([0, 0, -hz_], [hx_, hy_, hz_])]
            rim_t = PALM_RIM_T
            for sx in (-1, 1):
                parts.append(([sx * (hx_ - rim_t), 0, PALM_RIM / 2], [rim_t, hy_, PALM_RIM / 2]))
            for sy in (-1, 1):
                parts.append(([0, sy * (hy_ - rim_t), PALM_RIM / 2], [hx_, rim_t, PALM_RIM / 2]))
            for p, h in parts:
                b.add_box_collision(sapien.Pose(p), half_size=h, material=self.static_material)
                if self.render:
                    b.add_box_visual(sapien.Pose(p), half_size=h, material=skin)
            b.set_initial_pose(sapien.Pose([px, py, pz], _quat_z(yaw)))
            self.palms[user.name] = b.build_static(name=f"{user.name}_palm")
            palm_pose = sapien.Pose([px, py, pz], _quat_z(yaw))
            for k, (p, h) in enumerate(parts):
                self.static_boxes.append((f"{user.name}_palm{k}", np.array(h),
                                          palm_pose * sapien.Pose(p)))

    def _build_robot(self):
        loader = self.scene.create_urdf_loader()
        loader.set_material(0.8, 0.8, 0.0)
        for finger in ("panda_leftfinger", "panda_rightfinger"):
            loader.set_link_material(finger, FINGER_FRICTION, FINGER_FRICTION, 0.0)
        urdf = self.urdf if self.render else _physics_only_urdf(self.urdf)
        builder = loader.load_file_as_articulation_builder(str(urdf), str(self.srdf))
        if not self.render:
            for link_builder in builder.link_builders:
                link_builder.visual_records = []
        self.robot = builder.build(fix_root_link=True)
        self.robot.set_root_pose(sapien.Pose())
        self.robot.name = "panda"
        for link in self.robot.links:
            link.disable_gravity = True
        self.joints = self.robot.get_active_joints()
        self.arm_joints = self.joints[:7]
        self.finger_joints = self.joints[7:9]
        for joint in self.arm_joints:
            joint.set_drive_property(stiffness=4000.0, damping=400.0, force_limit=500.0)
        for joint in self.finger_joints:
            joint.set_drive_property(stiffness=2000.0, damping=100.0, force_limit=40.0)
        self.links = {link.name: link for link in self.robot.links}
        # rubber pads touch over an area, not a point: give the finger contacts torsional
        # friction (PhysX patch radius), or long thin objects pivot about the closing axis
        for finger in ("panda_leftfinger", "panda_rightfinger"):
            for shape in self.links[finger].get_collision_shapes():
                shape.set_patch_radius(FINGER_PATCH_RADIUS)
                shape.set_min_patch_radius(FINGER_PATCH_RADIUS)
        self.tcp = self.links["panda_hand_tcp"]
        self.robot_entity_ids = {link.entity.per_scene_id for link in self.robot.links}

    def _load_bodies(self, quiet: bool) -> None:
        """The items' mesh bodies from the set-up cache; an absent one keeps its primitive."""
        self.bodies: dict[str, Body] = {}
        missing = []
        for source in SOURCES:
            if source.item not in self.catalog.names:
                continue
            body = load_body(self.catalog.item(source.item))
            if body is None:
                missing.append(source.item)
            else:
                self.bodies[source.item] = body
        if missing and not quiet:
            print(f"sim: no mesh body for {', '.join(missing)} (run `make setup`); "
                  "using their primitives", file=sys.stderr)

    def _build_lights(self):
        self.scene.set_ambient_light([0.45, 0.45, 0.45])
        self.scene.add_directional_light([0.3, 0.2, -1.0], [0.8, 0.8, 0.8], shadow=False)
        self.scene.add_point_light([0.4, 0.0, 1.2], [0.6, 0.6, 0.6], shadow=False)

    def _build_item(self, item: Item) -> sapien.Entity:
        b = self.scene.create_actor_builder()
        l, w, h = (float(v) for v in item.size)
        mat, dens = self.object_material, OBJECT_DENSITY
        rgb = list(item.rgb)
        body = self.bodies.get(item.name)
        if body is not None:
            if body.parts > 1:
                b.add_multiple_convex_collisions_from_file(str(body.collision), material=mat,
                                                           density=dens)
            else:
                b.add_convex_collision_from_file(str(body.collision), material=mat, density=dens)
            if self.render:
                b.add_visual_from_file(str(body.visual),
                                       material=sapien.render.RenderMaterial(base_color=rgb + [1.0]))
        elif item.shape == "box":
            b.add_box_collision(half_size=[l / 2, w / 2, h / 2], material=mat, density=dens)
            if self.render:
                b.add_box_visual(half_size=[l / 2, w / 2, h / 2], material=rgb)
        elif item.shape == "cylinder":
            radius = max(l, w) / 2
            b.add_cylinder_collision(_X_TO_Z, radius=radius, half_length=h / 2, material=mat,
                                     density=dens)
            if self.render:
                b.add_cylinder_visual(_X_TO_Z, radius=radius, half_length=h / 2, material=rgb)
        elif item.shape == "sphere":
            radius = max(l, w, h) / 2
            b.add_sphere_collision(radius=radius, material=mat, density=dens)
            if self.render:
                b.add_sphere_visual(radius=radius, material=rgb)
        elif item.shape == "capsule":
            radius = min(w, h) / 2
            half_length = max(l / 2 - radius, 0.001)
            b.add_capsule_collision(radius=radius, half_length=half_length, material=mat,
                                    density=dens)
            if self.render:
                b.add_capsule_visual(radius=radius, half_length=half_length, material=rgb)
        else:
            raise ValueError(f"unknown shape {item.shape!r} for {item.name}")
        actor = b.build(name=item.name)
        body = actor.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent)
        body.linear_damping = 0.1
        body.angular_damping = 0.3
        return actor

    # ---- state ----------------------------------------------------------------------
    def reset(self, seed: int | None = None, items: list[str] | None = None) -> None:
        """Restore the layout (same seed) or lay out anew; the robot goes home, gripper open."""
        if seed is not None:
            self.seed = seed
        if items is not None and list(items) != self.item_names:
            unknown = self.catalog.unknown(list(items))
            if unknown:
                raise KeyError(f"unknown item(s): {', '.join(unknown)}")
            for name in list(self.actors):
                if name not in items:
                    self.scene.remove_entity(self.actors.pop(name))
            for name in items:
                if name not in self.actors:
                    self.actors[name] = self._build_item(self.catalog.item(name))
            self.item_names = list(items)
        self.layout = sample_layout([self.catalog.item(n) for n in self.item_names], self.seed,
                                    self.users)
        for place in self.layout:
            actor = self.actors[place.name]
            z = rest_height(self.catalog.item(place.name)) + 0.0005
            actor.set_pose(sapien.Pose([place.xy[0], place.xy[1], z], _quat_z(place.yaw)))
            body = actor.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent)
            body.set_linear_velocity([0, 0, 0])
            body.set_angular_velocity([0, 0, 0])
        self.robot.set_qpos(HOME_QPOS)
        self.robot.set_qvel(np.zeros(len(HOME_QPOS)))
        self.hold(HOME_QPOS)
        self.settle(60)

    def place_item(self, name: str, x: float, y: float, yaw: float = 0.0) -> None:
        """Put an item at (x, y) on the table (for tests and, later, direct commands)."""
        actor = self.actors[name]
        z = rest_height(self.catalog.item(name)) + 0.0005
        actor.set_pose(sapien.Pose([x, y, z], _quat_z(yaw)))
        body = actor.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent)
        body.set_linear_velocity([0, 0, 0])
        body.set_angular_velocity([0, 0, 0])

    def hold(self, qpos: np.ndarray) -> None:
        """Set every drive target to qpos (9 values: 7 arm + 2 fingers)."""
        for joint, q in zip(self.joints, qpos):
            joint.set_drive_target(float(q))
            joint.set_drive_velocity_target(0.0)

    def step(self, n: int = 1) -> None:
        for _ in range(n):
            self.scene.step()
        self._steps += n

    def settle(self, n: int = 100) -> None:
        self.step(n)

    @property
    def steps(self) -> int:
        return self._steps

    @property
    def sim_time(self) -> float:
        return self._steps * TIMESTEP

    def item(self, name: str) -> Item:
        return self.catalog.item(name)

    def user(self, name: str) -> User:
        for user in self.users:
            if user.name == name:
                return user
        raise KeyError(name)

    def object_pose(self, name: str) -> sapien.Pose:
        return self.actors[name].get_pose()

    def entity_labels(self) -> dict[int, str]:
        """per-scene entity id -> item name (the 'detector' stand-in for segmentation)."""
        return {actor.per_scene_id: name for name, actor in self.actors.items()}

    def ground_truth(self) -> list[ObjectTruth]:
        out = []
        for name in self.item_names:
            actor = self.actors[name]
            pose = actor.get_pose()
            item = self.catalog.item(name)
            rot = pose.to_transformation_matrix()[:3, :3]
            yaw = math.atan2(rot[1, 0], rot[0, 0])
            out.append(ObjectTruth(name, actor.per_scene_id, tuple(float(v) for v in pose.p),
                                   tuple(float(v) for v in item.size), yaw,
                                   tuple(item.rgb), item.colour, item.shape))
        return out

    def surface_points(self, name: str) -> np.ndarray:
        """A few points on the body's surface, in world coordinates (for distances)."""
        item = self.catalog.item(name)
        l, w, h = (float(v) for v in item.size)
        if name in self.bodies:
            g = self.bodies[name].surface
        elif item.shape == "box":
            g = np.array([[sx * l / 2, sy * w / 2, sz * h / 2]
                          for sx in (-1, 0, 1) for sy in (-1, 0, 1) for sz in (-1, 0, 1)])
        elif item.shape == "cylinder":
            r = max(l, w) / 2
            ang = np.linspace(0, 2 * math.pi, 12, endpoint=False)
            g = np.array([[r * math.cos(a), r * math.sin(a), z] for a in ang
                          for z in (-h / 2, 0, h / 2)] + [[0, 0, -h / 2], [0, 0, h / 2]])
        elif item.shape == "sphere":
            r = max(l, w, h) / 2
            g = np.vstack([np.eye(3) * r, -np.eye(3) * r])
        else:  # capsule along x
            r = min(w, h) / 2
            g = np.array([[sx * (l / 2 - r) + dx, dy, dz] for sx in (-1, 0, 1)
                          for dx, dy, dz in ((0, 0, r), (0, 0, -r), (0, r, 0), (0, -r, 0))]
                         + [[l / 2, 0, 0], [-l / 2, 0, 0]])
        m = self.object_pose(name).to_transformation_matrix()
        return g @ m[:3, :3].T + m[:3, 3]

    def distance_to_palm(self, name: str, user: str) -> float:
        """Gap between the item and the palm's top surface (0 when resting on it)."""
        u = self.user(user)
        pts = self.surface_points(name)
        c, s = math.cos(u.angle), math.sin(u.angle)
        rel = pts - np.array(u.palm)
        local_x = rel[:, 0] * c + rel[:, 1] * s
        local_y = -rel[:, 0] * s + rel[:, 1] * c
        hx, hy = PALM_SIZE[0] / 2, PALM_SIZE[1] / 2
        dx = np.maximum(np.abs(local_x) - hx, 0.0)
        dy = np.maximum(np.abs(local_y) - hy, 0.0)
        dz = np.maximum(rel[:, 2], 0.0) + np.maximum(-rel[:, 2] - 0.05, 0.0)
        return float(np.sqrt(dx ** 2 + dy ** 2 + dz ** 2).min())

    def tcp_pose(self) -> sapien.Pose:
        return self.tcp.entity_pose

    def qpos(self) -> np.ndarray:
        return np.asarray(self.robot.get_qpos(), dtype=float)
