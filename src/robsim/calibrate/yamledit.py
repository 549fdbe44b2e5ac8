"""The YAML round-trip editor, now :mod:`robsim.cell.yamledit` (beside the cell-file code).

Kept so that ``robsim.calibrate.yamledit`` stays importable for code written against it.
"""

from robsim.cell.yamledit import (
    check_plain_yaml,
    format_scalar,
    insert_comment,
    node_at,
    pose_value_like,
    printable,
    update_yaml_value,
    write_yaml_value,
    yaml_value,
)

__all__ = [
    "check_plain_yaml",
    "format_scalar",
    "insert_comment",
    "node_at",
    "pose_value_like",
    "printable",
    "update_yaml_value",
    "write_yaml_value",
    "yaml_value",
]
