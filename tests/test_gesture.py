"""Pointing (grounding.gesture), fusion with language (grounding.fusion), and the agent using both:
real geometry on the seeded table layout, the real NLU and ranker, the real simulator."""
import json
import math

import numpy as np
import pytest

from agent.cli.main import main
from agent.dialogue.world_view import layout_view
from agent.evaluation.cases import InputError, eval_cases
from agent.evaluation.suites import load_file, run_dialogue
from agent.learning.artefacts import trained
from grounding.fusion import Evidence, fuse
from grounding.gesture import WIDTH, Pointing, point_towards, pointed
from grounding.ranking import rank
from grounding.view import GestureSpec

SCENE = ("apple", "banana", "orange", "cup", "bottle", "book")
USERS = ("host", "Furong")


# -- geometry -------------------------------------------------------------------------------------
def test_distance_to_the_ray_and_angle():
    ray = Pointing((0.0, 0.0, 1.0), (1.0, 0.0, 0.0))
    along, across = ray.offsets(np.array([[2.0, 0.3, 1.0], [-1.0, 0.0, 1.0]]))
    assert along[0] == pytest.approx(2.0) and across[0] == pytest.approx(0.3)  # Eq. 1
    angles = ray.angles(np.array([[2.0, 0.3, 1.0], [-1.0, 0.0, 1.0]]))
    assert angles[0] == pytest.approx(math.atan2(0.3, 2.0))
    assert angles[1] == pytest.approx(math.pi)  # behind the hand: never pointed at


def test_ray_meets_the_table():
    down = Pointing((0.0, 0.0, 1.0), (math.sqrt(0.5), 0.0, -math.sqrt(0.5)))
    assert down.table_spot() == pytest.approx((1.0, 0.0))  # Eq. 5
    assert down.table_spot(height=0.5) == pytest.approx((0.5, 0.0))
    assert Pointing((0.0, 0.0, 1.0), (1.0, 0.0, 0.0)).table_spot() is None
    assert Pointing((0.0, 0.0, 1.0), (0.0, 0.6, 0.8)).table_spot() is None


def test_noise_is_seeded_and_about_as_large_as_asked():
    shoulder, target = (0.0, 1.0, 0.6), (0.4, 0.0, 0.03)
    exact = point_towards(shoulder, target, 0.0, np.random.default_rng(1))
    assert exact.angles(np.array([target]))[0] < 1e-9
    rays = [point_towards(shoulder, target, 5.0, np.random.default_rng(s)) for s in range(2000)]
    errors = np.degrees([r.angles(np.array([target]))[0] for r in rays])
    assert 4.5 < math.sqrt(np.mean(errors ** 2)) < 5.5
    again = point_towards(shoulder, target, 5.0, np.random.default_rng(7))
    assert again == point_towards(shoulder, target, 5.0, np.random.default_rng(7))


def test_a_ray_states_its_error_and_an_uncertain_ray_spreads_its_evidence():
    view = layout_view(SCENE, USERS)
    exact = view.point("host", GestureSpec(point_at="cup"), np.random.default_rng(0))
    assert exact.noise_deg == 0.0
    # the same ray, stated to be 10 degrees uncertain: the objects beside the cup gain, the cup
    # stays first, and every neighbour's share grows (no fixed width trusts both rays alike)
    shaky = Pointing(exact.origin, exact.direction, 10.0)
    sharp, wide = pointed(exact, view.objects), pointed(shaky, view.objects)
    assert sharp.items[int(np.argmax(sharp.probabilities))] == "cup" == wide.items[int(np.argmax(wide.probabilities))]
    others = [i for i, name in enumerate(sharp.items) if name != "cup"]
    assert all(wide.probabilities[i] > sharp.probabilities[i] for i in others)
    assert WIDTH.of(10.0) > WIDTH.of(5.0) > WIDTH.of(0.0) > 0


def test_pointing_without_noise_picks_each_object_of_a_layout():
    view = layout_view(SCENE, USERS)
    rng = np.random.default_rng(0)
    for speaker in USERS:
        for obj in view.objects:
            evidence = pointed(view.point(speaker, GestureSpec(point_at=obj.name), rng), view.objects)
            assert evidence.items[int(np.argmax(evidence.probabilities))] == obj.name


def test_pointing_works_on_a_whole_scenario():
    """A scenario's 23 items in rows: every one laid out, every one picked by exact pointing."""
    from grounding.catalog import load_catalog

    scene = load_catalog().scene_of(("kitchen", "sports", "food"))
    view = layout_view(scene, USERS)
    assert len(view.objects) == 23
    rng = np.random.default_rng(0)
    for speaker in USERS:
        for obj in view.objects:
            evidence = pointed(view.point(speaker, GestureSpec(point_at=obj.name), rng), view.objects)
            assert evidence.items[int(np.argmax(evidence.probabilities))] == obj.name


