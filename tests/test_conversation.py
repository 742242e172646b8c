"""Issue 14, a real conversation: the dialogue-act classifier, the world the session keeps, a new
request while a question is open, objects that are not on the table and misspellings. Real spaCy,
real models, no mocks."""
import json
import re
import time
from pathlib import Path

import pytest
import yaml

from agent.cli.chat import world_lines
from agent.cli.main import main
from agent.dialogue import spelling
from agent.dialogue.decision import Action
from agent.dialogue.world import Delivery, World
from agent.evaluation.cases import InputError
from agent.evaluation import report
from agent.evaluation.suites import load_file, run_dialogues
from agent.learning import artefacts
from agent.learning.artefacts import act_model, trained
from nlu import acts, understand
from nlu import model as nlu_model
from nlu.parse import parse
from nlu.understanding import Act, Kind

PROJECT = Path(__file__).resolve().parent.parent
SUITE = PROJECT / "corpora" / "dialogues" / "conversation.yaml"
HELD_OUT = PROJECT / "corpora" / "held_out" / "conversation.yaml"
UNTUNED = PROJECT / "corpora" / "held_out" / "conversation_g.yaml"   # the newest set: never tuned on
HELD_OUT_SETS = sorted((PROJECT / "corpora" / "held_out").glob("conversation*.yaml"))


def _manager(scene, users=("host", "Furong")):
    return trained().manager(tuple(scene), tuple(users), users[0])


# -- the act classifier ---------------------------------------------------------------------------
def test_the_act_model_is_cached_with_its_fingerprint():
    model = act_model()
    assert model.fingerprint == artefacts._act_fingerprint()
    assert (Path(artefacts.cache_dir()) / "acts.pkl").is_file()
    assert model.cv_macro_f1 >= 0.8, model.cv_macro_f1  # cross-validated over the 12 acts


@pytest.mark.parametrize("text, act", [
    ("hi, robot, lovely to see you", Act.GREETING),
    ("thanks ever so much", Act.THANKS),
    ("I'm going now, goodbye everyone", Act.GOODBYE),
    ("what sort of things are you able to do?", Act.CAPABILITIES),
    ("which objects have you got on the table?", Act.ASK_TABLE),
    ("where's the toothbrush?", Act.ASK_WHERE),
    ("who else is sitting here?", Act.ASK_PEOPLE),
    ("what did you hand to me?", Act.ASK_HISTORY),
    ("please put that back on the table, I changed my mind", Act.UNDO),
    ("no thanks, I'm all good", Act.DECLINE),
    ("please wash the car for me", Act.OUT_OF_SCOPE),
    ("I am thirsty", Act.REQUEST),
    ("no, something sour", Act.REQUEST),
    ("grasp the cup", Act.REQUEST),
    ("hello, could I have the banana?", Act.REQUEST),
])
def test_understand_carries_the_act(text, act):
    u = understand(text, ("host", "Furong"), "host", acts=act_model())
    assert u.act is act, (text, u.act)


def test_without_the_act_model_everything_is_a_request():
    assert understand("hello there").act is Act.REQUEST


def test_an_utterance_with_a_request_sentence_is_a_request():
    assert acts.act_of(parse("Where is the cup? I need it now."), act_model()) is Act.REQUEST


def test_a_sentence_the_classifier_is_unsure_of_leaves_the_act_to_the_other():
    model, doc = act_model(), parse("Good morning! Well, what now?")
    floor = acts.MIN_ACT_CONFIDENCE_OVER_ITEM  # as when the tagger found item words
    first, second = (acts._act(s.as_doc(), model, floor) for s in doc.sents)
    assert first is Act.GREETING and second is None  # unsure, so no request either
    assert acts.act_of(doc, model, item=True) is Act.GREETING


def test_the_act_is_cheap():
    model, doc = act_model(), parse("what is left on the table for Furong?")
    acts.act_of(doc, model)
    started = time.perf_counter()
    for _ in range(200):
        acts.act_of(doc, model)
    assert (time.perf_counter() - started) / 200 < 0.002


