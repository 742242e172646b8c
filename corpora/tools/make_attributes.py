"""Build the attribute-reference corpora from corpora/attributes/words.yaml over seeded scenes.

    python corpora/tools/make_attributes.py

corpora/attributes/train.jsonl   training references (what grounding/attributes.py learns from)
corpora/dev/attributes.jsonl     HELD-OUT references: other scenes (seeds) and other sentence
                                 frames; every describing word also occurs in training

Each line is an evaluation case (`handover eval` reads both): a random scene of catalog items
laid out by the simulator's seeded sampler (`seed`), a sentence that picks out one object by
one kind of attribute (`type`: colour, size, shape, position, relation, category+attribute),
and that object as `expected`. A target is only chosen when the attribute tells it apart from
every other object with a margin (a colour name nobody else has, a volume 1.5x anyone else's,
5 cm nearer the landmark than the runner-up, ...). Deterministic: re-running regenerates
byte-identical files.
"""
from __future__ import annotations

import json
import random
import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from agent.dialogue.world_view import layout_view  # noqa: E402
from grounding.catalog import load_catalog  # noqa: E402

WORDS = yaml.safe_load((ROOT / "corpora" / "attributes" / "words.yaml").read_text())
TRAIN_PATH = ROOT / "corpora" / "attributes" / "train.jsonl"
DEV_PATH = ROOT / "corpora" / "dev" / "attributes.jsonl"
USERS = ("host", "Furong")
SPEAKER = "host"
KINDS = ("colour", "size", "shape", "position", "relation", "category+attribute")
SIZES = {"train": 7200, "dev": 600}
SEED_BASE = {"train": 0, "dev": 500_000}
SCENE_SIZE = (4, 8)
COLOUR_GAP = 0.2           # RGB distance from every other object
VOLUME_RATIO = 1.5         # big / small: this many times anyone else's volume
EXTENT_RATIO = 1.25        # long / tall: this many times anyone else's length / height
PLACE_GAP = 0.06           # m: left / right / front / back margin over the runner-up
NEAR_GAP = 0.05            # m: nearer the landmark than the runner-up by this much
CAT = load_catalog()

# Sentence frames: training and dev share none (the dev frames stand for other people's ways).
LEADS = {
    "train": ["", "give me", "can I have", "pass me", "I want", "hand me", "bring me",
              "could you hand me", "could you pass me", "I would like", "can you give me", "get me"],
    "dev": ["may I have", "I need", "would you pass me", "fetch me", "grab me", "I'll take",
            "could I get", "pass over", "I'd love", "let me have"],
}
ENDS = {"train": ["", " please", ", please", " now"], "dev": ["", " for me", ", thanks", " quickly"]}
PLACEHOLDERS = {"train": ["one", "thing", "object", "item"], "dev": ["one", "thing"]}
PLACES = {"left": "on the", "right": "on the", "middle": "in the", "front": "at the", "back": "at the"}


def hypernym_words(name: str) -> set[str]:
    return {w for h in CAT.item(name).hypernyms for w in h.split()}


def _rgb_gap(a, b) -> float:
    return float(np.linalg.norm(np.subtract(a, b)))


