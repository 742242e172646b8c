"""`handover voice-bench`: how well and how fast the voice path hears, on the project's spoken sets
(corpora/tools/make_speech.py builds them into .cache/speech/ on first use).

    handover voice-bench                       # the test set: WER overall and on names, latency
    handover voice-bench --set dev             # the dev set from audio: WER, and MRR beside text
    handover voice-bench --hotwords none       # the same without the scene's names as hints
    handover voice-bench --set dev --sweep     # calibrate nlu.sound_alike's scene prior (odd scenes)
    handover voice-bench --jobs 2              # the clips on two worker processes (joblib)

WER is word-level (jiwer) after a plain normaliser (case, punctuation, contractions as Whisper's
English normaliser spells them out, "cannot" as "can not", small numbers), of the recogniser's
text and of that text after nlu.sound_alike (a misheard scene word put right; the test set has no
scene, so there every catalog item counts as on the table). The names' WER counts, over the
people's names said, each name missed or misheard plus each name heard where none was said
(hotwords can do that: "inserted"). Latency is the wall time from the audio to the text the agent
reads: the transcription (nlu.speech.Transcriber) and nlu.sound_alike's check of it against the
clip, median over the clips.
"""
from __future__ import annotations

import importlib.util
import json
import re
import statistics
import time
from dataclasses import dataclass
from functools import lru_cache, partial
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console
from rich.progress import Progress
from rich.table import Table

from agent.evaluation.sweep import add_options as add_sweep_options
from agent.evaluation.sweep import each
from agent.evaluation.sweep import sweep as run_sweep
from grounding.store import CORPORA_DIR, check_writable, write_atomic

if TYPE_CHECKING:  # spaCy and the voice models load when the bench runs, not at start-up
    from nlu.sound_alike import Hearing

HOTWORDS = ("none", "people", "people+items")
NUMBERS = "zero one two three four five six seven eight nine ten eleven twelve".split()
CONTRACTIONS = (("can't", "can not"), ("won't", "will not"), ("n't", " not"), ("'m", " am"),
                ("'re", " are"), ("'ll", " will"), ("'ve", " have"), ("'d", " would"))
IS_CONTRACTION = re.compile(r"\b(where|what|there|it|that|here|who|he|she|how)'s\b")
SWEEP = (0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0)


def normalise(text: str) -> str:
    """Lower case, no punctuation, contractions spelled out, 0-12 as words: a transcript and its
    reference differ only in words, not in how they are written."""
    text = text.lower().replace("\N{RIGHT SINGLE QUOTATION MARK}", "'")
    text = IS_CONTRACTION.sub(r"\1 is", text).replace("cannot", "can not")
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
    raw: str        # the recogniser's text
    seconds: float  # the recogniser's and nlu.sound_alike's
    hearing: Hearing | None = None   # nlu.sound_alike's scored readings of raw (None: it is off)

    @property
    def text(self) -> str:
        """The text the agent reads: after nlu.sound_alike."""
        return self.hearing.best() if self.hearing else self.raw


@dataclass(frozen=True)
class NameErrors:
    said: int
    errors: int     # said names not heard as themselves, plus names heard but not said
    inserted: int   # names heard but not said


def name_errors(reference: str, hypothesis: str, names: set[str]) -> NameErrors:
    """The people's names said in `reference`, and how `hypothesis` got them wrong."""
    import jiwer

    ref, hyp = normalise(reference).split(), normalise(hypothesis).split()
    said = sum(_name(w) in names for w in ref)
    if not ref:
        inserted = sum(_name(w) in names for w in hyp)
        return NameErrors(said, inserted, inserted)
    missed = inserted = 0
    alignment = jiwer.process_words(" ".join(ref), " ".join(hyp) or "<empty>").alignments[0]
    for chunk in alignment:
        r = ref[chunk.ref_start_idx:chunk.ref_end_idx]
        h = hyp[chunk.hyp_start_idx:chunk.hyp_end_idx] if hyp else []
        if chunk.type == "equal":
            continue
        missed += sum(_name(w) in names for w in r)
        inserted += sum(_name(w) in names and _name(w) not in {_name(x) for x in r} for w in h)
    return NameErrors(said, missed + inserted, inserted)


def wer(pairs: list[tuple[str, str]]) -> float:
    import jiwer

    refs = [normalise(r) for r, _ in pairs]
    hyps = [normalise(h) or "<empty>" for _, h in pairs]
    return jiwer.wer(refs, hyps)