def _tokens(text: str) -> frozenset[str]:
    text = text.lower().replace("'s", " is").replace("n't", " not").replace("'m", " am")
    return frozenset(w for w in re.findall(r"[a-z]+", text) if w not in {"a", "an", "the"})


def test_no_suite_sentence_is_a_copy_of_an_act_training_sentence():
    training = [_tokens(str(line)) for lines in yaml.safe_load(acts.ACTS_CORPUS.read_text()).values()
                for line in lines]
    said = [_tokens(str(turn["user"])) for path in (SUITE, HELD_OUT)
            for dialogue in yaml.safe_load(path.read_text()) for turn in dialogue["turns"]]
    copies = [(sorted(t), sorted(s)) for t in training for s in said
              if t and s and len(t & s) / len(t | s) >= 0.8]
    assert not copies, copies[:5]


# -- the suites -------------------------------------------------------------------------------------
def test_the_conversation_suite_covers_the_points():
    dialogues = load_file(SUITE)
    assert len(dialogues) >= 60
    points = {d.name.split("-")[0] for d in dialogues}
    assert {"p1", "p2", "p3", "p4", "p5", "p6"} <= points
    acts_expected = {t.expect.act for d in dialogues for t in d.turns if t.expect.act is not None}
    assert set(Act) - {Act.REQUEST} <= acts_expected


def test_the_held_out_sets_read():
    assert len(load_file(HELD_OUT)) == 37
    assert len(HELD_OUT_SETS) == 7
    untuned = load_file(UNTUNED)
    assert len(untuned) >= 60 and sum(len(d.turns) for d in untuned) >= 100
    assert {d.name.split("-")[0] for d in untuned} == {f"p{n}" for n in range(1, 8)}


def test_an_unknown_act_is_refused(tmp_path):
    path = tmp_path / "suite.yaml"
    path.write_text("- name: a\n  scene: [cup, book]\n  turns:\n    - user: hi\n      expect: {act: wave}\n")
    with pytest.raises(InputError, match="unknown act 'wave'"):
        load_file(path)


def test_parse_prints_the_act(capsys):
    assert main(["parse", "--json", "good morning, robot"]) == 0
    assert json.loads(capsys.readouterr().out)[0]["act"] == "greeting"


# -- the world --------------------------------------------------------------------------------------
def test_the_world_records_who_has_what():
    world = World.of(("apple", "book", "cup"))
    world = world.delivering("book", "host")
    assert world.table == ("apple", "cup") and world.received("host") == ("book",)
    world = world.delivering("book", "Furong")  # passed on
    assert world.received("host") == () and world.holder("book") == "Furong"
    world = world.undoing()
    assert world.table == ("apple", "book", "cup") and world.deliveries == ()
    world = world.grasping("cup").putting_down()
    assert world.table == ("apple", "book", "cup") and world.held is None
    assert World.of(("cup",)).delivering("cup", "host").last == Delivery("cup", "host")


def test_a_delivered_object_leaves_the_candidates():
    # proposals only (a width of 0): "yes" hands the first over
    manager = trained().with_choice_gap(0.0).manager(("bottle", "cup", "book"), ("host", "Furong"), "host")
    assert manager.turn("I'm thirsty").decision.item in {"bottle", "cup"}
    given = manager.turn("yes").decision.item
    turn = manager.turn("I'm still thirsty")
    assert given not in turn.ranking.items
    assert given not in manager.session.world.table
    assert world_lines(manager.session.world, ("host", "Furong"))[1] == f"host has: {given}"


def test_undo_puts_it_back_and_pass_on_moves_it():
    manager = _manager(("apple", "book", "cup"))
    manager.turn("can I have the book?")
    manager.turn("yes")
    passed = manager.turn("actually, that one is for Furong")
    assert passed.decision.action is Action.HAND_OVER and passed.decision.target == "Furong"
    assert manager.session.world.received("Furong") == ("book",)
    undone = manager.turn("take that back please")
    assert undone.decision.action is Action.UNDO
    assert "book" in manager.session.world.table and manager.session.world.deliveries == ()


