"""`handover chat`: talk to the robot. A rich REPL over one DialogueManager and one session log.

    handover chat                                   # food, kitchen and indoor items; sim on
    handover chat --no-sim --items bottle,apple,book
    printf 'I am thirsty\\nyes\\n' | handover chat --no-sim --items bottle,apple,book

Everything slow (spaCy, MiniLM, the ranker, the simulator) is loaded before the first prompt.
A turn that goes wrong is apologised for, logged and skipped: bad input never ends the chat.
"""
from __future__ import annotations

import io
import os
import sys
import time
import unicodedata
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from agent.evaluation.cases import InputError

# agent.dialogue.decision, agent.dialogue.manager and nlu import spaCy (seconds): they load in _build, after the
# arguments are checked, so a typo in --items is answered at once.

DEFAULT_CATEGORIES = ("food", "kitchen", "indoor")
ECHO_CHARS = 160          # how much of a piped line is echoed back
POINT_NOISE_DEG = 3.0     # a person's pointing error in the chat, degrees (root mean square)

HELP = """\
Type what you need in plain English, e.g. "I am thirsty", "something to read for Furong".
Answer my question with yes or no, or steer me: "no, something sour", "not for me, for Furong".
Or command the arm: "grasp the cup", "give it to Furong", "put it down (there)", "go home",
"open/close the gripper", "save this position", "record a program" ... "execute the program".
  /point ITEM   point at an object (or /point X Y: a spot on the table, metres); the gesture
                goes with your next line, e.g. /point apple, then "give me this"
  /why    the ranking behind my last suggestion (scores and probabilities)
  /scene  the world now: what is on the table, in the gripper, and who has what
  /add NAME [colour] [size]   put an object on the table, e.g. /add reading glasses red small
  /remove NAME                take it off the table
  /users  the people at the table
  /reset  forget the open request
  /forget [NAME]  forget what you (or NAME) meant in past sessions (your choices, yes and no)
  /help   this text
  /quit   end the chat (Ctrl-D and Ctrl-C work too)"""


# -- arguments ------------------------------------------------------------------------------------
def _split(text: str | None) -> list[str]:
    return [part.strip() for part in (text or "").split(",") if part.strip()]


def _resolve(names: list[str], valid: tuple[str, ...], what: str) -> tuple[str, ...]:
    """Catalog names, case-insensitively; an unknown one is an InputError listing the valid ones."""
    by_lower = {name.lower(): name for name in valid}
    unknown = [name for name in names if name.lower() not in by_lower]
    if unknown:
        raise InputError(f"unknown {what}{'s' if len(unknown) > 1 else ''}: {', '.join(unknown)} "
                         f"(valid: {', '.join(valid)})")
    resolved = tuple(dict.fromkeys(by_lower[name.lower()] for name in names))
    return resolved


def scene_and_people(args) -> tuple[tuple[str, ...], tuple[str, ...], str]:
    """(scene, users, speaker) from the chat arguments; InputError for anything unknown."""
    from grounding.catalog import load_catalog

    catalog = load_catalog()
    items, categories = _split(getattr(args, "items", None)), _split(getattr(args, "categories", None))
    if getattr(args, "items", None) is not None and not items:
        raise InputError(f"--items is empty (valid: {', '.join(catalog.names)})")
    if getattr(args, "categories", None) is not None and not categories:
        raise InputError(f"--categories is empty (valid: {', '.join(catalog.categories)})")
    scene: tuple[str, ...] = ()
    if categories:
        scene = catalog.scene_of(_resolve(categories, catalog.categories, "category"))
    if items:
        scene = tuple(dict.fromkeys(scene + _resolve(items, catalog.names, "item")))
    if not scene:
        scene = catalog.scene_of(DEFAULT_CATEGORIES)

    raw_users = getattr(args, "users", None)
    users = _split(raw_users) if raw_users is not None else ["host", "Furong"]
    if not users:
        raise InputError("--users is empty (e.g. --users host,Furong)")
    bad = [u for u in users if not u.replace("-", "").replace("_", "").isalnum()]
    if bad:
        raise InputError(f"bad user name(s): {', '.join(bad)} (one word each, e.g. host,Furong)")
    lowered = [u.lower() for u in users]
    if len(set(lowered)) != len(lowered):
        raise InputError(f"--users has a name twice: {', '.join(users)}")
    speaker = getattr(args, "speaker", None) or users[0]
    if speaker.lower() not in lowered:
        raise InputError(f"unknown user: {speaker} (valid: {', '.join(users)})")
    speaker = users[lowered.index(speaker.lower())]
    return scene, tuple(users), speaker


