"""Grow the TRAINING corpus (corpora/train/*.jsonl) from templates and hand-written pools.

    python corpora/tools/grow_training.py

Deterministic (seeded): re-running regenerates byte-identical files.

requests.jsonl  labelled request sentences (clear / vague / feeling), made by
                (a) the five Table 1 sentence structures of Li et al. (2021) filled from the catalog's
                    aliases / hypernyms / uses / needs and the pools in train_pools.yaml, and
                (b) hand-written frames for variety (interrogative, polite, negation, several people,
                    subordinate clauses, redundant lead-ins) plus fixed hand-written lines
                    (structure "handwritten", the shape in "frame").
feedback.jsonl  yes / no / no_info / other_one / never_mind replies to "Do you mean the X, for you?".
commands.jsonl  direct arm commands.

Held-out data (corpora/tools/dev_pool.yaml -> dev/unseen/episodes) is read ONLY as a block list:
any generated sentence whose normalised form equals a held-out sentence is dropped.
"""
from __future__ import annotations

import json
import random
import re
import sys
from collections import defaultdict
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from grounding.catalog import load_catalog  # noqa: E402

TOOLS = Path(__file__).resolve().parent
OUT = ROOT / "corpora" / "train"
SEED = 20210
PER_TYPE = 800          # generated requests per type (before the fixed hand-written lines)
FURONG_SHARE = 0.25

CAT = load_catalog()
POOLS = yaml.safe_load((TOOLS / "train_pools.yaml").read_text())

S_FEEL = "subject+copula+adjective"
S_INTR = "subject+modal+intransitive_verb"
S_TRAN = "subject+modal+transitive_verb+noun"
S_SOME = "predicate+something+indirect_object+adjective/infinitive"
S_WEATHER = "it(weather)+verb"
S_HAND = "handwritten"

STOP = {"the", "a", "an", "my", "it", "to", "of", "in", "on", "at", "for", "with", "and", "i", "me", "is",
        "am", "are", "be", "up", "out", "some", "something", "this", "that", "there", "have", "has",
        "want", "need", "must", "will", "pair", "his", "her", "your", "off", "so", "too", "much"}
PREPS = {"to", "in", "at", "on", "down", "up", "with", "and", "for", "around", "off", "out", "before"}


# ---------------------------------------------------------------- normalisation (decontamination)
def normalise(text: str) -> str:
    t = text.lower().replace("\u2019", "'")
    for a, b in (("can't", "can not"), ("won't", "will not"), ("n't", " not"), ("'m", " am"), ("'re", " are"),
                 ("'ve", " have"), ("'ll", " will"), ("'d", " would"), ("it's", "it is"), ("that's", "that is")):
        t = t.replace(a, b)
    t = re.sub(r"[^a-z0-9' ]+", " ", t)
    words = [w for w in t.split() if w not in {"a", "an", "the"}]
    return " ".join(words)


def held_out_texts() -> set[str]:
    pool = yaml.safe_load((TOOLS / "dev_pool.yaml").read_text())
    texts = set()
    for section in ("clear", "vague", "feeling", "unseen", "episodes"):
        for line in pool[section].splitlines():
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            fields = [f.strip() for f in line.split("|")]
            texts.add(fields[1] if section == "unseen" else fields[0])
    return {normalise(t) for t in texts}


class Blocked:
    """Held-out block list: exact normalised match, or token-set Jaccard >= NEAR with a held-out text."""
    NEAR = 0.8

    def __init__(self, normalised: set[str]):
        self.exact = normalised
        self.sets = [set(t.split()) for t in sorted(normalised)]
        self.cache: dict[str, bool] = {}

    def __contains__(self, norm: str) -> bool:
        if norm in self.exact:
            return True
        hit = self.cache.get(norm)
        if hit is None:
            a = set(norm.split())
            hit = False
            for b in self.sets:
                la, lb = len(a), len(b)
                if la * self.NEAR <= lb <= la / self.NEAR and len(a & b) / len(a | b) >= self.NEAR:
                    hit = True
                    break
            self.cache[norm] = hit
        return hit


# ---------------------------------------------------------------- helpers
def content_words(phrase: str) -> list[str]:
    return [w for w in re.findall(r"[A-Za-z']+", phrase) if w.lower() not in STOP]


