"""Closed-class words the rules and features rely on (function words, not content knowledge)."""
from __future__ import annotations

from grounding.targets import OTHER_PERSON_WORDS, SPEAKER_WORDS

PERSON_PRONOUNS = SPEAKER_WORDS - {"my", "mine"} | OTHER_PERSON_WORDS - {"himself", "herself"}

# Placeholders whose modifiers carry the item ("something sour", "the red one").
PLACEHOLDERS = frozenset({"something", "anything", "thing", "things", "stuff", "one", "ones",
                          "it", "this", "that", "these", "those", "everything", "whatever"})

# Verbs of wanting, having and passing: they frame a request but say nothing about the item.
LIGHT_VERBS = frozenset({
    "want", "need", "have", "get", "give", "bring", "pass", "hand", "take", "grab", "fetch",
    "like", "love", "require", "find", "see", "use", "go", "try", "start", "let", "make",
    "would", "could", "can", "may", "be", "do", "help", "put", "show", "offer", "lend",
    "borrow", "reach", "send", "wish", "prefer", "hope", "fancy", "deliver", "provide",
    "stop", "keep", "begin", "continue", "finish", "manage",
})

# Linking verbs of the feeling structure ("I am thirsty", "I feel cold", "I'm getting hungry").
LINKING_VERBS = frozenset({"be", "feel", "get", "seem", "look", "become", "grow", "sound", "stay", "keep"})

NEGATORS = frozenset({"not", "n't", "no", "never", "nothing"})

# Modals of ability: "I can't find my phone" says what the speaker lacks, not what they refuse.
ABILITY_MODALS = frozenset({"can", "could"})

# Closed-class words that refer by pointing ("give me this", "that one over there").
DEMONSTRATIVES = frozenset({"this", "that", "these", "those", "here", "there"})
