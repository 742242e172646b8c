"""A user's own table (issue 15): objects known by name only, their knowledge derived from WordNet,
in `handover eval` and a text chat; bad catalog files get one-line errors."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from agent.cli.main import main
from agent.learning.user_catalog import use
from grounding import wordnet as wordnet_module
from grounding.catalog import CATALOG_PATH, load_catalog, read_catalog
from grounding.knowledge import derive, user_catalog
from grounding.store import InputError

PROJECT = Path(__file__).resolve().parent.parent
USER = PROJECT / "corpora" / "user_catalog"
OBJECTS, REQUESTS = USER / "objects.yaml", USER / "requests.jsonl"
HANDOVER = str(PROJECT / ".venv" / "bin" / "handover")
if not os.path.exists(HANDOVER):
    HANDOVER = str(Path(sys.executable).parent / "handover")


@pytest.fixture(autouse=True)
def _built_in_catalog_after():
    yield
    use(None)  # a test that put a user's catalog in use leaves the built-in one behind


def test_the_ten_objects_are_new_and_get_knowledge():
    builtin = {name.lower() for name in read_catalog(CATALOG_PATH).names}
    catalog = user_catalog(OBJECTS)
    added = catalog.names[len(builtin):]
    assert len(added) == 10 and not builtin & {n.lower() for n in added}
    for name in added:
        item = catalog.item(name)
        assert item.description != f"a {name}" and item.hypernyms, name  # WordNet knew every one
        assert item.category in catalog.categories
    assert catalog.item("stapler").uses and "staple" in catalog.item("stapler").description
    assert catalog.item("keys").colour == "silver" and catalog.item("keys").size == (0.06, 0.04, 0.04)
    assert catalog.item("candle").shape == "cylinder" and catalog.item("headphones").shape == "box"


def test_the_sense_is_a_thing_and_the_nearest_to_the_name():
    assert "batter" in derive("charger").description          # the battery charger, not the war horse
    assert "fruit" in derive("banana").description            # the fruit, not the plant
    assert "key" in derive("keys").aliases                    # the plural is looked up as "key"
    phone = derive("phone charger")                            # not in WordNet: its last word, kept whole
    assert phone.description.startswith("phone charger:") and "charger" in phone.aliases
    unknown = derive("blorptastic zorbex")
    assert unknown.sense == "" and unknown.description == "a blorptastic zorbex"


def test_only_catalog_and_a_built_in_name(tmp_path):
    only = user_catalog(OBJECTS, only=True)
    assert len(only.names) == 10 and "cup" not in only.names
    path = tmp_path / "mine.yaml"
    path.write_text("- name: umbrella\n  colour: red\n- name: keys\n")
    mine = user_catalog(path)
    umbrella = mine.item("umbrella")
    assert umbrella.colour == "red" and umbrella.rgb != read_catalog(CATALOG_PATH).item("umbrella").rgb
    assert "brolly" in umbrella.aliases                      # the hand-written knowledge stays
    assert mine.names.count("umbrella") == 1 and len(mine.names) == 42


def test_eval_on_the_users_table(capsys):
    code = main(["-q", "eval", str(REQUESTS), "--catalog", str(OBJECTS), "--json", "--fail-under", "mrr=0.7"])
    rows = json.loads(capsys.readouterr().out)["rows"]
    overall = rows[-1]
    assert overall["type"] == "all" and overall["n"] == 30
    assert code == 0, overall
    assert load_catalog().item("lip balm")  # the catalog in use while the command ran


def test_eval_without_the_catalog_names_the_unknown_items(capsys):
    assert main(["-q", "eval", str(REQUESTS)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "unknown item(s) 'keys'" in err


@pytest.mark.parametrize("text, message", [
    ("name: keys\n", "expected a list of objects"),
    ("[]\n", "expected a list of objects"),
    ("- keys\n", "entry 1: expected a mapping"),
    ("- name: keys\n- colour: red\n", "entry 2, 'name': Field required"),
    ("- name: keys\n  colur: red\n", "entry 1 ('keys'), 'colur': Extra inputs are not permitted"),
    ("- name: keys\n  size: huge\n", "entry 1 ('keys'), 'size'"),
    ("- name: keys\n  size: [0.1, 0.1, 0.05]\n", "entry 1 ('keys'), 'size': one horizontal side"),
    ("- name: keys\n  shape: cube\n", "entry 1 ('keys'), 'shape'"),
    ("- name: keys\n  colour: blurple\n", "entry 1 ('keys'), 'colour': unknown colour 'blurple'"),
    ("- name: keys\n- name: Keys\n", "entry 2 ('Keys'): the name is already used"),
    ("- name: 'keys, wallet'\n", "entry 1 ('keys, wallet'), 'name'"),
    ("- name: keys\n  aliases: key\n", "entry 1 ('keys'), 'aliases': Input should be a list"),
    ("- name: [keys\n", "not valid YAML"),
])
def test_a_bad_catalog_is_one_line(tmp_path, capsys, text, message):
    path = tmp_path / "mine.yaml"
    path.write_text(text)
    assert main(["eval", str(REQUESTS), "--catalog", str(path)]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert err.startswith(f"error: {path}") and message in err, err


def test_the_catalog_options_are_checked(tmp_path, capsys):
    assert main(["eval", str(REQUESTS), "--only-catalog"]) == 2
    assert main(["eval", str(REQUESTS), "--catalog", str(tmp_path / "none.yaml")]) == 2
    assert main(["simulate", str(REQUESTS), "--catalog", str(OBJECTS), "--jobs", "2"]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 3 and "goes with --catalog" in lines[0] and "no such file" in lines[1] \
        and "one process" in lines[2]


def test_without_wordnet_a_new_name_says_run_make_setup(tmp_path, monkeypatch):
    monkeypatch.setenv("HANDOVER_CACHE", str(tmp_path / "cache"))
    wordnet_module.wordnet.cache_clear()
    try:
        with pytest.raises(InputError, match="make setup"):
            derive("paperweight")
    finally:
        monkeypatch.undo()
        wordnet_module.wordnet.cache_clear()


def test_a_text_chat_on_the_users_table(tmp_path):
    lines = ["Can you pass me my keys?", "/add stapler black", "/scene",
             "I need to fasten these sheets of paper together", "yes", "/remove candle", "/add candle",
             "/remove nothing", "/quit"]
    run = subprocess.run(
        [HANDOVER, "chat", "--no-sim", "--catalog", str(OBJECTS), "--items", "keys,wallet,candle,cup,book"],
        input="\n".join(lines) + "\n", capture_output=True, text=True, cwd=tmp_path, timeout=600,
        env=dict(os.environ, HANDOVER_SESSIONS=str(tmp_path / "sessions"), NO_COLOR="1", COLUMNS="200"))
    out = run.stdout
    assert run.returncode == 0 and "Traceback" not in run.stderr, run.stderr
    assert "I handed the keys to you" in out, out  # a clear request, handed over without asking
    assert "put a black stapler on the table" in out and "│ stapler" in out, out
    assert "Do you mean the stapler" in out and "I handed the stapler to you" in out, out  # vague: confirmed
    assert "took the candle off the table" in out and "put a ivory candle on the table" in out, out
    assert "there is no nothing on the table" in out, out


def test_dialogues_and_simulated_users_on_the_users_table(tmp_path, capsys):
    suite = tmp_path / "mine.yaml"
    suite.write_text("- name: the-stapler-by-name\n  scene: [keys, stapler, wallet, cup]\n  turns:\n"
                     "    - user: Pass me the stapler\n      expect: {hands_over: stapler, to: host}\n")
    assert main(["-q", "dialogues", str(suite), "--catalog", str(OBJECTS), "--json"]) == 0
    episodes = tmp_path / "episodes.jsonl"
    episodes.write_text(json.dumps({"id": "k1", "scene": ["keys", "wallet", "candle", "cup"], "users": ["host", "Furong"],
                                    "speaker": "host", "opening": "Can I have my keys?", "goal": "keys",
                                    "target": "host", "hints": []}) + "\n")
    capsys.readouterr()
    assert main(["-q", "simulate", str(episodes), "--catalog", str(OBJECTS), "--json",
                 "--fail-under", "success=1"]) == 0
    assert main(["-q", "dialogues", str(suite)]) == 2  # without the catalog the stapler is unknown
