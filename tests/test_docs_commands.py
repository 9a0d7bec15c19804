"""Every command README.md and docs/ show runs as written, on a copy of the repository.

The commands are read from the markdown itself (indented and fenced code blocks, and
inline code spans that start with a command), so a doc change that breaks one fails
here. Each command must match a rule of :data:`RULES`; a new kind of command needs a new
rule. Where a command names hardware (a Crazyradio swarm file, a QTM host), it runs
against the virtual drones that the README's own ``phasebal sitl serve`` starts. Synopses
(with placeholders such as ``MISSION.toml`` or ``[--out DIR]``) and prose mentions are
checked against the command's ``--help``: every option they name must exist.

The set-up commands themselves (``pip install .``, ``bash tests/run``) and the test
commands are what CI runs to get here, so they are not run again.
"""

from __future__ import annotations

import hashlib
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import phasebal
import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]

#: What starts a command (a block line or an inline span).
_COMMAND = re.compile(r"^(phasebal|pip|bash|make|python3?|PYTHONPATH=\S+|tools/\S+|"
                      r"benchmarks/run)(\s|$)")
#: Placeholders of a synopsis: MISSION.toml, RUN_DIR, DIR, [--out DIR], URI ...
_PLACEHOLDER = re.compile(r"\[|\.\.\.|(?<![\w/.=-])[A-Z][A-Z_]{2,}(\.toml)?\b(?!=)")
#: Hardware the README names, and the virtual stand-in the test uses for it.
HARDWARE = {"crazyflies.yaml": "sitl-crazyflies.yaml", "qtm:192.168.1.10": "qtm:127.0.0.1"}


@dataclass(frozen=True)
class Command:
    """A command as the markdown shows it: text, file, line, block or inline."""

    text: str
    doc: str
    line: int
    inline: bool

    def __str__(self) -> str:
        return f"{self.doc}:{self.line}: {self.text}"


def _strip_comment(line: str) -> str:
    return re.sub(r"\s+#\s.*$", "", line).rstrip()


def documented_commands(path: Path) -> list[Command]:
    """The commands of one markdown file, in file order."""
    text = path.read_text(encoding="utf-8")
    name = str(path.relative_to(ROOT))
    commands: list[Command] = []
    lines = text.splitlines()
    prose: list[tuple[int, str]] = []  # (line number, text) of the lines outside code
    fenced = False
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.lstrip().startswith("```"):
            fenced = not fenced
            i += 1
            continue
        indented = line.startswith("    ") and (i == 0 or not lines[i - 1].strip()
                                                or lines[i - 1].startswith("    "))
        body = line[4:] if indented and not fenced else line if fenced else None
        if body is not None and _COMMAND.match(body):
            start = i
            joined = _strip_comment(body)
            # A synopsis continues on lines indented further than the command.
            while i + 1 < len(lines) and re.match(r"^ {6,}\S", lines[i + 1]) \
                    and not _COMMAND.match(lines[i + 1].strip()):
                i += 1
                joined += " " + _strip_comment(lines[i].strip())
            commands.append(Command(joined, name, start + 1, inline=False))
        elif body is None:
            prose.append((i + 1, line))
        i += 1
    # Inline spans may wrap across lines: find them in each paragraph joined by spaces.
    joined, starts = "", []
    for number, line in prose:
        starts.append((len(joined), number))
        joined += line + " "
    for match in re.finditer(r"`([^`]+)`", joined):
        span = " ".join(match.group(1).split())
        if _COMMAND.match(span):
            number = max(n for offset, n in starts if offset <= match.start())
            commands.append(Command(span, name, number, inline=True))
    return sorted(commands, key=lambda c: c.line)


# --- rules ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class Rule:
    """How the test treats the commands matching ``pattern``.

    ``kind``: ``run`` (exit ``code``; ``needs`` a line in its output), ``serve`` (a server
    left running for the commands after it, stopped at the end), ``help`` (every option it
    names is in the command's --help), ``skip`` (``why`` says where it is covered).
    """

    pattern: str
    kind: str
    why: str = ""
    code: int = 0
    needs: str = ""
    timeout_s: float = 300.0
    #: A set-up prefix the command carries (``pip install . && ``): CI did it, not run again.
    setup_prefix: str = ""
    #: Every line the command prints is in its doc (a table the doc says it regenerates).
    output_in_doc: bool = False


