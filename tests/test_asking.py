"""Asking only when it matters: conformal candidate sets, open questions chosen by information
gain, and the simulated user's answers to them (real models)."""
import math
from dataclasses import replace

import pytest

from agent.dialogue.decision import Action, Facet
from agent.dialogue.policy import MAX_CHOICE, Policy, Proposal, conformal_width, nonconformity, opening_of
from agent.dialogue.questions import information_gain, open_question
from agent.evaluation.simulated_user import Episode, open_answer, run_episode
from agent.learning.artefacts import dialogue_calibration, trained
from agent.learning.fitting import HAND_OVER_MARGIN, hand_over_curve, hand_over_lead
from grounding.catalog import load_catalog
from grounding.ranking import Ranking
from nlu.understanding import RequestType

FRUIT = ("apple", "orange", "banana", "bottle", "book")
WIDE_TABLE = ("frisbee", "kite", "sports ball", "tennis racket", "skateboard", "baseball bat", "book", "cup")


def _ranking(items, scores) -> Ranking:
    return Ranking(tuple(items), tuple(scores), tuple(1 / len(items) for _ in items))


def test_conformal_width_is_the_finite_sample_quantile():
    scores = tuple(float(i) for i in range(9))  # n = 9
    assert conformal_width(scores, 0.5) == 4.0    # ceil(10 * 0.5) = 5th smallest
    assert conformal_width(scores, 0.85) == 8.0   # ceil(8.5) = 9th
    assert conformal_width(scores, 0.95) == math.inf  # ceil(9.5) = 10 > n: no finite set covers


def test_set_size_decides_the_move():
    ranking = _ranking(["a", "b", "c", "d", "e"], [3.0, 2.8, 2.6, 2.4, 0.0])
    assert Policy(choice_gap=0.1).move(ranking).action is Action.PROPOSE
    choice = Policy(choice_gap=0.5).move(ranking)
    assert choice.action is Action.ASK_CHOICE and choice.items == ("a", "b", "c")
    wide = Policy(choice_gap=1.0).move(ranking)
    assert wide.action is Action.ASK_OPEN and wide.items == ("a", "b", "c", "d")
    assert Policy(choice_gap=1.0).move(ranking, may_ask=False).items == ("a", "b", "c")[:MAX_CHOICE]
    assert Policy(choice_gap=1.0).move(ranking, may_ask=False, may_choose=False).action is Action.PROPOSE
    assert Policy(choice_gap=0.1, nothing_fits_below=5.0).move(ranking).action is Action.NOTHING_FITS
    # an object that would not fit on its own is no choice: only "a" and "b" score at the floor
    narrowed = Policy(choice_gap=1.0, nothing_fits_below=2.7).move(ranking)
    assert narrowed.action is Action.ASK_CHOICE and narrowed.items == ("a", "b")


def test_nonconformity_is_how_far_the_closest_wanted_object_trails():
    ranking = _ranking(["a", "b", "c"], [2.0, 1.5, 0.5])
    assert nonconformity(ranking, ("a",)) == 0.0
    assert nonconformity(ranking, ("c", "b")) == 0.5
    assert nonconformity(ranking, ("z",)) == math.inf
    assert nonconformity(ranking, ("c", "b"), floor=1.6) == math.inf  # neither would fit on its own


def test_an_opening_counts_the_sets_as_offered():
    ranking = _ranking(["a", "b", "c"], [2.0, 1.5, 0.5])
    assert opening_of(ranking, ("b",)).lead == 0.5
    # under the floor the runner-up is never offered: nothing is asked, and "b" is never in a set
    floored = opening_of(ranking, ("b",), floor=1.6)
    assert floored.lead == math.inf and floored.nonconformity == math.inf


