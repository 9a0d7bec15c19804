"""One definition of every code that crosses the air: protocol/phasebal.xml.

The drone's enums (pb_status.h, mission_fsm.h) are tied to the generated ones
by _Static_assert in mission_link.c; these tests check the other direction: a
code that exists on one side only (a new status code in pb_status.h, an app
error without its XML entry, an XML entry without its tie, a state named two
ways) fails here, with the line to add.
"""

from __future__ import annotations

import ctypes
import re
from pathlib import Path

import pytest
from phasebal.protocol import Command, Result, State
from phasebal.protocol.codes import (
    ERROR_CODES,
    FAILSAFE_CODES,
    ErrorKind,
    error_text,
    is_failsafe,
)
from phasebal.protocol.generated import phasebal as gen

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "firmware" / "app_phasebal" / "src"
XML = "protocol/phasebal.xml"


def c_enum(header: str, typedef: str) -> dict[str, int]:
    """NAME -> value of ``typedef enum {...} typedef;`` in a header of src/."""
    text = (SRC / header).read_text()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    match = re.search(r"typedef enum \{([^{}]*)\}\s*" + typedef + r";", text)
    assert match, f"{typedef} not found in {header}"
    out = {}
    for name, value in re.findall(r"(\w+)\s*=\s*(-?\d+)", match.group(1)):
        out[name] = int(value)
    return out


def xml_enum(name: str) -> dict[str, int]:
    return {e.name: v for v, e in gen.enums[name].items() if not e.name.endswith("_ENUM_END")}


def ties() -> set[tuple[str, str]]:
    text = (SRC / "mission_link.c").read_text()
    return set(re.findall(r"PB_TIE\((\w+), (\w+)\);", text))


APP_ENUMS = ("PB_APP_CHECK", "PB_FAILSAFE", "PB_APP_NOTE")


def test_that_every_law_status_code_is_in_the_protocol_and_back():
    c_codes = c_enum("pb_status.h", "pbStatus_t")
    xml = xml_enum("PB_LAW_STATUS")
    for name, value in c_codes.items():
        short = "OK" if name == "PB_OK" else name.removeprefix("PB_ERR_")
        want = f"PB_LAW_STATUS_{short}"
        assert xml.get(want) == value, (
            f"pb_status.h defines {name} = {value}, {XML} has no PB_LAW_STATUS entry for it: "
            f'add <entry value="{value}" name="{want}"><description>...</description></entry>, '
            f"a PB_TIE({name}, {want}) line in mission_link.c, then run "
            "python protocol/generate.py")
        assert (name, want) in ties(), f"add PB_TIE({name}, {want}); to mission_link.c"
    for name, value in xml.items():
        short = name.removeprefix("PB_LAW_STATUS_")
        c_name = "PB_OK" if short == "OK" else f"PB_ERR_{short}"
        assert c_codes.get(c_name) == value, f"{XML} has {name} = {value}, pb_status.h has not"


def test_that_every_app_error_is_in_exactly_one_protocol_enum_and_back():
    app = {n: v for n, v in c_enum("mission_fsm.h", "pbAppError_t").items() if n != "PB_APP_OK"}
    xml = {e: xml_enum(e) for e in APP_ENUMS}
    for name, value in app.items():
        short = name.removeprefix("PB_APP_ERR_")
        homes = [e for e in APP_ENUMS if xml[e].get(f"{e}_{short}") == value]
        assert len(homes) == 1, (
            f"mission_fsm.h defines {name} = {value}: {XML} must hold it in exactly one of "
            f"{', '.join(APP_ENUMS)} as <entry value=\"{value}\" name=\"<ENUM>_{short}\">, "
            "with a PB_TIE line in mission_link.c")
        assert (name, f"{homes[0]}_{short}") in ties(), f"add PB_TIE({name}, ...) to mission_link.c"
    for enum_name, entries in xml.items():
        for name, value in entries.items():
            c_name = "PB_APP_ERR_" + name.removeprefix(enum_name + "_")
            assert app.get(c_name) == value, f"{XML} has {name} = {value}; mission_fsm.h has not"


def test_that_codes_do_not_overlap_across_enums():
    seen: dict[int, str] = {}
    for enum_name in ("PB_LAW_STATUS", *APP_ENUMS):
        for name, value in xml_enum(enum_name).items():
            if value == 0:
                continue
            assert value not in seen, f"{name} and {seen[value]} share code {value}"
            assert value < 256, f"{name}: last_error is one byte"
            seen[value] = name


def test_that_states_commands_and_results_have_one_name_everywhere(app_lib):
    states = c_enum("mission_fsm.h", "pbFsmState_t")
    assert {n.removeprefix("PB_FSM_"): v for n, v in states.items()} == {
        s.name: int(s) for s in State}
    for state in State:
        assert app_lib.pbFsmStateName(int(state)).decode() == state.name
        assert (f"PB_FSM_{state.name}", f"PB_STATE_{state.name}") in ties()
    commands = c_enum("mission_fsm.h", "pbFsmCommand_t")
    assert {n.removeprefix("PB_FSM_CMD_"): v for n, v in commands.items()} == {
        c.name: int(c) for c in Command}
    results = c_enum("mission_fsm.h", "pbFsmResult_t")
    for name, value in results.items():
        assert Result[name.removeprefix("PB_FSM_RESULT_")] == value
        assert (name, "PB_RESULT_" + name.removeprefix("PB_FSM_RESULT_")) in ties()


def test_that_the_drone_and_the_ground_agree_on_which_codes_are_failsafes(app_lib):
    xml_failsafes = set(xml_enum("PB_FAILSAFE").values())
    assert FAILSAFE_CODES == xml_failsafes
    for code in range(256):
        assert bool(app_lib.pbFsmIsFailsafe(code)) == (code in xml_failsafes), code
        assert is_failsafe(code) == (code in xml_failsafes)


def test_that_the_ground_names_every_code_the_drone_can_report():
    every = set(c_enum("pb_status.h", "pbStatus_t").values()) | set(
        c_enum("mission_fsm.h", "pbAppError_t").values())
    for code in every - {0}:
        known = ERROR_CODES[code]
        assert known.description and not error_text(code).startswith("unknown code")
        assert (known.kind is ErrorKind.FAILSAFE) == is_failsafe(code)
    assert error_text(0) == "none"
    assert "unknown code 200" in error_text(200)


@pytest.fixture(scope="module")
def app_lib():
    from phasebal.swarm.app_instance import library_path

    lib = ctypes.CDLL(str(library_path()))
    lib.pbFsmStateName.restype = ctypes.c_char_p
    lib.pbFsmIsFailsafe.restype = ctypes.c_bool
    return lib


def test_that_the_app_readme_failsafe_table_is_generated_from_the_xml():
    import importlib.util

    spec = importlib.util.spec_from_file_location("generate", ROOT / "protocol" / "generate.py")
    generate = importlib.util.module_from_spec(spec)
    assert spec.loader is not None
    spec.loader.exec_module(generate)
    readme = generate.APP_README.read_text(encoding="utf-8")
    assert generate.readme_with_tables(readme) == readme, (
        "firmware/app_phasebal/README.md's failsafe table differs from protocol/phasebal.xml: "
        "run python protocol/generate.py")
    table = generate.failsafe_tables()
    for code in FAILSAFE_CODES:
        assert f"| {code} | {ERROR_CODES[code].name} |" in table
