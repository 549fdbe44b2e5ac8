"""The ``--out`` folder of one run: checked, an earlier run's outputs removed, a journal of what is written.

``summary.json`` is the completion marker: it is removed when a run starts and written after
every other output, so it exists only beside a complete set of outputs and lists them all
(``files``). A run first removes the files an earlier run listed there, in its ``summary.json`` or
in the journal ``.robsim-pending.json`` that a run keeps of the files it is writing (so a killed
run's outputs are found too). Only names RobSim writes (:data:`OUTPUT_PATTERNS`) that are regular
files inside the folder, reached without a symlink, and not the cell file or a file it refers to
are removed; anything else, the user's own files included, stays. A run that fails removes what
it wrote. Deleting listed files, rather than writing into a staging folder and swapping it into
place, keeps whatever else the user keeps in that folder and works where the folder itself is a
mount point or a symlink.
"""

from __future__ import annotations

import fnmatch
import json
import os
import stat
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from robsim._io import write_atomic
from robsim.errors import InputError

__all__ = ["OutputFolder", "OUTPUT_PATTERNS", "MIN_FREE_BYTES"]

OUTPUT_PATTERNS = ("summary.json", "report.html", "trajectory*.csv", "program/*")
"""Names (relative to the output folder, ``/`` separated) of the files a run writes; only these
are ever removed as an earlier run's outputs (``program/*`` matches everything below program/)."""
MIN_FREE_BYTES = 16 * 2**20
"""Free space the output folder's disk must have when a run starts (the demo's outputs take 12 MB)."""
_JOURNAL = ".robsim-pending.json"
_MAX_SUMMARY_BYTES = 16 * 2**20  # an earlier summary larger than this is not read