def alias_words(alias: str) -> list[str]:
    return [w for w in alias.split() if w not in {"of", "a", "the", "pair"}]


def indefinite(noun: str) -> str:
    det = POOLS["determiners"].get(noun)
    if det:
        return f"{det} {noun}"
    return ("an " if noun[0] in "aeiou" else "a ") + noun


def cap(s: str) -> str:
    return s[0].upper() + s[1:]


def finish(s: str, q: bool = False) -> str:
    s = cap(s.strip())
    if s[-1] in ".?!":
        return s
    return s + ("?" if q else ".")


def names_of(item) -> list[str]:
    return [item.name] + list(item.aliases)


def mentions_item_name(phrase: str, item) -> bool:
    return any(re.search(rf"\b{re.escape(n)}\b", phrase) for n in names_of(item))


def all_alias_phrases() -> set[str]:
    return {n for it in CAT.items for n in names_of(it)}


ALIASES = all_alias_phrases()
USE_GOALS: dict[str, list[str]] = defaultdict(list)
for _it in CAT.items:
    for _u in _it.uses:
        if not mentions_item_name(_u, _it):
            USE_GOALS[_u].append(_it.name)
HYP_GOALS: dict[str, list[str]] = defaultdict(list)
for _it in CAT.items:
    for _h in _it.hypernyms:
        if _h not in ALIASES:
            HYP_GOALS[_h].append(_it.name)
ADJ_OF_ITEM: dict[str, list[str]] = defaultdict(list)
for _adj, _items in POOLS["feeling_adjectives"].items():
    for _n in _items:
        ADJ_OF_ITEM[_n].append(_adj)
MASS_HYPERNYMS = {"fruit", "food", "cutlery", "silverware", "glassware", "reading material", "sports equipment",
                  "fast food", "rain gear", "clothing", "luggage", "tableware", "dessert", "pastry", "citrus"}


def is_intransitive(use: str) -> bool:
    words = use.split()
    return len(words) == 1 or words[1] in PREPS


def possessive(phrase: str, pron: str) -> str:
    return re.sub(r"\bmy\b", pron, phrase)


def third(verb_phrase: str) -> str:
    """Third person singular of the first verb: 'want a pet' -> 'wants a pet'."""
    first, _, rest = verb_phrase.partition(" ")
    irregular = {"have": "has", "must": "must", "cannot": "cannot", "got": "has got", "just": "just"}
    if first in irregular:
        v = irregular[first]
    elif first.endswith(("s", "sh", "ch", "x")):
        v = first + "es"
    else:
        v = first + "s"
    return f"{v} {rest}".strip()


DOUBLED_FINAL = {"cut", "hit", "put", "hug", "run", "swim", "get", "sit", "shop", "stir", "jog"}


def gerund(verb_phrase: str) -> str:
    """'type with' -> 'typing with', 'hit the ball' -> 'hitting the ball'."""
    first, _, rest = verb_phrase.partition(" ")
    if first in DOUBLED_FINAL:
        first += first[-1]
    elif first.endswith("e") and not first.endswith("ee"):
        first = first[:-1]
    return f"{first}ing {rest}".strip()


def req(text, type_, goal, item_words, target_word, target, structure, frame=None):
    rec = {"text": text, "kind": "request", "type": type_, "goal": sorted(set(goal)),
           "item_words": item_words, "target_word": target_word, "target": target, "structure": structure}
    if frame:
        rec["frame"] = frame
    return rec


# subject forms: (text, target_word, target, agreement) ; agreement "1" = I, "3" = third person
def host_subjects():
    return [("I", "I", "host", "1")]


def furong_subjects(rng):
    return [("Furong", "Furong", "host" and "Furong", "3"), ("My friend Furong", "Furong", "Furong", "3")]


MODAL_1 = ["I want to", "I need to", "I would like to", "I'd like to", "I have to", "I'm going to", "I wish to",
           "I really want to", "I really need to",
           "Let's", "Let me"]
MODAL_3 = ["Furong wants to", "Furong needs to", "Furong would like to", "Furong has to", "Furong is going to",
           "My friend Furong wants to", "Furong really wants to"]
