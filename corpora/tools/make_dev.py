"""Build the HELD-OUT evaluation files from the hand-written pool corpora/tools/dev_pool.yaml.

    python corpora/tools/make_dev.py

corpora/dev/dev.jsonl        35 scenarios x 21 instructions (7 clear + 7 vague + 7 feeling) = 735
corpora/dev/unseen.jsonl     instructions with sentence structures absent from training (type "unseen")
corpora/episodes/dev.jsonl   simulated-user episodes (opening, goal, target, correction hints)
corpora/episodes/test.jsonl  held-out episodes from other openings: reported, never calibrated on

Deterministic (seeded); re-running regenerates byte-identical files. Run grow_training.py first:
this script asserts that no held-out text occurs in corpora/train/*.jsonl (case-insensitive, and
after normalisation of contractions / punctuation / articles). Never train on these files.
"""
from __future__ import annotations

import json
import random
import sys
from collections import Counter
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from grounding.catalog import load_catalog  # noqa: E402
from grow_training import normalise  # noqa: E402  (same normalisation as the training block list)

TOOLS = Path(__file__).resolve().parent
SEED = 735
PER_TYPE = 7
N_EPISODES = 150
USERS = ["host", "Furong"]
CAT = load_catalog()
NAMES = set(CAT.names)
TYPE_CODE = {"clear": "c", "vague": "v", "feeling": "f"}


def parse(block: str, with_base: bool = False, episodes: bool = False):
    out = []
    for line in block.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        f = [x.strip() for x in line.split("|")]
        if episodes:
            opening, goal, tg, hints = f[0], f[1], f[2], (f[3] if len(f) > 3 else "")
            assert goal in NAMES, line
            out.append({"opening": opening, "goal": goal, "target": "Furong" if tg == "F" else "host",
                        "hints": [h.strip() for h in hints.split(";") if h.strip()]})
            continue
        base = None
        if with_base:
            base, f = f[0], f[1:]
        text, items, words, tg = f
        items = [i.strip() for i in items.split(",")]
        bad = [i for i in items if i not in NAMES]
        assert not bad, (line, bad)
        rec = {"text": text, "items": items, "item_words": [w.strip().lower() for w in words.split(",")],
               "target": "Furong" if tg == "F" else "host"}
        if base:
            rec["base_type"] = base
        out.append(rec)
    return out


def pick(rng, cands, n, usage):
    """n entries preferring the least used so far (seeded tie-break)."""
    order = sorted(cands, key=lambda e: (usage[e["text"]], rng.random()))
    return order[:n]


def build_dev(pool, rng):
    usage = Counter()
    lines = []
    for si, triple in enumerate(CAT.scenarios()):
        scene = list(CAT.scene_of(triple))
        for type_ in ("clear", "vague", "feeling"):
            apt = [e for e in pool[type_] if set(e["items"]) & set(scene)]
            fur = [e for e in apt if e["target"] == "Furong"]
            host = [e for e in apt if e["target"] == "host"]
            n_f = min(len(fur), 1 if si % 2 == 0 else 2)
            chosen = pick(rng, fur, n_f, usage) + pick(rng, host, PER_TYPE - n_f, usage)
            assert len(chosen) == PER_TYPE, (triple, type_, len(apt))
            rng.shuffle(chosen)
            for k, e in enumerate(chosen, 1):
                usage[e["text"]] += 1
                lines.append({"id": f"s{si + 1:02d}-{TYPE_CODE[type_]}{k:02d}", "text": e["text"], "scene": scene,
                              "expected": [i for i in scene if i in e["items"]], "type": type_,
                              "target": e["target"], "item_words": e["item_words"], "speaker": "host",
                              "users": USERS})
    return lines, usage


def build_unseen(pool, rng):
    lines = []
    scenarios = CAT.scenarios()
    for k, e in enumerate(pool["unseen"], 1):
        options = [t for t in scenarios if set(e["items"]) & set(CAT.scene_of(t))]
        scene = list(CAT.scene_of(rng.choice(options)))
        lines.append({"id": f"u{k:03d}", "text": e["text"], "scene": scene,
                      "expected": [i for i in scene if i in e["items"]], "type": "unseen",
                      "base_type": e["base_type"], "target": e["target"], "item_words": e["item_words"],
                      "speaker": "host", "users": USERS})
    return lines


