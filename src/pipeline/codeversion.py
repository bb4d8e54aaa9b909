"""Fingerprints of the library code a workflow script runs, used as Snakemake params.

Snakemake re-runs a rule when its params change but does not look inside imported modules, so each
rule passes ``script_code_version(<its script>)`` as a param. The modules are found from the import
graph — every ``pipeline`` module the script imports, transitively, with the packages that contain
them (their ``__init__`` runs on import) — so editing any module a script reaches re-runs exactly the
rules whose scripts reach it, and no hand-written list can fall behind the imports.
"""

from __future__ import annotations

import ast
import hashlib
import importlib.util
import os
from functools import lru_cache
from pathlib import Path

PACKAGE = "pipeline"


def _package_root() -> Path:
    spec = importlib.util.find_spec(PACKAGE)
    if spec is None or not spec.submodule_search_locations:
        raise ModuleNotFoundError(f"code_version: package {PACKAGE!r} not found")
    return Path(next(iter(spec.submodule_search_locations)))


def _module_file(name: str) -> Path | None:
    """Source file of a ``pipeline`` module or package, or None if ``name`` is not a module.

    Found on disk from the package's folder, without importing anything: importing a module to locate
    it would load numpy, scipy and matplotlib on every Snakemake start.
    """
    parts = name.split(".")
    if parts[0] != PACKAGE:
        return None
    base = _package_root().joinpath(*parts[1:])
    for candidate in (base / "__init__.py", base.with_suffix(".py")):
        if candidate.is_file():
            return candidate
    return None


def _file_imports(path: Path, module: str | None) -> frozenset[str]:
    """:func:`_imports` of a file, parsed once per version of it.

    Every rule's fingerprint walks the same shared modules; keyed by the file's modification time and size,
    so an edit made while the process runs is still seen.
    """
    stat = path.stat()
    return _parsed_imports(str(path), module, stat.st_mtime_ns, stat.st_size)


@lru_cache(maxsize=4096)
def _parsed_imports(path: str, module: str | None, mtime_ns: int, size: int) -> frozenset[str]:
    return frozenset(_imports(Path(path).read_text(), module))


def _imports(source: str, module: str | None) -> set[str]:
    """Dotted names of the ``pipeline`` modules an AST imports (``from m import x`` tries ``m.x``)."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level and module:
                parent = module.split(".")[: -node.level]
                base = ".".join([*parent, *([base] if base else [])])
            found.add(base)
            found.update(f"{base}.{alias.name}" for alias in node.names)
    return {name for name in found if name == PACKAGE or name.startswith(PACKAGE + ".")}


def imported_modules(script: str | os.PathLike) -> list[str]:
    """Every ``pipeline`` module a script reaches through imports, sorted.

    Parameters
    ----------
    script : path
        A Python file (a workflow script or a library module).

    Returns
    -------
    list of str
        Dotted module names, including the packages on the way (``pipeline``, ``pipeline.fe`` …).

    Examples
    --------
    >>> import pipeline.codeversion as cv
    >>> "pipeline.codeversion" in imported_modules(cv.__file__)
    False
    >>> imported_modules(cv.__file__)
    []
    """
    pending = sorted(_imports(Path(script).read_text(), None))
    seen: set[str] = set()
    while pending:
        name = pending.pop()
        if name in seen:
            continue
        path = _module_file(name)
        if path is None:  # ``from pipeline.x import some_function``: not a module
            continue
        seen.add(name)
        parts = name.split(".")
        pending += [".".join(parts[:i]) for i in range(1, len(parts))]
        own = name if path.name != "__init__.py" else f"{name}.__init__"
        pending += sorted(_file_imports(path, own) - seen)
    return sorted(seen)


def code_version(*modules: str) -> str:
    """Short SHA-256 of the source of the given modules (each package counted by its ``__init__``).

    Examples
    --------
    >>> len(code_version("pipeline.codeversion"))
    16
    """
    digest = hashlib.sha256()
    for name in sorted(set(modules)):
        path = _module_file(name)
        if path is None:
            raise ModuleNotFoundError(f"code_version: no module named {name!r}")
        digest.update(name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def script_code_version(script: str | os.PathLike) -> str:
    """Fingerprint of a workflow script and every ``pipeline`` module it reaches.

    The script itself is included, since Snakemake does not re-run a rule when only its script changed.
    """
    digest = hashlib.sha256(Path(script).read_bytes())
    digest.update(code_version(*imported_modules(script)).encode())
    return digest.hexdigest()[:16]
