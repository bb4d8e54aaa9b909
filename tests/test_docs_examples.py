"""Every example in README.md and docs/*.md runs as written, and the mesh numbers they quote are the run's.

The convention (docs/architecture.md, "Examples in the docs"):

- a fenced ```yaml block whose top-level keys are config blocks (``fall``, ``datasets``, ``fe`` …) is a config
  override: it is deep-merged into ``config/config.yaml`` in a temporary copy of the workflow and the whole DAG
  must pass ``snakemake -n``. A preceding ``<!-- example: config NAME -->`` names it (for shell blocks) and
  ``run=TARGET`` also builds TARGET for real. ``dicom_dir`` folders that do not exist are replaced by an
  empty temporary folder (the phantom stands in for the user's CT);
- every ``snakemake …`` command in a ```bash/sh/console or unlabelled block, and every inline ```snakemake …```
  span with arguments, runs with ``-n`` added, against the repository config or, after
  ``<!-- example: shell NAME -->``, against config example NAME. A profile whose executor plugin is not
  installed is checked without its ``executor`` line;
- ```python blocks compile, their imports resolve and the keyword arguments of the calls they show bind to
  the real signatures;
- ``<!-- example: skip -- why -->`` before a block leaves it out (with its reason).

Blocks that others add later are picked up without touching this file.
"""

from __future__ import annotations

import ast
import importlib
import importlib.util
import inspect
import json
import re
import shlex
import shutil
from dataclasses import dataclass, field
from pathlib import Path

import pytest
import yaml
from workflow_utils import REPO, deep_update, make_workdir, run_snakemake, run_snakemake_batch

from pipeline.clean import CASE_FILES, SCENARIO_FILES, stale_outputs
from pipeline.config import load_schema, validate_config
from pipeline.fall.scenarios import person_names, scenario_names
from pipeline.fe.cases import fe_case_scenarios

pytestmark = pytest.mark.e2e

DOCS = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]
CONFIG_BLOCKS = set(load_schema()["properties"])
SHELL_LANGS = {"bash", "sh", "shell", "console", ""}
MARKER = re.compile(r"<!--\s*example:\s*(?P<body>.*?)\s*-->")
FENCE = re.compile(r"^(?P<indent>\s*)```(?P<lang>[\w+-]*)\s*$")
INLINE = re.compile(r"(?P<marker><!--\s*example:[^>]*-->\s*)?`(?P<cmd>snakemake [^`]+)`")
SEPARATORS = {"&&", "||", ";", "|", "&"}
DRY_RUN_FLAGS = {"-n", "--dry-run", "--dryrun"}


@dataclass(frozen=True)
class Marker:
    kind: str  # config | shell | skip
    name: str | None = None
    options: dict = field(default_factory=dict)
    reason: str = ""

    @classmethod
    def parse(cls, body: str) -> Marker:
        body, _, reason = body.partition("--")
        words = body.split()
        if not words or words[0] not in {"config", "shell", "skip"}:
            raise ValueError(f"unknown example marker {body!r} (config | shell | skip)")
        options = dict(w.split("=", 1) for w in words[1:] if "=" in w)
        names = [w for w in words[1:] if "=" not in w]
        return cls(words[0], names[0] if names else None, options, reason.strip())


@dataclass(frozen=True)
class Block:
    where: str  # file:line
    lang: str
    text: str
    marker: Marker | None


def fenced_blocks(path: Path) -> tuple[list[Block], str]:
    """The fenced blocks of a Markdown file, each with the example marker on the line before it (if any),
    and the text outside the fences."""
    lines = path.read_text().splitlines()
    blocks, prose, i = [], [], 0
    while i < len(lines):
        opening = FENCE.match(lines[i])
        if not opening:
            prose.append(lines[i])
            i += 1
            continue
        start, body = i, []
        i += 1
        while i < len(lines) and lines[i].strip() != "```":
            body.append(lines[i])
            i += 1
        i += 1
        before = next((line for line in reversed(lines[:start]) if line.strip()), "")
        found = MARKER.fullmatch(before.strip())
        indent = len(opening["indent"])
        blocks.append(
            Block(
                f"{path.relative_to(REPO)}:{start + 1}",
                opening["lang"].lower(),
                "\n".join(line[indent:] for line in body),
                Marker.parse(found["body"]) if found else None,
            )
        )
    return blocks, "\n".join(prose)


