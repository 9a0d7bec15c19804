"""The ground station's import graph runs one way: docs/ARCHITECTURE.md's layers, no cycles.

The layer table is read from docs/ARCHITECTURE.md (the one definition); every
import of every module counts, including imports inside functions and under
``TYPE_CHECKING``: a late import is still a dependency, only a hidden one.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "ground" / "phasebal"
DOC = ROOT / "docs" / "ARCHITECTURE.md"
APP_SRC = ROOT / "firmware" / "app_phasebal" / "src"
#: Generated code is not hand-written and imports only what mavgen gives it.
SKIP = ("phasebal.protocol.generated",)

#: Edges still to cut, each with what cuts it; the test fails once one is gone, so
#: that the exception goes with it.
PENDING: dict[tuple[str, str], str] = {}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def all_modules() -> dict[str, Path]:
    found = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}
    return {m: p for m, p in found.items() if not m.startswith(SKIP)}


def imports_of(module: str, path: Path, modules: set[str]) -> set[str]:
    """The phasebal modules ``module`` imports (at any depth of its code)."""
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                base_name = ".".join(base + ([node.module] if node.module else []))
            else:
                base_name = node.module or ""
            # `from . import plots` imports the module phasebal.plots, not the package.
            targets = [f"{base_name}.{a.name}" if f"{base_name}.{a.name}" in modules
                       else base_name for a in node.names]
        else:
            continue
        for target in targets:
            if target.startswith(SKIP):
                continue
            while target and target not in modules:  # a name inside a module: the module
                target = target.rpartition(".")[0]
            if target and target != module:
                out.add(target)
    return out


def layer_table() -> list[tuple[int, str, list[str]]]:
    """(layer number, layer name, module entries) from the doc's table, lowest first."""
    rows = []
    row = re.compile(r"^\|\s*(\d+)\s*\|\s*([^|]+?)\s*\|([^|]*)\|")
    for line in DOC.read_text(encoding="utf-8").splitlines():
        m = row.match(line)
        if m:
            rows.append((int(m.group(1)), m.group(2), re.findall(r"`([\w.]+)`", m.group(3))))
    assert rows, f"{DOC.name} has no layer table"
    assert [r[0] for r in rows] == list(range(1, len(rows) + 1)), "layers are numbered 1, 2, ..."
    return rows


def layer_of(module: str, table: list[tuple[int, str, list[str]]]) -> int | None:
    """The layer of the longest entry naming ``module`` or a package holding it.

    The entry ``phasebal`` is the package's own ``__init__`` only, so that a new
    module is never placed by accident.
    """
    best: tuple[int, int] | None = None
    for number, _, entries in table:
        for entry in entries:
            hit = module == entry or (entry != "phasebal" and module.startswith(entry + "."))
            if hit and (best is None or len(entry) > best[0]):
                best = (len(entry), number)
    return None if best is None else best[1]


def graph() -> dict[str, set[str]]:
    modules = all_modules()
    return {m: imports_of(m, p, set(modules)) for m, p in modules.items()}


def test_that_the_resolver_sees_late_relative_and_type_only_imports(tmp_path):
    source = tmp_path / "x.py"
    source.write_text(
        "from __future__ import annotations\n"
        "from typing import TYPE_CHECKING\n"
        "from .core import Law\n"
        "if TYPE_CHECKING:\n    from .mission import Mission\n"
        "def f():\n    from . import plots\n    import phasebal.flight.link\n")
    modules = {"phasebal.x", "phasebal.core", "phasebal.mission", "phasebal.plots",
               "phasebal.flight.link", "phasebal.flight", "phasebal"}
    found = imports_of("phasebal.x", source, modules)
    assert found == {"phasebal.core", "phasebal.mission", "phasebal.plots",
                     "phasebal.flight.link"}


def test_that_every_module_has_a_layer():
    table = layer_table()
    missing = [m for m in all_modules() if layer_of(m, table) is None]
    assert not missing, (f"add these modules to the layer table of docs/ARCHITECTURE.md: "
                         f"{missing}")


def test_that_no_module_imports_a_higher_layer():
    table = layer_table()
    names = {number: name for number, name, _ in table}
    upward = []
    for module, targets in graph().items():
        here = layer_of(module, table)
        for target in sorted(targets):
            there = layer_of(target, table)
            if here is not None and there is not None and there > here \
                    and (module, target) not in PENDING:
                upward.append(f"{module} (layer {here}, {names[here]}) imports {target} "
                              f"(layer {there}, {names[there]})")
    assert not upward, "imports against the layers of docs/ARCHITECTURE.md:\n" + "\n".join(upward)


