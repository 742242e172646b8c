"""Direct robot commands: the dialogue suite on the real simulation, the arm session's physics
(put down at a spot, refusals, a program stopped mid-way) and the text-only robot's bookkeeping."""
import threading
import time
from pathlib import Path

import pytest

from agent.dialogue.decision import Action, Refusal
from agent.evaluation.cases import InputError
from agent.evaluation.suites import load_file, load_suites, run_dialogue
from agent.learning.artefacts import trained
from sim.program import Op, Step

PROJECT = Path(__file__).resolve().parent.parent
SIM_DIALOGUES = [d for d in load_suites([PROJECT / "corpora" / "dialogues"]) if d.sim]
COMMANDS = ["grasp", "give", "put_down", "go_home", "open_gripper", "close_gripper", "stop",
            "save_position", "record_program", "execute_program", "clear_program"]


def _sim_available():
    pytest.importorskip("sapien")
    pytest.importorskip("mplib")
    from sim.assets import AssetsMissing, panda_paths
    try:
        panda_paths()
    except AssetsMissing as exc:  # pragma: no cover - set-up problem, not a test failure
        pytest.skip(str(exc))


@pytest.fixture(scope="module")
def robots():
    """One simulator per set of users for all the sim dialogues (restarted per dialogue)."""
    _sim_available()
    shared: dict = {}
    yield shared
    for robot in shared.values():
        robot.close()


def test_the_suite_covers_every_command():
    from nlu import understand
    said = {understand(t.user).command for d in SIM_DIALOGUES for t in d.turns}
    assert set(COMMANDS) <= said
    actions = {t.expect.action for d in SIM_DIALOGUES for t in d.turns}
    assert {Action.ARM, Action.RECORD, Action.EXECUTE, Action.CLEAR, Action.STOP, Action.REFUSE} <= actions


@pytest.mark.parametrize("dialogue", SIM_DIALOGUES, ids=[d.id for d in SIM_DIALOGUES])
def test_sim_dialogue(dialogue, robots):
    result = run_dialogue(dialogue, trained(), robots=robots)
    assert result.passed, result.explain()


# -- the arm session on the simulation ---------------------------------------------------------
@pytest.fixture(scope="module")
def arm():
    _sim_available()
    from sim.arm import ArmSession
    from sim.handover import HandoverSimulator
    return ArmSession(HandoverSimulator(["cup", "apple", "book"], seed=0, render=False, quiet=True))


def _fresh(arm):
    from sim.arm import ArmSession
    arm.sim.reset(seed=0)
    return ArmSession(arm.sim)


def test_put_down_at_a_spot_and_where_it_was(arm):
    arm = _fresh(arm)
    table = arm.sim.table
    start = table.object_pose("apple").p.copy()
    assert arm.run(Step(Op.GRASP, item="apple")).held == "apple"
    assert table.object_pose("apple").p[2] > start[2] + 0.05        # lifted by the fingers
    put = arm.run(Step(Op.PUT_DOWN, at=(0.42, 0.0)))
    assert put.success and put.held is None, put.detail
    rest = table.object_pose("apple").p
    assert abs(rest[0] - 0.42) < 0.03 and abs(rest[1]) < 0.03 and rest[2] < 0.05
    assert arm.run(Step(Op.GRASP, item="apple")).success
    back = arm.run(Step(Op.PUT_DOWN))                                # where it was picked up
    assert back.success, back.detail
    assert abs(table.object_pose("apple").p[:2] - [0.42, 0.0]).max() < 0.03


def test_spots_that_cannot_take_it_are_refused_and_it_stays_in_hand(arm):
    arm = _fresh(arm)
    book = arm.sim.table.object_pose("book").p
    assert arm.run(Step(Op.GRASP, item="apple")).success
    taken = arm.run(Step(Op.PUT_DOWN, at=(float(book[0]), float(book[1]))))
    assert not taken.success and "book is in the way" in taken.detail and taken.held == "apple"
    off = arm.run(Step(Op.PUT_DOWN, at=(2.0, 0.0)))
    assert not off.success and "not on the table" in off.detail and off.held == "apple"
    assert arm.run(Step(Op.GRASP, item="cup")).detail == "I am already holding the apple"
    assert arm.run(Step(Op.PUT_DOWN)).success


