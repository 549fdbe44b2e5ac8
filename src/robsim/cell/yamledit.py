"""A YAML round-trip editor: one value replaced in a user's file, every other byte kept.

:func:`update_yaml_value` replaces the text of one node (PyYAML's marks say where it is) and
checks that the whole document reads back as the old data with only that value changed; comments,
key order, indentation, line ends and units elsewhere stay byte-identical. Why not ruamel.yaml:
``docs/calibration.md``. Poses are written in mm and deg (:func:`pose_value_like`).

This module knows YAML and poses only (no cell schema, no calibration).
"""

from __future__ import annotations

import copy
import json
import math
import os
import re
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robsim import spatial
from robsim._io import plain, write_atomic
from robsim.errors import InputError, RobSimError

__all__ = ["update_yaml_value", "write_yaml_value", "yaml_value", "pose_value_like", "check_plain_yaml", "node_at",
           "insert_comment", "format_scalar", "printable", "MAX_DEPTH"]

_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f\u2028\u2029]")  # would end a comment line or garble a terminal
MAX_DEPTH = 64
"""Deepest nesting of mappings and sequences an edited file may have."""

_POS_KEYS = ("xyz", "position", "pos", "translation", "t")
_QUAT_KEYS = ("quat", "quaternion", "q", "wxyz")
_ANGLE_KEYS = ("rpy", "abc", "wpr", "euler", "angles", "rxyz", "oat")


def _line(ev: Any) -> int:
    """The 1-based line a PyYAML parser event starts on (the parser marks every event it makes)."""
    mark = ev.start_mark
    return int(mark.line) + 1 if mark is not None else 0


def printable(text: str) -> str:
    """``text`` with every control character (and the Unicode line and paragraph separators) as
    ``?``: safe in one comment line and in a terminal."""
    return _CONTROL.sub("?", text)