def _all_blocks() -> tuple[list[Block], list[tuple[str, str, Marker | None]]]:
    blocks, inline = [], []
    for path in DOCS:
        found, prose = fenced_blocks(path)
        blocks += found
        for match in INLINE.finditer(prose):
            marker = MARKER.search(match["marker"]) if match["marker"] else None
            inline.append((f"{path.relative_to(REPO)} (inline)", match["cmd"], marker and Marker.parse(marker["body"])))
    return blocks, inline


BLOCKS, INLINE_COMMANDS = _all_blocks()


def config_examples() -> dict[str, tuple[str, dict, Marker | None]]:
    """name → (where, override, marker) of every YAML block that is a config override."""
    found = {}
    for block in BLOCKS:
        if block.lang not in {"yaml", "yml"} or (block.marker and block.marker.kind == "skip"):
            continue
        data = yaml.safe_load(block.text)
        is_config = isinstance(data, dict) and bool(data) and set(data) <= CONFIG_BLOCKS
        if block.marker and block.marker.kind == "config":
            assert is_config, f"{block.where}: marked as a config example but its keys are not config blocks"
        if is_config:
            name = block.marker.name if block.marker and block.marker.name else block.where
            assert name not in found, f"{block.where}: config example name {name!r} is used twice"
            found[name] = (block.where, data, block.marker)
        elif isinstance(data, dict) and set(data) & CONFIG_BLOCKS:
            raise AssertionError(
                f"{block.where}: mixes config blocks with other keys {sorted(set(data) - CONFIG_BLOCKS)}"
            )
    return found


def _split_commands(text: str) -> list[list[str]]:
    """``snakemake`` invocations of a shell snippet (comments, continuations, && ; | handled)."""
    commands = []
    for line in text.replace("\\\n", " ").splitlines():
        line = re.sub(r"^\s*\$\s+", "", line)  # console prompt
        lexer = shlex.shlex(line, posix=True, punctuation_chars=True)
        lexer.whitespace_split = True
        segment: list[str] = []
        for token in [*lexer, ";"]:
            if token in SEPARATORS:
                if segment and segment[0] == "snakemake":
                    commands.append(segment[1:])
                segment = []
            else:
                segment.append(token)
    return commands


def shell_commands() -> list[tuple[str, str | None, list[str]]]:
    """(where, config example name or None, snakemake arguments) of every command in the docs."""
    found = []
    for block in BLOCKS:
        if block.lang not in SHELL_LANGS or (block.marker and block.marker.kind == "skip"):
            continue
        text = block.text
        if block.lang == "":  # diagrams and the like: only lines that are a snakemake command
            text = "\n".join(line for line in text.splitlines() if line.startswith("snakemake "))
        config = block.marker.name if block.marker and block.marker.kind == "shell" else None
        found += [(block.where, config, args) for args in _split_commands(text)]
    for where, cmd, marker in INLINE_COMMANDS:
        if marker and marker.kind == "skip":
            continue
        config = marker.name if marker and marker.kind == "shell" else None
        found += [(where, config, args) for args in _split_commands(cmd)]
    return found


CONFIGS = config_examples()
COMMANDS = shell_commands()
# One dry run per distinct (config, arguments); README's `snakemake -j2` appears in a block and in the prose.
DRY_RUNS = sorted({(config, tuple(args)): where for where, config, args in COMMANDS}.items(), key=str)


# ---- running them ----


def _prepare_overrides(override: dict, work_root: Path) -> dict:
    """The override with every non-existent ``dicom_dir`` replaced by an empty folder."""
    override = json.loads(json.dumps(override))
    for name, entry in (override.get("datasets") or {}).items():
        if isinstance(entry, dict) and entry.get("dicom_dir") and not Path(entry["dicom_dir"]).exists():
            folder = work_root / "dicom_examples" / name
            folder.mkdir(parents=True, exist_ok=True)
            entry["dicom_dir"] = str(folder)
    return override