COP_1 = ["I am", "I'm", "I am so", "I'm really", "I feel", "I feel so", "I am a bit", "I'm very", "I feel quite"]
COP_3 = ["Furong is", "Furong is so", "Furong feels", "My friend Furong is", "Furong is really", "Furong seems"]
COP_PLAIN_1 = ["I am", "I'm", "I feel"]
COP_PLAIN_3 = ["Furong is", "My friend Furong is"]
WANT_1 = ["I want {n}", "I need {n}", "Can I have {n}?", "I would like {n}", "May I have {n}?", "I'd like {n}",
          "Could I have {n}?", "I want to have {n}"]
WANT_3 = ["Furong wants {n}", "Can Furong have {n}?", "Furong needs {n}", "Furong would like {n}",
          "My friend Furong wants {n}"]
GIVE_1 = ["Give me something {x}", "Bring me something {x}", "Get me something {x}", "Pass me something {x}",
          "Find me something {x}", "Hand me something {x}", "Please give me something {x}"]
GIVE_3 = [("Give Furong something {x}", "Furong"), ("Bring Furong something {x}", "Furong"),
          ("Get Furong something {x}", "Furong"), ("Furong is here, give her something {x}", "her"),
          ("Furong is over there, bring him something {x}", "him"), ("Hand Furong something {x}", "Furong")]


# ---------------------------------------------------------------- Table 1 structures
def gen_clear(rng, furong: bool):
    out = []
    for it in CAT.items:
        verbs = POOLS["category_verbs"][it.category]
        for alias in names_of(it):
            iw = alias_words(alias)
            for n in (f"the {alias}", indefinite(alias)):
                if furong:
                    for fr in WANT_3:
                        out.append(req(finish(fr.format(n=n), "?" in fr), "clear", [it.name], iw, "Furong", "Furong", S_TRAN))
                    for v in verbs:
                        out.append(req(finish(f"Furong wants to {v} {n}"), "clear", [it.name], iw, "Furong", "Furong", S_TRAN))
                else:
                    for fr in WANT_1:
                        out.append(req(finish(fr.format(n=n), "?" in fr), "clear", [it.name], iw, "I", "host", S_TRAN))
                    for v in verbs:
                        out.append(req(finish(f"I want to {v} {n}"), "clear", [it.name], iw, "I", "host", S_TRAN))
    return out


def gen_vague(rng, furong: bool):
    out = []
    # uses: Subject + modal + (in)transitive verb (+ noun)
    for use, goal in USE_GOALS.items():
        iw = content_words(use)
        struct = S_INTR if is_intransitive(use) else S_TRAN
        if furong:
            for m in MODAL_3:
                pron = rng.choice(["his", "her"])
                out.append(req(finish(f"{m} {possessive(use, pron)}"), "vague", goal, content_words(possessive(use, pron)), "Furong", "Furong", struct))
        else:
            for m in MODAL_1:
                out.append(req(finish(f"{m} {use}"), "vague", goal, iw, "I", "host", struct))
    # hypernyms: Subject + modal + transitive verb + noun (vague: no name)
    for hyp, goal in HYP_GOALS.items():
        n = f"some {hyp}" if hyp in MASS_HYPERNYMS else indefinite(hyp)
        iw = hyp.split()
        frames = WANT_3 if furong else WANT_1
        tw, tg = ("Furong", "Furong") if furong else ("I", "host")
        for fr in frames:
            out.append(req(finish(fr.format(n=n), "?" in fr), "vague", goal, iw, tw, tg, S_TRAN))
    # Predicate + something + indirect object + adjective / infinitive
    xs = []
    for adj, goal in POOLS["something_adjectives"].items():
        xs.append((adj, goal, [adj]))
    for inf, goal in POOLS["something_infinitives"].items():
        xs.append((inf, goal, content_words(inf)))
    for adj, g1 in POOLS["something_adjectives"].items():
        for inf, g2 in POOLS["something_infinitives"].items():
            both = [g for g in g1 if g in g2]
            if both:
                xs.append((f"{adj} {inf}", both, [adj] + content_words(inf)))
    for use, goal in USE_GOALS.items():
        if "something" not in use:
            xs.append((f"to {use}", goal, content_words(use)))
    for x, goal, iw in xs:
        if furong:
            for fr, tw in GIVE_3:
                pron = "her" if "her" in fr else ("his" if "him" in fr else rng.choice(["his", "her"]))
                xx = possessive(x, pron)
                out.append(req(finish(fr.format(x=xx)), "vague", goal, content_words(xx) if x.startswith("to ") else iw, tw, "Furong", S_SOME))
        else:
            for fr in GIVE_1:
                out.append(req(finish(fr.format(x=x)), "vague", goal, iw, "me", "host", S_SOME))
    return out