def build_episodes(entries, rng, prefix="e"):
    scenarios = CAT.scenarios()
    lines = []
    k = 0
    rnd = 0
    while len(lines) < N_EPISODES:
        for j, e in enumerate(entries):
            if len(lines) >= N_EPISODES:
                break
            options = [t for t in scenarios if e["goal"] in CAT.scene_of(t)]
            full = list(CAT.scene_of(rng.choice(options)))
            if (j + rnd) % 2 == 0:
                scene = full
            else:
                size = rng.randint(5, min(12, len(full)))
                others = rng.sample([i for i in full if i != e["goal"]], size - 1)
                scene = [i for i in full if i == e["goal"] or i in others]
            k += 1
            lines.append({"id": f"{prefix}{k:03d}", "scene": scene, "users": USERS, "speaker": "host",
                          "opening": e["opening"], "goal": e["goal"], "target": e["target"], "hints": e["hints"]})
        rnd += 1
    return lines


def training_texts():
    texts = []
    for p in sorted((ROOT / "corpora" / "train").glob("*.jsonl")):
        texts += [json.loads(x)["text"] for x in p.read_text().splitlines() if x.strip()]
    assert texts, "run corpora/tools/grow_training.py first"
    return texts


def check(dev, unseen, episodes):
    train = training_texts()
    train_lower = {t.lower().strip() for t in train}
    train_norm = {normalise(t) for t in train}
    held = [d["text"] for d in dev] + [u["text"] for u in unseen] + [e["opening"] for e in episodes]
    for t in held:
        assert t.lower().strip() not in train_lower, f"held-out text in training: {t}"
        assert normalise(t) not in train_norm, f"held-out text (normalised) in training: {t}"
    for d in dev + unseen:
        assert d["scene"] and set(d["scene"]) <= NAMES, d
        assert d["expected"] and set(d["expected"]) <= set(d["scene"]), d
        assert d["item_words"], d
    for e in episodes:
        assert set(e["scene"]) <= NAMES and e["goal"] in e["scene"] and len(e["hints"]) <= 2, e
        assert 5 <= len(e["scene"]), e
    assert len(dev) == 35 * 21
    per = Counter((d["id"][:3], d["type"]) for d in dev)
    assert set(per.values()) == {PER_TYPE} and len(per) == 35 * 3
    # near-copy report: token-set Jaccard between held-out and training sentences
    tsets = [(t, set(normalise(t).split())) for t in train]
    near = []
    for t in sorted(set(held)):
        a = set(normalise(t).split())
        best = max(((len(a & b) / len(a | b), u) for u, b in tsets if a | b), default=(0, ""))
        if best[0] >= 0.8:
            near.append((round(best[0], 2), t, best[1]))
    return near


def write_jsonl(path: Path, records):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in records))


def main():
    raw = yaml.safe_load((TOOLS / "dev_pool.yaml").read_text())
    pool = {t: parse(raw[t]) for t in ("clear", "vague", "feeling")}
    pool["unseen"] = parse(raw["unseen"], with_base=True)
    pool["episodes"] = parse(raw["episodes"], episodes=True)
    pool["test_episodes"] = parse(raw["test_episodes"], episodes=True)
    texts = [e["text"] for t in ("clear", "vague", "feeling", "unseen") for e in pool[t]]
    dup = [t for t, c in Counter(x.lower() for x in texts).items() if c > 1]
    assert not dup, dup
    dev, usage = build_dev(pool, random.Random(SEED))
    unseen = build_unseen(pool, random.Random(SEED + 1))
    episodes = build_episodes(pool["episodes"], random.Random(SEED + 2))
    test_episodes = build_episodes(pool["test_episodes"], random.Random(SEED + 3), prefix="t")
    openings = {e["opening"].lower() for e in episodes}
    assert not openings & {e["opening"].lower() for e in test_episodes}, "an opening is in both episode sets"
    near = check(dev, unseen, episodes + test_episodes)
    write_jsonl(ROOT / "corpora" / "dev" / "dev.jsonl", dev)
    write_jsonl(ROOT / "corpora" / "dev" / "unseen.jsonl", unseen)
    write_jsonl(ROOT / "corpora" / "episodes" / "dev.jsonl", episodes)
    write_jsonl(ROOT / "corpora" / "episodes" / "test.jsonl", test_episodes)
    print("pool sizes", {t: len(pool[t]) for t in pool})
    print("dev", len(dev), Counter(d["type"] for d in dev), Counter(d["target"] for d in dev),
          "distinct texts", len({d["text"] for d in dev}), "max reuse", max(usage.values()))
    print("unseen", len(unseen), Counter(u["base_type"] for u in unseen), Counter(u["target"] for u in unseen))
    for name, lines in (("episodes", episodes), ("test episodes", test_episodes)):
        print(name, len(lines), Counter(e["target"] for e in lines), Counter(len(e["hints"]) for e in lines))
    print(f"near-copies (token Jaccard >= 0.8 with a training sentence, not identical): {len(near)}")
    for n in near[:40]:
        print("  ", n)


if __name__ == "__main__":
    main()