def test_questions_are_answered_from_the_world():
    manager = _manager(("apple", "book", "cup"))
    manager.turn("I want the apple")
    manager.turn("yes")
    table = manager.turn("which things are still on the table?")
    assert table.understanding.act is Act.ASK_TABLE
    assert "book" in table.reply and "apple" not in table.reply
    history = manager.turn("what have you handed to me?")
    assert "apple" in history.reply


# -- a new request while a question is open; objects not on the table -------------------------------
def test_a_new_request_drops_the_open_question():
    learned = trained().with_choice_gap(1.0)  # the cat and the dog are a choice (a wider set is asked openly)
    manager = learned.manager(("cat", "dog", "banana", "bottle"), ("host", "Furong"), "host")
    asked = manager.turn("I'd like a pet")
    assert asked.decision.action is Action.ASK_CHOICE
    turn = manager.turn("actually I'm really thirsty")
    assert turn.decision.item == "bottle" and turn.decision.dropped == asked.decision.items
    assert turn.reply.startswith("OK, forget my question about the " + " or the ".join(asked.decision.items) + ".")


def test_a_need_said_anew_to_a_no_is_a_new_request():
    learned = trained().with_choice_gap(1.0)
    manager = learned.manager(("bottle", "cup", "apple", "banana"), ("host", "Furong"), "host")
    asked = manager.turn("I'm thirsty")
    assert set(asked.decision.items) <= {"bottle", "cup"}
    turn = manager.turn("no, I'm hungry actually")
    assert turn.decision.dropped == asked.decision.items
    assert turn.decision.items and set(turn.decision.items) <= {"apple", "banana"}


def test_a_yes_whose_words_want_another_object_proposes_that_one():
    manager = _manager(("scissors", "book", "bottle", "apple"))
    assert manager.turn("something to drink").decision.items == ("bottle",)
    assert manager.turn("yes please, I'm so thirsty").decision.action is Action.HAND_OVER  # the same object
    manager.turn("I need a pencil")  # not here: the closest by use is offered
    turn = manager.turn("ok then, something to read")
    assert turn.decision.action is Action.PROPOSE and turn.decision.items == ("book",)


def test_never_mind_with_a_new_need_is_a_new_request():
    manager = _manager(("bottle", "cup", "book"))
    asked = manager.turn("I'm thirsty")
    turn = manager.turn("forget it. I want something to read")
    assert turn.decision.items == ("book",) and turn.decision.dropped == asked.decision.items
    assert manager.turn("never mind").decision.action is Action.CANCEL


def test_preferring_something_else_is_a_request_not_a_decline():
    u = understand("actually I'd rather read something", ("host", "Furong"), "host", None, act_model())
    assert u.act is Act.REQUEST
    assert understand("I'd rather not", ("host", "Furong"), "host", None, act_model()).act is Act.DECLINE


def test_an_object_that_is_not_on_the_table_is_named():
    turn = _manager(("apple", "orange", "book")).turn("could I have the banana please")
    assert turn.decision.missing is not None and "no banana on the table" in turn.reply


@pytest.mark.parametrize("text, item", [("banan for me pls", "banana"), ("I need the umbrela, it's pouring", "umbrella")])
def test_a_misspelt_object_word_the_tagger_cannot_read_is_read_corrected(text, item):
    assert _manager(("banana", "umbrella", "book")).turn(text).decision.item == item


def test_plural_missing_things_are_said_in_the_plural():
    turn = _manager(("fork", "book", "cup")).turn("do you have chopsticks? my noodles are getting cold")
    assert "There are no chopsticks on the table" in turn.reply


def test_an_object_on_the_table_is_not_missing_whatever_its_lemma():
    turn = _manager(("scissors", "apple", "book")).turn("could you hand me the scissors?")
    assert turn.decision.missing is None and turn.decision.item == "scissors"


