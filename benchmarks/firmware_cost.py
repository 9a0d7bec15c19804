"""The app's cost inside the real crazyflie-firmware: flash, static RAM, the app task's stack.

Two builds of the firmware tree ``CRAZYFLIE_BASE`` (outside the working tree,
under build/firmware-bench/, so later runs only recompile what changed):

- *stock*: the firmware alone, configured as app-config configures it (Kalman
  estimator, PID controller), without the app;
- *app*: the app built as firmware/app_phasebal/README.md says, from a copy of
  firmware/app_phasebal and protocol/, with ``-fstack-usage
  -fcallgraph-info=su`` for every file of the firmware: each function's frame
  and its callees.

Flash is text + data (what the image holds), static RAM data + bss (SRAM) and
ccmbss (CCM), as the firmware's tools/make/size.py counts them. The app
task's worst-case stack is the
deepest call chain from ``appMain`` (frames summed; firmware callees included),
plus what an exception and a context switch push on a task's stack on the
Cortex-M4F (26 words, the hardware frame with FPU state, and 25 words saved by
FreeRTOS's PendSV: 204 B), against CONFIG_APP_STACKSIZE of app-config (words).
Calls through function pointers cannot be followed statically; they are listed.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
APP = ROOT / "firmware" / "app_phasebal"
WORK = ROOT / "build" / "firmware-bench"
#: Bytes a task stack must hold beyond its calls on the M4F: the exception frame with FPU
#: context (26 words) and FreeRTOS's saved r4-r11, lr, s16-s31 (25 words).
CONTEXT_BYTES = (26 + 25) * 4


def _run(cmd: list[str], cwd: Path, log: Path) -> None:
    with log.open("a") as out:
        out.write(f"$ {' '.join(cmd)}\n")
        out.flush()
        proc = subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT,
                              stdin=subprocess.DEVNULL)
    if proc.returncode != 0:
        raise SystemExit(f"firmware build failed ({' '.join(cmd)}): see {log}")


def _app_config() -> tuple[list[str], int]:
    lines = [ln for ln in (APP / "app-config").read_text().splitlines() if ln.strip()]
    words = next(int(ln.split("=")[1]) for ln in lines if ln.startswith("CONFIG_APP_STACKSIZE="))
    return lines, words


def build_stock(base: Path, jobs: int = 2) -> Path:
    """The firmware without the app, configured like app-config; returns cf2.elf."""
    out = WORK / "stock"
    out.mkdir(parents=True, exist_ok=True)
    log = WORK / "stock.log"
    log.write_text("")
    lines, _ = _app_config()
    fragment = out / "stock-config"
    fragment.write_text("\n".join(ln for ln in lines if "CONFIG_APP_" not in ln) + "\n")
    if not (out / ".config").exists():
        _run(["make", "-C", str(base), f"KBUILD_OUTPUT={out}", "alldefconfig"], ROOT, log)
    _run([str(base / "scripts/kconfig/merge_config.sh"), "-O", str(out), "-m",
          str(out / ".config"), str(fragment)], ROOT, log)
    _run(["make", "-C", str(base), f"KBUILD_OUTPUT={out}", "oldconfig"], ROOT, log)
    _run(["make", "-C", str(base), f"KBUILD_OUTPUT={out}", f"-j{jobs}"], ROOT, log)
    return out / "cf2.elf"


def build_app(base: Path, jobs: int = 2) -> Path:
    """The firmware with the app (a copy of the app's sources), every file with call graphs."""
    tree = WORK / "app"
    for part in ("firmware/app_phasebal/src", "protocol"):
        src, dst = ROOT / part, tree / part
        dst.mkdir(parents=True, exist_ok=True)
        for f in src.rglob("*"):
            if f.is_file() and f.suffix in (".c", ".h", "") and "build" not in f.parts:
                if f.suffix == "" and f.name != "Kbuild":
                    continue
                target = dst / f.relative_to(src)
                target.parent.mkdir(parents=True, exist_ok=True)
                if not target.exists() or target.read_bytes() != f.read_bytes():
                    shutil.copy2(f, target)
    for name in ("Makefile", "Kbuild", "app-config"):
        shutil.copy2(APP / name, tree / "firmware/app_phasebal" / name)
    log = WORK / "app.log"
    log.write_text("")
    _run(["make", "-C", str(tree / "firmware/app_phasebal"), f"CRAZYFLIE_BASE={base}",
          "EXTRA_CFLAGS=-fstack-usage -fcallgraph-info=su", f"-j{jobs}"], ROOT, log)
    return tree / "firmware/app_phasebal/build/cf2.elf"


def sizes(elf: Path, base: Path) -> dict[str, int]:
    """flash (text + data), ram (data + bss), ccm (ccmbss) of an image, bytes.

    The firmware's own accounting: tools/make/size.py, the last lines of its build.
    """
    out = subprocess.run(["python3", str(base / "tools/make/size.py"), "arm-none-eabi-size",
                          str(elf), "1008", "128", "64"], capture_output=True, text=True,
                         check=True).stdout
    found = dict(re.findall(r"^(Flash|RAM|CCM)\s*\|\s*(\d+)/", out, re.M))
    if set(found) != {"Flash", "RAM", "CCM"}:
        raise SystemExit(f"unexpected output of the firmware's size.py:\n{out}")
    return {"flash": int(found["Flash"]), "ram": int(found["RAM"]), "ccm": int(found["CCM"])}


def call_graph(roots: list[Path]) -> tuple[dict[str, int], dict[str, set[str]], set[str]]:
    """Frames (bytes), callees and dynamic-frame functions from every .ci file under ``roots``."""
    node = re.compile(r'node: \{ title: "([^"]+)" label: "([^"\\]+)\\n([^"]*)"')
    edge = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
    frames: dict[str, int] = {}
    calls: dict[str, set[str]] = {}
    dynamic: set[str] = set()
    for root in roots:
        for ci in root.rglob("*.ci"):
            text = ci.read_text(errors="replace")
            for m in node.finditer(text):
                size = re.search(r"(\d+) bytes \((\w+)", m.group(3))
                if size:
                    frames[m.group(1)] = int(size.group(1))
                    if size.group(2) != "static":
                        dynamic.add(m.group(1))
            for m in edge.finditer(text):
                calls.setdefault(m.group(1), set()).add(m.group(2))
    return frames, calls, dynamic


def worst_path(start: str, frames: dict[str, int], calls: dict[str, set[str]]
               ) -> tuple[int, list[str], set[str], set[str]]:
    """Deepest chain from ``start``: (bytes, path, unknown callees, recursive functions)."""
    memo: dict[str, tuple[int, list[str]]] = {}
    unknown: set[str] = set()
    recursive: set[str] = set()
    active: set[str] = set()

    def visit(f: str) -> tuple[int, list[str]]:
        if f in memo:
            return memo[f]
        if f in active:
            recursive.add(f)
            return 0, [f]
        if f not in frames:
            unknown.add(f)
            return 0, [f]
        active.add(f)
        best = (0, [])
        for callee in sorted(calls.get(f, ())):
            best = max(best, visit(callee), key=lambda b: b[0])
        active.discard(f)
        memo[f] = (frames[f] + best[0], [f, *best[1]])
        return memo[f]

    total, path = visit(start)
    return total, path, unknown, recursive


def measure(base: Path, jobs: int = 2) -> dict:
    """Build both images and return the figures (results.json form)."""
    stock_elf = build_stock(base, jobs)
    app_elf = build_app(base, jobs)
    stock, app = sizes(stock_elf, base), sizes(app_elf, base)
    frames, calls, dynamic = call_graph([app_elf.parent, WORK / "app/firmware/app_phasebal/src"])
    total, path, unknown, recursive = worst_path("appMain", frames, calls)
    _, words = _app_config()
    short = [p.rsplit(":", 1)[-1] for p in path]
    return {
        "firmware": str(base),
        "cf2_bin_bytes": (app_elf.parent / "cf2.bin").stat().st_size,
        "stock_cf2_bin_bytes": (stock_elf.parent / "cf2.bin").stat().st_size,
        "flash_bytes": {"stock": stock["flash"], "app": app["flash"],
                        "delta": app["flash"] - stock["flash"]},
        "ram_bytes": {"stock": stock["ram"], "app": app["ram"],
                      "delta": app["ram"] - stock["ram"]},
        "ccm_bytes": {"stock": stock["ccm"], "app": app["ccm"],
                      "delta": app["ccm"] - stock["ccm"]},
        "app_stack": {
            "worst_call_chain_bytes": total,
            "context_bytes": CONTEXT_BYTES,
            "worst_case_bytes": total + CONTEXT_BYTES,
            "configured_bytes": 4 * words,
            "configured_words": words,
            "within": total + CONTEXT_BYTES <= 4 * words,
            "path": short,
            "path_frames": [frames.get(p, 0) for p in path],
            "unknown_frames": sorted(u.rsplit(":", 1)[-1] for u in unknown
                                     if u != "__indirect_call"),
            "indirect_calls_on_path": "__indirect_call" in path,
            "indirect_calls_reachable": "__indirect_call" in unknown,
            "recursive": sorted(recursive),
            "dynamic_frames": sorted(d for d in dynamic if d in {p for p in path}),
        },
    }


def table(r: dict) -> str:
    """The section of docs/BENCHMARKS.md."""
    f, ram, ccm, s = r["flash_bytes"], r["ram_bytes"], r["ccm_bytes"], r["app_stack"]
    chain = " -> ".join(f"{n} ({b})" for n, b in zip(s["path"], s["path_frames"], strict=True))
    lines = [
        "### The app inside crazyflie-firmware 2026.08 (the firmware's size.py, -Os)",
        "",
        "| image | cf2.bin | flash (text + data) | SRAM (data + bss) | CCM |",
        "|---|---:|---:|---:|---:|",
        f"| stock (app-config's estimator and controller, no app) | "
        f"{r['stock_cf2_bin_bytes']:,} | {f['stock']:,} | {ram['stock']:,} | {ccm['stock']:,} |",
        f"| with app_phasebal | {r['cf2_bin_bytes']:,} | {f['app']:,} | {ram['app']:,} | "
        f"{ccm['app']:,} |",
        f"| **the app's cost** | | **{f['delta']:+,}** | **{ram['delta']:+,}** | "
        f"{ccm['delta']:+,} |",
        "",
        f"App task stack (-fstack-usage, call graph from appMain): deepest chain "
        f"**{s['worst_call_chain_bytes']:,} B** + {s['context_bytes']} B exception and "
        f"context-switch frame = **{s['worst_case_bytes']:,} B** of the configured "
        f"{s['configured_bytes']:,} B ({s['configured_words']} words, app-config): "
        f"{'within' if s['within'] else 'OVER'}.",
        "",
        f"Deepest chain (frame bytes): {chain}.",
    ]
    if s["unknown_frames"]:
        lines += ["", "Callees without a frame in the call graph (newlib/libgcc, counted as 0): "
                  + ", ".join(s["unknown_frames"]) + "."]
    if s["indirect_calls_reachable"]:
        lines += ["", "Calls through function pointers are reachable from appMain (firmware "
                  "code: console, queues, drivers) and are not followed; "
                  + ("one is on the deepest chain." if s["indirect_calls_on_path"] else
                     "none is on the deepest chain.")]
    if s["recursive"]:
        lines += ["", "Recursion reached (not followed): " + ", ".join(s["recursive"]) + "."]
    return "\n".join(lines) + "\n"