# -- output ---------------------------------------------------------------------------------------
def _console() -> Console:
    """A console on a private copy of stdout: the simulator moves fd 1 to stderr while it runs
    (mplib prints from C++), and the chat's own lines must still reach stdout."""
    try:
        fd = os.dup(sys.stdout.fileno())
        encoding = getattr(sys.stdout, "encoding", None) or "utf-8"
        stream = open(fd, "w", encoding=encoding, errors="replace", buffering=1, closefd=True)
    except (AttributeError, OSError, ValueError, io.UnsupportedOperation):
        stream = sys.stdout  # e.g. under pytest's capture: no real file descriptor
    console = Console(file=stream, highlight=False)
    console.soft_wrap = not console.is_terminal  # piped: one line per reply, easy to grep
    return console


def printable(text: str, limit: int | None = None) -> str:
    """Text safe to show: control characters as �, at most `limit` characters."""
    head = text[:limit] if limit else text
    clean = "".join(ch if ch == "\t" or unicodedata.category(ch)[0] != "C" else "\N{REPLACEMENT CHARACTER}"
                    for ch in head)
    if limit and len(text) > limit:
        clean += f"… ({len(text):,} characters)"
    return clean


def scene_table(scene: tuple[str, ...]) -> Table:
    from grounding.catalog import load_catalog

    catalog = load_catalog()
    table = Table(title=f"on the table ({len(scene)} objects)")
    for column in ("object", "category", "colour"):
        table.add_column(column)
    for name in scene:
        item = catalog.item(name)
        table.add_row(name, item.category, item.colour)
    return table


def world_lines(world, users: tuple[str, ...]) -> list[str]:
    """What is in the gripper and what each person has received (the session's world)."""
    lines = [f"in the gripper: {world.held or 'nothing'}"]
    for user in users:
        got = world.received(user)
        lines.append(f"{user} has: {', '.join(got) if got else 'nothing yet'}")
    return lines


def why_table(ranking) -> Table:
    table = Table(title="why: the last ranking")
    for column, justify in (("#", "right"), ("object", "left"), ("score", "right"),
                            ("probability", "right")):
        table.add_column(column, justify=justify)
    for i, (name, score, p) in enumerate(zip(ranking.items, ranking.scores, ranking.probabilities), 1):
        table.add_row(str(i), name, f"{score:.3f}", f"{p:.3f}")
    return table


def users_line(users: tuple[str, ...], speaker: str) -> str:
    return "at the table: " + ", ".join(f"{u} (typing)" if u == speaker else u for u in users)


def status_line(session) -> str:
    requests = len(session.rrs)
    mrr = f"{session.mrr:.3f}" if session.mrr is not None else "-"
    open_request = " · a question is open" if session.request and session.request.offered else ""
    return f"session MRR {mrr} · {requests} request{'s' if requests != 1 else ''} · " \
           f"{session.turns} turn{'s' if session.turns != 1 else ''}{open_request}"