def test_a_thing_the_catalog_does_not_have_is_named():
    turn = _manager(("scissors", "book", "cup")).turn("can you pass me a paintbrush?")
    assert "no paintbrush" in turn.reply


def test_a_fragment_that_names_a_person_passes_the_object_on():
    manager = _manager(("apple", "book", "cup"))
    manager.turn("can I have the cup?")
    manager.turn("yes")
    assert understand("that one to Furong?", ("host", "Furong"), "host").target == "Furong"
    passed = manager.turn("that one to Furong?")
    assert passed.decision.action is Action.HAND_OVER and passed.decision.target == "Furong"
    assert manager.session.world.received("Furong") == ("cup",)


def test_a_fragment_that_names_a_thing_is_a_request_not_a_yes():
    assert understand("a bit of cake please", ("host", "Furong"), "host").kind is Kind.REQUEST
    assert understand("yes please", ("host", "Furong"), "host").kind is Kind.YES
    assert understand("pass me the pillow please", ("host", "Furong"), "host").item.head == "pillow"


def test_a_word_for_a_kind_names_the_objects_of_that_kind():
    assert spelling.kinds_of("fruit", ("apple", "book", "clock", "orange")) == ("apple", "orange")
    assert spelling.kinds_of("veg", ("broccoli", "remote")) == ("broccoli",)
    assert spelling.kinds_of("evening", ("apple", "book")) == ()
    turn = _manager(("orange", "laptop", "vase")).turn("a piece of fruit for me")
    assert turn.decision.items == ("orange",) and turn.decision.missing is None


def test_a_thing_of_no_kind_the_catalog_has_is_said_to_be_missing():
    assert spelling.other_thing(("spanner",), "spanner", ("cup", "book"))
    assert not spelling.other_thing(("veg",), "veg", ("cup", "book"))       # the carrot is veg
    assert not spelling.other_thing(("drink",), "drink", ("cup", "book"))   # what a cup is for
    turn = _manager(("fork", "book", "clock")).turn("give me the spanner please")
    assert "no spanner" in turn.reply


def test_a_gone_object_named_with_its_use_keeps_nothing_fits():
    manager = _manager(("laptop", "banana", "vase"))
    manager.turn("can I have the laptop?")
    manager.turn("yes")
    turn = manager.turn("Furong needs to do some typing on a computer")
    assert turn.decision.action is Action.NOTHING_FITS and "gave it to you" in turn.reply


def test_a_list_split_by_commas_is_one_plan():
    proposed = _manager(("apple", "cup", "book", "clock")).turn("the clock, the cup and the apple for me")
    assert proposed.decision.action is Action.PROPOSE_PLAN
    assert [d.item for d in proposed.decision.plan] == ["clock", "cup", "apple"]


def test_who_wants_what_in_one_sentence_is_one_plan():
    proposed = _manager(("bottle", "book", "laptop", "vase")).turn("Furong is thirsty and I want to read")
    assert proposed.decision.action is Action.PROPOSE_PLAN
    assert {(d.item, d.to) for d in proposed.decision.plan} == {("bottle", "Furong"), ("book", "host")}
    once = _manager(("bottle", "cup", "book")).turn("I'm so thirsty, can I have the bottle?")
    assert once.decision.action is not Action.PROPOSE_PLAN and once.decision.items == ("bottle",)


def test_several_requests_are_one_plan_confirmed_once():
    manager = _manager(("apple", "banana", "book", "cup"))
    proposed = manager.turn("the banana for me and the book for Furong")
    assert proposed.decision.action is Action.PROPOSE_PLAN
    assert [(d.item, d.to) for d in proposed.decision.plan] == [("banana", "host"), ("book", "Furong")]
    corrected = manager.turn("no, the apple for me")
    assert [(d.item, d.to) for d in corrected.decision.plan] == [("apple", "host"), ("book", "Furong")]
    done = manager.turn("yes")
    assert done.decision.action is Action.HAND_OVER and done.outcome.success
    assert manager.session.world.received("host") == ("apple",)
    assert manager.session.world.received("Furong") == ("book",)
    assert manager.session.request is None