def test_calibrated_levels_widen_the_set():
    policy = trained().policy
    assert policy.nonconformity and policy.confidence is not None
    widths = [policy.at_confidence(level).choice_gap for level in (0.8, 0.9, 0.95, 0.99)]
    assert widths == sorted(widths)
    # at each level, at least that share of the dev requests' own scores is inside the set
    for level in (0.9, 0.95):
        at = policy.at_confidence(level)
        assert sum(at.within(n) for n in policy.nonconformity) / len(policy.nonconformity) >= level


def test_information_gain_over_uses_of_distinct_objects():
    catalog = load_catalog()
    toys = {"frisbee": 0.5, "kite": 0.5}
    # no use of one is a use of the other: the answer tells them apart entirely
    assert information_gain(toys, catalog, Facet.USE) == pytest.approx(1.0)
    assert information_gain(toys, catalog, Facet.KIND) < 1.0  # both are toys
    question = open_question(tuple(toys), tuple(toys.values()), catalog)
    assert question.facet is Facet.USE and question.gain == pytest.approx(1.0)
    # "eat a fruit" is a use of all three: answering it tells nothing, so the gain is less
    fruit = {"apple": 1 / 3, "orange": 1 / 3, "banana": 1 / 3}
    assert 0 < information_gain(fruit, catalog, Facet.USE) < math.log2(3)


def test_a_wide_set_asks_openly_and_the_answer_narrows_it():
    learned = trained().with_choice_gap(50.0)  # every object in the set: ask what it is for
    manager = learned.manager(WIDE_TABLE, ("host", "Furong"), "host")
    asked = manager.turn("I want to play outside")
    assert asked.decision.action is Action.ASK_OPEN
    assert asked.decision.question.facet is Facet.USE
    assert "use it for" in asked.reply
    answer = open_answer(asked.decision.question, load_catalog().item("kite"))
    assert answer.startswith("I want to ") and answer[len("I want to "):] in load_catalog().item("kite").uses
    then = manager.turn(answer)
    assert then.decision.action is not Action.ASK_OPEN  # asked once per request
    assert then.decision.item == "kite"


def test_the_simulated_user_answers_an_open_question_from_its_goal():
    episode = Episode("open", WIDE_TABLE, ("host", "Furong"), "host", "I want to play outside", "kite", "host", ())
    result = run_episode(episode, trained().with_choice_gap(50.0))
    assert [t["action"] for t in result.turns][0] == "ask_open"
    assert result.success and result.questions >= 1
    assert result.said == len(result.turns)


# -- handing over without asking (issue 14 point 7) -----------------------------------------
def _at_once(lead: float):
    learned = trained()
    return replace(learned, policy=replace(learned.policy, hand_over_lead=lead))


def test_a_confident_lone_candidate_is_handed_over_only_as_the_first_offer():
    ranking = _ranking(["a", "b", "c"], [4.0, 1.0, 0.5])
    policy = Policy(choice_gap=0.1, hand_over_lead=2.5)
    assert policy.move(ranking, may_hand_over=True, kind=RequestType.CLEAR).action is Action.HAND_OVER
    assert policy.move(ranking, kind=RequestType.CLEAR).action is Action.PROPOSE  # something was offered already
    # only a clear request is handed over at once, however far its object leads
    assert policy.move(ranking, may_hand_over=True, kind=RequestType.VAGUE).action is Action.PROPOSE
    assert policy.move(ranking, may_hand_over=True, kind=RequestType.FEELING).action is Action.PROPOSE
    assert policy.move(ranking, may_hand_over=True, kind=None).action is Action.PROPOSE
    assert not policy.confident(ranking, "b", RequestType.CLEAR)  # only the best object can lead
    # a set of two is asked about however far it leads the rest
    wide = Policy(choice_gap=3.5, hand_over_lead=0.0)
    assert wide.move(ranking, may_hand_over=True, kind=RequestType.CLEAR).action is Action.ASK_CHOICE


