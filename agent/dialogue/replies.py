"""What the agent says, and what a turn leaves in the session log."""
from __future__ import annotations

from agent.dialogue.decision import Action, Answer, Decision, Facet, Missing, Outcome, Refusal
from agent.dialogue.state import RequestState
from grounding.wordnet import wordnet
from nlu import Understanding
from nlu.understanding import Act
from sim.program import Op


def person(user: str | None, speaker: str) -> str:
    return "you" if user is None or user == speaker else user


OPEN_QUESTIONS = {
    Facet.USE: "What will you use it for?",
    Facet.KIND: "What kind of thing is it?",
    Facet.COLOUR: "What colour is it?",
}


def question(decision: Decision, speaker: str) -> str:
    if decision.action is Action.ASK_OPEN:
        return f"A few things here could do. {OPEN_QUESTIONS[decision.question.facet]}"
    if decision.action is Action.ASK_CHOICE:
        return f"Which one: {' or '.join(listed(decision.items).rsplit(' and ', 1))}?"
    return f"Do you mean the {decision.item}, for {person(decision.target, speaker)}?"


def listed(items: tuple[str, ...] | list[str]) -> str:
    """"the apple, the book and the cup"."""
    named = [f"the {item}" for item in items]
    return named[0] if len(named) == 1 else ", ".join(named[:-1]) + " and " + named[-1]


def reply(decision: Decision, u: Understanding, outcome: Outcome | None, speaker: str,
          request: RequestState | None) -> str:
    """What the agent says; an object taken back, a dropped question and an object that is not
    there are said first."""
    notes = []
    if decision.taken_back is not None:
        notes.append(f"Sorry: I took the {decision.taken_back} back, it is on the table again.")
    if decision.dropped:
        # the question, not its objects: the new request may want one of them ("a drink for Furong")
        notes.append(f"OK, forget my question about {' or '.join(f'the {item}' for item in decision.dropped)}.")
    if decision.missing is not None:
        notes.append(not_here(decision.missing, speaker))
    said = _reply(decision, u, outcome, speaker, request)
    return " ".join(notes + [said]) if said else " ".join(notes)


def not_here(missing: Missing, speaker: str) -> str:
    if missing.holder is not None:
        return f"There is no {missing.words} on the table: I gave it to {person(missing.holder, speaker)}."
    return f"There {'are' if _plural(missing.words) else 'is'} no {missing.words} on the table."


def _plural(word: str) -> bool:
    """"glasses", "chopsticks": a noun WordNet has without its plural ending ("bus" has none)."""
    return word.endswith("s") and any(len(word) > n + 2 and wordnet().lemma(word[:-n]) for n in (1, 2))


def _reply(decision: Decision, u: Understanding, outcome: Outcome | None, speaker: str,
           request: RequestState | None) -> str:
    action = decision.action
    if action is Action.PROPOSE and decision.missing is not None:
        return f"The closest by use is the {decision.item}: shall I hand it to {person(decision.target, speaker)}?"
    if action in {Action.PROPOSE, Action.ASK_CHOICE, Action.ASK_OPEN}:
        return question(decision, speaker)
    if action is Action.NOT_HERE:
        return "Nothing else here does the same job. What else can I get you?"
    if action is Action.PROPOSE_PLAN:
        return f"Shall I hand {_plan(decision, speaker, ' and then ')}?"
    if action is Action.ANSWER:
        again = _open_question(request, speaker)
        if decision.items:  # "where is the remote?": there, and offered
            again = f"Shall I hand it to {person(decision.target, speaker)}?"
        return " ".join(part for part in (answer(decision.answer, speaker), again) if part)
    if action is Action.UNDO:
        return (f"OK, I took the {decision.item} back from {person(decision.target, speaker)}: "
                f"it is on the table again.")
    if action is Action.HAND_OVER:
        to = person(decision.target, speaker)
        if outcome is not None and not outcome.success:
            return f"I tried to hand the {decision.item} to {to}, but it failed ({outcome.detail})."
        done = f"Here you are: I handed the {decision.item} to {to}."
        if decision.plan:
            done = f"Here you are: I handed {_plan(decision, speaker, ' and ')}."
        if decision.passed_from is not None:
            done = f"OK: I took the {decision.item} from {person(decision.passed_from, speaker)} and handed it to {to}."
        return f"{done} ({outcome.detail})" if outcome is not None and outcome.detail else done
    if action is Action.NOTHING_FITS:
        to = person(decision.target, speaker)
        if request is not None and request.offers > 1:
            return f"Nothing else here really fits. The next closest is the {decision.item}: shall I hand it to {to}?"
        return (f"I don't see anything on the table that really fits that. The closest is the "
                f"{decision.item}: shall I hand it to {to}?")
    if action is Action.GIVE_UP:
        return "Sorry, I've run out of ideas for that. What would you like instead?"
    if action is Action.CANCEL:
        return "OK, never mind. What else can I do for you?"
    if action is Action.NOTHING_PENDING:
        return "There is nothing to confirm yet. What would you like?"
    if action in COMMAND_REPLIES:
        return COMMAND_REPLIES[action](decision, outcome, speaker)
    again = _open_question(request, speaker) or "What would you like?"
    return f"Sorry, {u.reason or 'I did not understand that'}. {again}"