def _drop_missing_executors(work: Path) -> None:
    """Profiles whose executor plugin is not installed are checked with the local executor."""
    for path in (work / "profiles").glob("*/config.yaml"):
        profile = yaml.safe_load(path.read_text()) or {}
        executor = profile.get("executor")
        if executor and executor not in {"local", "dryrun", "touch"}:
            if importlib.util.find_spec(f"snakemake_executor_plugin_{executor.replace('-', '_')}") is None:
                del profile["executor"]
                path.write_text(yaml.safe_dump(profile, sort_keys=False))


def _workdir(root: Path, name: str | None) -> Path:
    folder = root / re.sub(r"[^\w.-]", "_", name or "repository-config")
    if (folder / "wf").exists():
        return folder / "wf"
    override = _prepare_overrides(CONFIGS[name][1], folder) if name else {}
    work = make_workdir(folder, override)
    _drop_missing_executors(work)
    return work


def _dry_run_args(args: tuple[str, ...]) -> tuple[str, ...]:
    return args if DRY_RUN_FLAGS & set(args) else (*args, "-n")


@pytest.fixture(scope="module")
def dry_runs(tmp_path_factory):
    """Every config example's whole DAG and every command, dry-run two at a time (from one process that
    imports Snakemake once: workflow_utils.run_snakemake_batch)."""
    root = tmp_path_factory.mktemp("docs")
    jobs = {("config", name): (name, ()) for name in CONFIGS}
    jobs.update({("command", config, args): (config, args) for (config, args), _ in DRY_RUNS})
    works = {config: _workdir(root, config) for config, _ in jobs.values()}
    procs = run_snakemake_batch([(works[config], _dry_run_args(args)) for config, args in jobs.values()], timeout=300)
    return dict(zip(jobs, procs))


def _failure(proc) -> str:
    return f"exit {proc.returncode}\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"


# ---- the extraction itself ----


def test_the_docs_hold_examples_of_each_kind():
    """A broken extractor must not pass by finding nothing."""
    assert len(CONFIGS) >= 5, sorted(CONFIGS)
    assert {"fall-scenarios", "own-ct"} <= set(CONFIGS)
    assert len(DRY_RUNS) >= 8, DRY_RUNS
    assert any(block.lang == "python" for block in BLOCKS)


def test_command_splitting():
    text = "# comment\n./install.sh && . .venv/bin/activate && snakemake -j2 && snakemake --report r.html  # note\n"
    assert _split_commands(text) == [["-j2"], ["--report", "r.html"]]
    assert _split_commands("$ snakemake --workflow-profile p \\\n  results/x.csv") == [
        ["--workflow-profile", "p", "results/x.csv"]
    ]
    assert _split_commands("python benchmarks/bench_fall.py") == []


def test_every_marker_belongs_to_an_example():
    for path in DOCS:
        lines = path.read_text().splitlines()
        for i, line in enumerate(lines):
            if MARKER.fullmatch(line.strip()):
                following = next((nxt for nxt in lines[i + 1 :] if nxt.strip()), "")
                assert FENCE.match(following), f"{path.name}:{i + 1}: an example marker is not right before a block"
    names = {config for _, config, _ in COMMANDS if config}
    assert names <= set(CONFIGS), f"shell examples refer to unknown config examples {names - set(CONFIGS)}"
    for block in BLOCKS:
        if block.marker and block.marker.kind == "skip":
            assert block.marker.reason, f"{block.where}: a skipped example says why (<!-- example: skip -- why -->)"


# ---- the examples run ----


