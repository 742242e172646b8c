"""Build the spoken sets as WAV files in a cache folder (never committed):

    python corpora/tools/make_speech.py [--set test|dev|all] [--out DIR]

test  corpora/speech/test.txt: every sentence in 2 voices (espeak-ng en-us, Piper joe) x 3 speeds
dev   corpora/dev/dev.jsonl: one clip per line, voice and speed taking turns by line, for the
      dev-set MRR from audio (agent/voice_bench.py)

Each clip: text to speech, then sox resamples it to 16 kHz, pads it with 0.1-1.0 s of silence at
each end and mixes in pink noise at 15-35 dB SNR (or none, one clip in four). Deterministic:
a fixed seed draws the silences and noise levels, sox runs in repeatable mode (-R) and Piper's
noise scales are 0, so a rerun writes the same samples. Each set's folder has manifest.jsonl:
{"id", "file", "text", "users", "speaker", "voice", "speed", "snr_db"} (dev lines keep their id
and add their scene).
A set whose manifest matches its sentences and settings is not rebuilt.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import random
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from agent.cli.voice import Espeak, Piper, read_wav, write_wav  # noqa: E402
from grounding.store import CORPORA_DIR, cache_dir  # noqa: E402

SEED = 7
VOICES = ("espeak", "piper")
SPEEDS = (0.85, 1.0, 1.2)
SNRS_DB = (None, 35.0, 25.0, 15.0)   # None: no noise
SILENCE_S = (0.1, 1.0)
RATE = 16_000
PINK_RMS = 0.145   # measured: sox's pink noise at vol 1 (`sox -n ... synth 3 pinknoise; sox stat`)
TEST_TEXT = CORPORA_DIR / "speech" / "test.txt"
DEV = CORPORA_DIR / "dev" / "dev.jsonl"
DEFAULT_USERS = ("host", "Furong")
SETTINGS = f"{SEED} {VOICES} {SPEEDS} {SNRS_DB} {SILENCE_S} {RATE} v1"


def speech_dir() -> Path:
    return cache_dir() / "speech"


def test_lines(path: Path = TEST_TEXT) -> list[dict]:
    """The hand-written sentences, each with its users; blank and # lines skipped."""
    lines = []
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        text, _, people = raw.partition("|")
        users = tuple(u.strip() for u in people.split(",") if u.strip()) or DEFAULT_USERS
        lines.append({"id": f"t{number:03d}", "text": text.strip(), "users": list(users)})
    return lines


def test_clips(lines: list[dict]) -> list[dict]:
    return [{**line, "id": f"{line['id']}-{voice}-{speed}", "voice": voice, "speed": speed}
            for line in lines for voice in VOICES for speed in SPEEDS]


def dev_clips(path: Path = DEV) -> list[dict]:
    clips = []
    for i, raw in enumerate(path.read_text(encoding="utf-8").splitlines()):
        if raw.strip():
            record = json.loads(raw)
            clips.append({"id": record["id"], "text": record["text"], "scene": record["scene"],
                          "users": record.get("users", list(DEFAULT_USERS)),
                          "voice": VOICES[i % len(VOICES)], "speed": SPEEDS[(i // 2) % len(SPEEDS)]})
    return clips


def _sox(*args: str) -> None:
    subprocess.run(["sox", "-R", *args], check=True, capture_output=True)


def degrade(sound, rng: random.Random, out: Path, workdir: Path) -> float | None:
    """Resample, pad with silence and add pink noise with sox; the SNR used (None: clean)."""
    raw, speech, noise = workdir / "raw.wav", workdir / "speech.wav", workdir / "noise.wav"
    write_wav(raw, sound)
    lead, trail = (round(rng.uniform(*SILENCE_S), 2) for _ in range(2))
    _sox(str(raw), "-r", str(RATE), "-c", "1", "-b", "16", str(speech), "pad", str(lead), str(trail))
    snr = rng.choice(SNRS_DB)
    if snr is None:
        speech.replace(out)
        return None
    samples = read_wav(speech).samples
    voiced = samples[np.abs(samples) > 0.01]
    rms = float(np.sqrt(np.mean(voiced ** 2))) if voiced.size else 0.1
    level = rms / (10 ** (snr / 20)) / PINK_RMS
    _sox("-n", "-r", str(RATE), "-c", "1", "-b", "16", str(noise), "synth",
         f"{samples.size / RATE:.3f}", "pinknoise", "vol", f"{level:.5f}")
    _sox("-m", "-v", "1", str(speech), "-v", "1", str(noise), str(out))
    return snr


def _fingerprint(clips: list[dict]) -> str:
    blob = json.dumps([SETTINGS] + [[c["id"], c["text"], c["voice"], c["speed"]] for c in clips])
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def build(name: str, clips: list[dict], out: Path | None = None, progress=None) -> Path:
    """Write the clips and the manifest into out/name; returns the manifest's path."""
    folder = (out or speech_dir()) / name
    manifest = folder / "manifest.jsonl"
    stamp = folder / "fingerprint"
    fingerprint = _fingerprint(clips)
    if manifest.is_file() and stamp.is_file() and stamp.read_text() == fingerprint:
        return manifest
    folder.mkdir(parents=True, exist_ok=True)
    engines = {}
    rng = random.Random(f"{SEED}-{name}")
    task = progress.add_task(f"speaking the {name} set", total=len(clips)) if progress else None
    records = []
    with tempfile.TemporaryDirectory() as tmp:
        for clip in clips:
            voice = clip["voice"]
            if voice not in engines:
                engines[voice] = Piper() if voice == "piper" else Espeak()
            file = folder / f"{clip['id']}.wav"
            snr = degrade(engines[voice].synthesize(clip["text"], clip["speed"]), rng, file, Path(tmp))
            records.append({**clip, "file": file.name, "speaker": clip["users"][0], "snr_db": snr})
            if progress:
                progress.advance(task)
    manifest.write_text("".join(json.dumps(r) + "\n" for r in records), encoding="utf-8")
    stamp.write_text(fingerprint)
    return manifest


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--set", choices=("test", "dev", "all"), default="all")
    parser.add_argument("--out", type=Path, help=f"folder for the sets (default {speech_dir()})")
    args = parser.parse_args(argv)
    from rich.progress import Progress

    with Progress() as progress:
        if args.set in ("test", "all"):
            print(build("test", test_clips(test_lines()), args.out, progress))
        if args.set in ("dev", "all"):
            print(build("dev", dev_clips(), args.out, progress))
    return 0


if __name__ == "__main__":
    sys.exit(main())
