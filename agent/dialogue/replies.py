"""What the agent says, and what a turn leaves in the session log."""
from __future__ import annotations

from agent.dialogue.decision import Action, Decision, Outcome, Refusal
from agent.dialogue.state import RequestState
from nlu import Understanding
from sim.program import Op


def person(user: str | None, speaker: str) -> str:
    return "you" if user is None or user == speaker else user


def question(decision: Decision, speaker: str) -> str:
    if decision.action is Action.ASK_CHOICE:
        a, b = decision.items[:2]
        return f"Which one: the {a} or the {b}?"
    return f"Do you mean the {decision.item}, for {person(decision.target, speaker)}?"


def reply(decision: Decision, u: Understanding, outcome: Outcome | None, speaker: str,
          request: RequestState | None) -> str:
    action = decision.action
    pending = request.offered if request else ()
    if action in {Action.PROPOSE, Action.ASK_CHOICE}:
        return question(decision, speaker)
    if action is Action.HAND_OVER:
        to = person(decision.target, speaker)
        if outcome is not None and not outcome.success:
            return f"I tried to hand the {decision.item} to {to}, but it failed ({outcome.detail})."
        done = f"Here you are: I handed the {decision.item} to {to}."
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
    again = f" {question(Decision(Action.PROPOSE if len(pending) == 1 else Action.ASK_CHOICE, pending, request.target), speaker)}" if pending else " What would you like?"
    return f"Sorry, {u.reason or 'I did not understand that'}.{again}"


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
