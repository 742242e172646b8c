"""What the agent says, and what a turn leaves in the session log."""
from __future__ import annotations

from agent.decision import Action, Decision, Outcome, Turn
from agent.state import RequestState
from nlu import Understanding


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
    if action is Action.UNSUPPORTED:
        return f"I can't do '{u.command.replace('_', ' ')}' yet; I can fetch things from the table."
    again = f" {question(Decision(Action.PROPOSE if len(pending) == 1 else Action.ASK_CHOICE, pending, request.target), speaker)}" if pending else " What would you like?"
    return f"Sorry, {u.reason or 'I did not understand that'}.{again}"


def log_record(turn: Turn, seconds: float, mrr: float | None) -> dict:
    u, ranking = turn.understanding, turn.ranking
    return {
        "event": "turn",
        "turn": turn.number,
        "user": turn.user,
        "kind": u.kind.value,
        "request_type": u.request_type.value if u.request_type else None,
        "item_words": list(u.item.words),
        "target": u.target,
        "negated": list(u.negated),
        "ranking": [[name, round(score, 4)] for name, score in zip(ranking.items, ranking.scores)]
        if ranking else None,
        "action": turn.decision.action.value,
        "items": list(turn.decision.items),
        "to": turn.decision.target,
        "command": turn.decision.command,
        "outcome": {"success": turn.outcome.success, "detail": turn.outcome.detail}
        if turn.outcome else None,
        "reply": turn.reply,
        "rr": turn.closed_rr,
        "session_mrr": mrr,
        "seconds": round(seconds, 4),
    }
