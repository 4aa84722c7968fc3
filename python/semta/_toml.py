"""Python values as TOML text: `set` values (Scene.set) and campaign dicts."""
import json
import math


def value(v):
    """One TOML value: what `--set section.key=VALUE` takes."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)  # a JSON string is a TOML basic string
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {value(x)}" for k, x in v.items()) + "}"
    if hasattr(v, "item"):  # a numpy scalar
        return value(v.item())
    raise TypeError(f"no TOML value for {type(v).__name__} {v!r}")


def _key(k):
    k = str(k)
    return k if k and all(c.isalnum() or c in "_-" for c in k) else json.dumps(k)


def dumps(doc):
    """A document of tables: {"campaign": {...}, "fidelity": [{...}, ...]}."""
    lines = []
    plain = {k: v for k, v in doc.items() if not isinstance(v, dict) and not _is_table_array(v)}
    for k, v in plain.items():
        lines.append(f"{_key(k)} = {value(v)}")
    for k, v in doc.items():
        if isinstance(v, dict):
            lines += ["", f"[{_key(k)}]"] + [f"{_key(a)} = {value(b)}" for a, b in v.items()]
        elif _is_table_array(v):
            for t in v:
                lines += ["", f"[[{_key(k)}]]"] + [f"{_key(a)} = {value(b)}" for a, b in t.items()]
    return "\n".join(lines).lstrip("\n") + "\n"


def _is_table_array(v):
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(isinstance(t, dict) for t in v)
