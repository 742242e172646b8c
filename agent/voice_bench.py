"""`handover voice-bench`: how well and how fast the voice path hears, on the project's spoken sets
(corpora/tools/make_speech.py builds them into .cache/speech/ on first use).

    handover voice-bench                       # the test set: WER overall and on names, latency
    handover voice-bench --set dev             # the dev set from audio: WER, and MRR beside text
    handover voice-bench --hotwords none       # the same without the scene's names as hints

WER is word-level (jiwer) after a plain normaliser (case, punctuation, contractions, small
numbers). The names' WER counts, over the people's names said, each name missed or misheard
plus each name heard where none was said (hotwords can do that). Latency is the wall time of
one transcription (nlu.speech.Transcriber), median over the clips.
"""
from __future__ import annotations

import importlib.util
import json
import re
import statistics
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.progress import Progress
from rich.table import Table

from grounding.store import PROJECT_DIR

HOTWORDS = ("none", "people", "people+items")
NUMBERS = "zero one two three four five six seven eight nine ten eleven twelve".split()
CONTRACTIONS = (("can't", "can not"), ("won't", "will not"), ("n't", " not"), ("'m", " am"),
                ("'re", " are"), ("'ll", " will"), ("'ve", " have"), ("'d", " would"))
IS_CONTRACTION = re.compile(r"\b(where|what|there|it|that|here|who|he|she|how)'s\b")


def normalise(text: str) -> str:
    """Lower case, no punctuation, contractions spelled out, 0-12 as words: a transcript and its
    reference differ only in words, not in how they are written."""
    text = text.lower().replace("\N{RIGHT SINGLE QUOTATION MARK}", "'")
    text = IS_CONTRACTION.sub(r"\1 is", text)
    for short, long in CONTRACTIONS:
        text = text.replace(short, long)
    text = re.sub(r"\b\d+\b", lambda m: NUMBERS[int(m.group())] if int(m.group()) < len(NUMBERS)
                  else m.group(), text)
    text = re.sub(r"[^a-z0-9' ]+", " ", text)
    return " ".join(word.strip("'") for word in text.split())


def _name(word: str) -> str:
    return word.removesuffix("'s")


@dataclass(frozen=True)
class Heard:
    clip: dict
    text: str
    seconds: float


def name_errors(reference: str, hypothesis: str, names: set[str]) -> tuple[int, int]:
    """(names said, name errors): a said name not heard as itself, or a name heard but not said."""
    import jiwer

    ref, hyp = normalise(reference).split(), normalise(hypothesis).split()
    said = sum(_name(w) in names for w in ref)
    if not ref:
        return said, sum(_name(w) in names for w in hyp)
    errors = 0
    alignment = jiwer.process_words(" ".join(ref), " ".join(hyp) or "<empty>").alignments[0]
    for chunk in alignment:
        r = ref[chunk.ref_start_idx:chunk.ref_end_idx]
        h = hyp[chunk.hyp_start_idx:chunk.hyp_end_idx] if hyp else []
        if chunk.type == "equal":
            continue
        errors += sum(_name(w) in names for w in r)
        errors += sum(_name(w) in names and _name(w) not in {_name(x) for x in r} for w in h)
    return said, errors


def wer(pairs: list[tuple[str, str]]) -> float:
    import jiwer

    refs = [normalise(r) for r, _ in pairs]
    hyps = [normalise(h) or "<empty>" for _, h in pairs]
    return jiwer.wer(refs, hyps)