def test_a_spot_on_the_table_is_where_the_ray_lands():
    view = layout_view(SCENE, USERS)
    ray = view.point("Furong", GestureSpec(point_to=(0.4, -0.1)), np.random.default_rng(0))
    assert ray.table_spot() == pytest.approx((0.4, -0.1), abs=0.02)  # the hand is seen to ~1 cm


# -- fusion ---------------------------------------------------------------------------------------
def test_fusion_is_floored_sum(ranker_model):
    language = rank([], SCENE, ranker_model.weights)  # words that say nothing: uniform
    assert fuse(language, []) is language
    gesture = Evidence("gesture", ("cup", "book"), (0.9, 0.3))
    fused = fuse(language, [gesture], epsilon=0.05)
    k = {name: 1 / 6 + {"cup": 0.9, "book": 0.3}.get(name, 0.05) for name in SCENE}
    assert fused.items[:2] == ("cup", "book")
    assert fused.probabilities[0] == pytest.approx(k["cup"] / sum(k.values()))
    assert sum(fused.probabilities) == pytest.approx(1.0)


def test_uninformative_gesture_keeps_the_language_order_and_gaps(ranker_model):
    from grounding.ranking import Query

    language = rank([Query("I am thirsty", ("thirsty",), "thirsty")], SCENE, ranker_model.weights)
    flat = Evidence("gesture", SCENE, (0.0,) * len(SCENE))
    fused = fuse(language, [flat], epsilon=1e-6)
    assert fused.items == language.items
    assert fused.scores == pytest.approx(language.scores, abs=1e-3)  # language units kept


# -- the agent ------------------------------------------------------------------------------------
def _say(manager, text, spec=None, seed=0):
    gesture = manager.look().point(manager.session.speaker, spec, np.random.default_rng(seed)) if spec else None
    return manager.turn(text, gesture)


def test_give_me_this_needs_the_gesture():
    manager = trained().manager(SCENE, USERS, "host")
    turn = _say(manager, "give me this", GestureSpec(point_at="book"))
    # the tall bottle stands close to the book's line of sight: a choice question is fair too
    assert "book" in turn.decision.items[:1] and turn.decision.target == "host"
    without = trained().manager(SCENE, USERS, "host")
    assert not _say(without, "give me this").decision.proposes  # words alone name nothing


def test_the_fruit_over_there_between_two_fruits_then_the_other_one():
    manager = trained().with_choice_gap(0.0).manager(SCENE, USERS, "host")  # propose, never ask: the gesture is tested
    first = _say(manager, "the fruit over there", GestureSpec(point_to=(0.51, 0.28)))
    assert first.decision.item in {"apple", "banana"}
    other = _say(manager, "no, the other one")
    assert other.decision.item in {"apple", "banana"} - {first.decision.item}


def test_put_it_down_there_stays_a_command():
    manager = trained().manager(SCENE, USERS, "host")
    turn = _say(manager, "put it down there", GestureSpec(point_to=(0.3, 0.0)))
    assert turn.understanding.kind.value == "command"


# -- files ----------------------------------------------------------------------------------------
def _corpus(tmp_path, gesture, scene=("apple", "cup")):
    path = tmp_path / "g.jsonl"
    path.write_text(json.dumps({"id": "1", "text": "give me this", "scene": list(scene),
                                "expected": ["cup"], "gesture": gesture}) + "\n")
    return path


@pytest.mark.parametrize("gesture, message", [
    ({"point_at": "cup", "point_to": [0.4, 0.1]}, "one of 'point_at'"),
    ({}, "one of 'point_at'"),
    ({"point_at": "kite"}, "must name an item in the scene"),
    ({"point_to": [4.0, 0.0]}, "off the table"),
    ({"point_to": [0.4]}, "'point_to' must be [x, y]"),
    ({"point_at": "cup", "noise_deg": -1}, "'noise_deg' must be a number"),
    ({"point_at": "cup", "wave": True}, "unknown gesture key"),
    ("cup", "a gesture must be a mapping"),
])
def test_bad_gestures_are_named(tmp_path, gesture, message, capsys):
    path = _corpus(tmp_path, gesture)
    with pytest.raises(InputError, match=message.replace("[", r"\[").replace("]", r"\]")):
        eval_cases(path)
    assert main(["eval", str(path), "--quiet"]) == 2
    assert "g.jsonl:1" in capsys.readouterr().err