def check_plain_yaml(text: str, source_name: str) -> None:
    """Refuse YAML that an in-place edit cannot treat as plain data: aliases (changing one value
    would change others, and their expansion is unbounded) and nesting deeper than
    :data:`MAX_DEPTH` levels. PyYAML's parser is not recursive, so this scan is safe on any input."""
    import yaml

    depth = 0
    try:
        for ev in yaml.parse(text, Loader=yaml.SafeLoader):
            if isinstance(ev, yaml.AliasEvent):
                raise InputError(
                    f"{source_name} line {_line(ev)}: the YAML alias *{printable(str(ev.anchor))} "
                    "cannot be edited in place; write the value out."
                )
            if isinstance(ev, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
                depth += 1
                if depth > MAX_DEPTH:
                    raise InputError(f"{source_name} line {_line(ev)}: nested deeper than {MAX_DEPTH} levels.")
            elif isinstance(ev, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
                depth -= 1
    except yaml.YAMLError as exc:
        raise InputError(f"{source_name} is not valid YAML: {_yaml_problem(exc)}") from None


def _yaml_problem(exc: Exception) -> str:
    mark = getattr(exc, "problem_mark", None)
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    return printable(f"{problem} (line {mark.line + 1})" if mark is not None else str(problem)) + "."


def format_scalar(v: Any) -> str:
    """A scalar as YAML text that PyYAML reads back as the same value (floats with a dot and a
    signed exponent, strings plain where that is unambiguous, JSON-quoted otherwise)."""
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        f = float(v)
        if math.isnan(f):
            return ".nan"
        if math.isinf(f):
            return ".inf" if f > 0 else "-.inf"
        r = repr(f)
        if "e" in r and 1e-10 <= abs(f) < 1e-4:  # 0.00001 reads better than 1.0e-05 in a cell file
            r = np.format_float_positional(f, trim="0")
        elif "e" in r:  # YAML 1.1 (PyYAML) reads a float only with a dot and a signed exponent
            m, e = r.split("e")
            r = (m if "." in m else m + ".0") + "e" + (e if e[0] in "+-" else "+" + e)
        return r
    if isinstance(v, str):
        import yaml

        try:
            plain_ok = v != "" and v == v.strip() and not any(ch in v for ch in ":#,[]{}&*!|>'\"%@`\n") and yaml.safe_load(v) == v
        except yaml.YAMLError:
            plain_ok = False
        return v if plain_ok else json.dumps(v, ensure_ascii=False)
    raise InputError(f"cannot write a {type(v).__name__} into the YAML file.")


def _fmt_flow(v: Any) -> str:
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if isinstance(v, dict):
        return "{" + ", ".join(f"{format_scalar(str(k))}: {_fmt_flow(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_fmt_flow(x) for x in v) + "]"
    return format_scalar(v)


def _fmt_block(v: Any, indent: int) -> list[str]:
    """Block-style lines (without the first line's indentation) for a mapping or sequence."""
    if isinstance(v, np.ndarray):
        v = v.tolist()
    pad = " " * indent
    lines: list[str] = []
    if isinstance(v, dict):
        for k, x in v.items():
            key = format_scalar(str(k))
            if isinstance(x, dict) and x:
                lines.append(f"{pad}{key}:")
                lines.extend(_fmt_block(x, indent + 2))
            else:
                lines.append(f"{pad}{key}: {_fmt_flow(x)}")
    else:
        for x in v:
            lines.append(f"{pad}- {_fmt_flow(x)}")
    return lines


def _node_end(node: Any) -> int:
    """Character index just after the last character of a node's own text."""
    import yaml

    if isinstance(node, yaml.MappingNode) and node.flow_style is not True and node.value:
        return _node_end(node.value[-1][1])
    if isinstance(node, yaml.SequenceNode) and node.flow_style is not True and node.value:
        return _node_end(node.value[-1])
    return int(node.end_mark.index)


def _line_start(text: str, i: int) -> int:
    return text.rfind("\n", 0, i) + 1


def _walk(root: Any, parts: list[str], source_name: str) -> tuple[Any, Any, Any]:
    """``(key node, value node, parent)`` at a dotted path; the value node is None (and the parent
    the mapping to add it to) when only the last key is missing."""
    import yaml

    node, key_node = root, None
    for depth, part in enumerate(parts):
        here = ".".join(parts[:depth]) or "the top level"
        if isinstance(node, yaml.MappingNode):
            match = [(k, v) for k, v in node.value if isinstance(k, yaml.ScalarNode) and k.value == part]
            if len(match) > 1:
                raise InputError(
                    f"{source_name} line {match[1][0].start_mark.line + 1}: key {'.'.join(parts[: depth + 1])!r} "
                    "is given twice."
                )
            if not match:
                if depth == len(parts) - 1:
                    return None, None, node
                raise InputError(f"{source_name} has no key {'.'.join(parts[: depth + 1])!r}.")
            key_node, node = match[0]
        elif isinstance(node, yaml.SequenceNode):
            try:
                node, key_node = node.value[int(part)], None
            except (ValueError, IndexError):
                raise InputError(
                    f"{source_name}: {here} is a list of {len(node.value)}; {part!r} is not an index in it."
                ) from None
        else:
            raise InputError(f"{source_name}: {here} is a single value, it has no key {part!r}.")
    return key_node, node, None


def _append_key(text: str, parent: Any, name: str, value: Any, record: str | None, eol: str, what: str) -> str:
    """``text`` with ``name: value`` added as the last entry of the block mapping ``parent``."""
    if parent.flow_style or not parent.value:
        raise InputError(f"{what} and its parent is not a block mapping to add it to.")
    col = parent.value[0][0].start_mark.column
    end = _node_end(parent.value[-1][1])
    nl = end - 1 if text[end - 1 : end] == "\n" else text.find("\n", end)
    at = len(text) if nl < 0 else nl + 1
    lines = []
    if record:
        lines.append(" " * col + "# " + record)
    if isinstance(value, dict) and value:
        lines.append(" " * col + f"{format_scalar(name)}:")
        lines.extend(_fmt_block(value, col + 2))
    else:
        lines.append(" " * col + f"{format_scalar(name)}: {_fmt_flow(value)}")
    prefix = text[:at] if (at == 0 or text[:at].endswith("\n")) else text[:at] + eol
    return prefix + eol.join(lines) + eol + text[at:]


def _replace_node(text: str, key_node: Any, node: Any, value: Any, record: str | None, eol: str) -> str:
    """``text`` with the text of ``node`` replaced by ``value`` (block style where it was a block)."""
    import yaml

    start = int(node.start_mark.index)
    end = _node_end(node)
    empty = isinstance(node, yaml.ScalarNode) and node.tag.endswith(":null") and start == end
    tail = ""
    block = not empty and isinstance(node, (yaml.MappingNode, yaml.SequenceNode)) and not node.flow_style
    if block and isinstance(value, (dict, list, tuple)) and value:
        col = node.start_mark.column
        body = _fmt_block(value, col)
        rendered = body[0][col:] + ("\n" + "\n".join(body[1:]) if len(body) > 1 else "")
    else:
        # a scalar or flow value, or a block replaced by a single value: a flow value in place
        # ("key:\n    5" is valid YAML, so the comment after "key:" survives as well)
        rendered = _fmt_flow(value)
        if empty and not text[start - 1 : start].isspace():
            rendered = " " + rendered
        if isinstance(node, yaml.ScalarNode) and node.style in ("|", ">"):
            span = text[start:end]  # a block scalar's text runs to its line break(s)
            tail = span[len(span.rstrip("\r\n")) :] or eol
    new = text[:start] + rendered.replace("\n", eol) + tail + text[end:]
    if record:
        anchor = key_node if key_node is not None else node
        ls = _line_start(new, int(anchor.start_mark.index))
        indent = new[ls : ls + len(new[ls:]) - len(new[ls:].lstrip(" "))]
        new = new[:ls] + indent + "# " + record + eol + new[ls:]
    return new


def update_yaml_value(
    text: str,
    key: str,
    value: Any,
    *,
    record: str | None = None,
    source_name: str = "the YAML text",
) -> str:
    """Replace the value at a dotted key path in YAML text, keeping everything else byte-identical.

    Parameters
    ----------
    text : str
        The YAML document.
    key : str
        Dotted path of mapping keys and sequence indices, e.g. ``"tool.tcp"``,
        ``"work_objects.0.frame"``. The last key may be new: it is then appended to its parent
        block mapping.
    value : Any
        The new value: numbers, strings, booleans, None, lists and dicts of them (numpy arrays
        become lists). It is written in flow style (``[1.0, 2.0]``) when the old value was a
        scalar or in flow style, and in block style when the old value was a block.
    record : str, optional
        A comment line (without ``#``) inserted just above the key's line with the key's
        indentation, e.g. a calibration record. Earlier records stay, so they form a history.
    source_name : str
        Names the file in error messages.

    Returns
    -------
    str
        The new text. Only the replaced value's text (comments inside a replaced block value
        included) and the inserted record differ from the input.

    Raises
    ------
    InputError
        Text that is not YAML, a missing key, a path through a non-mapping.
    """
    import yaml

    parts = key.split(".")
    if not key or any(not s for s in parts):
        raise InputError(f"{key!r} is not a dotted key path such as tool.tcp.")
    check_plain_yaml(text, source_name)
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
        old_data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise InputError(f"{source_name} is not valid YAML: {_yaml_problem(exc)}") from None
    if root is None:
        raise InputError(f"{source_name} is empty; it has no key {key!r}.")
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if record is not None and ("\n" in record or "\r" in record):
        raise InputError("a calibration record must be one line.")
    eol = "\r\n" if "\r\n" in text else "\n"
    key_node, node, parent = _walk(root, parts, source_name)
    if node is None:
        new = _append_key(text, parent, parts[-1], value, record, eol, f"{source_name} has no key {key!r}")
    else:
        new = _replace_node(text, key_node, node, value, record, eol)
    # self-check: the new value reads back and nothing else changed
    try:
        new_data = yaml.safe_load(new)
    except yaml.YAMLError as exc:  # pragma: no cover - a bug of ours, not of the input
        raise RobSimError(f"updating {key!r} produced invalid YAML: {exc}") from None
    if new_data != _set_path(old_data, parts, plain(value)):
        raise RobSimError(f"updating {key!r} in {source_name} did not read back as written; file left unchanged.")
    return new


def yaml_value(text: str, key: str, *, source_name: str = "the YAML text") -> Any:
    """The value at a dotted key path of YAML text, or None when only the last key is missing."""
    import yaml

    check_plain_yaml(text, source_name)
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise InputError(f"{source_name} is not valid YAML: {_yaml_problem(exc)}") from None
    cur = data
    parts = key.split(".")
    for depth, part in enumerate(parts):
        last = depth == len(parts) - 1
        if isinstance(cur, dict):
            if part not in cur:
                if last:
                    return None
                raise InputError(f"{source_name} has no key {'.'.join(parts[: depth + 1])!r}.")
            cur = cur[part]
        elif isinstance(cur, list) and part.lstrip("-").isdigit() and -len(cur) <= int(part) < len(cur):
            cur = cur[int(part)]
        else:
            raise InputError(f"{source_name}: {'.'.join(parts[:depth]) or 'the top level'} has no key {part!r}.")
    return cur


def node_at(text: str, key: str) -> tuple[Any, Any]:
    """``(key node, value node)`` (PyYAML nodes) at a dotted key of YAML text (mappings and list
    indices), or ``(None, None)`` when the key is missing."""
    import yaml

    node: Any = yaml.compose(text, Loader=yaml.SafeLoader)
    key_node = None
    for part in key.split("."):
        if isinstance(node, yaml.MappingNode):
            match = [(k, v) for k, v in node.value if isinstance(k, yaml.ScalarNode) and k.value == part]
            if not match:
                return None, None
            key_node, node = match[0]
        elif isinstance(node, yaml.SequenceNode) and part.isdigit() and int(part) < len(node.value):
            key_node, node = None, node.value[int(part)]
        else:
            return None, None
    return key_node, node


def insert_comment(text: str, key: str, comment: str) -> str:
    """A comment line above the line of ``key`` (which must exist), with that line's indentation."""
    key_node, node = node_at(text, key)
    anchor = key_node if key_node is not None else node
    eol = "\r\n" if "\r\n" in text else "\n"
    ls = _line_start(text, int(anchor.start_mark.index))
    indent = text[ls : ls + len(text[ls:]) - len(text[ls:].lstrip(" "))]
    return text[:ls] + indent + "# " + printable(comment) + eol + text[ls:]


def pose_value_like(
    old: Any,
    X: ArrayLike,
    *,
    angle_set: str = "rpy_deg",
    position_only: bool = False,
    decimals: int = 4,
) -> Any:
    """A pose (m) as a YAML value (mm, deg) in the shape of the value it replaces.

    Parameters
    ----------
    old : Any
        The current value: a list of 3 (x, y, z mm), 6 (x, y, z mm and three angles of
        ``angle_set`` in deg), 7 (x, y, z mm and a quaternion w, x, y, z), a 4 x 4 matrix (mm),
        a mapping with position (``xyz``/``position``/``pos``/``translation``, or ``x``, ``y``,
        ``z``), angle (``rpy``/``abc``/``wpr``/``euler``/``angles``/...) and quaternion
        (``quat``/``quaternion``/``q``) entries (a mapping without a rotation entry gets ``rpy``
        in roll-pitch-yaw degrees), or None (new key: a list of 6, or of 3 with
        ``position_only``). A full pose is not written over a position-only list. Cell-file
        frames are written with :func:`robsim.calibrate.frame_value`.
    X : (4, 4) float
        The pose, m.
    angle_set : str
        Angle set (:data:`robsim.spatial.ANGLE_SETS`) of the three angles.
    position_only : bool
        Write only the position and keep the old orientation entries (a pivot calibration
        finds no orientation).
    decimals : int
        Millimetres are rounded to this many decimals; degrees to ``decimals + 2``; quaternions
        to ``decimals + 5``.
    """
    A = np.asarray(X, dtype=np.float64)
    v = spatial.vendor_from_pose(A, angle_set)
    xyz = [round(float(c), decimals) + 0.0 for c in v[:3]]
    ang = [round(float(c), decimals + 2) + 0.0 for c in v[3:]]
    quat = [round(float(c), decimals + 5) + 0.0 for c in spatial.quat_from_matrix(A)]

    def num(x: Any) -> bool:
        return isinstance(x, (int, float)) and not isinstance(x, bool)

    if old is None:
        return xyz if position_only else xyz + ang
    if isinstance(old, list) and all(num(x) for x in old):
        if len(old) == 3:
            if not position_only:
                raise InputError(
                    f"the value {old!r} holds a position only, but the result is a full pose; write it to a "
                    "value of 6 or 7 numbers or to a mapping with position and orientation."
                )
            return xyz
        if len(old) == 6:
            return xyz + (list(old[3:]) if position_only else ang)
        if len(old) == 7:
            return xyz + (list(old[3:]) if position_only else quat)
    if isinstance(old, list) and len(old) == 4 and all(isinstance(r, list) and len(r) == 4 for r in old):
        M = np.round(A, decimals + 5)
        M[:3, 3] = np.round(A[:3, 3] * 1000.0, decimals)
        if position_only:
            M[:3, :3] = np.asarray(old, dtype=np.float64)[:3, :3]
        return [[float(c) + 0.0 for c in row] for row in M]
    if isinstance(old, dict):
        new = _pose_mapping(old, A, xyz, ang, quat, position_only, decimals)
        if new is not None:
            return new
    raise InputError(
        f"cannot tell how to write a pose over the value {old!r}: expected a list of 3, 6 or 7 numbers, "
        "a 4x4 matrix, or a mapping with xyz/position entries."
    )


def _pose_mapping(old: dict[Any, Any], A: Any, xyz: list[float], ang: list[float], quat: list[float],
                  position_only: bool, decimals: int) -> dict[Any, Any] | None:
    """A pose mapping's entries replaced in place, or None when it has no position entry."""
    new = dict(old)
    done = turned = False
    for k in old:
        lk = str(k).lower()
        if lk in _POS_KEYS:
            new[k], done = xyz, True
        elif lk in ("x", "y", "z"):
            new[k], done = xyz["xyz".index(lk)], True
        elif lk in _ANGLE_KEYS and not position_only:
            new[k], turned = ang, True
        elif lk in _QUAT_KEYS and not position_only:
            new[k], turned = quat, True
    if done and not (turned or position_only):  # the whole pose, also where the old value had no rotation
        new["rpy"] = [round(float(c), decimals + 2) + 0.0 for c in np.degrees(spatial.rpy_from_matrix(A[:3, :3]))]
    return new if done else None


def _set_path(data: Any, parts: list[str], value: Any) -> Any:
    out = copy.deepcopy(data)
    cur = out
    for part in parts[:-1]:
        cur = cur[int(part)] if isinstance(cur, list) else cur[part]
    if isinstance(cur, list):
        cur[int(parts[-1])] = value
    else:
        cur[parts[-1]] = value
    return out


def write_yaml_value(path: str | os.PathLike[str], key: str, value: Any, *, record: str | None = None) -> None:
    """:func:`update_yaml_value` on a file, written atomically."""
    p = Path(path)
    try:
        with open(p, encoding="utf-8", newline="") as f:
            text = f.read()
    except OSError as exc:
        raise InputError(f"cannot read {p}: {exc.strerror or exc}.") from exc
    write_atomic(p, update_yaml_value(text, key, value, record=record, source_name=str(p)))