def speech_tool():
    """corpora/tools/make_speech.py as a module (it is a script, outside the packages)."""
    path = PROJECT_DIR / "corpora" / "tools" / "make_speech.py"
    spec = importlib.util.spec_from_file_location("make_speech", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def read_manifest(manifest: Path) -> list[dict]:
    return [json.loads(line) for line in manifest.read_text(encoding="utf-8").splitlines() if line]


def hints(clip: dict, mode: str, default_scene: tuple[str, ...]) -> tuple[str, ...]:
    if mode == "none":
        return ()
    people = tuple(clip["users"])
    return people if mode == "people" else people + tuple(clip.get("scene") or default_scene)


def transcribe_all(clips: list[dict], folder: Path, mode: str, progress: Progress) -> list[Heard]:
    from agent.repl import DEFAULT_CATEGORIES
    from grounding.catalog import load_catalog
    from nlu.speech import Transcriber, read_audio

    model = Transcriber()
    default_scene = load_catalog().scene_of(DEFAULT_CATEGORIES)
    task = progress.add_task(f"transcribing ({mode} hints)", total=len(clips))
    heard = []
    for clip in clips:
        result = model.transcribe(read_audio(folder / clip["file"]), hints(clip, mode, default_scene))
        heard.append(Heard(clip, result.text, result.seconds))
        progress.advance(task)
    return heard


def hearing_summary(heard: list[Heard]) -> dict:
    said = errors = 0
    for h in heard:
        s, e = name_errors(h.clip["text"], h.text, {u.lower() for u in h.clip["users"]} - {"host"})
        said, errors = said + s, errors + e
    by_voice = {voice: wer([(h.clip["text"], h.text) for h in heard if h.clip["voice"] == voice])
                for voice in sorted({h.clip["voice"] for h in heard})}
    return {"clips": len(heard), "wer": wer([(h.clip["text"], h.text) for h in heard]),
            "names_said": said, "name_wer": errors / said if said else None,
            "wer_by_voice": by_voice,
            "median_latency_s": statistics.median(h.seconds for h in heard),
            "p95_latency_s": sorted(h.seconds for h in heard)[int(0.95 * (len(heard) - 1))]}


def dev_mrr(heard: list[Heard], dev: Path, progress: Progress) -> list[dict]:
    """MRR per request type from the transcripts, beside MRR from the dev set's own text."""
    from dataclasses import replace

    from agent import evaluate
    from agent.cases import eval_cases
    from agent.models import ranker

    by_id = {h.clip["id"]: h.text for h in heard}
    cases = [case for case in eval_cases(dev) if case.id in by_id]
    spoken = [replace(case, text=by_id[case.id]) for case in cases]
    weights = ranker().weights
    text = evaluate.summarise([evaluate.score(a, weights) for a in evaluate.analyse(cases, progress)])
    audio = evaluate.summarise([evaluate.score(a, weights) for a in evaluate.analyse(spoken, progress)])
    return [{"type": t.type, "n": t.n, "mrr_text": t.mrr, "mrr_audio": a.mrr,
             "slot_text": t.slot_accuracy, "slot_audio": a.slot_accuracy} for t, a in zip(text, audio)]


def _table(title: str, rows: list[tuple[str, str]]) -> Table:
    table = Table(title=title)
    table.add_column("figure")
    table.add_column("value", justify="right")
    for row in rows:
        table.add_row(*row)
    return table


def run(args) -> int:
    tool = speech_tool()
    console = Console()
    report: dict = {"hotwords": args.hotwords}
    with Progress(console=console, transient=True) as progress:
        if args.set == "test":
            clips = tool.test_clips(tool.test_lines())
        else:
            clips = tool.dev_clips()
        if args.limit:
            clips = clips[:: max(1, len(clips) // args.limit)][: args.limit]
        manifest = tool.build(args.set, clips, progress=progress)
        folder = manifest.parent
        wanted = {c["id"] for c in clips}
        clips = [c for c in read_manifest(manifest) if c["id"] in wanted]
        heard = transcribe_all(clips, folder, args.hotwords, progress)
        report["hearing"] = hearing_summary(heard)
        if args.out:
            Path(args.out).write_text("".join(json.dumps({"id": h.clip["id"], "text": h.clip["text"],
                                                          "heard": h.text, "seconds": round(h.seconds, 3)})
                                              + "\n" for h in heard), encoding="utf-8")
        if args.set == "dev":
            report["mrr"] = dev_mrr(heard, tool.DEV, progress)
    if args.json:
        print(json.dumps(report))
        return 0
    hearing = report["hearing"]
    rows = [("clips", str(hearing["clips"])), ("WER", f"{hearing['wer']:.1%}"),
            ("names said", str(hearing["names_said"])),
            ("WER on names", "-" if hearing["name_wer"] is None else f"{hearing['name_wer']:.1%}")]
    rows += [(f"WER, {voice} voice", f"{value:.1%}") for voice, value in hearing["wer_by_voice"].items()]
    rows += [("median latency per utterance", f"{hearing['median_latency_s']:.3f} s"),
             ("p95 latency per utterance", f"{hearing['p95_latency_s']:.3f} s")]
    console.print(_table(f"voice-bench: {args.set} set, hotwords {args.hotwords}", rows))
    if "mrr" in report:
        table = Table(title="dev-set MRR: from audio vs from text")
        for column in ("type", "n", "MRR text", "MRR audio", "difference"):
            table.add_column(column, justify="left" if column == "type" else "right")
        for row in report["mrr"]:
            table.add_row(row["type"], str(row["n"]), f"{row['mrr_text']:.3f}", f"{row['mrr_audio']:.3f}",
                          f"{row['mrr_audio'] - row['mrr_text']:+.3f}")
        console.print(table)
    return 0


def register(sub) -> None:
    command = sub.add_parser("voice-bench", help="WER, names' WER, latency and audio MRR (voice extra)")
    command.add_argument("--set", choices=("test", "dev"), default="test",
                         help="test: corpora/speech/test.txt; dev: corpora/dev/dev.jsonl spoken")
    command.add_argument("--hotwords", choices=HOTWORDS, default="people",
                         help="recognition hints from the scene (default people: the users' names)")
    command.add_argument("--limit", type=int, help="only this many clips, spread over the set")
    command.add_argument("--out", help="write each clip's transcript here (JSONL)")
    command.add_argument("--json", action="store_true", help="print one JSON object")
    command.set_defaults(handler=run)
