"""The Robot behind `handover chat`: one long-lived SAPIEN HandoverSimulator for the chat's scene.

    robot = SimRobot(("bottle", "apple", "book"), ("host", "Furong"))   # builds the simulator
    robot.hand_over("bottle", "Furong")  # -> Outcome(True, "delivered onto Furong's palm in 1.8 s")

Every simulator call (build, handover, reset) runs on one worker thread that owns the SAPIEN
scene, so the build can overlap with loading the language models (`background=True`, then
`wait_ready()`), and a long handover never runs on a thread the REPL needs. After each handover
the layout is restored, so an object handed over is back on the table for the next request.
"""
from __future__ import annotations

import queue
import threading
from concurrent.futures import Future
from pathlib import Path

from agent.decision import Outcome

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
        self.build_s = time.perf_counter() - started

    def _run_handover(self, item: str, to: str) -> Outcome:
        from sim.quiet import stdout_to_stderr
        render_dir = self.snapshot_dir if self.rendering else None
        try:
            with stdout_to_stderr():
                result = self._sim.handover(item, to, render_dir=render_dir)
        except KeyError as exc:  # UnknownName: an item or person the simulation does not have
            return Outcome(False, str(exc).strip("'\""))
        except Exception as exc:  # noqa: BLE001 - a simulator bug must not end the chat
            return Outcome(False, f"simulation error: {type(exc).__name__}: {exc}")
        finally:
            self._restore_layout()
        snapshot = result.snapshots[-1] if result.snapshots else None
        return Outcome(result.success, describe(result), snapshot)

    def _restore_layout(self) -> None:
        from sim.quiet import stdout_to_stderr
        try:
            with stdout_to_stderr():
                self._sim.reset()
        except Exception:  # noqa: BLE001 - the next handover reports whatever is wrong
            pass

    # -- the Robot protocol -------------------------------------------------------------------
    def wait_ready(self) -> None:
        """Block until the simulator is built; raises SimUnavailable if it could not be."""
        self._ready.result()

    @property
    def ready(self) -> bool:
        return self._ready.done() and self._ready.exception() is None

    def hand_over(self, item: str, to: str) -> Outcome:
        try:
            self.wait_ready()
        except SimUnavailable as exc:
            return Outcome(False, str(exc))
        return self._submit(self._run_handover, item, to).result()

    def close(self) -> None:
        self._jobs.put(None)


def describe(result) -> str:
    """One line for a HandoverResult: "delivered 3 cm from Furong's palm in 1.1 s" or the reason."""
    if not result.success:
        return result.reason or f"the {result.item} did not reach {result.to}'s palm"
    cm = result.distance_m * 100
    where = f"onto {result.to}'s palm" if cm < 0.5 else f"{cm:.0f} cm from {result.to}'s palm"
    return f"delivered {where} in {result.wall_s:.1f} s"
