"""Every rule's code fingerprint covers every library module its script reaches."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

from pipeline.codeversion import imported_modules, script_code_version

REPO = Path(__file__).resolve().parents[1]
SCRIPTS = sorted((REPO / "workflow" / "scripts").glob("*.py"))

# Run the script's imports (not its body, which needs Snakemake) and list what Python loaded.
PROBE = """
import ast, sys
tree = ast.parse(open(sys.argv[1]).read())
exec(compile(ast.Module([n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))], []), "x", "exec"))
print("\\n".join(sorted(m for m in sys.modules if m == "pipeline" or m.startswith("pipeline."))))
"""


def loaded_by_python(script: Path) -> set[str]:
    proc = subprocess.run([sys.executable, "-c", PROBE, str(script)], capture_output=True, text=True, check=True)
    return set(proc.stdout.split())


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.name)
def test_fingerprint_covers_every_module_python_loads(script):
    loaded = loaded_by_python(script)
    assert loaded, "the script imports no pipeline module"
    assert loaded <= set(imported_modules(script))


def test_every_rule_fingerprints_its_own_script():
    text = "\n".join(p.read_text() for p in sorted((REPO / "workflow" / "rules").glob("*.smk")))
    rules = re.split(r"\nrule ", text)[1:]
    with_script = [r for r in rules if "    script:" in r]
    assert len(with_script) == len(SCRIPTS)
    for rule in with_script:
        name = rule.split(":")[0]
        script = re.search(r'script:\s*"\.\./scripts/(\w+\.py)"', rule).group(1)
        assert f'code=script_code("{script}")' in rule, name


def test_editing_a_reached_module_changes_the_fingerprint(tmp_path, monkeypatch):
    # A copy of the package, so that the edit happens in a module the script reaches only indirectly
    # (fe_protocol → fe.case → fe.export → calculix.inp → tetra).
    import shutil

    shutil.copytree(REPO / "src" / "pipeline", tmp_path / "pipeline")
    monkeypatch.syspath_prepend(str(tmp_path))
    for name in [m for m in sys.modules if m == "pipeline" or m.startswith("pipeline.")]:
        monkeypatch.delitem(sys.modules, name)
    script = REPO / "workflow" / "scripts" / "fe_protocol.py"
    before = script_code_version(script)
    assert "pipeline.tetra" in imported_modules(script)
    (tmp_path / "pipeline" / "tetra.py").write_text((tmp_path / "pipeline" / "tetra.py").read_text() + "\n# edited\n")
    assert script_code_version(script) != before
    other = REPO / "workflow" / "scripts" / "fall_simulate.py"
    unchanged = script_code_version(other)
    (tmp_path / "pipeline" / "fe" / "model.py").write_text("# edited\n")
    assert script_code_version(other) == unchanged
