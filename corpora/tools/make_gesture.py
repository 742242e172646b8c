"""Build the pointing sets: language with a pointing gesture, at 0, 5 and 10 degrees of noise.

    python corpora/tools/make_gesture.py

corpora/dev/gesture.jsonl       the evaluation split (reported)
corpora/dev/gesture_tune.jsonl  the tuning split: the gesture width and the fusion floor are
                                calibrated on it, never on gesture.jsonl

Each scene has six objects on the seeded table layout, the wanted one with one or two others of
its category (a catalog hypernym such as fruit, container, toy), so that a category word alone
is ambiguous, and the layout packs them close. The speaker (host and Furong in turn) points at
the wanted object; every scene gets three utterances, each at the three noise levels:
    deictic   the words only point ("give me this"): the gesture must decide
    category  "the fruit over there": the words narrow it down, the gesture decides among those
    clear     "the banana, please": the words alone decide; the gesture must not spoil it
The two splits use different scenes and different halves of each phrase pool. Deterministic
(seeded): re-running regenerates byte-identical files. Asserts that no text occurs in
corpora/train/ (normalised as the training block list is).
"""
from __future__ import annotations

import json
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from grounding.catalog import load_catalog  # noqa: E402
from grow_training import normalise  # noqa: E402

SEED = 2026
SCENES = 40                 # per split
SCENE_SIZE = 6
NOISE_DEG = (0, 5, 10)
USERS = ["host", "Furong"]
# Category words a person would say for a group: catalog hypernyms with 2 to 6 members.
MIN_MEMBERS, MAX_MEMBERS = 2, 6

DEICTIC = [
    "give me this", "this one", "can I have that one?", "I'd like this one, please",
    "that one over there", "hand me that", "I want this", "could you pass me that one?",
    "this one please", "give me that one", "bring me this", "can I get that?",
    "that one, please", "I'll take this one",
]
CATEGORY = [
    "the {c} over there", "give me that {c}", "can I have this {c}?", "I want the {c} there",
    "that {c}, please", "pass me the {c} over here", "I'd like this {c}", "the {c} there, please",
    "could I have that {c} over there?", "this {c} please",
]
CLEAR = [
    "give me the {n}", "can I have the {n}?", "the {n} over there, please", "I want that {n}",
    "pass me the {n}", "could I get this {n}?", "the {n}, please", "I'd like the {n} there",
]


def categories(catalog) -> dict[str, list[str]]:
    members: dict[str, list[str]] = {}
    for item in catalog.items:
        for word in item.hypernyms:
            members.setdefault(word, []).append(item.name)
    return {w: names for w, names in sorted(members.items()) if MIN_MEMBERS <= len(names) <= MAX_MEMBERS}


def split_pool(pool: list[str], half: int) -> list[str]:
    return pool[half::2]


def training_texts() -> set[str]:
    texts = set()
    for path in (ROOT / "corpora" / "train").glob("*.jsonl"):
        for line in path.read_text().splitlines():
            if line.strip():
                texts.add(normalise(json.loads(line)["text"]))
    return texts


def build(split: str, half: int, seed: int, train: set[str]) -> list[dict]:
    catalog = load_catalog()
    groups = categories(catalog)
    rng = random.Random(seed)
    pools = {name: split_pool(pool, half) for name, pool in
             (("deictic", DEICTIC), ("category", CATEGORY), ("clear", CLEAR))}
    records = []
    for s in range(SCENES):
        word = rng.choice(list(groups))
        members = groups[word]
        target = rng.choice(members)
        same = rng.sample([m for m in members if m != target], min(len(members) - 1, rng.choice((1, 2))))
        others = [n for n in catalog.names if n not in members]
        scene = [target, *same, *rng.sample(others, SCENE_SIZE - 1 - len(same))]
        rng.shuffle(scene)
        speaker = USERS[s % 2]
        item = catalog.item(target)
        name = rng.choice([item.name, *item.aliases[:2]])
        fill = {"deictic": {}, "category": {"c": word}, "clear": {"n": name}}
        texts = {}
        for kind, pool in pools.items():  # a phrasing that training has is passed over
            options = [t.format(**fill[kind]) for t in rng.sample(pool, len(pool))]
            texts[kind] = next(t for t in options if normalise(t) not in train)
        words = {"deictic": [], "category": word.split(), "clear": name.split()}
        layout_seed = seed + s
        for kind, text in texts.items():
            for noise in NOISE_DEG:
                record = {"id": f"{split}-s{s:02d}-{kind}-n{noise:02d}", "text": text, "scene": scene,
                          "expected": [target], "type": kind, "target": speaker,
                          "speaker": speaker, "users": USERS, "seed": layout_seed,
                          "gesture": {"point_at": target, "noise_deg": noise}}
                if words[kind]:
                    record["item_words"] = words[kind]
                records.append(record)
    return records


def held_out_check(records: list[dict], train: set[str]) -> None:
    leaked = sorted({r["text"] for r in records if normalise(r["text"]) in train})
    assert not leaked, f"texts also in corpora/train/: {leaked}"


def write(path: Path, records: list[dict]) -> None:
    path.write_text("".join(json.dumps(r) + "\n" for r in records))
    print(f"{path.relative_to(ROOT)}: {len(records)} cases")


def main() -> None:
    train = training_texts()
    evaluation, tuning = build("eval", 0, SEED, train), build("tune", 1, SEED + 1000, train)
    held_out_check(evaluation + tuning, train)
    texts = {r["text"] for r in evaluation}
    assert not texts & {r["text"] for r in tuning}, "a text is in both splits"
    write(ROOT / "corpora" / "dev" / "gesture.jsonl", evaluation)
    write(ROOT / "corpora" / "dev" / "gesture_tune.jsonl", tuning)


if __name__ == "__main__":
    main()