# -- the chat -------------------------------------------------------------------------------------
class Chat:
    voice = None  # an agent.cli.voice.Voice that speaks each reply (chat --voice / --audio-out)

    def __init__(self, console: Console, manager, log, robot_kind: str, robot=None):
        self.console = console
        self.manager = manager
        self.log = log
        self.robot_kind = robot_kind
        self.robot = robot  # the SimRobot to close at the end, if any
        self.gesture = None  # a pointing ray for the next utterance (/point)
        self.rng = np.random.default_rng(0)  # the pointing noise, seeded

    @property
    def session(self):
        return self.manager.session

    def say(self, text: str, style: str = "bold cyan") -> None:
        self.console.print(f"[{style}]robot:[/] {escape(printable(text))}")
        if self.voice is not None:
            self.voice.speak(text)

    def note(self, text: str) -> None:
        self.console.print(f"[dim]{escape(text)}[/dim]")

    def _log(self, write, *args) -> None:
        try:
            write(*args)
        except Exception:  # noqa: BLE001 - a full disk must not end the chat
            pass

    def command(self, line: str) -> bool:
        """A slash command; False means quit."""
        name = line.split()[0].lower() if line.split() else "/"
        if name in {"/quit", "/exit", "/q"}:
            return False
        if name == "/why":
            ranking = self.session.last_ranking
            if ranking is None or not ranking.items:
                self.note("no ranking yet: ask for something first")
            else:
                self.console.print(why_table(ranking))
        elif name == "/scene":
            self.console.print(scene_table(self.session.world.table))
            for line in world_lines(self.session.world, self.session.users):
                self.note(line)
        elif name == "/users":
            self.note(users_line(self.session.users, self.session.speaker))
        elif name == "/reset":
            had = self.session.request is not None
            self.manager.reset()
            self.say("OK, I forgot that request. What would you like?" if had
                     else "Nothing was open. What would you like?")
        elif name == "/point":
            self.point(line.split()[1:])
        elif name == "/forget":
            self.forget(line.split()[1:])
        elif name == "/add" and self.robot is not None:
            self.note("/add works in a text chat (--no-sim); for the simulation, start it with --catalog FILE.yaml")
        elif name == "/add":
            from agent.learning.user_catalog import add_to_table
            self.manager, said = add_to_table(self.manager, line.split()[1:])
            self.note(said)
        elif name == "/remove":
            from agent.learning.user_catalog import remove_from_table
            self.note(remove_from_table(self.manager, line.split()[1:]))
        elif name in {"/help", "/?"}:
            self.console.print(escape(HELP))
        else:
            self.note(f"unknown command {printable(name, 40)}: try /help")
        self._log(self.log.append_command, name)
        return True

    def forget(self, words: list[str]) -> None:
        """/forget or /forget NAME: clear a person's memory (the speaker's by default)."""
        memory = self.session.memory
        if memory is None:
            self.note("memory is off in this chat (--no-memory): nothing is kept")
            return
        person = " ".join(words) or self.session.speaker
        forgotten = memory.forget(person)
        self.note(f"forgot what {printable(person, 40)} meant before ({forgotten} "
                  f"event{'s' if forgotten != 1 else ''})")

    def point(self, words: list[str]) -> None:
        """/point ITEM or /point X Y: the speaker points there, with a few degrees of noise."""
        from agent.dialogue.world_view import table_error
        from grounding.view import GestureSpec

        if not words:
            self.note("usage: /point ITEM, or /point X Y for a spot on the table in metres (see /scene)")
            return
        try:
            x, y = (float(w) for w in words)
        except ValueError:
            by_lower = {name.lower(): name for name in self.session.scene}
            item = by_lower.get(" ".join(words).lower())
            if item is None:
                self.note(f"there is no {printable(' '.join(words), 40)} on the table (see /scene)")
                return
            spec = GestureSpec(point_at=item, noise_deg=POINT_NOISE_DEG)
        else:
            problem = table_error(x, y)
            if problem:
                self.note(f"can't point there: {problem}")
                return
            spec = GestureSpec(point_to=(x, y), noise_deg=POINT_NOISE_DEG)
        view = self.manager.look()
        if view is None:
            self.note("can't point: the objects could not be laid out on the table")
            return
        try:
            self.gesture = view.point(self.session.speaker, spec, self.rng)
        except ValueError as exc:  # the item is not where the camera can see it
            self.note(str(exc))
            return
        spot = self.gesture.table_spot()
        where = f", the ray meets the table at ({spot[0]:.2f}, {spot[1]:.2f})" if spot else ""
        self.note(f"{self.session.speaker} is {spec.describe()}{where}; say what you want")
        if self.robot is not None:
            snapshot = self.robot.show_pointing(self.gesture)
            if snapshot:
                self.console.print(f"  snapshot: {escape(snapshot)}")

    def utterance(self, text: str) -> None:
        gesture, self.gesture = self.gesture, None  # a gesture goes with one utterance
        try:
            if self.console.is_terminal and self.robot_kind == "sim":
                with self.console.status("thinking...", spinner="dots"):
                    turn = self.manager.turn(text, gesture)
            else:
                turn = self.manager.turn(text, gesture)
        except Exception as exc:  # noqa: BLE001 - one bad turn never ends the chat
            self.failed(text, exc)
            return
        finally:
            if gesture is not None and self.robot is not None:
                self.robot.show_pointing(None)  # the arm comes down
        self.show(turn)

    def failed(self, text: str, exc: Exception) -> None:
        try:
            self.say("Sorry, something went wrong on my side with that; please try again.",
                     style="bold red")
        except Exception:  # noqa: BLE001
            pass
        self._log(self.log.append_error, text, exc)

    def show(self, turn) -> None:
        from agent.dialogue.decision import Action

        self.say(turn.reply)
        outcome = turn.outcome
        if turn.decision.action is Action.HAND_OVER and outcome is not None:
            mark = "[green]done[/]" if outcome.success else "[red]failed[/]"
            self.console.print(f"  {mark} {escape(turn.decision.command or '')}: "
                               f"{escape(printable(outcome.detail))}")
            if outcome.snapshot:
                self.console.print(f"  snapshot: {escape(outcome.snapshot)}")
        self.note(status_line(self.session))

    def goodbye(self) -> None:
        session = self.session
        requests = len(session.rrs)
        mrr = f"{session.mrr:.3f}" if session.mrr is not None else "-"
        self._log(self.log.append_end, session.turns, requests, session.mrr)
        self.say(f"Goodbye. Session MRR {mrr} over {requests} request{'s' if requests != 1 else ''}.")
        self.console.print(f"session log: {escape(str(self.log.path))}")


