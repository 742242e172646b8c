"""The Robot behind `handover chat`: one long-lived SAPIEN HandoverSimulator for the chat's scene,
with an arm session (sim.arm) for the direct commands.

    robot = SimRobot(("bottle", "apple", "book"), ("host", "Furong"))   # builds the simulator
    robot.hand_over("bottle", "Furong")  # -> Outcome(True, "delivered onto Furong's palm in 1.8 s")
    robot.run(Step(Op.GRASP, item="apple")); robot.held  # -> "apple"

Every simulator call (build, handover, command, reset) runs on one worker thread that owns the
SAPIEN scene, so the build can overlap with loading the language models (`background=True`,
then `wait_ready()`), and a long handover never runs on a thread the REPL needs. An object
handed over is taken by the person and put back where it was, ready for the next request.
"""
from __future__ import annotations

import queue
import threading
from concurrent.futures import Future
from pathlib import Path

from agent.dialogue.decision import Outcome
from sim.program import Step

PHYSICS_ONLY_NOTICE = ("sim: no Vulkan rendering device; physics-only simulation "
                       "(ground-truth perception, no snapshots)")


class SimUnavailable(RuntimeError):
    """The simulator could not be built (missing assets, no sapien/mplib, a bad scene, ...)."""


class SimRobot:
    """Robot protocol over one HandoverSimulator, built once for the chat's scene and users."""

    def __init__(self, scene: tuple[str, ...] | list[str], users: tuple[str, ...] | list[str],
                 seed: int = 0, render: bool | None = None,
                 snapshot_dir: str | Path | None = None, background: bool = False):
        self.scene = tuple(scene)
        self.users = tuple(users)
        self.seed = seed
        self.snapshot_dir = Path(snapshot_dir) if snapshot_dir is not None else None
        self.rendering = False
        self.notice: str | None = None       # one line for the user (physics-only), or None
        self.build_s: float | None = None
        self._sim = None
        self._arm_session = None   # sim.arm.ArmSession: the hand, saved positions (worker thread)
        self._arm = None      # the speaker's pointing arm (sim.pointing), made on first use
        self._pointings = 0
        self._jobs: queue.Queue = queue.Queue()
        # A daemon thread: ending the chat never waits for a handover in flight.
        self._worker = threading.Thread(target=self._work, name="handover-sim", daemon=True)
        self._worker.start()
        self._ready = self._submit(self._build, render)
        if not background:
            self.wait_ready()

    # -- the worker thread --------------------------------------------------------------------
    def _work(self) -> None:
        while True:
            job = self._jobs.get()
            if job is None:
                return
            future, fn, args = job
            if not future.set_running_or_notify_cancel():
                continue
            try:
                future.set_result(fn(*args))
            except BaseException as exc:  # noqa: BLE001 - handed to the caller via the future
                future.set_exception(exc)

    def _submit(self, fn, *args) -> Future:
        future: Future = Future()
        self._jobs.put((future, fn, args))
        return future

    def _build(self, render: bool | None) -> None:
        import time
        started = time.perf_counter()
        try:
            from sim.assets import AssetsMissing, panda_paths
            from sim.quiet import stdout_to_stderr
        except ImportError as exc:
            raise SimUnavailable(f"simulation unavailable: {exc}") from exc
        try:
            panda_paths()
        except AssetsMissing as exc:
            raise SimUnavailable(f"simulation unavailable: {exc}") from exc
        try:
            with stdout_to_stderr():  # mplib / OMPL print to fd 1
                from sim.handover import HandoverSimulator
                from sim.scene import render_available
                if render is None:
                    render = render_available()
                self._sim = HandoverSimulator(list(self.scene), users=self.users, seed=self.seed,
                                              render=render, quiet=True)
        except SimUnavailable:
            raise
        except Exception as exc:  # noqa: BLE001 - any build failure means "no simulation"
            message = str(exc).strip("'\"") or type(exc).__name__
            raise SimUnavailable(f"simulation unavailable: {message}") from exc
        self.rendering = self._sim.table.camera is not None
        self.notice = None if self.rendering else PHYSICS_ONLY_NOTICE
        from sim.arm import ArmSession
        self._arm_session = ArmSession(self._sim)
        self.build_s = time.perf_counter() - started

    def _call(self, fn, *args) -> Outcome:
        """Run an arm-session call (on the worker thread) and turn its ArmResult into an Outcome."""
        from sim.quiet import stdout_to_stderr
        try:
            with stdout_to_stderr():
                result = fn(*args)
        except KeyError as exc:  # UnknownName: an item or person the simulation does not have
            return Outcome(False, str(exc).strip("'\""))
        except Exception as exc:  # noqa: BLE001 - a simulator bug must not end the chat
            return Outcome(False, f"simulation error: {type(exc).__name__}: {exc}")
        return Outcome(result.success, result.detail, result.snapshot)

    def _restart(self, scene: tuple[str, ...]) -> None:
        from sim.arm import ArmSession
        from sim.quiet import stdout_to_stderr
        with stdout_to_stderr():
            self._sim.reset(seed=self.seed, items=list(scene))
        self.scene = scene
        self._arm_session = ArmSession(self._sim)

    # -- the Robot protocol -------------------------------------------------------------------
    def wait_ready(self) -> None:
        """Block until the simulator is built; raises SimUnavailable if it could not be."""
        self._ready.result()

    @property
    def ready(self) -> bool:
        return self._ready.done() and self._ready.exception() is None

    def _arm_call(self, fn, *args) -> Outcome:
        try:
            self.wait_ready()
        except SimUnavailable as exc:
            return Outcome(False, str(exc))
        return self._submit(self._call, fn, *args).result()

    def hand_over(self, item: str, to: str) -> Outcome:
        render_dir = self.snapshot_dir if self.rendering else None
        return self._arm_call(lambda: self._arm_session.hand_over(item, to, render_dir))

    def run(self, step: Step) -> Outcome:
        return self._arm_call(lambda: self._arm_session.run(step))

    def execute(self, program: tuple[Step, ...]) -> Outcome:
        return self._arm_call(lambda: self._arm_session.execute(program))

    def stop(self) -> bool:
        """Called from any thread: a program that runs stops after its current step."""
        arm = self._arm_session
        if arm is None or not arm.running:
            return False
        arm.halt.set()
        return True

    @property
    def held(self) -> str | None:
        return self._arm_session.holding if self._arm_session else None

    @property
    def saved_positions(self) -> int:
        return len(self._arm_session.waypoints) if self._arm_session else 0

    def restart(self, scene: tuple[str, ...] | list[str]) -> None:
        """A fresh table (this scene, the same people) and a fresh arm session, without
        rebuilding the simulator: for running one dialogue after another."""
        self.wait_ready()
        self._submit(self._restart, tuple(scene)).result()

    def perceive(self) -> list:
        """The table as the robot's camera sees it now (its ground truth when it cannot render)."""
        self.wait_ready()
        return self._submit(self._sim.perceive).result()

    def show_pointing(self, pointing) -> str | None:
        """Draw the speaker's arm along a pointing ray (None lowers it); a snapshot when rendering."""
        self.wait_ready()
        return self._submit(self._show_pointing, pointing).result()

    def _show_pointing(self, pointing) -> str | None:
        if not self.rendering:  # a physics-only scene may create no visual at all
            return None
        from sim.pointing import PointingArm
        self._arm = self._arm or PointingArm(self._sim.table.scene)
        if pointing is None:
            self._arm.hide()
            return None
        self._arm.show(pointing)
        if self.snapshot_dir is None:
            return None
        self._pointings += 1
        path = self.snapshot_dir / f"pointing_{self._pointings}.png"
        return str(self._sim.table.camera.save_png(path))

    def close(self) -> None:
        self._jobs.put(None)