def _open_question(request: RequestState | None, speaker: str) -> str:
    """The question still open, asked again ("" when none is)."""
    if request is not None and request.question is not None:
        return OPEN_QUESTIONS[request.question.facet]
    pending = request.offered if request else ()
    if not pending:
        return ""
    return question(Decision(Action.PROPOSE if len(pending) == 1 else Action.ASK_CHOICE, pending, request.target),
                    speaker)


def _plan(decision: Decision, speaker: str, joint: str) -> str:
    """"the apple to you and then the book to Furong"; a person named once for their objects in a row."""
    said = [f"the {d.item}" if later is not None and later.to == d.to else f"the {d.item} to {person(d.to, speaker)}"
            for d, later in zip(decision.plan, (*decision.plan[1:], None))]
    return joint.join(said)


# -- dialogue acts answered from the world ------------------------------------------------------
CAPABILITIES = ("I hand over the objects on this table, to you or to anyone at it. Tell me what you need, "
                "by name or by what it is for (\"I'm thirsty\", \"something to read for Furong\"), and I'll "
                "suggest something; answer yes or no. You can also ask what is on the table, who got what, "
                "or tell me to take something back.")


def answer(a: Answer, speaker: str) -> str:
    world = a.world
    if a.act is Act.GREETING:
        return f"Hello {speaker}! What can I get you?"
    if a.act is Act.THANKS:
        return "You're welcome!"
    if a.act is Act.GOODBYE:
        return "Goodbye! Call me whenever you need something."
    if a.act is Act.CAPABILITIES:
        return CAPABILITIES
    if a.act is Act.OUT_OF_SCOPE:
        return ("Sorry, I can't do that: I can only hand over the objects on this table "
                "(or grasp, give and put them down when you tell me to).")
    if a.act is Act.ASK_TABLE:
        table = f"On the table: {listed(world.table)}." if world.table else "The table is empty now."
        return table + (f" I'm holding the {world.held}." if world.held else "")
    if a.act is Act.ASK_PEOPLE:
        others = [p for p in a.people if p != speaker]
        return f"At the table: you ({speaker})" + (f" and {', '.join(others)}." if others else ", nobody else.")
    if a.act is Act.ASK_HISTORY:
        return _history(a, speaker)
    if a.act is Act.UNDO:
        return "There is nothing to take back: I haven't handed anything over yet."
    return _where(a, speaker)


def _history(a: Answer, speaker: str) -> str:
    world = a.world
    if a.people:
        parts = []
        for who in a.people:
            got = world.received(who)
            name = "You have" if who == speaker else f"{who} has"
            parts.append(f"{name} {listed(got)}." if got else
                         f"{'You have' if who == speaker else who + ' has'} not received anything yet.")
        return " ".join(parts)
    if world.last is None:
        return "I haven't handed anything over yet."
    last = world.last
    done = f"I just handed the {last.item} to {person(last.to, speaker)}."
    if len(world.deliveries) > 1:
        done += " So far: " + ", ".join(f"the {d.item} to {person(d.to, speaker)}" for d in world.deliveries) + "."
    return done