def _read_line(interactive: bool) -> str:
    """The next line of input, without its newline; EOFError at the end."""
    if interactive:
        return input("you> ")
    line = sys.stdin.readline()
    if not line:
        raise EOFError
    return line.rstrip("\r\n")


def _build(args, console: Console, scene, users, speaker, sessions):
    """(learned parameters, robot, robot kind, memory, notices): loads everything before the first prompt."""
    from agent.learning.artefacts import trained

    notices: list[str] = []
    memory = None
    if not getattr(args, "no_memory", False):
        from agent.dialogue.memory import MEMORY_FILE, Memory
        memory = Memory.open(sessions.parent / MEMORY_FILE)  # beside the session logs; unreadable: moved aside
        if memory.notice:
            notices.append(memory.notice)
    robot, kind = None, "text"
    if not getattr(args, "no_sim", False):
        from agent.robots.simulated import SimRobot, SimUnavailable
        try:
            robot, kind = SimRobot(scene, users, background=True), "sim"
        except SimUnavailable as exc:
            notices.append(f"{exc}; text only")
    learned = trained()
    # spaCy, the CRF and MiniLM load on first use: do that now, on a scratch session
    try:
        learned.manager(scene, users, speaker).turn("I would like something to drink")
    except Exception:  # noqa: BLE001 - only a warm-up; the first real turn reports any problem
        pass
    if robot is not None:
        from agent.robots.simulated import SimUnavailable
        try:
            robot.wait_ready()
            if robot.notice:
                notices.append(robot.notice)
        except SimUnavailable as exc:
            notices.append(f"{exc}; text only")
            robot.close()
            robot, kind = None, "text"
    return learned, robot, kind, memory, notices


