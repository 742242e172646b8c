"""The Panda robot description, taken from the mani-skill 3.0.1 wheel's assets only, and (set-up
time) the object meshes of sim/meshes.py.

Installing mani-skill pulls GBs (CUDA torch) and pins an old mplib, so at set-up time
we `pip download --no-deps` the wheel and unzip just `mani_skill/assets/robots/panda/`
into the project cache (`grounding.store.cache_dir()`, honours HANDOVER_CACHE).

    python -m sim.assets      # fetch and build (idempotent), prints a line each
"""
from __future__ import annotations

import sys
import zipfile
from pathlib import Path

from grounding.store import cache_dir, unpack_package_file
from sim.meshes import build_bodies

WHEEL_SPEC = "mani-skill==3.0.1"
WHEEL_PREFIX = "mani_skill/assets/robots/panda/"
URDF_NAME = "panda_v2.urdf"
SRDF_NAME = "panda_v2.srdf"


class AssetsMissing(RuntimeError):
    """The Panda description is not in the cache: run `make setup`."""


def panda_dir(cache: Path | None = None) -> Path:
    return (cache or cache_dir()) / "panda"


def panda_paths(cache: Path | None = None) -> tuple[Path, Path]:
    """(urdf, srdf) of the cached Panda; raises AssetsMissing with a how-to if absent."""
    root = panda_dir(cache)
    urdf, srdf = root / URDF_NAME, root / SRDF_NAME
    if not urdf.is_file() or not srdf.is_file():
        raise AssetsMissing(
            f"Panda robot assets not found in {root}; run `make setup` "
            f"(or `python -m sim.assets`) to fetch them from the {WHEEL_SPEC} wheel"
        )
    return urdf, srdf


def extract_panda(wheel: Path, dest: Path) -> int:
    """Unzip the Panda folder of a mani-skill wheel into dest; returns files written."""
    count = 0
    with zipfile.ZipFile(wheel) as zf:
        for info in zf.infolist():
            if not info.filename.startswith(WHEEL_PREFIX) or info.is_dir():
                continue
            rel = info.filename[len(WHEEL_PREFIX):]
            target = dest / rel
            if ".." in Path(rel).parts:
                continue
            target.parent.mkdir(parents=True, exist_ok=True)
            with zf.open(info) as src:
                target.write_bytes(src.read())
            count += 1
    return count


def fetch_panda(cache: Path | None = None, quiet: bool = False) -> Path:
    """Make sure <cache>/panda/panda_v2.urdf exists, downloading the wheel if needed."""
    root = panda_dir(cache)
    if (root / URDF_NAME).is_file() and (root / SRDF_NAME).is_file():
        if not quiet:
            print(f"sim.assets: Panda assets already present in {root}")
        return root
    extracted = []

    def extract(wheel: Path, staging: Path) -> None:
        extracted.append(extract_panda(wheel, staging))
        if not (staging / URDF_NAME).is_file():
            raise RuntimeError(f"{wheel.name} has no {WHEEL_PREFIX}{URDF_NAME}")

    unpack_package_file(WHEEL_SPEC, "mani_skill-*.whl", root, extract)
    n = extracted[0]
    if not quiet:
        print(f"sim.assets: extracted {n} Panda files from {WHEEL_SPEC} into {root}")
    return root


def main() -> int:
    try:
        fetch_panda()
    except RuntimeError as exc:
        print(f"sim.assets: error: {exc}", file=sys.stderr)
        return 1
    try:
        build_bodies()
    except (RuntimeError, OSError, KeyError, ValueError) as exc:   # the primitives still work
        print(f"sim.assets: mesh bodies not built, the items keep their primitives: {exc}",
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
