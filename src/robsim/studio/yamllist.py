"""Append an item to a list of a user's YAML file, every other byte kept.

The list-append twin of :func:`robsim.cell.yamledit.update_yaml_value`: the studio adds a
path entry to the cell file's ``paths:`` list this way. The new item is written in block style with
the indentation of the list's first item (its mapping values in flow style); a missing list is added
as the last top-level key. The result is read back and must equal the old data with the item added.
"""

from __future__ import annotations

from typing import Any

from robsim.cell.yamledit import check_plain_yaml, format_scalar, node_at
from robsim.errors import InputError, RobSimError

__all__ = ["append_yaml_item", "flow"]


def flow(v: Any) -> str:
    """A value as one line of YAML flow text (mappings keep their key order)."""
    if isinstance(v, dict):
        return "{" + ", ".join(f"{format_scalar(str(k))}: {flow(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(flow(x) for x in v) + "]"
    return format_scalar(v)


def _item_lines(item: dict[str, Any], col: int) -> list[str]:
    """``- key: value`` lines of a mapping item whose dash stands at column ``col``."""
    if not item:
        raise InputError("a new list item must have at least one key.")
    pad = " " * col
    lines = []
    for n, (k, v) in enumerate(item.items()):
        lines.append(f"{pad}{'- ' if n == 0 else '  '}{format_scalar(str(k))}: {flow(v)}")
    return lines


def _last_line_end(text: str, i: int) -> int:
    """Index just after the line break that ends the line holding index ``i - 1`` (len(text) at the end)."""
    nl = text.find("\n", max(i - 1, 0))
    return len(text) if nl < 0 else nl + 1


def _line(prefix: str, eol: str) -> str:
    """``prefix`` ending with a line break (one added when the text ends mid-line)."""
    return prefix if (not prefix or prefix.endswith("\n")) else prefix + eol


def append_yaml_item(text: str, key: str, item: dict[str, Any], *, source_name: str = "the YAML text") -> str:
    """``text`` with ``item`` appended to the block list at the dotted ``key``.

    Parameters
    ----------
    text : the YAML document.
    key : dotted path of the list (``"paths"``); a missing top-level key is added at the end.
    item : the new entry: a mapping of scalars, lists and mappings (written in flow style per key).
    source_name : names the file in error messages.

    Raises
    ------
    InputError
        The key holds something other than a list, or a flow-style list (``[...]``) that a block
        item cannot follow.
    """
    import yaml

    check_plain_yaml(text, source_name)
    old = yaml.safe_load(text) or {}
    eol = "\r\n" if "\r\n" in text else "\n"
    _, node = node_at(text, key) if text.strip() else (None, None)
    if node is None:
        if "." in key:
            raise InputError(f"{source_name} has no list {key!r} to add to.")
        new = _line(text, eol) + f"{format_scalar(key)}:" + eol + eol.join(_item_lines(item, 2)) + eol
    elif isinstance(node, yaml.ScalarNode) and node.tag.endswith(":null"):
        at = _last_line_end(text, int(node.end_mark.index) + 1)
        new = _line(text[:at], eol) + eol.join(_item_lines(item, 2)) + eol + text[at:]
    elif not isinstance(node, yaml.SequenceNode):
        raise InputError(f"{source_name}: {key!r} is not a list.")
    elif node.flow_style and not node.value:  # "paths: []": the empty flow list gives way to a block list
        start, end = int(node.start_mark.index), int(node.end_mark.index)
        rest = text[:start].rstrip(" ") + text[end:]
        at = _last_line_end(rest, start)
        new = _line(rest[:at], eol) + eol.join(_item_lines(item, 2)) + eol + rest[at:]
    elif node.flow_style:
        raise InputError(f"{source_name}: {key!r} is a flow list ([...]); write it as a block list (one '- ' "
                         "line per item) to add to it.")
    else:
        col = int(node.start_mark.column)
        last = node.value[-1]
        end = int(last.end_mark.index)
        if isinstance(last, (yaml.MappingNode, yaml.SequenceNode)) and not last.flow_style and last.value:
            inner = last.value[-1][1] if isinstance(last, yaml.MappingNode) else last.value[-1]
            end = int(inner.end_mark.index)
        at = _last_line_end(text, end)
        new = _line(text[:at], eol) + eol.join(_item_lines(item, col)) + eol + text[at:]
    try:
        got = yaml.safe_load(new)
    except yaml.YAMLError as exc:  # pragma: no cover - a bug of ours, not of the input
        raise RobSimError(f"adding to {key!r} in {source_name} gave invalid YAML ({exc}); nothing changed.") from None
    want = _appended(old, key.split("."), item)
    if got != want:
        raise RobSimError(f"adding to {key!r} in {source_name} did not read back as written; nothing changed.")
    return new


def _appended(data: Any, parts: list[str], item: dict[str, Any]) -> Any:
    import copy

    out = copy.deepcopy(data) if data is not None else {}
    cur = out
    for p in parts[:-1]:
        cur = cur[int(p)] if isinstance(cur, list) else cur[p]
    last = parts[-1]
    if isinstance(cur, dict) and cur.get(last) is None:
        cur[last] = []
    cur[last].append(item)
    return out