def run_chat(args) -> int:
    scene, users, speaker = scene_and_people(args)  # InputError -> one line, exit 2 (cli.main)
    from agent.dialogue.session_log import writable_sessions_dir
    try:  # checked before anything loads
        sessions = writable_sessions_dir(getattr(args, "sessions", None))
    except ValueError as error:
        raise InputError(str(error)) from None
    console = _console()
    from agent.cli.voice import open_voice
    voice = open_voice(args, console, users, scene)  # None when typing; InputError -> one line, exit 2
    listening = voice is not None and voice.listening
    interactive = sys.stdin.isatty() and not listening
    if interactive:
        try:
            import readline  # noqa: F401 - line editing and history for input()
        except ImportError:
            pass
    try:
        sys.stdin.reconfigure(errors="replace")  # binary garbage on stdin is just bad words
    except (AttributeError, ValueError):
        pass

    started = time.perf_counter()
    # Models (and the simulator) load in the background while the person reads the scene and
    # types; the first line waits for them only if it comes sooner.
    loader = ThreadPoolExecutor(max_workers=1, thread_name_prefix="handover-load")
    pending = loader.submit(_build, args, console, scene, users, speaker, sessions)
    loader.shutdown(wait=False)
    console.print(scene_table(scene))
    other = f" for {users[-1]}" if len(users) > 1 else ""
    greeting = (f'Hello {speaker}! Tell me what you need, e.g. "I am thirsty" or "something to '
                f'read{other}", and answer my questions with yes or no. /help for commands.')
    console.print(f"[bold cyan]robot:[/] {escape(greeting)}")
    chat: Chat | None = None

    def ready() -> Chat:
        nonlocal chat
        if chat is not None:
            return chat
        if console.is_terminal and not pending.done():
            label = "loading... (language models" + ("" if getattr(args, "no_sim", False) else ", simulation") + ")"
            with console.status(label, spinner="dots"):
                learned, robot, kind, memory, notices = pending.result()
        else:
            learned, robot, kind, memory, notices = pending.result()
        loaded_s = time.perf_counter() - started
        from agent.dialogue.session_log import Header, SessionLog
        log = SessionLog(sessions,
                         Header(tuple(scene), tuple(users), speaker, kind, bool(robot and robot.rendering)))
        look = None
        if robot is not None:  # point into what the robot's camera sees
            from agent.dialogue.world_view import perceived_view
            look = lambda: perceived_view(robot.perceive(), users)  # noqa: E731
        manager = learned.manager(scene, users, speaker, robot=robot, log=log, look=look, memory=memory)
        if robot is not None and robot.rendering:
            robot.snapshot_dir = log.path.parent / f"{log.id}-snapshots"
        chat = Chat(console, manager, log, kind, robot)
        chat.voice = voice
        for notice in notices:
            console.print(f"[yellow]{escape(notice)}[/yellow]")
        chat.note(users_line(users, speaker) + f" · robot: {'simulated Panda' if kind == 'sim' else 'text only'}"
                  f" · ready in {loaded_s:.1f} s")
        return chat

    try:
        while True:
            try:
                line = voice.listen() if listening else _read_line(interactive)
            except EOFError:
                if interactive:
                    console.print()
                break
            except KeyboardInterrupt:
                console.print()
                break
            if not interactive:
                shown = printable(line, ECHO_CHARS)
                console.print(f"[bold]you>[/] {escape(shown)}")
            if listening:  # read back what was heard, as Kulecki et al.'s operators heard it
                ready().say(f"I heard: {line}" if line.strip() else "I heard nothing; please say that again.")
                if not line.strip():
                    continue
            stripped = line.strip()
            try:
                if stripped.startswith("/"):
                    if not ready().command(stripped):
                        break
                    continue
                ready().utterance(line)
            except KeyboardInterrupt:
                console.print()
                break
            except Exception as exc:  # noqa: BLE001 - e.g. a console that cannot show a reply
                ready().failed(line, exc)
    finally:
        done = ready()
        done.goodbye()
        done.log.close()
        if done.session.memory is not None:
            done.session.memory.close()
        if done.robot is not None:
            done.robot.close()
        console.file.flush()
    return 0
