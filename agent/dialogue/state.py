"""The dialogue state of one open request, replaced (never mutated) as turns go by."""
from __future__ import annotations

from dataclasses import dataclass, replace

from agent.dialogue.decision import OpenQuestion
from agent.dialogue.world import Delivery
from grounding.fusion import Evidence
from grounding.ranking import Query
from nlu.understanding import RequestType


@dataclass(frozen=True)
class RequestState:
    queries: tuple[Query, ...]               # every utterance that described the item (Eq. 4)
    target: str
    kind: RequestType | None = None          # the opening's request type (clear, vague, feeling)
    rejected: frozenset[str] = frozenset()   # turned down, or ruled out ("not the fork")
    offered: tuple[str, ...] = ()            # what the open question offers (1 = proposal, 2-3 = choice)
    offers: int = 0                          # proposals and choice questions made so far
    asked_choice: bool = False
    question: OpenQuestion | None = None     # the open question waiting for its answer
    asked_open: bool = False                 # an open question was asked (once per request)
    pointed: Evidence | None = None          # the latest pointing gesture about this request
    plan: tuple[Delivery, ...] = ()          # several hand-overs asked for at once, awaiting one yes

    def with_query(self, query: Query) -> "RequestState":
        return replace(self, queries=self.queries + (query,))

    def rejecting(self, items: tuple[str, ...]) -> "RequestState":
        return replace(self, rejected=self.rejected | frozenset(items), offered=())

    def offering(self, items: tuple[str, ...], choice: bool = False) -> "RequestState":
        return replace(self, offered=items, offers=self.offers + 1,
                       asked_choice=self.asked_choice or choice, question=None)

    def asking(self, question: OpenQuestion) -> "RequestState":
        return replace(self, offered=(), question=question, asked_open=True)

    def answered(self, query: Query | None) -> "RequestState":
        """The open question answered: its words (if any) describe the wanted object further."""
        request = replace(self, question=None)
        return request.with_query(query) if query is not None else request