NEED_OVERRIDES = {
    "baseball practice": "have baseball practice", "tennis match": "have a tennis match",
    "formal meeting": "have a formal meeting", "deadline tomorrow": "have a deadline tomorrow",
    "bad breath": "have bad breath", "soup to serve": "have soup to serve", "after running": None,
    "going to the court": "going to the court", "dinner is served": None,
}


def need_sentences(need: str, goal: list[str], furong: bool):
    """Catalog 'needs' phrases -> feeling sentences (copula/adjective or weather shapes)."""
    need = NEED_OVERRIDES.get(need, need)
    if need is None:
        return []
    iw = content_words(need)
    pron = "her"
    if need.startswith(("it is", "it will", "there is", "rainy")):
        return []  # weather handled by the weather pool
    if need in POOLS["feeling_adjectives"]:
        return []  # adjectives handled by the adjective pool
    if need.startswith(("going", "off ", "on ", "low ", "craving", "bored", "in ", "scared", "sad")):
        if furong:
            return [req(finish(f"{s} {need}"), "feeling", goal, iw, "Furong", "Furong", S_FEEL) for s in COP_PLAIN_3]
        return [req(finish(f"{s} {need}"), "feeling", goal, iw, "I", "host", S_FEEL) for s in COP_PLAIN_1]
    if need.split()[0] in {"have", "want", "need", "must", "got", "just", "cannot"}:
        if furong:
            return [req(finish(f"Furong {third(possessive(need, pron))}"), "feeling", goal, iw, "Furong", "Furong", S_FEEL),
                    req(finish(f"My friend Furong {third(possessive(need, 'his'))}"), "feeling", goal, iw, "Furong", "Furong", S_FEEL)]
        return [req(finish(f"I {need}"), "feeling", goal, iw, "I", "host", S_FEEL)]
    if need in {"lunchtime", "party time"}:
        return [] if furong else [req(finish(f"It is {need}"), "feeling", goal, iw, None, "host", S_FEEL)]
    if need in {"am I late", "what time is it"}:
        return [] if furong else [req(finish(need, q=True), "feeling", goal, iw, "I" if " I " in f" {need} " else None, "host", S_FEEL)]
    if " is " in need or " looks " in need:
        body = re.sub(r"^(the )?", "", need)
        if furong:
            return [req(finish(f"Furong's {body}"), "feeling", goal, iw, "Furong", "Furong", S_FEEL)]
        return [req(finish(f"my {body}"), "feeling", goal, iw, "my", "host", S_FEEL),
                req(finish(f"the {body}"), "feeling", goal, iw, None, "host", S_FEEL)]
    return []


def gen_feeling(rng, furong: bool):
    out = []
    for adj, goal in POOLS["feeling_adjectives"].items():
        multi = " " in adj
        if furong:
            for s in (COP_PLAIN_3 if multi else COP_3):
                out.append(req(finish(f"{s} {adj}"), "feeling", goal, adj.split() if multi else [adj], "Furong", "Furong", S_FEEL))
            for pro in ("she", "he"):
                out.append(req(finish(f"That's Furong over there, {pro} is {adj}"), "feeling", goal, adj.split() if multi else [adj], pro, "Furong", S_FEEL))
        else:
            for s in (COP_PLAIN_1 if multi else COP_1):
                out.append(req(finish(f"{s} {adj}"), "feeling", goal, adj.split() if multi else [adj], "I", "host", S_FEEL))
    needs = defaultdict(list)
    for it in CAT.items:
        for nd in it.needs:
            needs[nd].append(it.name)
    for nd, goal in needs.items():
        out.extend(need_sentences(nd, goal, furong))
    for key, spec in POOLS["weather"].items():
        for form in spec["forms"]:
            for tail in POOLS["weather_tails"]:
                if furong:
                    for tw, txt in (("Furong", f"{form}{tail} and Furong has to go out"),
                                    ("Furong", f"{form}{tail}, and Furong is about to leave"),
                                    ("her", f"{form}{tail}; Furong is leaving, help her")):
                        out.append(req(finish(txt), "feeling", spec["items"], [key], tw, "Furong", S_WEATHER))
                else:
                    out.append(req(finish(f"{form}{tail}"), "feeling", spec["items"], [key], None, "host", S_WEATHER))
                    out.append(req(finish(f"{form}{tail} and I have to go out"), "feeling", spec["items"], [key], "I", "host", S_WEATHER))
    return out