@pytest.mark.parametrize("text, plan", [
    ("give Furong the umbrella, then pass me the book", [("umbrella", "Furong"), ("book", "host")]),
    ("hand me the cup then give Furong the apple", [("cup", "host"), ("apple", "Furong")]),
])
def test_requests_one_after_the_other_are_one_plan(text, plan):
    proposed = _manager(("apple", "cup", "book", "umbrella")).turn(text)
    assert [(d.item, d.to) for d in proposed.decision.plan] == plan


def test_two_people_wanting_something_is_a_plan_of_their_best_objects():
    manager = _manager(("apple", "bottle", "book", "umbrella"))
    proposed = manager.turn("I'm hungry and Furong is thirsty")
    assert [(d.item, d.to) for d in proposed.decision.plan] == [("apple", "host"), ("bottle", "Furong")]
    assert proposed.reply == "Shall I hand the apple to you and then the bottle to Furong?"
    fragment = _manager(("apple", "bottle", "book", "scissors")).turn("the scissors for Furong and a drink for me")
    assert [(d.item, d.to) for d in fragment.decision.plan] == [("scissors", "Furong"), ("bottle", "host")]


def test_a_plan_names_each_person_once_for_their_objects_in_a_row():
    proposed = _manager(("apple", "cup", "book")).turn("could I get the apple and the book?")
    assert proposed.reply == "Shall I hand the apple and then the book to you?"


def test_misspelt_object_words_are_read():
    turn = _manager(("apple", "orange", "banana")).turn("can I have the ornage")
    assert turn.decision.item == "orange"
    assert "orange" in turn.understanding.item.words
    kept = _manager(("book", "backpack", "cup")).turn("I've got so many books to carry to class")
    assert "glass" not in kept.understanding.item.words  # "class" is a word, no misspelt "glass"


@pytest.mark.parametrize("typed, read", [
    ("banan", "banana"),    # a GloVe word, but far rarer than the object's name
    ("bananna", "banana"),  # no word at all
    ("cable", None),        # a word in its own right, one edit from "table"
    ("class", None),
])
def test_a_rare_word_one_edit_from_an_object_is_a_typo(typed, read):
    assert spelling.closest(typed, spelling.vocabulary(nlu_model.load())) == read


def test_a_misspelling_is_read_as_typed_when_its_lemma_is_too_far():
    turn = _manager(("scissors", "book", "cup")).turn("could you pass me the scissers")
    assert turn.understanding.item.said == ("scissers",) and "scissors" in turn.understanding.item.words
    assert turn.decision.item == "scissors" and turn.decision.missing is None


def test_a_plural_with_a_sense_of_its_own_is_not_its_singular():
    glasses = understand("I need my glasses to read this", ("host", "Furong"), "host")
    assert "glasses" in glasses.item.words and "glass" not in glasses.item.words
    apples = understand("could I have some apples", ("host", "Furong"), "host")
    assert "apple" in apples.item.words
    turn = _manager(("wine glass", "book", "cup")).turn("where did my glasses go?")
    assert turn.decision.missing.words == "glasses" and "no glasses on the table" in turn.reply
    assert turn.decision.action is not Action.HAND_OVER  # what is closest by use is offered, not handed over


# -- people -----------------------------------------------------------------------------------------
@pytest.mark.parametrize("text, users, target", [
    ("my son is sad, give him something to hug", ("host", "Furong"), "host"),
    ("a colleague of mine is freezing, get her something warm", ("host", "Furong"), "host"),
    ("Tom is coming round later and he is always hungry", ("host", "Furong"), "host"),
    ("Furong is tired, bring her a coffee", ("host", "Furong"), "Furong"),
    ("she would like a snack", ("host", "Furong"), "Furong"),
    ("he wants something to read", ("Mia", "Tom"), "Tom"),
    ("my daughter and Tom are hungry, give him a sandwich", ("Mia", "Tom"), "Tom"),
])
def test_a_pronoun_is_the_person_the_sentence_mentioned(text, users, target):
    u = understand(text, users, users[0])
    assert (u.target or users[0]) == target, (text, u.target)


