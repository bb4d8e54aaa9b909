"""Validate a workflow configuration against ``config/config.schema.yaml``.

The schema is split into one file per stage (``config/schemas/*.yaml``)
joined with ``$ref``. Snakemake's own ``validate`` does not fill defaults
through ``$ref``, so this module does both validation and default filling,
and reports the first problem as one line naming the config key.
"""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import jsonschema
import yaml

SCHEMA_PATH = Path(__file__).resolve().parents[2] / "config" / "config.schema.yaml"


class ConfigError(ValueError):
    """A configuration value is invalid; the message names the key."""


def load_schema(path: str | Path = SCHEMA_PATH) -> dict:
    """Load a YAML schema and inline every relative-file ``$ref`` in it."""
    path = Path(path)
    schema = yaml.safe_load(path.read_text())

    def inline(node: Any, base: Path) -> Any:
        if isinstance(node, dict):
            ref = node.get("$ref")
            if isinstance(ref, str) and not ref.startswith("#"):
                target = (base / ref).resolve()
                loaded = inline(yaml.safe_load(target.read_text()), target.parent)
                loaded.pop("$schema", None)
                rest = {k: inline(v, base) for k, v in node.items() if k != "$ref"}
                return {**loaded, **rest}
            return {k: inline(v, base) for k, v in node.items()}
        if isinstance(node, list):
            return [inline(v, base) for v in node]
        return node

    return inline(schema, path.parent)


def _fill_defaults(schema: dict, instance: Any) -> None:
    """Fill ``default`` values of ``properties`` recursively, in place."""
    if not isinstance(instance, dict) or not isinstance(schema, dict):
        return
    for key, sub in schema.get("properties", {}).items():
        if key not in instance and "default" in sub:
            instance[key] = copy.deepcopy(sub["default"])
        if key in instance:
            _fill_defaults(sub, instance[key])
    extra = schema.get("additionalProperties")
    if isinstance(extra, dict):
        for key, value in instance.items():
            if key not in schema.get("properties", {}):
                _fill_defaults(extra, value)
    items = schema.get("items")
    if isinstance(items, dict) and isinstance(instance, list):
        for value in instance:
            _fill_defaults(items, value)
    for sub in schema.get("allOf", []):
        _fill_defaults(sub, instance)


def _non_finite(instance: Any, path: tuple = ()) -> tuple[tuple, float] | None:
    """The first NaN or infinite number in a config (YAML ``.nan``/``.inf``) and its key path, else None.

    JSON Schema's ``minimum``/``maximum`` comparisons are all false for NaN, so
    the schema alone would let ``.nan`` through for any number.
    """
    if isinstance(instance, float) and not math.isfinite(instance):
        return path, instance
    items = (
        instance.items() if isinstance(instance, dict) else enumerate(instance) if isinstance(instance, list) else ()
    )
    for key, value in items:
        found = _non_finite(value, (*path, key))
        if found:
            return found
    return None


def _alternatives_message(error: jsonschema.ValidationError) -> str | None:
    """``exactly one of a, b`` for a ``oneOf`` of required keys (instead of a dump of the whole entry)."""
    if error.validator != "oneOf" or not isinstance(error.instance, dict):
        return None
    branches = [branch.get("required") for branch in error.validator_value]
    if not all(isinstance(keys, list) and len(keys) == 1 for keys in branches):
        return None
    names = [keys[0] for keys in branches]
    present = [name for name in names if name in error.instance]
    given = f"{' and '.join(present)} given" if present else "none given"
    return f"give exactly one of {', '.join(names)} ({given})"


def _key_path(error: jsonschema.ValidationError) -> str:
    parts = [str(p) for p in error.absolute_path]
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        allowed = set(error.schema.get("properties", {}))
        unknown = sorted(set(error.instance) - allowed)
        if unknown:
            parts.append(unknown[0])
            return ".".join(parts) + " (unknown key)"
    return ".".join(parts) or "<root>"


def validate_config(config: dict, schema_path: str | Path = SCHEMA_PATH) -> dict:
    """Return a validated copy of ``config`` with schema defaults filled in.

    Raises
    ------
    ConfigError
        One line: ``config key <dotted.path>: <what is wrong>``; NaN and
        infinite numbers are refused wherever they are.

    Examples
    --------
    >>> cfg = validate_config({})
    >>> cfg["fall"]["formulation"]
    'paper'
    """
    schema = load_schema(schema_path)
    filled = copy.deepcopy(config) if config else {}
    for block, block_schema in schema.get("properties", {}).items():
        if "default" not in block_schema:
            filled.setdefault(block, {})  # an omitted stage block still gets its keys' defaults
    _fill_defaults(schema, filled)
    non_finite = _non_finite(filled)
    if non_finite:
        path, value = non_finite
        raise ConfigError(f"config key {'.'.join(map(str, path))}: {value} is not a finite number")
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(filled), key=lambda e: (list(e.absolute_path), e.message))
    if errors:
        error = min(errors, key=lambda e: len(list(e.absolute_path)) * -1)
        raise ConfigError(f"config key {_key_path(error)}: {_alternatives_message(error) or error.message}")
    return filled
