"""The manual: the README stays a short entry point without dated notes, the MkDocs site builds strictly
(offline), and the generated pages (configuration, results tables) equal what their scripts write now."""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import pytest
from repo_paths import ROOT

MONTHS = ("Jan(?:uary)?|Feb(?:ruary)?|Mar(?:ch)?|Apr(?:il)?|May|June?|July?|Aug(?:ust)?|Sep(?:t(?:ember)?)?|"
          "Oct(?:ober)?|Nov(?:ember)?|Dec(?:ember)?")
#: "14 Dec 2026", "15 December 2026, evening", "2026-12-14"
DATED = re.compile(rf"\b\d{{1,2}}\.? (?:{MONTHS})\.? 20\d\d\b|\b20\d\d-\d\d-\d\d\b")
#: a word of 7 to 40 hex digits with at least one digit and one letter: what a commit hash looks like
COMMIT_HASH = re.compile(r"\b(?=[0-9a-f]*\d)(?=[0-9a-f]*[a-f])[0-9a-f]{7,40}\b")


def _script(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_readme_is_short_and_keeps_its_two_commands():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) < 200
    blocks = (ROOT / "README.md").read_text().split("```bash\n")[1:3]
    first, second = (b.split("\n```", 1)[0].strip() for b in blocks)
    assert first.endswith(".venv/bin/leapad demo") and "lock/run.txt" in first
    assert second in (ROOT / ".ci/run").read_text().splitlines()
    assert (lines[25], lines[32]) == (first, second)  # README lines 26 and 33, where they have always been


def test_the_readme_has_no_dated_notes_or_commit_hashes():
    text = (ROOT / "README.md").read_text()
    assert DATED.findall(text) == []
    assert COMMIT_HASH.findall(text) == []


@pytest.mark.parametrize("text, dated, hashed", [
    ("measured 14 Dec 2026, evening", True, False),
    ("on 15 December 2026", True, False),
    ("at `34eb036` (2026-12-14)", True, True),
    ("SHA-256, 0.1.0, 256-d, 10-20m, deadbeef, 1234567", False, False),
])
def test_the_patterns_catch_what_they_are_for(text, dated, hashed):
    assert bool(DATED.search(text)) is dated
    assert bool(COMMIT_HASH.search(text)) is hashed


def test_the_site_builds_strictly(tmp_path):
    if not (ROOT / "docs" / "security.md").is_file():
        pytest.fail("docs/security.md is in mkdocs.yml's nav but missing")
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                          cwd=ROOT, capture_output=True, text=True, timeout=300,
                          env={"PATH": str(Path(sys.executable).parent), "NO_MKDOCS_2_WARNING": "1"})
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (tmp_path / "site" / "index.html").is_file()
    assert (tmp_path / "site" / "results" / "demo.html").is_file()
    html = (tmp_path / "site" / "index.html").read_text()
    assert "fonts.googleapis.com" not in html  # built offline: nothing fetched when the pages are read


def test_the_configuration_page_is_generated_from_the_settings():
    gen = _script("gen_config_docs")
    page = (ROOT / "docs" / "configuration.md").read_text()
    assert page == gen.render(), "docs/configuration.md is stale: run .venv/bin/python scripts/gen_config_docs.py"


def test_the_configuration_page_names_every_setting_and_hides_secrets():
    from leapad_service.config import Settings

    gen = _script("gen_config_docs")
    page = gen.render()
    for path, model in gen.sections(Settings):
        for name, info in model.model_fields.items():
            if not gen._is_section(info.annotation):
                assert f"| `{gen.env_name(path, name)}` |" in page
    assert "| `LEAPAD_API__API_KEY` | secret string |  |" in page
    assert "| `LEAPAD_PID__KP` | number | `5.0` |" in page
    assert "| `LEAPAD_ANALYTIC__BACKEND` | one of `rules`, `llm` | `rules` |" in page