# ---------------------------------------------------------------- hand-written variety frames
def gen_variety(rng, type_: str, furong: bool):
    out = []
    leads = POOLS["lead_ins"]
    if type_ == "clear":
        for it in CAT.items:
            same_cat = [o for o in CAT.items if o.category == it.category and o.name != it.name]
            for alias in names_of(it):
                iw = alias_words(alias)
                g = [it.name]
                if furong:
                    for txt, tw in ((f"Can you bring the {alias} to Furong?", "Furong"),
                                    (f"Give Furong the {alias}", "Furong"),
                                    (f"Furong asked for the {alias}, please give it to her", "her"),
                                    (f"Please hand the {alias} to Furong, not me", "Furong"),
                                    (f"Could you pass the {alias} to my friend Furong?", "Furong"),
                                    (f"Furong is sitting over there, could you give him the {alias}?", "him")):
                        out.append(req(finish(txt, txt.endswith("?")), "clear", g, iw, tw, "Furong", S_HAND, "several_people"))
                    other = rng.choice(same_cat) if same_cat else None
                    if other:
                        out.append(req(finish(f"Not the {other.name} for Furong, the {alias}"), "clear", g, iw, "Furong", "Furong", S_HAND, "negation"))
                else:
                    for txt, fr in ((f"Could you pass me the {alias}?", "interrogative"),
                                    (f"Would you hand me the {alias}?", "interrogative"),
                                    (f"Would you mind giving me the {alias}?", "polite"),
                                    (f"Please give me the {alias}", "polite"),
                                    (f"Could I please have the {alias}?", "polite"),
                                    (f"{rng.choice(leads)} could you give me the {alias}?", "redundant"),
                                    (f"{rng.choice(leads)} I would really like the {alias}, thanks", "redundant")):
                        out.append(req(finish(txt, txt.endswith("?")), "clear", g, iw, "me" if " me " in f" {txt} " else "I", "host", S_HAND, fr))
                    for other in same_cat[:3]:
                        ob = rng.choice(names_of(other))
                        out.append(req(finish(f"Not the {ob}, the {alias}"), "clear", g, iw, None, "host", S_HAND, "negation"))
                        out.append(req(finish(f"I don't want the {ob}, I want the {alias}"), "clear", g, iw, "I", "host", S_HAND, "negation"))
                    for adj in ADJ_OF_ITEM.get(it.name, [])[:3]:
                        if " " not in adj:
                            out.append(req(finish(f"I'm so {adj} that I need {indefinite(alias)}"), "clear", g, iw, "I", "host", S_HAND, "subordinate"))
                            out.append(req(finish(f"Since I am {adj}, could you get me the {alias}?"), "clear", g, iw, "me", "host", S_HAND, "subordinate"))
    elif type_ == "vague":
        uses = [(u, g) for u, g in USE_GOALS.items() if "something" not in u]
        for use, goal in uses:
            iw = content_words(use)
            if furong:
                pron = rng.choice(["his", "her"])
                u = possessive(use, pron)
                for txt, tw in ((f"My friend Furong wants to {u}", "Furong"),
                                (f"Furong says {'he' if pron == 'his' else 'she'} wants to {u}", "Furong"),
                                (f"Could you help Furong? {'He' if pron == 'his' else 'She'} needs to {u}", "Furong"),
                                (f"Please give Furong something to {u}", "Furong")):
                    out.append(req(finish(txt), "vague", goal, content_words(u), tw, "Furong", S_HAND, "several_people"))
            else:
                for txt, fr, tw in ((f"Could you give me something to {use}?", "interrogative", "me"),
                                    (f"Can you find me something to {use}?", "interrogative", "me"),
                                    (f"Please bring me something so I can {use}", "polite", "me"),
                                    (f"{rng.choice(leads)} I need to {use}", "redundant", "I"),
                                    (f"I would be grateful for something to {use}", "polite", "I")):
                    out.append(req(finish(txt, txt.endswith("?")), "vague", goal, iw, tw, "host", S_HAND, fr))
                other_use, other_goal = rng.choice(uses)
                if not set(other_goal) & set(goal):
                    out.append(req(finish(f"I don't want to {other_use}, I want to {use}"), "vague", goal, iw, "I", "host", S_HAND, "negation"))
        adjs = list(POOLS["something_adjectives"].items())
        for adj, goal in adjs:
            other, og = rng.choice(adjs)
            if furong:
                out.append(req(finish(f"Furong would like something {adj}, could you bring it to her?"), "vague", goal, [adj], "her", "Furong", S_HAND, "several_people"))
            else:
                out.append(req(finish(f"Can you find me something {adj}?", True), "vague", goal, [adj], "me", "host", S_HAND, "interrogative"))
                if not set(og) & set(goal):
                    out.append(req(finish(f"Not something {other}, something {adj}"), "vague", goal, [adj], None, "host", S_HAND, "negation"))
    else:
        adjs = [(a, g) for a, g in POOLS["feeling_adjectives"].items() if " " not in a]
        for adj, goal in adjs:
            if furong:
                for txt, tw in ((f"Furong says he is {adj}", "Furong"), (f"Furong is {adj}, can you help her?", "her"),
                                (f"My friend Furong is feeling {adj}", "Furong"),
                                (f"I'm fine, but Furong is {adj}", "Furong")):
                    out.append(req(finish(txt, txt.endswith("?")), "feeling", goal, [adj], tw, "Furong", S_HAND, "several_people"))
            else:
                for txt, fr in ((f"I'm so {adj} that I can't think straight", "subordinate"),
                                (f"I have been feeling {adj} since this morning", "redundant"),
                                (f"{rng.choice(leads)} I am really {adj}", "redundant"),
                                (f"Can you help me? I'm {adj}", "interrogative"),
                                (f"Honestly, I've been {adj} all afternoon", "redundant"),
                                (f"I think that I am {adj}", "subordinate"),
                                (f"I'm feeling {adj} today and I don't know what to do", "redundant"),
                                (f"Could you help me out? I am {adj}", "interrogative")):
                    out.append(req(finish(txt), "feeling", goal, [adj], "I" if "I" in txt.split() or "I'm" in txt or "I've" in txt else "me", "host", S_HAND, fr))
                other, og = rng.choice(adjs)
                if not set(og) & set(goal):
                    out.append(req(finish(f"I'm not {other}, I'm {adj}"), "feeling", goal, [adj], "I", "host", S_HAND, "negation"))
    return out


