"""What the NLU makes of one utterance: small immutable results."""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

from grounding.description import Reference


class Kind(str, Enum):
    REQUEST = "request"
    YES = "yes"
    NO = "no"                    # a plain no
    NO_INFO = "no_info"          # no, with new information ("No, something sour", "not for me")
    OTHER_ONE = "other_one"      # "the other one": the runner-up
    NEVER_MIND = "never_mind"
    COMMAND = "command"
    UNKNOWN = "unknown"


class Command(str, Enum):
    """A direct robot command (kulecki 3.2); the values are the intent labels' suffixes."""
    GIVE = "give"
    GRASP = "grasp"
    PUT_DOWN = "put_down"
    GO_HOME = "go_home"
    OPEN_GRIPPER = "open_gripper"
    CLOSE_GRIPPER = "close_gripper"
    SAVE_POSITION = "save_position"
    RECORD_PROGRAM = "record_program"
    EXECUTE_PROGRAM = "execute_program"
    CLEAR_PROGRAM = "clear_program"
    STOP = "stop"


class Act(str, Enum):
    """The dialogue act (issue 14): what the utterance does in the conversation. REQUEST covers
    requests, feedback and commands, which go on to the request pipeline; the others are
    answered from the world the agent keeps."""
    REQUEST = "request"
    GREETING = "greeting"
    THANKS = "thanks"
    GOODBYE = "goodbye"
    CAPABILITIES = "capabilities"  # "what can you do?"
    ASK_TABLE = "ask_table"        # "what is on the table / left?"
    ASK_WHERE = "ask_where"        # "where is the remote?"
    ASK_PEOPLE = "ask_people"      # "who is here?"
    ASK_HISTORY = "ask_history"    # "what did I get?", "what did you just do?"
    UNDO = "undo"                  # "take it back"
    DECLINE = "decline"            # "no thanks, nothing": ends the open request
    OUT_OF_SCOPE = "out_of_scope"  # something the agent cannot do


class RequestType(str, Enum):
    CLEAR = "clear"
    VAGUE = "vague"
    FEELING = "feeling"


@dataclass(frozen=True)
class ItemWords:
    """The words that carry the wanted item, with the context grounding needs."""
    words: tuple[str, ...] = ()    # lower-case keywords, in sentence order ("feed", "monkey")
    lemmas: tuple[str, ...] = ()   # their lemmas in context ("parched" -> "parch")
    phrase: str = ""               # the phrase they sit in ("feed my monkey")
    head: str | None = None        # the phrase's head noun or adjective ("monkey")
    verb: str | None = None        # the verb governing it ("feed")
    said: tuple[str, ...] = ()     # the words as typed, lower-case ("sissors" for "sissor")

    def __bool__(self) -> bool:
        return bool(self.words)


@dataclass(frozen=True)
class Understanding:
    text: str
    kind: Kind
    request_type: RequestType | None = None
    item: ItemWords = field(default_factory=ItemWords)
    target: str | None = None      # the resolved user; None when the utterance names nobody
    negated: tuple[str, ...] = ()  # words the speaker ruled out ("not the fork")
    command: Command | None = None  # for Kind.COMMAND
    confidence: float = 1.0
    reason: str = ""               # for Kind.UNKNOWN: why, in plain words
    reference: Reference = field(default_factory=Reference)  # what it says of attributes, places
    by_looks: bool = False         # the reference describes by attributes or places, as learned ("the red one")
    deictic: bool = False          # it refers by pointing ("this", "that one", "there")
    negative: bool = False         # it has a negator ("no", "not that one")
    act: Act = Act.REQUEST
    clause: bool = False           # a sentence with a subject, not a fragment ("something sour")
    # the nouns the words ask for: objects of a verb of wanting, having or passing, or of no verb
    # ("bring me a blanket, I'm freezing": the blanket; not "my slides", "a film" to watch)
    asked: tuple[str, ...] = ()
    mentioned: tuple[str, ...] = ()  # nouns a content verb governs ("I've lost the remote")
    people: tuple[str, ...] = ()   # everyone named as a recipient, in order (`target` is the one chosen)
    # a sentence of several requests, cut at its commas and "and"s when its parse coordinates two
    # things or two clauses ("the apple for me and the book for Furong"), each part read alone
    parts: tuple["Understanding", ...] = ()
