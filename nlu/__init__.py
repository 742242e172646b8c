"""Natural-language understanding: parsing, Table 1 rules, the CRF tagger, understand()."""
from nlu.understand import understand
from nlu.understanding import ItemWords, Kind, RequestType, Understanding

__all__ = ["understand", "Understanding", "ItemWords", "Kind", "RequestType"]