def test_eval_modes_on_a_small_set(tmp_path, capsys):
    lines = [{"id": f"c{noise}", "text": "give me this", "scene": list(SCENE), "expected": ["cup"],
              "type": "deictic", "gesture": {"point_at": "cup", "noise_deg": noise}} for noise in (0, 5)]
    path = tmp_path / "g.jsonl"
    path.write_text("".join(json.dumps(line) + "\n" for line in lines))
    assert main(["eval", str(path), "--quiet", "--modes"]) == 0
    out = capsys.readouterr().out
    assert "language / gesture / combined" in out
    row = next(line for line in out.splitlines() if line.strip().startswith("│ 0°") and "all" in line)
    assert "1.000" in row  # exact pointing at noise 0: gesture and combined are right


def test_ties_and_draws_are_credited_in_expectation():
    from agent.evaluation.gesture_modes import _credit

    values = np.array([[0.5, 0.5, 0.1],    # the wanted item ties for first with one other
                       [0.2, 0.7, 0.1],    # second
                       [0.9, 0.05, 0.05]])  # first
    top1, rr = _credit(values, np.array([True, False, False]))
    assert top1 == pytest.approx([0.5, 0.0, 1.0])
    assert rr == pytest.approx([(1 + 1 / 2) / 2, 1 / 2, 1.0])


def test_eval_draws_average_fresh_noise(tmp_path, capsys):
    lines = [{"id": f"c{noise}", "text": "give me this", "scene": list(SCENE), "expected": ["cup"],
              "type": "deictic", "gesture": {"point_at": "cup", "noise_deg": noise}} for noise in (0, 30)]
    path = tmp_path / "g.jsonl"
    path.write_text("".join(json.dumps(line) + "\n" for line in lines))
    assert main(["eval", str(path), "--quiet", "--modes", "--draws", "40"]) == 0
    out = capsys.readouterr().out
    assert "mean of 40 noise draws" in out
    rows = {line.split("│")[1].strip(): line for line in out.splitlines() if "deictic" in line and "│" in line}
    assert "1.000" in rows["0°"]
    gesture = float(rows["30°"].split("│")[5])  # 30 degrees of noise on 40 draws: sometimes right, often not
    assert 0.05 < gesture < 0.95
    assert main(["eval", str(path), "--quiet", "--modes", "--draws", "0"]) == 2
    assert "--draws must be from 1" in capsys.readouterr().err


def test_dialogue_files_validate_pointing(tmp_path):
    path = tmp_path / "d.yaml"
    path.write_text("- name: x\n  scene: [apple, cup]\n  turns:\n    - user: this one\n      point_at: kite\n")
    with pytest.raises(InputError, match="point_at"):
        load_file(path)
    path.write_text("- name: x\n  scene: [apple, cup]\n  turns:\n    - user: this one\n      point_at: cup\n"
                    "      expect: {proposes: cup}\n")
    assert run_dialogue(load_file(path)[0], trained()).passed


# -- the simulator --------------------------------------------------------------------------------
def test_the_arm_shows_in_the_camera_and_perception_ignores_it():
    from sim.scene import TableScene, render_available

    if not render_available():
        pytest.skip("no Vulkan rendering device")
    from agent.dialogue.world_view import perceived_view
    from sim.perceive import perceive
    from sim.pointing import PointingArm

    table = TableScene(list(SCENE), users=USERS, seed=0, quiet=True)
    view = perceived_view(perceive(table), USERS)
    assert {o.name for o in view.objects} == set(SCENE)
    before = table.camera.capture()
    arm = PointingArm(table.scene)
    arm.show(view.point("Furong", GestureSpec(point_at="orange"), np.random.default_rng(0)))
    after = table.camera.capture()
    ids = {e.per_scene_id for e in arm.entities}
    assert np.isin(after.seg, list(ids)).sum() > 200  # the arm and the marker are in the picture
    assert not np.isin(before.seg, list(ids)).any()
    again = perceived_view(perceive(table), USERS)
    assert {o.name for o in again.objects} == set(SCENE)
    arm.hide()
    assert not np.isin(table.camera.capture().seg, list(ids)).any()


def test_chat_point_command(tmp_path):
    import subprocess

    from tests.conftest import HANDOVER

    lines = "/point cup\ngive me this\n/point unicorn\n/point 9 9\n/point 0.33 0.26\nI'd like this\n"
    result = subprocess.run([HANDOVER, "chat", "--no-sim", "--items", ",".join(SCENE),
                             "--sessions", str(tmp_path)], input=lines, capture_output=True,
                            text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "host is pointing at the cup" in out and "Do you mean the cup" in out
    assert "there is no unicorn on the table" in out and "off the table" in out
    assert "I handed the cup to you" in out  # pointing beside the offered cup again accepts it
