"""Layering: a text-only chat lays out and describes the table from sim.layout without loading
SAPIEN or mplib (ManiSkill's split: the scene and the robot are loaded only to simulate)."""
import subprocess
import sys
from pathlib import Path

PROJECT = Path(__file__).resolve().parent.parent

TEXT_ONLY_TURNS = """
import sys
from agent.learning.artefacts import trained
manager = trained().manager(("bottle", "apple", "book", "cup", "banana"), ("host", "Furong"), "host")
manager.turn("I am thirsty")
manager.turn("the red one")
print(sorted(m for m in ("sapien", "mplib", "sim.layout") if m in sys.modules))
"""


def test_text_only_turns_do_not_load_the_simulator():
    # a fresh interpreter: other tests in this process may have imported sapien already
    result = subprocess.run([sys.executable, "-c", TEXT_ONLY_TURNS], capture_output=True,
                            text=True, cwd=PROJECT, timeout=600)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip().splitlines()[-1] == "['sim.layout']"