def speech_tool():
    """corpora/tools/make_speech.py as a module (it is a script, outside the packages)."""
    path = CORPORA_DIR / "tools" / "make_speech.py"
    spec = importlib.util.spec_from_file_location("make_speech", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def read_manifest(manifest: Path) -> list[dict]:
    return [json.loads(line) for line in manifest.read_text(encoding="utf-8").splitlines() if line]


def hints(clip: dict, mode: str) -> tuple[str, ...]:
    """The hotwords for a clip: its people and, with people+items, its scene's item names (a
    test clip has no scene: only its people)."""
    if mode == "none":
        return ()
    people = tuple(clip["users"])
    return people if mode == "people" else people + tuple(clip.get("scene") or ())


def sound_alike(clip: dict):
    """nlu.sound_alike for the clip's scene (a dev line's; the whole catalog for the test set)."""
    from grounding.catalog import load_catalog
    from nlu.sound_alike import for_scene

    return for_scene(clip.get("scene") or load_catalog().names, clip["users"])


@lru_cache(maxsize=2)
def _transcriber(prompt: bool):
    """Whisper, loaded once per process (per worker with --jobs)."""
    from nlu.speech import PROMPT, Transcriber

    return Transcriber(prompt=PROMPT if prompt else None)


def _hear(folder: Path, mode: str, correct: bool, prompt: bool, clip: dict) -> Heard:
    from nlu.speech import read_audio

    model = _transcriber(prompt)
    started = time.perf_counter()
    result = model.transcribe(read_audio(folder / clip["file"]), hints(clip, mode))
    hearing = sound_alike(clip).hear(result.text, partial(model.likelihoods, result)) if correct else None
    return Heard(clip, result.text, time.perf_counter() - started, hearing)


def transcribe_all(clips: list[dict], folder: Path, mode: str, correct: bool, prompt: bool,
                   progress: Progress, jobs: int = 1, backend: str = "loky") -> list[Heard]:
    """Every clip heard, on `jobs` workers (each loads Whisper once); latency is per clip, so
    with more workers than cores it includes waiting for one."""
    work = partial(each, partial(_hear, folder, mode, correct, prompt), description=f"transcribing ({mode} hints)")
    return list(run_sweep(work, clips, jobs, backend, progress, warm=None))


def hearing_summary(heard: list[Heard]) -> dict:
    said = errors = inserted = 0
    for h in heard:
        counts = name_errors(h.clip["text"], h.text, {u.lower() for u in h.clip["users"]} - {"host"})
        said, errors, inserted = said + counts.said, errors + counts.errors, inserted + counts.inserted
    by_voice = {voice: wer([(h.clip["text"], h.text) for h in heard if h.clip["voice"] == voice])
                for voice in sorted({h.clip["voice"] for h in heard})}
    return {"clips": len(heard), "wer": wer([(h.clip["text"], h.text) for h in heard]),
            "wer_recogniser": wer([(h.clip["text"], h.raw) for h in heard]),
            "names_said": said, "name_wer": errors / said if said else None, "names_inserted": inserted,
            "wer_by_voice": by_voice,
            "median_latency_s": statistics.median(h.seconds for h in heard),
            "p95_latency_s": sorted(h.seconds for h in heard)[int(0.95 * (len(heard) - 1))]}


def dev_mrr(heard: list[Heard], dev: Path, progress: Progress) -> list[dict]:
    """MRR per request type from the transcripts, beside MRR from the dev set's own text."""
    from agent.evaluation import requests as evaluate
    from agent.evaluation.cases import eval_cases
    from agent.learning.artefacts import ranker

    cases = {case.id: case for case in eval_cases(dev)}
    weights = ranker().weights
    written = [cases[h.clip["id"]] for h in heard]
    text = evaluate.summarise([evaluate.score(a, weights) for a in evaluate.analyse(written, progress)])
    audio = _summary([h.text for h in heard], written, weights, progress)
    return [{"type": t.type, "n": t.n, "mrr_text": t.mrr, "mrr_audio": a.mrr,
             "slot_text": t.slot_accuracy, "slot_audio": a.slot_accuracy} for t, a in zip(text, audio)]


def _summary(texts: list[str], cases: list, weights, progress: Progress):
    from dataclasses import replace

    from agent.evaluation import requests as evaluate

    spoken = [replace(case, text=text) for case, text in zip(cases, texts)]
    return evaluate.summarise([evaluate.score(a, weights) for a in evaluate.analyse(spoken, progress)])


def sweep(heard: list[Heard], dev: Path, progress: Progress) -> list[dict]:
    """WER and MRR of the odd-numbered dev scenes (the tuning half) for sound-alike's scene
    priors; None is the recogniser's text alone."""
    from agent.evaluation.cases import eval_cases
    from agent.learning.artefacts import ranker

    tuning = [h for h in heard if int(h.clip["id"][1:3]) % 2]
    cases = {case.id: case for case in eval_cases(dev)}
    written = [cases[h.clip["id"]] for h in tuning]
    rows = []
    for prior in (None, *SWEEP):
        texts = [h.raw if prior is None else h.hearing.best(prior) for h in tuning]
        summary = _summary(texts, written, ranker().weights, progress)
        rows.append({"prior": prior, "wer": wer([(h.clip["text"], t) for h, t in zip(tuning, texts)]),
                     "changed": sum(t != h.raw for h, t in zip(tuning, texts)),
                     "mrr": {s.type: s.mrr for s in summary}})
    return rows


def _table(title: str, rows: list[tuple[str, str]]) -> Table:
    table = Table(title=title)
    table.add_column("figure")
    table.add_column("value", justify="right")
    for row in rows:
        table.add_row(*row)
    return table


def run(args) -> int:
    if args.sweep and (args.set != "dev" or args.sound_alike == "off"):
        from agent.evaluation.cases import InputError
        raise InputError("--sweep calibrates sound-alike on the dev set: use it with --set dev "
                         "and sound-alike on")
    if args.out:
        check_writable(Path(args.out))  # before the clips are heard, not after
    tool = speech_tool()
    console = Console()
    report: dict = {"hotwords": args.hotwords}
    with Progress(console=console, transient=True) as progress:
        if args.set == "test":
            clips = tool.test_clips(tool.test_lines())
        else:
            clips = tool.dev_clips()
        # the whole set is built (once): a clip's silence and noise do not depend on --limit
        manifest = tool.build(args.set, clips, progress=progress)
        if args.limit:
            clips = clips[:: max(1, len(clips) // args.limit)][: args.limit]
        records = {r["id"]: r for r in read_manifest(manifest)}
        clips = [{**records[c["id"]], **c} for c in clips]
        heard = transcribe_all(clips, manifest.parent, args.hotwords, args.sound_alike == "on",
                               args.prompt == "on", progress, args.jobs, args.backend)
        report["hearing"] = hearing_summary(heard)
        if args.out:
            write_atomic(Path(args.out), "".join(json.dumps({"id": h.clip["id"], "text": h.clip["text"],
                                                             "recogniser": h.raw, "heard": h.text,
                                                             "seconds": round(h.seconds, 3)})
                                                 + "\n" for h in heard).encode("utf-8"))
        if args.set == "dev":
            report["mrr"] = dev_mrr(heard, tool.DEV, progress)
        if args.sweep:
            report["sweep"] = sweep(heard, tool.DEV, progress)
    if args.json:
        print(json.dumps(report))
        return 0
    hearing = report["hearing"]
    rows = [("clips", str(hearing["clips"])), ("WER", f"{hearing['wer']:.1%}"),
            ("WER of the recogniser alone", f"{hearing['wer_recogniser']:.1%}"),
            ("names said", str(hearing["names_said"])),
            ("WER on names", "-" if hearing["name_wer"] is None else f"{hearing['name_wer']:.1%}"),
            ("names heard but not said", str(hearing["names_inserted"]))]
    rows += [(f"WER, {voice} voice", f"{value:.1%}") for voice, value in hearing["wer_by_voice"].items()]
    rows += [("median latency per utterance", f"{hearing['median_latency_s']:.3f} s"),
             ("p95 latency per utterance", f"{hearing['p95_latency_s']:.3f} s")]
    console.print(_table(f"voice-bench: {args.set} set, hotwords {args.hotwords}, prompt {args.prompt}, "
                         f"sound-alike {args.sound_alike}", rows))
    if "sweep" in report:
        table = Table(title="sound-alike scene prior on the tuning half (odd dev scenes; -: none)")
        for column in ("prior", "changed", "WER", "MRR clear", "MRR vague", "MRR feeling", "MRR all"):
            table.add_column(column, justify="right")
        for row in report["sweep"]:
            prior = "-" if row["prior"] is None else f"{row['prior']:.1f}"
            table.add_row(prior, str(row["changed"]), f"{row['wer']:.2%}",
                          *(f"{row['mrr'][t]:.3f}" if t in row["mrr"] else "-"
                            for t in ("clear", "vague", "feeling", "all")))
        console.print(table)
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
    command.add_argument("--hotwords", choices=HOTWORDS, default="people+items",
                         help="recognition hints (default people+items: the users' and the scene's "
                              "item names, as the chat uses; test clips have no scene)")
    command.add_argument("--prompt", choices=("on", "off"), default="on",
                         help="nlu.speech.PROMPT as Whisper's initial prompt (default on)")
    command.add_argument("--sound-alike", choices=("on", "off"), default="on",
                         help="put misheard scene words right (nlu.sound_alike; default on)")
    command.add_argument("--sweep", action="store_true",
                         help="with --set dev: WER and MRR on the odd scenes for sound-alike's scene priors")
    command.add_argument("--limit", type=int, help="only this many clips, spread over the set")
    command.add_argument("--out", help="write each clip's transcript here (JSONL)")
    command.add_argument("--json", action="store_true", help="print one JSON object")
    add_sweep_options(command)
    command.set_defaults(handler=run)