RULES = [
    Rule(r"^pip install \. && phasebal demo$", "run", needs="Demo report: ",
         setup_prefix="pip install . && "),
    Rule(r"^pip install", "skip", "the set-up command: CI installs the package so"),
    Rule(r"^pip download --no-binary :all: --no-deps cflib==0\.1\.34$", "skip",
         "tests/sitl/test_cflib_examples.py fetches cflib's source package with this command"),
    Rule(r"^bash tests/run", "skip", "the set-up and test command: CI runs it to get here"),
    Rule(r"python3? -m pytest", "skip", "a part of the test suite, which CI runs"),
    Rule(r"^make -C firmware/app_phasebal CRAZYFLIE_BASE=", "skip",
         "tests/firmware/test_firmware_build.py runs this build against the real firmware"),
    Rule(r"^make cload$", "skip", "flashes over a Crazyradio: no virtual counterpart"),
    Rule(r"^phasebal sitl serve \S+ --write-swarm \S+$", "serve", needs="serving"),
    Rule(r"^phasebal flash( |$)", "run", code=2,
         needs="error: "),  # no cf2.bin in a fresh clone, and virtual drones have no bootloader
    Rule(r"^phasebal report RUN_DIR$", "run", needs="Report written to "),
    Rule(r"^python3? -c \"from phasebal.mission import reference_markdown", "run",
         needs="### `[curve]`"),
    Rule(r"^phasebal (sim|fly|demo|--version)\b(?!.*[\[A-Z])", "run"),
    Rule(r"^(python3? tools/arm_check\.py|make -C firmware/app_phasebal arm-check)$", "run"),
    Rule(r"^tools/dev_build\.sh$", "run"),
    Rule(r"^(PYTHONPATH=ground )?benchmarks/run( --update-doc)?$", "run",
         needs="instructions"),
    Rule(r"^PYTHONPATH=ground python3 benchmarks/swarm_balance\.py$", "run", needs="| 50 |",
         timeout_s=900.0, output_in_doc=True),
    Rule(r"^phasebal ", "help"),
]

#: Inline spans that are commands to run; every other inline span is a mention (help check).
RUN_INLINE = (r"^phasebal --version$", r"^phasebal sim --paper circle --out \S+$",
              r"^python3? tools/arm_check\.py$", r"^benchmarks/run$", r"^tools/dev_build\.sh$",
              r"^python3? -c ", r"^phasebal report RUN_DIR$", r"^make cload$",
              r"^PYTHONPATH=ground python3? -m pytest", r"^PYTHONPATH=ground python3 benchmarks/",
              r"^pip download ")


def rule_of(command: Command) -> Rule:
    text = command.text
    if command.inline and not any(re.search(p, text) for p in RUN_INLINE):
        if text == "phasebal" or text.startswith("phasebal "):
            return Rule("", "help")
        if " " not in text:
            return Rule("", "skip", "a path named in prose (tools/..., benchmarks/...)")
        raise AssertionError(f"{command}: an inline command the test does not know; add it "
                             "to RUN_INLINE or RULES in tests/test_docs_commands.py")
    for rule in RULES:
        if re.search(rule.pattern, text):
            if rule.kind == "run" and _PLACEHOLDER.search(text) and "RUN_DIR" not in text:
                return Rule("", "help")
            return rule
    raise AssertionError(f"{command}: no rule in tests/test_docs_commands.py says how to "
                         "check this documented command")


def test_that_the_docs_show_the_commands_a_new_user_needs_and_each_has_a_rule():
    commands = [c for doc in DOCS for c in documented_commands(doc)]
    texts = {c.text for c in commands}
    for needed in ("pip install . && phasebal demo", "bash tests/run",
                   "phasebal sitl serve examples/circle_paper.toml --write-swarm "
                   "sitl-crazyflies.yaml",
                   "phasebal fly examples/circle_paper.toml --swarm sitl-crazyflies.yaml "
                   "--mocap qtm:127.0.0.1"):
        assert needed in texts, needed
    for command in commands:
        rule_of(command)  # raises for a command without a rule


# --- running them --------------------------------------------------------------------------


def _package_path() -> str:
    """The directory holding the phasebal under test (the worktree's ground/ or an install)."""
    return str(Path(phasebal.__file__).resolve().parents[1])


def _copy_repository(dest: Path) -> None:
    """Tracked and new (not ignored) files of the checkout: what a fresh clone holds."""
    listing = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], capture_output=True, check=True)
    for name in listing.stdout.decode().split("\0"):
        src = ROOT / name
        if name and src.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)