def _results_markers() -> list[tuple[Path, str, str]]:
    tables = _script("results_tables")
    return [(page, kind, path) for page in sorted((ROOT / "docs" / "results").glob("*.md"))
            for kind, path in tables.markers(page)]


@pytest.mark.parametrize("page, kind, data", _results_markers(),
                         ids=lambda v: v.name if isinstance(v, Path) else v)
def test_results_blocks_are_generated_from_their_data(page, kind, data):
    tables = _script("results_tables")
    if not (page.parent / data).exists():
        pytest.skip(f"{page.name}: {data} is not committed yet")
    block = next(m for m in tables.MARKER.finditer(page.read_text()) if (m["kind"], m["path"]) == (kind, data))
    assert block["body"] == f"\n{tables.render_block(kind, page.parent / data)}\n", (
        f"{page.name} is stale: run .venv/bin/python scripts/results_tables.py")


def test_every_results_page_is_in_the_nav_and_has_its_command():
    nav = (ROOT / "mkdocs.yml").read_text()
    for page in sorted((ROOT / "docs" / "results").glob("*.md")):
        assert f"results/{page.name}" in nav
        if page.name != "index.md":
            text = page.read_text()
            assert "```bash\n" in text and _script("results_tables").markers(page), page.name


def test_the_results_generator_renders_a_run_folder_and_names_missing_data(tmp_path):
    from leapad_service.evaluation.results import ResultsStore, RunHeader
    from leapad_service.schemas import CaseResult, CaseStatus, EndReason, Infraction, InfractionType

    tables = _script("results_tables")
    data = tmp_path / "data" / "x"
    page = tmp_path / "x.md"
    page.write_text("# x\n\n<!-- results-table: data/x -->\nold\n<!-- /results-table -->\n\ntail\n"
                    "    <!-- results-table: data/an-indented-example -->\n    <!-- /results-table -->\n")
    with pytest.raises(tables.ResultsDataError, match="does not exist"):
        tables.rewrite(page)
    for agent, ds in (("sumo", 100.0), ("always-ac", 60.0)):
        store = ResultsStore(data / agent, RunHeader(agent=agent, seed=42), resume=False)
        inf = [] if ds == 100.0 else [Infraction(time=3.0, type=InfractionType.COLLISION_VEHICLE, penalty=0.6, other_id="v1")]
        store.add(CaseResult(case="a/01.sumocfg", case_id="a/01", agent=agent, seed=42, status=CaseStatus.SCORED,
                             end_reason=EndReason.COMPLETED, ds=ds, rc=100.0, is_=ds, infractions=inf,
                             route_length_m=500.0, decisions=10), [])
    with pytest.raises(tables.ResultsDataError, match="COMMIT"):
        tables.rewrite(page)
    (data / "COMMIT").write_text("0123456789abcdef0123456789abcdef01234567\n")
    text = tables.rewrite(page)
    assert text.startswith("# x\n\n<!-- results-table: data/x -->\n\nMeasured on code version `0123456789abcdef")
    assert "<!-- /results-table -->\n\ntail\n    <!-- results-table: data/an-indented" in text
    assert "\nold\n" not in text
    rows = [line for line in text.splitlines() if line.startswith("| `")]
    assert rows[0].startswith("| `always-ac` | `always-ac` | 42 | 1 | 0 | 60.0 ± 0.0 | 100.0 ± 0.0 | 60.0 ± 0.0 | 0.50 "
                              "| 0 | 1 |")
    assert rows[1].startswith("| `sumo` | `sumo` | 42 | 1 | 0 | 100.0 ± 0.0 |")
    page.write_text(text)
    assert tables.rewrite(page) == text  # regenerating is stable
    (data / "timings.json").write_text('{"drive": 12.5, "total": 30}\n')
    (data / "summary.md").write_text("| agent | DS |\n|---|---:|\n| sumo | 100.0 |\n")
    assert tables.render_file(data / "timings.json").endswith("| timings | value |\n|---|---:|\n| drive | 12.5 |\n"
                                                              "| total | 30 |\n")
    assert tables.render_file(data / "summary.md").endswith("\n\n| agent | DS |\n|---|---:|\n| sumo | 100.0 |\n")
    (data / "bench.json").write_text('[{"case": "a|b", "wall_s": 4.21, "same": true}, {"case": "c", "extra": 1}]')
    assert tables.render_file(data / "bench.json").endswith(
        "| case | wall_s | same | extra |\n|---|---|---|---|\n| a\\|b | 4.21 | true | - |\n| c | - | - | 1 |\n")
    (data / "nested.json").write_text('[{"case": "a", "runs": [1, 2]}]')
    with pytest.raises(tables.ResultsDataError, match="'runs' is not a number"):
        tables.render_file(data / "nested.json")
    with pytest.raises(tables.ResultsDataError, match="does not exist"):
        tables.render_file(data / "nothing.md")