def fixed_handwritten():
    out = []
    for line in POOLS["handwritten_requests"].splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        type_, text, goal, iw, tw, tg = [f.strip() for f in line.split("|")]
        out.append(req(text, type_, [g.strip() for g in goal.split(",")], [w.strip() for w in iw.split(",")],
                       None if tw == "-" else tw, "Furong" if tg == "F" else "host", S_HAND, "fixed"))
    return out


def stratified(rng, cands, n):
    """Draw n records spread evenly over (structure, frame) groups, dedup by text."""
    groups = defaultdict(list)
    for c in cands:
        groups[(c["structure"], c.get("frame"))].append(c)
    keys = sorted(groups, key=str)
    for k in keys:
        rng.shuffle(groups[k])
    chosen, seen = [], set()
    while len(chosen) < n and any(groups[k] for k in keys):
        for k in keys:
            while groups[k]:
                c = groups[k].pop()
                if c["text"].lower() not in seen:
                    seen.add(c["text"].lower())
                    chosen.append(c)
                    break
            if len(chosen) >= n:
                break
    return chosen


def build_requests(rng, blocked):
    fixed = [r for r in fixed_handwritten() if normalise(r["text"]) not in blocked]
    out = list(fixed)
    taken = {r["text"].lower() for r in out}
    gens = {"clear": gen_clear, "vague": gen_vague, "feeling": gen_feeling}
    for type_ in ("clear", "vague", "feeling"):
        for furong in (False, True):
            cands = gens[type_](rng, furong) + gen_variety(rng, type_, furong)
            cands = [c for c in cands if normalise(c["text"]) not in blocked and c["text"].lower() not in taken]
            n = round(PER_TYPE * (FURONG_SHARE if furong else 1 - FURONG_SHARE))
            # ~60% from the five Table 1 structures, ~40% from the hand-written variety frames
            table1 = [c for c in cands if c["structure"] != S_HAND]
            variety = [c for c in cands if c["structure"] == S_HAND]
            got = stratified(rng, table1, round(n * 0.6))
            got_texts = {c["text"].lower() for c in got}
            got += stratified(rng, [c for c in variety if c["text"].lower() not in got_texts], n - len(got))
            taken |= {c["text"].lower() for c in got}
            out.extend(got)
    rng.shuffle(out)
    return out