def test_empty_hand_and_unknown_names(arm):
    arm = _fresh(arm)
    assert arm.run(Step(Op.GIVE, to="host")).detail == "I am not holding anything"
    assert arm.run(Step(Op.PUT_DOWN)).detail == "I am not holding anything"
    assert "unknown item" in arm.run(Step(Op.GRASP, item="unicorn")).detail
    assert "not on the table" in arm.run(Step(Op.GRASP, item="bottle")).detail
    assert "no saved position 3" in arm.run(Step(Op.MOVE_TO, waypoint=3)).detail


def test_saved_position_is_a_waypoint(arm):
    arm = _fresh(arm)
    assert arm.run(Step(Op.GRASP, item="cup")).success
    lifted = arm.sim.table.qpos()[:7].copy()
    assert "position 1" in arm.run(Step(Op.SAVE_POSITION)).detail
    assert arm.run(Step(Op.GO_HOME)).success and arm.holding == "cup"
    assert arm.run(Step(Op.MOVE_TO, waypoint=1)).success
    assert abs(arm.sim.table.qpos()[:7] - lifted).max() < 0.02
    assert arm.run(Step(Op.PUT_DOWN)).success


def test_a_running_program_stops_when_told(arm):
    arm = _fresh(arm)
    program = (Step(Op.GRASP, item="apple"), Step(Op.PUT_DOWN), Step(Op.GRASP, item="cup"),
               Step(Op.PUT_DOWN))
    result = {}
    worker = threading.Thread(target=lambda: result.update(r=arm.execute(program)))
    worker.start()
    deadline = time.monotonic() + 30
    while not arm.running and time.monotonic() < deadline:
        time.sleep(0.01)
    arm.halt.set()
    worker.join(60)
    assert not result["r"].success and result["r"].detail.startswith("stopped before step")
    assert arm.run(Step(Op.GO_HOME)).success


# -- the agent, text only (no simulation): same refusals, same program -------------------------
def test_text_only_tracks_the_hand_and_the_program():
    m = trained().manager(("cup", "apple", "book"), ("host", "Furong"), "host")
    said = {}
    for text in ["put it down", "grasp the mug", "grab the book", "record a program", "give it to Furong",
                 "save this position", "stop", "execute the program", "clear the program"]:
        said[text] = m.turn(text)
    assert said["put it down"].decision.refusal is Refusal.NOT_HOLDING
    assert said["grasp the mug"].decision.step == Step(Op.GRASP, item="cup")
    assert said["grab the book"].decision.refusal is Refusal.HOLDING
    assert said["give it to Furong"].decision.step == Step(Op.GIVE, to="Furong")
    assert "2 steps" in said["stop"].reply
    assert said["execute the program"].outcome.success is False   # replay: nothing in the hand to give
    assert "step 1 of 2 (give it to Furong) failed" in said["execute the program"].reply
    assert said["clear the program"].decision.action is Action.CLEAR
    assert m.session.program.steps == ()


def test_give_the_named_object_without_holding_it_is_still_a_request():
    m = trained().manager(("cup", "apple", "book"), ("host", "Furong"), "host")
    decision = m.turn("give the cup to Furong").decision  # confident: handed over without asking
    assert decision.action is Action.HAND_OVER and decision.direct and decision.step is None


def test_suite_keys_are_checked(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("- name: a\n  sim: maybe\n  scene: [cup]\n  turns:\n    - user: grasp the cup\n")
    with pytest.raises(InputError, match="'sim' must be true or false"):
        load_file(path)
    path.write_text("- name: a\n  scene: [cup]\n  turns:\n    - user: grasp the cup\n"
                    "      expect: {holds: unicorn}\n")
    with pytest.raises(InputError, match="'holds' names 'unicorn', not in the scene"):
        load_file(path)