def test_someone_not_at_the_table_leaves_the_speaker_to_receive():
    turn = _manager(("teddy bear", "book", "cup")).turn("my nephew is upset, could you find him something soft")
    assert turn.decision.target == "host" and turn.decision.item == "teddy bear"


@pytest.mark.parametrize("text, wanted", [
    ("I can't find my keys", "key"),
    ("I cannot reach the cup", "cup"),
    ("Furong couldn't see the clock", "clock"),
])
def test_not_finding_or_reaching_a_thing_asks_for_it(text, wanted):
    u = understand(text, ("host", "Furong"), "host")
    assert wanted in u.item.words and not u.negated, (text, u)


def test_not_wanting_a_thing_still_rules_it_out():
    u = understand("I don't want the banana", ("host", "Furong"), "host")
    assert u.negated == ("banana",) and "banana" not in u.item.words


@pytest.mark.parametrize("text, item", [
    ("I can't find the remote anywhere", "remote"),
    ("ugh, I cannot find my toothbrush", "toothbrush"),
    ("Furong has no idea where her phone went", "cell phone"),
])
def test_a_lost_object_is_asked_for(text, item):
    turn = _manager(("remote", "toothbrush", "cell phone", "book", "cup")).turn(text)
    assert turn.decision.action is Action.PROPOSE and turn.decision.item == item


def test_an_answer_with_nothing_asked_is_a_request():
    manager = _manager(("book", "cup", "apple"))
    assert manager.turn("yes").decision.action is Action.NOTHING_PENDING
    assert manager.turn("ok then, something to read").decision.items == ("book",)


# -- the report's conversation sections -------------------------------------------------------------
def test_the_report_counts_turns_by_act_and_passes_per_point(tmp_path):
    suite = tmp_path / "talk.yaml"
    suite.write_text(
        "- name: p1-hello\n  scene: [cup, book]\n  turns:\n"
        "    - user: hello there\n      expect: {act: greeting}\n"
        "    - user: what is on the table?\n      expect: {act: ask_table}\n"
        "- name: p6-wrong-on-purpose\n  scene: [cup, book]\n  turns:\n"
        "    - user: good morning\n      expect: {act: goodbye}\n"
        "    - user: bye\n      expect: {act: goodbye}\n")
    results = list(run_dialogues(load_file(suite), learned=trained()))
    rows = {r.act: r for r in report.turns_by_act(results)}
    assert rows[Act.GREETING].turns == 2 and dict(rows[Act.GREETING].handled)[Action.ANSWER] == 2
    assert rows[Act.ASK_TABLE].turns == 1 and Act.GOODBYE not in rows  # the failed dialogue stopped
    rates = {r.point: r for r in report.point_rates(results)}
    assert (rates["p1"].dialogues_passed, rates["p1"].turns_passed, rates["p1"].turns) == (1, 2, 2)
    assert (rates["p6"].dialogues_passed, rates["p6"].turns_passed, rates["p6"].turns) == (0, 0, 2)
    sections = report.conversation_sections(results, tmp_path)
    assert [s.title for s in sections] == ["Turns by dialogue act", "Conversation suites: pass rate per point"]
    assert (tmp_path / sections[0].image).stat().st_size > 1000
    assert ["greeting", "2", "answer 2"] in sections[0].table[1]