def _tracked_hashes(repo: Path) -> dict[str, str]:
    listing = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], capture_output=True,
                             check=True).stdout.decode().split("\0")
    return {n: hashlib.sha256((repo / n).read_bytes()).hexdigest() for n in listing
            if n and (repo / n).is_file()}


@dataclass
class Session:
    """The copy of the repository the commands run in, its environment and its servers."""

    repo: Path
    env: dict[str, str]
    servers: list[subprocess.Popen] = field(default_factory=list)
    last_run_dir: str | None = None
    done: set[str] = field(default_factory=set)
    #: Commands on virtual hardware waiting for the doc's server to start.
    waiting: list[tuple[Command, Rule]] = field(default_factory=list)

    def effective(self, text: str) -> tuple[str, bool]:
        """The command as run, and whether it uses the virtual drones' stand-ins."""
        virtual = False
        for real, stand_in in HARDWARE.items():
            text, count = re.subn(rf"(?<![\w-]){re.escape(real)}(?![\w.])", stand_in, text)
            virtual = virtual or count > 0
        if "RUN_DIR" in text:
            if self.last_run_dir is None:
                self.run(Command("phasebal sim --paper circle --out runs/for-report", "test",
                                 0, inline=False), Rule("", "run"))
            text = text.replace("RUN_DIR", self.last_run_dir)
        return text, virtual

    def run(self, command: Command, rule: Rule) -> None:
        text, virtual = self.effective(command.text.removeprefix(rule.setup_prefix))
        if virtual and not self.servers:
            self.waiting.append((command, rule))  # run once the doc's virtual drones serve
            return
        if text in self.done:
            return  # the same command already ran (README and docs/ repeat a few)
        self.done.add(text)
        if rule.kind == "serve":
            self.serve(command, text, rule)
            waiting, self.waiting = self.waiting, []
            for queued in waiting:
                self.run(*queued)
            return
        proc = subprocess.run(["bash", "-c", text], cwd=self.repo, env=self.env,
                              capture_output=True, text=True, timeout=rule.timeout_s)
        output = proc.stdout + proc.stderr
        assert proc.returncode == rule.code, f"{command} (ran: {text}) exit {proc.returncode}" \
                                             f"\n{output[-3000:]}"
        assert "Traceback" not in output, f"{command}\n{output[-3000:]}"
        assert rule.needs in output, f"{command}: no {rule.needs!r} in\n{output[-3000:]}"
        if rule.code == 2:
            errors = [line for line in output.splitlines() if line.startswith("error: ")]
            assert len(errors) == 1, f"{command}: a refusal is one error line\n{output}"
        if rule.output_in_doc:
            doc = (ROOT / command.doc).read_text(encoding="utf-8")
            stale = [line for line in proc.stdout.splitlines() if line and line not in doc]
            assert not stale, f"{command} prints lines its doc does not show: {stale}"
        out = re.search(r"--out (\S+)", text)
        if out and proc.returncode == 0:
            self.last_run_dir = out.group(1)

    def serve(self, command: Command, text: str, rule: Rule) -> None:
        proc = subprocess.Popen(["bash", "-c", f"exec {text}"], cwd=self.repo, env=self.env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.servers.append(proc)
        lines = []
        deadline = time.monotonic() + 60
        while not lines or rule.needs not in lines[-1]:
            line = proc.stdout.readline()
            assert line and time.monotonic() < deadline, \
                f"{command}: the server ended or hung: {lines} {proc.stderr.read()}"
            lines.append(line)

    def stop_servers(self) -> None:
        assert not self.waiting, f"{self.waiting[0][0]} names hardware, and the doc starts no " \
                                 "virtual drones for it (phasebal sitl serve)"
        for proc in self.servers:
            proc.send_signal(signal.SIGINT)  # Ctrl-C, as the README says
            try:
                code = proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
                raise
            rest = proc.stdout.read()
            assert code == 0 and "stopped" in rest, (code, rest, proc.stderr.read())
        self.servers.clear()


_HELP: dict[tuple[str, ...], str | None] = {}


def _help(sub: tuple[str, ...], env: dict[str, str]) -> str | None:
    """``phasebal SUB --help`` (once per command: the docs mention each many times)."""
    if sub not in _HELP:
        proc = subprocess.run([sys.executable, "-m", "phasebal", *sub, "--help"], env=env,
                              capture_output=True, text=True, timeout=60)
        _HELP[sub] = proc.stdout if proc.returncode == 0 else None
    return _HELP[sub]


def check_help(command: Command, env: dict[str, str]) -> None:
    """Every --option the synopsis or mention names is in its command's --help."""
    words = shlex.split(command.text.replace("[", " ").replace("]", " ").replace("|", " ")
                        .replace("(", " ").replace(")", " "))
    sub = []
    for word in words[1:]:
        if word.startswith("-") or not re.fullmatch(r"[a-z]+", word):
            break
        sub.append(word)
        if word != "sitl":
            break
    help_text = _help(tuple(sub), env)
    assert help_text is not None, f"{command}: phasebal {' '.join(sub)} --help failed"
    for word in words:
        for option in re.findall(r"^--[a-z][a-z-]*", word.split("=")[0]):
            for name in option.split("/"):
                assert name in help_text, f"{command}: {name} is not an option of " \
                                          f"phasebal {' '.join(sub)}"
        if "/" in word and word.startswith("--"):
            for name in word.split("/"):
                assert name in help_text, f"{command}: {name} is not an option"


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    base = tmp_path_factory.mktemp("docs")
    repo, bin_dir, temp = base / "repo", base / "bin", base / "tmp"
    for d in (repo, bin_dir, temp):
        d.mkdir()
    _copy_repository(repo)
    # `phasebal` is the package under test (the worktree's or the installed one).
    shim = bin_dir / "phasebal"
    shim.write_text(f'#!/bin/sh\nexec "{sys.executable}" -m phasebal "$@"\n')
    shim.chmod(0o755)
    env = dict(os.environ)
    env.update(PATH=f"{bin_dir}{os.pathsep}{env.get('PATH', '')}", PYTHONPATH=_package_path(),
               TMPDIR=str(temp), XDG_CACHE_HOME=str(base / "cache"), COLUMNS="100")
    env.pop("CRAZYFLIE_BASE", None)  # a fresh clone's user has not set it
    s = Session(repo, env)
    yield s
    for proc in s.servers:
        proc.kill()


def _docs_and_rules():
    for doc in DOCS:
        commands = documented_commands(doc)
        if commands:
            yield pytest.param(doc, id=str(doc.relative_to(ROOT)))


@pytest.mark.parametrize("doc", list(_docs_and_rules()))
def test_that_every_command_of_the_doc_runs_as_written(doc, session):
    before = _tracked_hashes(session.repo)
    demo_dirs = set((Path(session.env["TMPDIR"])).iterdir())
    try:
        for command in documented_commands(doc):
            rule = rule_of(command)
            if rule.kind == "skip":
                continue
            if rule.kind == "help":
                check_help(command, session.env)
                continue
            session.run(command, rule)
    finally:
        session.stop_servers()
    # Nothing tracked changes, except what a command is documented to rewrite.
    after = _tracked_hashes(session.repo)
    changed = sorted(n for n in before if before[n] != after.get(n))
    allowed = {"docs/BENCHMARKS.md", "benchmarks/results.json"} if any(
        "--update-doc" in c.text for c in documented_commands(doc)) else set()
    assert set(changed) <= allowed, f"{doc.name}'s commands changed tracked files {changed}"
    if doc.name == "README.md":
        check_demo_output(session, demo_dirs)


def check_demo_output(session: Session, before: set[Path]) -> None:
    """`phasebal demo` flew the circle through cflib and reported into a fresh temp folder."""
    import json

    new = set(Path(session.env["TMPDIR"]).iterdir()) - before
    demos = [d for d in new if d.name.startswith("phasebal-demo-20")]
    assert len(demos) == 1, new  # the demo wrote a fresh dated temporary folder ...
    assert not (session.repo / "phasebal-demo").exists()  # ... and nothing where it ran
    out = demos[0]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["parameters"]["curve"]["kind"] == "circle"
    assert summary["stack"] == "flight" and summary["flight"]["outcome"] == "completed"
    assert summary["max_e_over_delta"] < 1.0 and summary["max_gap_error_final"] < 0.1
    assert summary["t_balanced_s"] is not None and summary["clock"] == "flight"
    for name in ("metadata.json", "mocap.csv", "report.png", "figures.md"):
        assert (out / name).stat().st_size > 0, name
    assert json.loads((out / "run.json").read_text())["kind"] == "flight"