def test_the_clear_hand_over_lead_is_its_lowest_with_nothing_wrong_on_dev_plus_a_margin():
    clear, vague = RequestType.CLEAR, RequestType.VAGUE
    requests = [Proposal(0.5, False, clear), Proposal(1.0, True, clear), Proposal(3.0, True, clear),
                Proposal(2.5, False, vague)]
    dialogues = [Proposal(1.5, False, clear), Proposal(2.0, True, clear)]
    assert hand_over_lead(requests, dialogues) == 1.5 + HAND_OVER_MARGIN  # the wrong vague one does not count
    assert hand_over_lead([Proposal(2.5, False, vague)], []) == math.inf  # no clear proposal: never
    curve = {(p.kind, p.threshold): p for p in hand_over_curve(requests, dialogues)}
    assert (curve[clear, 0.0].wrong, curve[clear, 0.0].saved) == (2, 3)
    point = curve[clear, 1.5]
    assert (point.wrong_dialogues, point.saved_requests, point.saved_dialogues) == (1, 1, 1)
    assert (curve[clear, 1.75].wrong, curve[clear, 1.75].saved) == (0, 2)
    assert (curve[vague, 2.5].wrong, curve[vague, 2.5].saved) == (1, 0)


def test_the_calibrated_leads_hand_nothing_over_wrongly_on_dev_and_save_turns():
    calibration = dialogue_calibration()
    lead = calibration.policy.hand_over_lead
    assert math.isfinite(lead)
    points = [p for p in calibration.hand_over if p.kind is RequestType.CLEAR]
    above = [p for p in points if p.threshold >= lead]
    assert all(p.wrong == 0 for p in above)
    assert above and above[0].saved > 0
    below = [p for p in points if p.threshold < lead - HAND_OVER_MARGIN]
    assert not below or below[-1].wrong > 0  # the margin sits on a measured edge


def test_no_after_a_direct_hand_over_takes_it_back_and_goes_on():
    manager = _at_once(0.0).manager(FRUIT, ("host", "Furong"), "host")
    handed = manager.turn("Can I have the apple?")
    assert handed.decision.action is Action.HAND_OVER and handed.decision.direct
    assert "apple" not in manager.session.world.table and manager.session.rrs == [1.0]
    back = manager.turn("no, something sour")
    assert back.decision.taken_back == "apple" and back.reply.startswith("Sorry: I took the apple back")
    assert "apple" in manager.session.world.table and manager.session.rrs == []
    # the request goes on, asked now: it was offered once already
    assert back.decision.action in {Action.PROPOSE, Action.ASK_CHOICE} and back.decision.item == "orange"
    chosen = manager.turn("the orange").decision
    assert (chosen.action, chosen.item, chosen.direct, manager.session.rrs) == (Action.HAND_OVER, "orange", False, [0.5])


def test_no_thanks_and_a_new_request_after_a_direct_hand_over_keep_it():
    manager = _at_once(0.0).manager(FRUIT, ("host", "Furong"), "host")
    manager.turn("Can I have the apple?")
    passed = manager.turn("no, it's for Furong")  # the object was right, the person wrong: it goes on
    assert passed.decision.action is Action.HAND_OVER and passed.decision.passed_from == "host"
    assert passed.decision.taken_back is None
    later = manager.turn("thanks")
    assert later.decision.taken_back is None and "apple" not in manager.session.world.table


def test_the_simulated_user_counts_a_wrong_direct_hand_over_as_a_failed_proposal():
    episode = Episode("wrong", FRUIT, ("host", "Furong"), "host", "Can I have the apple?", "orange", "host",
                      ("no, something sour",))
    result = run_episode(episode, _at_once(0.0))
    assert result.turns[0]["action"] == "hand_over" and result.turns[1]["user"] == "no, something sour"
    assert (result.at_once, result.wrong_at_once) == (1, 1)
    assert result.success and result.proposals == 2 and result.rr == 0.5
    assert result.first == Proposal(result.first.lead, False, RequestType.CLEAR)
    right = run_episode(replace(episode, id="right", goal="apple", hints=()), _at_once(0.0))
    assert right.success and (right.proposals, right.at_once, right.wrong_at_once, right.said) == (1, 1, 0, 1)