# -- issue 14 on new wordings: what the parse says is asked for, plans from one parse, passing on --
def test_the_nouns_asked_for_come_from_the_parse():
    blanket = understand("bring me a blanket, I'm freezing on this sofa", ("host", "Furong"), "host")
    assert blanket.asked == ("blanket",) and "sofa" in blanket.mentioned
    slides = understand("I have to finish my slides for tomorrow", ("host", "Furong"), "host")
    assert "slide" not in slides.asked and "slides" not in slides.asked  # the speaker's own: a use
    film = understand("do you have a tablet? I want to watch a film", ("host", "Furong"), "host")
    assert "tablet" in film.asked and "film" not in film.asked


def test_a_thing_asked_for_beside_other_words_is_said_to_be_missing():
    blanket = _manager(("book", "vase", "clock")).turn("please bring me a blanket, I'm shivering on the couch")
    assert blanket.decision.missing is not None and "no blanket on the table" in blanket.reply
    tablet = _manager(("laptop", "vase", "apple")).turn("have you got a tablet? I'd like to watch a movie")
    assert tablet.decision.missing.words == "tablet" and "clock" not in tablet.reply  # "watch" is what it is for


def test_an_idiom_or_a_use_is_no_missing_thing():
    assert spelling.names_no_thing("fix") and not spelling.names_no_thing("blanket")
    assert _manager(("donut", "book", "cup")).turn("I really need a sugar fix").decision.missing is None
    assert _manager(("laptop", "book", "clock")).turn("I must finish my slides tonight").decision.missing is None


def test_a_missing_thing_offers_what_is_of_its_kind():
    assert spelling.nearest_kind("fork", ("spoon", "bowl")) == "spoon"
    assert spelling.nearest_kind("fork", ()) is None
    turn = _manager(("spoon", "bowl", "book")).turn("give me a fork so I can have my supper")
    assert turn.decision.missing.words == "fork" and turn.decision.items == ("spoon",)


def test_the_parts_of_a_plan_come_from_the_one_parse():
    u = understand("can I get the cup and the bowl", ("host", "Furong"), "host")
    assert [p.item.words for p in u.parts] == [("cup",), ("bowl",)]
    assert u.parts[1].kind is Kind.REQUEST  # "the bowl" read as if said alone, no dangling conjunct
    assert understand("bring me a blanket, I'm freezing", ("host", "Furong"), "host").parts == ()


def test_two_things_in_one_command_are_a_plan():
    turn = _manager(("tennis racket", "sports ball", "cup", "book")).turn("I'll take the ball and the racket")
    assert turn.decision.action is Action.PROPOSE_PLAN
    assert [d.item for d in turn.decision.plan] == ["sports ball", "tennis racket"]


def test_a_negated_part_of_a_plan_is_the_one_replaced():
    manager = _manager(("spoon", "fork", "bowl", "cup"))
    assert manager.turn("the cup and the fork please").decision.action is Action.PROPOSE_PLAN
    corrected = manager.turn("not the fork, the spoon")
    assert [(d.item, d.to) for d in corrected.decision.plan] == [("cup", "host"), ("spoon", "host")]


def test_an_object_someone_has_passes_on_from_them():
    manager = _manager(("book", "cup", "apple"))
    manager.turn("Furong wants the book")
    if manager.session.world.holder("book") is None:
        manager.turn("yes")
    assert manager.session.world.holder("book") == "Furong"
    passed = manager.turn("Furong is done with the book, could I have it?")
    assert passed.decision.action is Action.HAND_OVER and passed.decision.passed_from == "Furong"
    assert passed.decision.target == "host" and manager.session.world.holder("book") == "host"
    again = manager.turn("she needs it more than I do, give it to her")
    assert again.decision.action is Action.HAND_OVER and manager.session.world.holder("book") == "Furong"


def test_an_object_told_of_is_asked_about_not_handed_over():
    u = understand("I've mislaid the remote again", ("host", "Furong"), "host")
    assert "remote" in u.mentioned and "remote" not in u.asked
    turn = _manager(("remote", "cup", "book")).turn("I've mislaid the remote again")
    assert turn.decision.action is Action.PROPOSE and turn.decision.items == ("remote",)
