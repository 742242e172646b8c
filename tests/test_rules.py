"""Table 1's rules: the sentence structure found and the tokens labelled item / target."""
import pytest

from nlu.parse import parse
from nlu.rules import ITEM, TARGET, label, negated_tokens

USERS = frozenset({"host", "furong"})


def labelled(text):
    doc = parse(text)
    result = label(doc, USERS)
    items = {t.lower_ for t, tag in zip(doc, result.labels) if tag == ITEM}
    targets = {t.lower_ for t, tag in zip(doc, result.labels) if tag == TARGET}
    return result.structure, items, targets


@pytest.mark.parametrize("text, structure, items, targets", [
    # feeling: subject (user) + linking verb + adjective
    ("I am thirsty.", "feeling-linking", {"thirsty"}, {"i"}),
    ("Furong feels cold.", "feeling-linking", {"cold"}, {"furong"}),
    # vague: subject + modal + intransitive verb
    ("I would like to read.", "intransitive-verb", {"read"}, {"i"}),
    # clear/vague: subject + modal + transitive verb + noun
    ("Can I have a cup of tea?", "transitive-noun", {"cup", "tea"}, {"i"}),
    ("I'm going to feed my monkey.", "transitive-noun", {"feed", "monkey"}, {"i"}),
    # vague: predicate + something + indirect object + adjective / infinitive
    ("Give Furong something to drink.", "something-modifier", {"drink"}, {"furong"}),
    ("Bring me something sour.", "something-modifier", {"sour"}, {"me"}),
    # feeling: it (weather) + verb
    ("It's pouring outside.", "weather-it", {"pouring"}, set()),
    ("The dark clouds show that it will rain soon.", "weather-it", {"rain", "clouds", "dark"}, set()),
])
def test_table1_structures(text, structure, items, targets):
    found_structure, found_items, found_targets = labelled(text)
    assert found_structure == structure
    assert items <= found_items
    assert found_targets == targets


def test_a_person_is_a_target_never_an_item():
    _, items, targets = labelled("Hand Furong the shears.")
    assert "furong" in targets and "furong" not in items and "shears" in items


def test_possessive_name_is_the_target():
    _, items, targets = labelled("Furong's rabbit is starving.")
    assert targets == {"furong"} and "rabbit" in items


@pytest.mark.parametrize("text, negated", [
    ("Not the fork, the spoon please", {"fork"}),
    ("I want the spoon, not the fork", {"fork"}),
    ("I don't want the knife, give me the fork", {"knife"}),
    ("not for me, for Furong", {"me"}),
    ("No, I want something sour", set()),
    # not being able to get at a thing is no refusal: it asks for it
    ("I can't find my phone", set()),
    ("Furong couldn't reach the cup", set()),
    ("I can't eat the cake, I'm full", {"cake"}),
    ("I'm so tired that I can't keep my head up.", {"my", "head"}),  # what cannot be done with it
    # a clause of its own is not in the scope: it tells where the thing went
    ("Furong has no idea where her phone went", {"idea"}),
    ("I want no cup that is chipped", {"cup", "that", "chipped"}),
])
def test_negation_scope(text, negated):
    doc = parse(text)
    assert {doc[i].lower_ for i in negated_tokens(doc)} == negated