def _where(a: Answer, speaker: str) -> str:
    world = a.world
    if a.item is None:
        return f"I don't see {a.asked or 'that'} on the table."
    if a.item in world.table:
        near = f", nearest to {person(a.near, speaker)}" if a.near else ""
        return f"The {a.item} is on the table{near}."
    if world.held == a.item:
        return f"I'm holding the {a.item}."
    holder = world.holder(a.item)
    if holder is not None:
        return f"I gave the {a.item} to {person(holder, speaker)}."
    return f"There is no {a.item} on the table."


# -- direct commands ----------------------------------------------------------------------------
DONE = {  # Op -> what the arm did
    Op.GRASP: "I've got the {item}.",
    Op.GIVE: "Here you are: I gave the {item} to {to}.",
    Op.PUT_DOWN: "I put the {item} {where}.",
    Op.GO_HOME: "I'm back in the home position.",
    Op.OPEN_GRIPPER: "The gripper is open.",
    Op.CLOSE_GRIPPER: "The gripper is closed.",
    Op.SAVE_POSITION: "I saved this position.",
}
TRIED = {Op.GIVE: "give the {item} to {to}", Op.PUT_DOWN: "put the {item} {where}"}
REFUSALS = {
    Refusal.NOT_HOLDING: lambda d: "I'm not holding anything. Tell me what to grasp first, or what you would like.",
    Refusal.HOLDING: lambda d: f"I'm already holding the {d.item}: tell me to give it to someone or to put it down first.",
    Refusal.WHICH: lambda d: (f"Which one should I grasp: the {d.items[0]} or the {d.items[1]}?" if len(d.items) > 1
                              else "Which object should I grasp?"),
    Refusal.NOT_HERE: lambda d: "I don't see anything like that on the table.",
    Refusal.NO_PROGRAM: lambda d: "There is no program recorded. Say \"record a program\", then the commands.",
    Refusal.RECORDING: lambda d: "I'm already recording; say \"execute the program\" to run what I have.",
}


def _arm(decision: Decision, outcome: Outcome | None, speaker: str) -> str:
    step = decision.step
    where = "back where it was" if step.at is None else f"down at ({step.at[0]:.2f}, {step.at[1]:.2f}) m"
    words = {"item": decision.item, "to": person(decision.target, speaker), "where": where}
    if outcome is not None and not outcome.success:
        return f"I couldn't {TRIED.get(step.op, step.describe()).format(**words)}: {outcome.detail}."
    done = DONE[step.op].format(**words)
    return f"{done} ({outcome.detail})" if outcome is not None and outcome.detail else done


def _record(decision: Decision, outcome: Outcome | None, speaker: str) -> str:
    return ("Recording a program: I'll do each command and remember it. Say \"execute the program\" "
            "to run it again.")


def _execute(decision: Decision, outcome: Outcome | None, speaker: str) -> str:
    if not outcome.success:
        return f"The program did not finish: {outcome.detail}."
    return f"I ran the program ({outcome.detail})."


def _clear(decision: Decision, outcome: Outcome | None, speaker: str) -> str:
    return f"I cleared the program ({outcome.detail})."


def _stop(decision: Decision, outcome: Outcome | None, speaker: str) -> str:
    if outcome.detail:  # a recording ended
        return f"I stopped recording; the program has {outcome.detail}. Say \"execute the program\" to run it."
    if outcome.success:
        return "Stopped."
    return "Nothing is moving right now; I'm holding still."


COMMAND_REPLIES = {Action.ARM: _arm, Action.RECORD: _record, Action.EXECUTE: _execute,
                   Action.CLEAR: _clear, Action.STOP: _stop,
                   Action.REFUSE: lambda d, outcome, speaker: REFUSALS[d.refusal](d)}
