"""Natural-language understanding: parsing, Table 1 rules, the CRF tagger, understand()."""
from nlu.understand import understand
from nlu.understanding import (
    Command,
    ItemWords,
    Kind,
    Reference,
    RequestType,
    Understanding,
)

__all__ = ["understand", "Understanding", "ItemWords", "Kind", "RequestType", "Command", "Reference"]