def _leapad_invocations(text: str) -> list[str]:
    """Every `leapad ...` command in the bash and text blocks of a page (ENV=... prefixes dropped, a command cut
    at the shell's | && ; &)."""
    blocks = re.findall(r"^```(?:bash|text)\n(.*?)^```$", text, flags=re.M | re.S)
    found = []
    for block in blocks:
        for line in block.replace("\\\n", " ").splitlines():
            line = re.sub(r"(^|\s)#.*", "", line)  # a comment starts a word (an edge id may hold a '#')
            for part in re.split(r"\|\||&&|[|;&)]|\$\(|\bdo\b", line):
                words = part.split()
                while words and re.match(r"^[A-Z_][A-Z0-9_]*=", words[0]):
                    words.pop(0)
                if words and words[0] in ("leapad", ".venv/bin/leapad"):
                    found.append(" ".join(words))
    return found


def _command_problems(command: str) -> list[str]:
    """What is wrong with one `leapad ...` command line: a sub-command or an option the CLI does not have."""
    import typer

    from leapad_service.cli.main import app

    words = [w.strip("'\"") for w in command.split()[1:]]
    cmd = typer.main.get_command(app)  # typer's own (vendored) click: a group is what has sub-commands
    while hasattr(cmd, "commands") and words:
        group_options = {opt: p for p in cmd.params for opt in p.opts}
        if words[0] in group_options:  # `leapad --log-level INFO eval ...`
            takes_value = not getattr(group_options[words.pop(0)], "is_flag", False)
            del words[:takes_value]
            continue
        if words[0].startswith("-"):
            break
        name = words.pop(0)
        if name not in cmd.commands:
            return [f"no command {name!r}"]
        cmd = cmd.commands[name]
    known = {opt for p in cmd.params for opt in (*p.opts, *p.secondary_opts)} | {"--help"}
    return [f"{cmd.name} has no option {w}" for w in words
            if w.startswith("--") and w != "--" and w.split("=", 1)[0] not in known]


def test_the_command_check_catches_typos():
    assert _command_problems("leapad eval x --agnet sumo") == ["eval has no option --agnet"]
    assert _command_problems("leapad memory serch q") == ["no command 'serch'"]
    assert _command_problems("leapad --log-level INFO eval x --agent sumo --no-gate --out=runs/x") == []
    assert _leapad_invocations("```bash\nA=1 B=2 leapad agents  # x\nfor S in 1; do leapad eval y --seed $S; done\n```\n") == [
        "leapad agents", "leapad eval y --seed $S"]


@pytest.mark.slow
def test_every_leapad_command_in_the_docs_names_real_subcommands_and_options():
    problems, checked = [], 0
    for page in [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]:
        for command in _leapad_invocations(page.read_text()):
            problems += [f"{page.name}: `{command}`: {p}" for p in _command_problems(command)]
            checked += 1
    assert checked > 50
    assert problems == []