# ---------------------------------------------------------------- feedback and commands
def build_feedback(rng, blocked):
    P = POOLS
    out = []

    def fb(text, kind, iw=(), tw=None, tg=None, goal=None):
        rec = {"text": text, "kind": kind, "item_words": list(iw), "target_word": tw, "target": tg}
        if goal:
            rec["goal"] = sorted(set(goal))
        out.append(rec)

    def variants(s):
        vs = [s, cap(s), cap(s) + ".", cap(s) + "!", s + ", thanks"]
        return vs + ([] if "please" in s else [cap(s) + ", please."])

    for s in P["feedback_yes"]:
        for v in rng.sample(variants(s), 3):
            fb(v, "yes")
    for s in P["feedback_no"]:
        for v in rng.sample(variants(s), 3):
            fb(v, "no")
    for s in P["feedback_other"]:
        for v in rng.sample(variants(s), 3):
            fb(v, "other_one")
    for s in P["feedback_never"]:
        for v in rng.sample(variants(s), 3):
            fb(v, "never_mind")
    pre = P["feedback_no_prefixes"]
    for adj, goal in P["something_adjectives"].items():
        for fr in rng.sample(P["feedback_item_frames"], 2):
            fb(f"{rng.choice(pre)} {fr.format(adj=adj)}", "no_info", [adj], None, None, goal)
    for inf, goal in P["something_infinitives"].items():
        for fr in rng.sample(P["feedback_use_frames"], 2):
            fb(f"{rng.choice(pre)} {fr.format(inf=inf)}", "no_info", content_words(inf), None, None, goal)
    for behaviour, goal in P["object_behaviours"].items():
        for fr in rng.sample(P["feedback_behaviour_frames"], 3):
            fb(f"{rng.choice(pre)} {fr.format(b=behaviour)}", "no_info", content_words(behaviour), None, None, goal)
    for inf, goal in P["something_infinitives"].items():
        for fr in rng.sample(P["feedback_relative_frames"], 2):
            fb(f"{rng.choice(pre)} {fr.format(vp=inf.removeprefix('to '))}", "no_info", content_words(inf),
               None, None, goal)
    purposes = {inf.removeprefix("to "): goal for inf, goal in P["something_infinitives"].items()}
    purposes.update(rng.sample(sorted(USE_GOALS.items()), 30))
    for purpose, goal in purposes.items():
        for fr in rng.sample(P["feedback_purpose_frames"], 2):
            fb(f"{rng.choice(pre)} {fr.format(g=gerund(purpose))}", "no_info", content_words(purpose), None, None, goal)
    for it in CAT.items:
        for alias in rng.sample(names_of(it), min(2, len(names_of(it)))):
            fr = rng.choice(P["feedback_alias_frames"])
            fb(f"{rng.choice(pre)} {fr.format(alias=alias)}", "no_info", alias_words(alias), None, None, [it.name])
    colours = defaultdict(list)
    for it in CAT.items:
        colours[it.colour].append(it.name)
    for col, goal in sorted(colours.items()):
        for fr in P["feedback_colour_frames"]:
            fb(f"{rng.choice(pre)} {fr.format(colour=col)}", "no_info", [col], None, None, goal)
    for line in P["feedback_target"].splitlines():
        line = line.strip()
        if not line:
            continue
        text, tw, tg = [f.strip() for f in line.split("|")]
        tg = "Furong" if tg == "F" else "host"
        for p in rng.sample(pre, 3):
            fb(f"{p} {text}", "no_info", [], tw, tg)
        fb(cap(text), "no_info", [], tw, tg)
    # no + new item info + target change
    for adj, goal in list(P["something_adjectives"].items())[:12]:
        fb(f"No, something {adj} for Furong", "no_info", [adj], "Furong", "Furong", goal)
    # confirmations of a plan, as written, after the draw: the pools' sampled lines stay as they were
    confirmations = [{"text": s, "kind": "yes", "item_words": [], "target_word": None, "target": None}
                     for s in P["feedback_yes_as_written"] if normalise(s) not in blocked]
    return unique_shuffled(out, blocked, rng) + confirmations