@pytest.mark.parametrize("name", sorted(CONFIGS))
def test_config_example_is_valid_and_its_dag_builds(name, dry_runs, tmp_path):
    where, override, marker = CONFIGS[name]
    config = deep_update(yaml.safe_load((REPO / "config" / "config.yaml").read_text()), override)
    validate_config(config)  # the one-line message is clearer than a failed dry run
    proc = dry_runs[("config", name)]
    assert proc.returncode == 0, f"{where}: snakemake -n with this config fails\n{_failure(proc)}"
    if marker and marker.options.get("run"):
        work = make_workdir(tmp_path, _prepare_overrides(override, tmp_path))
        run_snakemake(work, *marker.options["run"].split(","))


@pytest.mark.parametrize(("config", "args"), [key for key, _ in DRY_RUNS], ids=[" ".join(k[1]) for k, _ in DRY_RUNS])
def test_shell_command_runs(config, args, dry_runs):
    where = dict(DRY_RUNS)[(config, args)]
    proc = dry_runs[("command", config, args)]
    if "--report" in args:
        # A report needs a finished run; without one, the command must get as far as collecting the files.
        assert "marked for report but does not exist" in proc.stderr + proc.stdout, f"{where}\n{_failure(proc)}"
        return
    assert proc.returncode == 0, f"{where}: snakemake {' '.join(args)} -n fails\n{_failure(proc)}"


def _python_blocks():
    return [b for b in BLOCKS if b.lang == "python" and not (b.marker and b.marker.kind == "skip")]


@pytest.mark.parametrize("block", _python_blocks(), ids=lambda b: b.where)
def test_python_example_matches_the_api(block):
    tree = ast.parse(block.text, filename=block.where)
    names = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            module = importlib.import_module(node.module)
            for alias in node.names:  # as Python does: an attribute, else a submodule (else: renamed, fail)
                value = getattr(module, alias.name, None) or importlib.import_module(f"{node.module}.{alias.name}")
                names[alias.asname or alias.name] = value
        elif isinstance(node, ast.Import):
            for alias in node.names:
                importlib.import_module(alias.name)
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and callable(names.get(node.func.id)):
            signature = inspect.signature(names[node.func.id])
            signature.bind(*[None] * len(node.args), **{kw.arg: None for kw in node.keywords if kw.arg})


# ---- every key the schema allows ----


def _nullable_with_other_default(schema: dict, path: tuple[str, ...] = ()):
    for key, sub in schema.get("properties", {}).items():
        types = sub.get("type", [])
        nullable = "null" in (types if isinstance(types, list) else [types]) or None in sub.get("enum", [])
        if nullable and sub.get("default") is not None:
            yield (*path, key)
        yield from _nullable_with_other_default(sub, (*path, key))


def _set_to_null_by_an_example(path) -> bool:
    for _, override, _ in CONFIGS.values():
        node = override
        for key in path[:-1]:
            node = node.get(key) if isinstance(node, dict) else None
        if isinstance(node, dict) and path[-1] in node and node[path[-1]] is None:
            return True
    return False


NULLABLE = list(_nullable_with_other_default(load_schema()))
# a null that a docs example sets is dry-run by test_config_example_is_valid_and_its_dag_builds already
NULLABLE_NOT_IN_EXAMPLES = [path for path in NULLABLE if not _set_to_null_by_an_example(path)]


def test_the_schema_has_null_values_to_check():
    assert ("mesh", "target_elements") in NULLABLE
    assert ("mesh", "target_elements") not in NULLABLE_NOT_IN_EXAMPLES  # docs/mesh.md shows it


@pytest.mark.parametrize("path", NULLABLE_NOT_IN_EXAMPLES, ids=".".join)
def test_null_where_the_schema_allows_it_builds_the_dag(path, tmp_path):
    override: dict = {}
    node = override
    for key in path[:-1]:
        node = node.setdefault(key, {})
    node[path[-1]] = None
    run_snakemake(make_workdir(tmp_path, override), "-n", "--quiet")


# ---- the numbers the docs quote are the default run's ----

MESH = "results/phantom/mesh"


