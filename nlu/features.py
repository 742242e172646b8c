"""The CRF's feature template: word, lemma, POS, dependency, head, position, a +-2 window, flags."""
from __future__ import annotations

from spacy.tokens import Doc, Token

from nlu.lexicon import LIGHT_VERBS, LINKING_VERBS, NEGATORS, OTHER_PERSON_WORDS, PLACEHOLDERS, SPEAKER_WORDS


def _flags(token: Token, users: frozenset[str], object_words: frozenset[str]) -> dict[str, bool]:
    return {
        "speaker": token.lower_ in SPEAKER_WORDS,
        "other_person": token.lower_ in OTHER_PERSON_WORDS,
        "user": token.lower_ in users,
        "object_word": token.lemma_.lower() in object_words or token.lower_ in object_words,
        "placeholder": token.lower_ in PLACEHOLDERS,
        "light_verb": token.lemma_.lower() in LIGHT_VERBS,
        "linking_verb": token.lemma_.lower() in LINKING_VERBS,
        "negator": token.lower_ in NEGATORS,
        # a first word set off by a comma: an interjection or an address ("Nope, ...")
        "opener": token.i == 0 and len(token.doc) > 1 and token.doc[1].text == ",",
    }


def _token_features(token: Token, users: frozenset[str], object_words: frozenset[str]) -> dict:
    head = token.head
    features = {
        "bias": 1.0,
        "lower": token.lower_,
        "lemma": token.lemma_.lower(),
        "suffix3": token.lower_[-3:],
        "pos": token.pos_,
        "tag": token.tag_,
        "dep": token.dep_,
        "shape": token.shape_[:4],
        "is_title": token.is_title,
        "head_lemma": head.lemma_.lower(),
        "head_pos": head.pos_,
        "head_dep": head.dep_,
        "dep+head_pos": f"{token.dep_}|{head.pos_}",
        "grandhead_dep": head.head.dep_,
        "relative_position": round(token.i / max(len(token.doc) - 1, 1), 1),
        "n_children": min(sum(1 for _ in token.children), 4),
        "child_deps": "|".join(sorted({c.dep_ for c in token.children})),
        "head_is_light": head.lemma_.lower() in LIGHT_VERBS,
        "head_is_placeholder": head.lower_ in PLACEHOLDERS,
        "head_is_linking": head.lemma_.lower() in LINKING_VERBS,
        "subject_is_it": any(c.dep_ == "nsubj" and c.lower_ == "it" for c in head.children)
        or any(c.dep_ == "nsubj" and c.lower_ == "it" for c in token.children),
        "negated_head": any(c.lower_ in NEGATORS for c in head.children),
    }
    features.update({f"flag:{k}": v for k, v in _flags(token, users, object_words).items()})
    return features


def sentence_features(doc: Doc, users: frozenset[str], object_words: frozenset[str]) -> list[dict]:
    users = frozenset(u.lower() for u in users)
    base = [_token_features(t, users, object_words) for t in doc]
    rows = []
    for i, own in enumerate(base):
        row = dict(own)
        for offset in (-2, -1, 1, 2):
            j = i + offset
            if 0 <= j < len(doc):
                other = base[j]
                for key in ("lower", "pos", "dep", "flag:user", "flag:speaker", "flag:placeholder"):
                    row[f"{offset}:{key}"] = other[key]
            else:
                row[f"{offset}:edge"] = True
        rows.append(row)
    return rows