def test_that_the_import_graph_has_no_cycle():
    edges = {m: {t for t in ts if (m, t) not in PENDING} for m, ts in graph().items()}
    cycles = []
    state: dict[str, int] = {}  # 1 on the path, 2 done
    path: list[str] = []

    def visit(node: str) -> None:
        state[node] = 1
        path.append(node)
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 1:
                cycles.append(" -> ".join(path[path.index(nxt):] + [nxt]))
            elif nxt not in state:
                visit(nxt)
        path.pop()
        state[node] = 2

    for node in sorted(edges):
        if node not in state:
            visit(node)
    assert not cycles, "import cycles:\n" + "\n".join(cycles)


def apart_table() -> list[tuple[str, str]]:
    """Pairs of packages that must not import each other, from the doc."""
    row = re.compile(r"^\|\s*`([\w.]+)`,\s*`([\w.]+)`\s*\|")
    pairs = [m.groups() for line in DOC.read_text(encoding="utf-8").splitlines()
             if (m := row.match(line))]
    assert pairs, "docs/ARCHITECTURE.md has no table of packages kept apart"
    return pairs


def test_that_the_packages_kept_apart_do_not_import_each_other():
    def inside(module: str, package: str) -> bool:
        return module == package or module.startswith(package + ".")

    crossing = []
    for a, b in apart_table():
        for module, targets in graph().items():
            for one, other in ((a, b), (b, a)):
                if inside(module, one):
                    crossing += [f"{module} imports {t}" for t in targets if inside(t, other)]
    assert not crossing, "\n".join(crossing)


def classes_named_twice(modules: dict[str, Path]) -> dict[str, list[str]]:
    """Class names defined more than once across ``modules`` (nested classes included)."""
    where: dict[str, list[str]] = {}
    for module, path in modules.items():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ClassDef):
                where.setdefault(node.name, []).append(module)
    return {name: places for name, places in where.items() if len(places) > 1}


def test_that_a_class_name_defined_in_two_modules_is_found(tmp_path):
    (tmp_path / "a.py").write_text("class Packet:\n    pass\nclass Beacon:\n    pass\n")
    (tmp_path / "b.py").write_text("def f():\n    class Packet:\n        pass\n")
    (tmp_path / "c.py").write_text("class Frame:\n    pass\n")
    modules = {p.stem: p for p in sorted(tmp_path.glob("*.py"))}
    assert classes_named_twice(modules) == {"Packet": ["a", "b"]}


def test_that_no_two_classes_of_the_ground_package_share_a_name():
    """A class name says what the thing is: one name, one thing (ARCHITECTURE.md: Names)."""
    twice = classes_named_twice(all_modules())
    assert not twice, f"rename one of each (docs/ARCHITECTURE.md, Names): {twice}"


def test_that_every_pending_edge_still_exists():
    edges = graph()
    gone = [f"{a} -> {b}" for a, b in PENDING if b not in edges.get(a, set())]
    assert not gone, f"remove from PENDING (the edge is cut): {gone}"


def include_table() -> dict[str, set[str] | None]:
    """Drone module -> the modules of ours it may include (None: anything), from the doc."""
    rows = {}
    row = re.compile(r"^\|\s*`(\w+)`\s*\|[^|]*\|([^|]*)\|")
    for line in DOC.read_text(encoding="utf-8").splitlines():
        m = row.match(line)
        if m:
            cell = m.group(2).strip()
            rows[m.group(1)] = None if cell == "anything" else set(re.findall(r"`(\w+)`", cell))
    return rows


def test_that_each_drone_module_includes_only_what_the_doc_allows():
    allowed = include_table()
    sources = sorted(APP_SRC.glob("*.[ch]"))
    unlisted = sorted({p.stem for p in sources} ^ set(allowed))
    assert not unlisted, f"docs/ARCHITECTURE.md's drone module table differs from src/: {unlisted}"
    wrong = []
    for path in sources:
        may = allowed[path.stem]
        if may is None:
            continue
        for name in re.findall(r'^#include "([\w.]+)"', path.read_text(), re.MULTILINE):
            stem = name.rsplit(".", 1)[0]
            if stem != path.stem and stem not in may:
                wrong.append(f"{path.name} includes {name}")
    assert not wrong, "includes the doc does not allow (a firmware header belongs in the glue):" \
        + "\n" + "\n".join(wrong)
