"""The dialogue-act classifier on new wordings (issue 14 point 1): its parse features, its
training labels, its confidence floors and the suite of acts. Real spaCy, real models."""
import re
from pathlib import Path

import pytest
import yaml

from agent.evaluation.suites import load_file, run_dialogues
from agent.learning.artefacts import act_model, trained
from nlu import acts, understand
from nlu.corpus import TrainingSentence
from nlu.model import object_words
from nlu.parse import parse
from nlu.understanding import Act, Kind

PROJECT = Path(__file__).resolve().parent.parent
ACTS_SUITE = PROJECT / "corpora" / "dialogues" / "acts.yaml"
SEEN_SETS = [PROJECT / "corpora" / "held_out" / f"conversation{s}.yaml" for s in ("", "_b", "_c")]


def _features(text: str) -> dict[str, float]:
    return acts.act_features(parse(text), object_words())


# -- features from the parse ----------------------------------------------------------------------
def test_the_frame_is_read_past_the_openers():
    feats = _features("oh, well, where did you put it")
    assert feats["core_first:where"] == 1.0 and feats["first:oh"] == 1.0


def test_a_verb_carries_its_particles():
    feats = _features("no, set it back down")
    assert {"verb_particle:set_back", "verb_particle:set_down"} <= set(feats)


def test_the_question_word_says_its_role_and_verb():
    feats = _features("which drink went to her?")
    assert feats["wh_role:nsubj"] == 1.0 and feats["wh_root:which_go"] == 1.0
    assert feats["wh_phrase:which_drink"] == 1.0


def test_a_relative_that_is_no_question_word():
    assert not any(name.startswith("wh") for name in _features("drop that, it's fine"))


def test_an_intransitive_pass_differs_from_passing_something():
    assert "root_object:pass_False" in _features("I'll pass")
    assert "root_object:pass_True" in _features("pass the bowl")


def test_the_person_of_subject_and_possessor():
    feats = _features("what have you got in your hand?")
    assert feats["subj_person:2"] == 1.0 and feats["poss_person:2"] == 1.0


# -- training labels --------------------------------------------------------------------------------
def test_a_put_back_command_trains_as_an_undo_and_a_put_down_as_a_request():
    back = TrainingSentence("Could you put it back please?", "command:put_down", None, ("host",))
    down = TrainingSentence("put it down", "command:put_down", None, ("host",))
    assert acts._act_of_training(back) is Act.UNDO
    assert acts._act_of_training(down) is Act.REQUEST


# -- the classifier on wordings none of its training sentences has ----------------------------------
@pytest.mark.parametrize("text, act", [
    ("right, whats your role then", Act.CAPABILITIES),
    ("cheerio, and have a restful night", Act.GOODBYE),
    ("the cup... which end of the table is it at?", Act.ASK_WHERE),
    ("oh, no, stick it back down please", Act.UNDO),
    ("mm, on second thoughts I'll pass", Act.DECLINE),
    ("and which thing went to Furong?", Act.ASK_HISTORY),
    ("so what's that in your grip?", Act.ASK_TABLE),
    ("pass the bowl over to me", Act.REQUEST),
    ("would you mind getting me the book", Act.REQUEST),
])
def test_new_wordings(text, act):
    assert understand(text, ("host", "Furong"), "host", acts=act_model()).act is act, text


def test_a_request_sentence_after_a_question_is_a_request_even_with_an_item():
    """The item's words make an act less sure, not a request: the second sentence decides."""
    assert acts.act_of(parse("Where's the bowl? Hand it over, please."), act_model(), item=True) is Act.REQUEST


@pytest.mark.parametrize("text", ["yes, carry right on", "alright, do it then", "sure, proceed"])
def test_a_plan_confirmed_in_other_words_is_a_yes(text):
    assert understand(text, ("host", "Furong"), "host", acts=act_model()).kind is Kind.YES, text


# -- the corpus and the suite ---------------------------------------------------------------------
def _tokens(text: str) -> frozenset[str]:
    text = text.lower().replace("'s", " is").replace("n't", " not").replace("'m", " am")
    return frozenset(w for w in re.findall(r"[a-z]+", text) if w not in {"a", "an", "the"})


def test_no_seen_or_suite_sentence_is_a_copy_of_a_training_sentence():
    training = {_tokens(str(line)) for lines in yaml.safe_load(acts.ACTS_CORPUS.read_text()).values()
                for line in lines}
    said = [_tokens(str(turn["user"])) for path in (*SEEN_SETS, ACTS_SUITE)
            for dialogue in yaml.safe_load(path.read_text()) for turn in dialogue["turns"]]
    copies = [(sorted(t), sorted(s)) for t in training for s in said
              if t and s and len(t & s) / len(t | s) >= 0.8]
    assert not copies, copies[:5]


def test_the_acts_suite_passes():
    results = list(run_dialogues(load_file(ACTS_SUITE), learned=trained()))
    assert len(results) >= 10
    wrong = [r.explain() if not r.passed else f"{r.dialogue.id} passes: remove its known_failure"
             for r in results if r.passed == bool(r.dialogue.known_failure)]
    assert not wrong, wrong