def unique_shuffled(records, blocked, rng):
    """Each text once (case-insensitive), none that copies a held-out sentence, in seeded order."""
    seen, final = set(), []
    for r in records:
        if r["text"].lower() not in seen and normalise(r["text"]) not in blocked:
            seen.add(r["text"].lower())
            final.append(r)
    rng.shuffle(final)
    return final


def build_commands(rng, blocked):
    P = POOLS["commands"]
    out = []

    def cmd(text, command, iw=(), tw=None, tg=None):
        out.append({"text": text, "kind": "command", "command": command, "item_words": list(iw),
                    "target_word": tw, "target": tg})

    pre, suf = POOLS["command_prefixes"], POOLS["command_suffixes"]

    def dress(s):
        p = rng.choice(pre)
        s = p + s + rng.choice(suf)
        if p in ("could you ", "can you "):
            s += "?"
        return cap(s)

    for it in CAT.items:
        for alias in rng.sample(names_of(it), min(2, len(names_of(it)))):
            for fr in rng.sample(P["grasp"], 2):
                cmd(dress(fr.format(a=alias)), "grasp", alias_words(alias))
            fr = rng.choice(P["give_item"])
            tphrase, tw, tg = rng.choice([("me", "me", "host"), ("Furong", "Furong", "Furong"), ("me", "me", "host")])
            cmd(dress(fr.format(a=alias, t=tphrase)), "give", alias_words(alias), tw, tg)
    for fr in P["give"]:
        for tphrase, tw, tg in (("me", "me", "host"), ("Furong", "Furong", "Furong"), ("her", "her", "Furong"), ("him", "him", "Furong")):
            cmd(dress(fr.format(t=tphrase)), "give", [], tw, tg)
    for fr in P["give_hand"]:
        for _ in range(2):
            cmd(dress(fr), "give", [], "my" if "my" in fr else None, "host")
    for name in ("put_down", "go_home", "open_gripper", "close_gripper", "stop", "save_position",
                 "record_program", "execute_program", "clear_program"):
        for fr in P[name]:
            for _ in range(3):
                cmd(dress(fr), name)
    return unique_shuffled(out, blocked, rng)


def vary_people(records, rng):
    """Name someone other than Furong in about a third of the sentences that name Furong."""
    for r in records:
        if "Furong" in r["text"] and rng.random() < 0.35:
            name = rng.choice(POOLS["other_people"])
            r["text"] = r["text"].replace("Furong", name)
            for key in ("target_word", "target"):
                if r.get(key) == "Furong":
                    r[key] = name
            r["users"] = ["host", name]
    return records


def write_jsonl(path: Path, records):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in records))


def main():
    blocked = Blocked(held_out_texts())
    rng = random.Random(SEED)
    people = random.Random(SEED + 3)
    requests = vary_people(build_requests(rng, blocked), people)
    feedback = vary_people(build_feedback(random.Random(SEED + 1), blocked), people)
    commands = vary_people(build_commands(random.Random(SEED + 2), blocked), people)
    names = set(CAT.names)
    for r in requests:
        assert r["goal"] and set(r["goal"]) <= names, r
        assert r["item_words"], r
        assert normalise(r["text"]) not in blocked, r
    write_jsonl(OUT / "requests.jsonl", requests)
    write_jsonl(OUT / "feedback.jsonl", feedback)
    write_jsonl(OUT / "commands.jsonl", commands)
    from collections import Counter
    print("requests", len(requests), Counter(r["type"] for r in requests),
          Counter(r["target"] for r in requests), Counter(r["structure"] for r in requests))
    print("feedback", len(feedback), Counter(r["kind"] for r in feedback))
    print("commands", len(commands), Counter(r["command"] for r in commands))


if __name__ == "__main__":
    main()