class OutputFolder:
    """The ``--out`` folder of one run (see "The output folder" in the module docstring).

    ``prepare()`` checks it and removes an earlier run's outputs; ``writing(*names)`` journals
    names before a block writes them; ``finish()`` drops the journal after summary.json is in
    place; ``abandon()`` removes what this run wrote (a failed run).
    """

    def __init__(self, out: Path, protect: list[Path]) -> None:
        self.out = out
        self.protect = {_real(q) for q in protect}
        self.written: list[str] = []
        self.warnings: list[str] = []
        self._created = False

    # -- checks and clean-up at the start

    def prepare(self) -> None:
        """Check that the folder can take the outputs (InputError otherwise) and remove an earlier
        run's outputs."""
        out = self.out
        if out.exists() and not out.is_dir():
            raise InputError(f"--out {str(out)!r} is a file, not a folder; give a folder for the outputs.")
        try:
            if not out.exists():
                out.mkdir(parents=True)
                self._created = True
        except OSError as exc:
            raise InputError(f"cannot create the output folder {str(out)!r}: {exc.strerror or exc}.") from None
        try:
            st = os.statvfs(out)
        except OSError as exc:
            raise InputError(f"cannot use the output folder {str(out)!r}: {exc.strerror or exc}.") from None
        free = st.f_bavail * st.f_frsize
        if free < MIN_FREE_BYTES:
            self._drop_created()
            raise InputError(f"the disk of the output folder {str(out)!r} is full: {free / 2**20:.1f} MB free, a run "
                             f"needs at least {MIN_FREE_BYTES // 2**20} MB for its outputs.")  # fmt: skip
        earlier = self._earlier()
        self._journal(earlier)  # also the proof that the folder is writable
        for name in ["summary.json"] + [n for n in earlier if n != "summary.json"]:
            self._remove(name)
        self._journal([])

    def _earlier(self) -> list[str]:
        """The names an earlier run listed (its summary.json ``files`` and its journal), unchecked."""
        names: list[str] = []
        for src, key in ((self.out / "summary.json", "files"), (self.out / _JOURNAL, "files")):
            try:
                st = src.lstat()
            except FileNotFoundError:
                continue
            except OSError as exc:
                self.warnings.append(f"{src.name} of an earlier run could not be read ({exc.strerror}); the files it "
                                     "may list were left in place")  # fmt: skip
                continue
            if not stat.S_ISREG(st.st_mode) or st.st_size > _MAX_SUMMARY_BYTES:
                self.warnings.append(f"{src.name} in the output folder is not a RobSim file (not a regular file or too "
                                     "large); the files of an earlier run there were left in place")  # fmt: skip
                continue
            try:
                data = json.loads(src.read_bytes().decode("utf-8"))
                listed = data.get(key) if isinstance(data, dict) else None
                if not isinstance(listed, list):
                    raise ValueError(f"no '{key}' list")
            except (OSError, ValueError, RecursionError) as exc:
                self.warnings.append(f"{src.name} of an earlier run could not be read ({type(exc).__name__}); the files "
                                     "it may list were left in place")  # fmt: skip
                continue
            names += [n for n in listed if isinstance(n, str)]
        return list(dict.fromkeys(names))

    def _target(self, name: str) -> Path | None:
        """The file ``name`` stands for when RobSim may remove it (a RobSim output name, a regular
        file inside the folder reached without a symlink, not one of the cell's files), else None."""
        if not name or "\x00" in name or "\\" in name or name.startswith("/"):
            return None
        parts = name.split("/")
        if any(q in ("", ".", "..") for q in parts) or len(name) > 4096:
            return None
        if not _is_output_name(parts):
            return None
        here = self.out
        for q in parts[:-1]:
            here = here / q
            try:
                if not stat.S_ISDIR(here.lstat().st_mode):  # a symlinked folder is not followed
                    return None
            except OSError:
                return None
        target = here / parts[-1]
        try:
            if not stat.S_ISREG(target.lstat().st_mode):
                return None
        except OSError:
            return None
        if _real(target) in self.protect or not _real(target).is_relative_to(_real(self.out)):
            return None
        return target

    def _remove(self, name: str) -> None:
        target = self._target(name)
        if target is None:
            return
        try:
            target.unlink()
        except FileNotFoundError:
            return
        except OSError as exc:
            raise InputError(f"cannot remove {str(target)!r} of an earlier run: {exc.strerror or exc}.") from None
        folder = target.parent
        while folder != self.out:  # folders the outputs lived in go when they are empty
            try:
                folder.rmdir()
            except OSError:
                break
            folder = folder.parent

    # -- the journal

    def _journal(self, names: list[str]) -> None:
        try:
            write_atomic(self.out / _JOURNAL, (json.dumps({"files": names}, indent=1) + "\n").encode(), parents=False)
        except OSError as exc:
            self._drop_created()
            raise InputError(f"cannot write to the output folder {str(self.out)!r}: {exc.strerror or exc}.") from None

    @contextmanager
    def writing(self, *names: str) -> Iterator[None]:
        """Journal ``names`` (relative, ``/`` separated) before the block writes them; an OSError
        while writing (a disk that fills up) becomes an InputError naming the file."""
        self.written += [n for n in names if n not in self.written]
        self._journal(self.written)
        try:
            yield
        except OSError as exc:
            raise InputError(f"cannot write {names[0]!r} into the output folder {str(self.out)!r}: "
                             f"{exc.strerror or exc}.") from None

    def finish(self) -> None:
        """summary.json is in place and lists every output: the journal goes."""
        (self.out / _JOURNAL).unlink(missing_ok=True)

    def abandon(self) -> None:
        """Remove what this run wrote, the journal and a folder this run created (a failed run)."""
        for name in reversed(self.written):
            try:
                self._remove(name)
            except InputError:
                continue
        (self.out / _JOURNAL).unlink(missing_ok=True)
        self._drop_created()

    def _drop_created(self) -> None:
        if self._created:
            try:
                self.out.rmdir()
            except OSError:
                pass


def _is_output_name(parts: list[str]) -> bool:
    """``parts`` of a relative name match one of :data:`OUTPUT_PATTERNS` (``*`` within one name,
    ``program/*`` anything below program/)."""
    for pat in OUTPUT_PATTERNS:
        head, _, tail = pat.partition("/")
        if not tail and len(parts) == 1 and fnmatch.fnmatchcase(parts[0], head):
            return True
        if tail == "*" and len(parts) > 1 and parts[0] == head:
            return True
    return False


def _real(p: Path) -> Path:
    return Path(os.path.realpath(p))