@pytest.fixture(scope="module")
def mesh_run(tmp_path_factory):
    """The default phantom through the mesh stage, as `snakemake results/phantom/mesh/radius.vtu` runs it."""
    work = make_workdir(tmp_path_factory.mktemp("mesh"))
    run_snakemake(work, f"{MESH}/materials.json")
    read = lambda name: json.loads((work / name).read_text())  # noqa: E731
    numbers = {
        "surface": read(f"{MESH}/surface_report.json"),
        "quality": read(f"{MESH}/mesh_quality.json"),
        "materials": read(f"{MESH}/materials.json"),
        "segmentation": read("results/phantom/segmentation/report.json"),
    }
    return work, numbers


def _number(text: str) -> str:
    return re.sub(r"[\s\u00a0\u2009\u202f,]", "", text).replace("−", "-")


def quoted_matches(quoted: str, value: float) -> bool:
    """Does a number as the docs write it (``15 450``, ``26.4``, ``100``) equal ``value`` at its precision?

    Trailing zeros of an integer count as rounding (``15 450`` is 15 453.8 to tens).

    >>> quoted_matches("15 450", 15453.8), quoted_matches("15 454", 15453.8), quoted_matches("15 200", 15453.8)
    (True, True, False)
    >>> quoted_matches("26.4", 26.4156), quoted_matches("26", 26.4156), quoted_matches("0.53", 0.5288)
    (True, True, True)
    """
    quoted = _number(quoted)
    if "." in quoted:
        decimals = len(quoted.split(".")[1])
        return round(value, decimals) == pytest.approx(float(quoted))
    if int(quoted) == round(value):
        return True
    zeros = len(quoted) - len(quoted.rstrip("0"))
    return zeros > 0 and round(value, -zeros) == int(quoted)


# (file, pattern with one group per number, function of the run's JSON giving those numbers)
QUOTED = [
    ("README.md", r"segmentation reaches Dice ([\d.]+)", lambda n: [n["segmentation"]["dice"]]),
    ("README.md", r"mesh has ([\d  ]+) tetrahedra", lambda n: [n["quality"]["elements"]]),
    ("README.md", r"from ([\d  ]+) surface triangles", lambda n: [n["surface"]["triangles"]]),
    ("README.md", r"surface triangles[^,.]*, min dihedral (\d+)°", lambda n: [n["quality"]["min_dihedral_deg"]]),
    (
        "README.md",
        r"E spans ([\d  ]+) \(clamp\) to ([\d  ]+) MPa, median ([\d  ]+) MPa",
        lambda n: [n["materials"]["E_MPa"][k] for k in ("min", "max", "p50")],
    ),
    ("docs/mesh.md", r"Surface: ([\d  ]+) triangles \(target", lambda n: [n["surface"]["triangles"]]),
    ("docs/mesh.md", r"min triangle angle ([\d.]+)°", lambda n: [n["surface"]["min_angle_deg"]]),
    (
        "docs/mesh.md",
        r"Mesh: ([\d  ]+) tetrahedra \(target [\d  ]+ ± 5 %\), ([\d  ]+) / ([\d  ]+) nodes",
        lambda n: [n["quality"][k] for k in ("elements", "nodes_tet4", "nodes_tet10")],
    ),
    (
        "docs/mesh.md",
        r"minimum dihedral ([\d.]+)° \(1st percentile ([\d.]+)°, median ([\d.]+)°\), radius ratio ≥ ([\d.]+)",
        lambda n: [
            n["quality"][k]
            for k in ("min_dihedral_deg", "p1_min_dihedral_deg", "median_min_dihedral_deg", "min_radius_ratio")
        ],
    ),
    (
        "docs/mesh.md",
        r"element HU ([\d  ]+)–([\d  ]+), E ([\d  ]+) \(clamp, ([\d  ]+) elements\) – ([\d  ]+) MPa",
        lambda n: [
            n["materials"]["hu"]["min"],
            n["materials"]["hu"]["max"],
            n["materials"]["E_MPa"]["min"],
            n["materials"]["elements_at_E_min"],
            n["materials"]["E_MPa"]["max"],
        ],
    ),
    (
        "docs/mesh.md",
        r"volume-weighted median ([\d  ]+) MPa, 99th percentile ([\d  ]+) MPa",
        lambda n: [n["materials"]["E_MPa"]["p50"], n["materials"]["E_MPa"]["p99"]],
    ),
    ("docs/mesh.md", r"the top is ([\d  ]+) MPa because", lambda n: [n["materials"]["E_MPa"]["max"]]),
]