class Builder:
    def __init__(self, split: str, rng: random.Random):
        self.split, self.rng = split, rng

    def pick(self, values):
        return self.rng.choice(list(values))

    def lead(self, phrase: str) -> str:
        lead, end = self.pick(LEADS[self.split]), self.pick(ENDS[self.split])
        text = f"{lead} {phrase}{end}".strip()
        return text[0].upper() + text[1:]

    def placeholder_np(self, modifier: str) -> str:
        return f"the {modifier} {self.pick(PLACEHOLDERS[self.split])}"

    # each returns (target, phrase, attribute) or None when this scene has no such reference
    def colour(self, objects):
        for t in self.rng.sample(range(len(objects)), len(objects)):
            colour = CAT.item(objects[t].name).colour
            others = [o for i, o in enumerate(objects) if i != t]
            if all(CAT.item(o.name).colour != colour and _rgb_gap(o.rgb, objects[t].rgb) > COLOUR_GAP
                   for o in others):
                word = self.pick(WORDS["colour"][colour])
                form = self.rng.random()
                if self.split == "train" and form < 0.15:
                    phrase = f"something {word}"
                elif self.split == "train" and form < 0.25:
                    phrase = f"the one that is {word}"
                elif self.split == "dev" and form < 0.2:
                    phrase = f"the one which is {word}"
                else:
                    phrase = self.placeholder_np(word)
                return t, phrase, colour
        return None

    def size(self, objects):
        ext = np.array([o.extents for o in objects])
        measures = {"big": ext.prod(1), "small": -ext.prod(1), "long": ext[:, 0], "tall": ext[:, 2]}
        for which in self.rng.sample(list(measures), len(measures)):
            values = measures[which]
            order = np.argsort(-values)
            best, second = values[order[0]], values[order[1]]
            ratio = VOLUME_RATIO if which in {"big", "small"} else EXTENT_RATIO
            if (abs(best) >= ratio * abs(second)) if which != "small" else (abs(second) >= ratio * abs(best)):
                return int(order[0]), self.placeholder_np(self.pick(WORDS["size"][which])), which
        return None

    def shape(self, objects):
        shapes = [CAT.item(o.name).shape for o in objects]
        for t in self.rng.sample(range(len(objects)), len(objects)):
            if shapes.count(shapes[t]) == 1:
                forms = WORDS["shape"][shapes[t]]
                if self.rng.random() < 0.5:
                    return t, f"the {self.pick(forms['noun'])}", shapes[t]
                return t, self.placeholder_np(self.pick(forms["adj"])), shapes[t]
        return None

    def place_target(self, objects, where: str, among: list[int]):
        """The object of `among` that is furthest `where`, by a margin, or None."""
        xy = np.array([objects[i].centroid[:2] for i in among])
        if where == "middle":
            if len(among) % 2 == 0:
                return None
            order = np.argsort(xy[:, 1])
            mid = len(order) // 2
            y = xy[order, 1]
            if min(y[mid] - y[mid - 1], y[mid + 1] - y[mid]) < PLACE_GAP:
                return None
            return among[int(order[mid])]
        value = {"left": xy[:, 1], "right": -xy[:, 1], "back": xy[:, 0], "front": -xy[:, 0]}[where]
        order = np.argsort(-value)
        if value[order[0]] - value[order[1]] < PLACE_GAP:
            return None
        return among[int(order[0])]

    def place_phrase(self, where: str, head: str | None = None) -> str:
        forms = WORDS["position"][where]
        if self.rng.random() < 0.5:
            adj = self.pick(forms["adj"])
            return f"the {adj} {head}" if head else self.placeholder_np(adj)
        place = self.pick(forms["place"])
        noun = head or self.pick(PLACEHOLDERS[self.split])
        return f"the {noun} {PLACES[where]} {place}"

    def position(self, objects):
        for where in self.rng.sample(list(PLACES), len(PLACES)):
            t = self.place_target(objects, where, list(range(len(objects))))
            if t is not None:
                return t, self.place_phrase(where), where
        return None

    def relation(self, objects, shoulders):
        xy = np.array([o.centroid[:2] for o in objects])
        landmarks = [(i, objects[i].name, xy[i]) for i in range(len(objects))]
        landmarks += [(None, person, np.array(shoulders[person][:2])) for person in USERS]
        landmarks += [(None, "robot", np.zeros(2))]
        for index, name, at in self.rng.sample(landmarks, len(landmarks)):
            kinds = ["near", "left_of", "right_of"] if index is not None else ["near"]
            which = self.pick(kinds)
            offset = xy - at
            candidates = [i for i in range(len(objects)) if i != index and (
                which == "near" or (which == "left_of" and offset[i, 1] > 0.03)
                or (which == "right_of" and offset[i, 1] < -0.03))]
            if len(candidates) < 2 and which != "near" or not candidates:
                continue
            distance = np.hypot(offset[candidates, 0], offset[candidates, 1])
            order = np.argsort(distance)
            if len(order) > 1 and distance[order[1]] - distance[order[0]] < NEAR_GAP:
                continue
            target = candidates[int(order[0])]
            words = self.pick(WORDS["relation"][which])
            if index is not None:
                landmark = f"the {name}"
            elif name == "robot":
                landmark = self.pick(WORDS["robot_words"])
            elif name == SPEAKER:
                landmark = self.pick(WORDS["speaker_words"])
            else:
                landmark = name
            if self.rng.random() < 0.25:
                head = objects[target].name
            else:
                head = self.pick(PLACEHOLDERS[self.split])
            return target, f"the {head} {words} {landmark}", f"{which} {name}"
        return None

    def category(self, objects):
        for t in self.rng.sample(range(len(objects)), len(objects)):
            words = sorted(hypernym_words(objects[t].name) & set(WORDS["categories"]))
            for category in self.rng.sample(words, len(words)):
                members = [i for i, o in enumerate(objects) if category in hypernym_words(o.name)]
                if len(members) < 2:
                    continue
                for which in self.rng.sample(["colour", "size", "position"], 3):
                    found = self._in_category(objects, t, members, category, which)
                    if found is not None:
                        return t, found[0], f"{found[1]} {category}"
        return None

    def _in_category(self, objects, t, members, category, which):
        others = [i for i in range(len(objects)) if i not in members]
        if which == "colour":
            colour = CAT.item(objects[t].name).colour
            rivals = [i for i in members if i != t]
            if any(CAT.item(objects[i].name).colour == colour
                   or _rgb_gap(objects[i].rgb, objects[t].rgb) <= COLOUR_GAP for i in rivals):
                return None
            if not any(CAT.item(objects[i].name).colour == colour for i in others):
                return None  # only when the colour alone would not do
            return f"the {self.pick(WORDS['colour'][colour])} {category}", colour
        if which == "size":
            volume = np.array([np.prod(o.extents) for o in objects])
            for size, sign in (("big", 1.0), ("small", -1.0)):
                inside = sorted(members, key=lambda i: -sign * volume[i])
                if inside[0] != t or volume[inside[0]] ** sign < VOLUME_RATIO * volume[inside[1]] ** sign:
                    continue
                if all(sign * volume[i] < sign * volume[t] for i in others):
                    continue  # the size alone would do
                return f"the {self.pick(WORDS['size'][size])} {category}", size
            return None
        for where in self.rng.sample(["left", "right", "front", "back"], 4):
            if self.place_target(objects, where, members) != t:
                continue
            if self.place_target(objects, where, list(range(len(objects)))) == t:
                continue  # the place alone would do
            return self.place_phrase(where, category), where
        return None