@pytest.mark.parametrize(("doc", "pattern", "values"), QUOTED, ids=[f"{d}#{i}" for i, (d, _, _) in enumerate(QUOTED)])
def test_quoted_numbers_are_those_of_the_default_run(doc, pattern, values, mesh_run):
    _, numbers = mesh_run
    found = re.findall(pattern, re.sub(r"\s+", " ", (REPO / doc).read_text()))  # a sentence may wrap
    assert len(found) == 1, f"{doc}: the sentence /{pattern}/ is gone or doubled; quote the run's numbers again"
    quoted = found[0] if isinstance(found[0], tuple) else (found[0],)
    expected = values(numbers)
    wrong = [(q, v) for q, v in zip(quoted, expected) if not quoted_matches(q, v)]
    assert not wrong, f"{doc}: quoted vs this run's {wrong}"


def test_paper_modulus_range_example_clamps_both_ends(mesh_run, tmp_path):
    """docs/mesh.md's `E_min_MPa: 600, E_max_MPa: 12000` example really gives the paper's 600–12 000 MPa."""
    work, _ = mesh_run
    (name,) = [n for n, (_, o, _) in CONFIGS.items() if o.get("materials", {}).get("E_max_MPa") == 12000]
    copy = tmp_path / "wf"
    shutil.copytree(work, copy, symlinks=True)
    config = deep_update(yaml.safe_load((copy / "config/config.yaml").read_text()), CONFIGS[name][1])
    (copy / "config/config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    run_snakemake(copy, f"{MESH}/materials.json")
    modulus = json.loads((copy / f"{MESH}/materials.json").read_text())["E_MPa"]
    assert (modulus["min"], modulus["max"]) == (600.0, 12000.0)


def test_mesh_stage_accepts_a_null_element_target(mesh_run, tmp_path):
    """`mesh.target_elements: null` ("what the surface gives") meshes, with a readable log line."""
    work, numbers = mesh_run
    copy = tmp_path / "wf"
    shutil.copytree(work, copy, symlinks=True)
    config = yaml.safe_load((copy / "config/config.yaml").read_text())
    config["mesh"]["target_elements"] = None
    (copy / "config/config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    proc = run_snakemake(copy, f"{MESH}/mesh_quality.json")
    assert "Logging error" not in proc.stderr
    quality = json.loads((copy / f"{MESH}/mesh_quality.json").read_text())
    assert quality["inverted_elements"] == 0
    assert 0 < quality["elements"] < numbers["quality"]["elements"]  # no interior refinement
    assert "target none" in (copy / "logs/phantom/mesh_volume.log").read_text()
    quoted = re.findall(r"≈ ([\d  ]+) tetrahedra on the phantom", (REPO / "docs/mesh.md").read_text())
    assert len(quoted) == 1 and quoted_matches(quoted[0], quality["elements"]), (quoted, quality["elements"])


# ---- results/ holds only what the config asks for ----


def test_clean_stale_removes_what_the_config_no_longer_asks_for(tmp_path):
    work = make_workdir(tmp_path)
    case, (_, _, protocol) = next(
        iter(
            fe_case_scenarios(validate_config(yaml.safe_load((work / "config/config.yaml").read_text()))["fe"]).items()
        )
    )
    current = [
        "results/fall/v1.5_phi15/grf.csv",
        "results/fall/figures/fig6_grf_history.png",
        f"results/phantom/fe/{case}/summary.json",
        "results/phantom/fe/figures/fig12_von_mises.png",
        f"results/phantom/fe/solved/{protocol}.npz",
        f"results/benchmarks/phantom/fe_protocol_{protocol}.tsv",
        "results/benchmarks/fall/simulate.tsv",
        f"logs/phantom/fe_protocol_{protocol}.log",
        "logs/phantom/mesh_volume.log",
        "resources/phantom/phantom/dicom/CT0001.dcm",
        "results/provenance.json",
        "results/notes/readme.txt",  # not a dataset's folder: left alone
        "results/phantom/fe/sensitivity/table.csv",  # not an FE case's folder: left alone
    ]
    stale = [
        "results/fall/v9_phi9/grf.csv",  # scenario no longer in the grid
        "results/phantom/fe/old_phi45/summary.json",  # FE case no longer configured
        "results/phantom/fe/solved/old_protocol.npz",  # load protocol no longer listed
        "logs/phantom/fe_protocol_old_protocol.log",
        f"logs/phantom/fe_case_{case}.log",  # the one-job-per-case rule of earlier versions
        "results/benchmarks/phantom/fe_case_old_phi45.tsv",
        "results/subjects/someone/summary.csv",  # person no longer in `subjects`
        "results/forearm_02/mesh/radius.vtu",  # dataset no longer configured
        "results/benchmarks/forearm_02/mesh_volume.tsv",
        "logs/forearm_02/mesh_volume.log",
        "resources/phantom/old_phantom/dicom/CT0001.dcm",
    ]
    for name in current + stale:
        (work / name).parent.mkdir(parents=True, exist_ok=True)
        (work / name).write_text("x")
    note = run_snakemake(work, "-n", "--quiet").stderr
    assert f"{len(stale)} output folder(s)/file(s)" in note and "snakemake clean_stale" in note
    run_snakemake(work, "clean_stale")
    assert [name for name in current if not (work / name).exists()] == []
    assert [name for name in stale if (work / name).exists()] == []
    assert not (work / "results/forearm_02").exists() and not (work / "results/fall/v9_phi9").exists()
    assert "results/fall/v9_phi9" in (work / "logs/clean_stale.log").read_text()
    # the files that mark a folder as an FE case's or a scenario's are ones the rules really write there
    fe_rules, common = (REPO / "workflow/rules" / name for name in ("fe.smk", "common.smk"))
    assert set(re.findall(r'fe_case_paths\("([^"/]+)"\)', fe_rules.read_text())) & set(CASE_FILES)
    assert set(re.findall(r'"results/fall/\{scenario\}/([^"/]+)"', common.read_text())) & set(SCENARIO_FILES)
    cfg = validate_config(yaml.safe_load((work / "config/config.yaml").read_text()))
    now = {
        "fall_scenarios": scenario_names(cfg["fall"]),
        "datasets": sorted(cfg["datasets"]),
        "phantom_datasets": [name for name, entry in cfg["datasets"].items() if "phantom" in entry],
        "fe_cases": list(fe_case_scenarios(cfg["fe"])),
        "fe_protocols": cfg["fe"]["load_protocols"],
        "subjects": person_names(cfg["subjects"]),
    }
    assert stale_outputs(work, **now) == []  # nothing left: the note stays away


# ---- errors name the key the user set ----


def test_errors_name_dataset_level_overrides(mesh_run, tmp_path):
    """A seed outside the bone, with seed_mm and threshold_hu set on the dataset: the message names those."""
    work, numbers = mesh_run
    copy = tmp_path / "wf"
    shutil.copytree(work, copy, symlinks=True)
    config = yaml.safe_load((copy / "config/config.yaml").read_text())
    config["segmentation"]["select"] = "seed"
    affine = json.loads((copy / "results/phantom/ct/metadata.json").read_text())["affine"]
    corner = [affine[r][0] + affine[r][1] + affine[r][2] + affine[r][3] for r in range(3)]  # voxel (1, 1, 1): air
    config["datasets"]["phantom"].update(seed_mm=corner, threshold_hu=250)
    (copy / "config/config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    proc = run_snakemake(copy, "results/phantom/segmentation/report.json", check=False)
    assert proc.returncode != 0
    message = (copy / "logs/phantom/mesh_segment.log").read_text()
    assert "datasets.phantom.seed_mm" in message and "datasets.phantom.seed_mm" in proc.stderr
    assert "segmentation.seed_mm" not in message and "segmentation.threshold_hu" not in message