def build(split: str) -> list[dict]:
    rng = random.Random(f"attributes-{split}")
    builder = Builder(split, rng)
    records, seen = [], set()
    names = list(CAT.names)
    attempt = 0
    while len(records) < SIZES[split]:
        kind = KINDS[len(records) % len(KINDS)]
        attempt += 1
        seed = SEED_BASE[split] + attempt
        if kind == "category+attribute":  # enough category mates to choose between
            anchor = rng.choice(names)
            mates = [n for n in names if n != anchor and hypernym_words(n) & hypernym_words(anchor)
                     & set(WORDS["categories"])]
            if not mates:
                continue
            scene = [anchor] + rng.sample(mates, min(len(mates), rng.randint(1, 3)))
            rest = [n for n in names if n not in scene]
            scene += rng.sample(rest, max(rng.randint(*SCENE_SIZE) - len(scene), 2))
            rng.shuffle(scene)
        else:
            scene = rng.sample(names, rng.randint(*SCENE_SIZE))
        view = layout_view(tuple(scene), USERS, seed)
        objects = view.objects
        shoulders = dict(view.shoulders)
        if kind == "relation":
            found = builder.relation(objects, shoulders)
        elif kind == "category+attribute":
            found = builder.category(objects)
        else:
            found = getattr(builder, kind)(objects)
        if found is None:
            continue
        target, phrase, attribute = found
        text = builder.lead(phrase)
        if text.lower() in seen:
            continue
        seen.add(text.lower())
        records.append({"id": f"{split[0]}{len(records) + 1:04d}", "text": text, "scene": scene,
                        "seed": seed, "expected": [objects[target].name], "type": kind,
                        "attribute": attribute, "speaker": SPEAKER, "users": list(USERS)})
    return records


def _strings(data) -> list[str]:
    if isinstance(data, str):
        return [data]
    values = data.values() if isinstance(data, dict) else data
    return [s for value in values for s in _strings(value)]


def _words(text: str) -> set[str]:
    return {w.strip(",.").lower() for w in text.split()}


def main() -> None:
    train, dev = build("train"), build("dev")
    train_texts = {r["text"].lower() for r in train}
    overlap = [r["text"] for r in dev if r["text"].lower() in train_texts]
    assert not overlap, overlap[:5]
    describing = _words(" ".join(_strings(WORDS)))
    train_words = set().union(*(_words(r["text"]) for r in train))
    unseen = sorted(set().union(*(_words(r["text"]) for r in dev)) & describing - train_words)
    assert not unseen, f"dev describing words never seen in training: {unseen}"
    for path, records in ((TRAIN_PATH, train), (DEV_PATH, dev)):
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("".join(json.dumps(r) + "\n" for r in records))
        kinds = {k: sum(r["type"] == k for r in records) for k in KINDS}
        print(f"{path.relative_to(ROOT)}: {len(records)} references, {kinds}")


if __name__ == "__main__":
    main()
