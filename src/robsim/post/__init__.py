"""Post processors: one module per controller language, one registry.

Every language module ``robsim.post.<name>`` has the same small interface::

    LANGUAGE: Language              # its declaration: name, label, extensions, flag brand, limits, ...
    NAME: str                       # LANGUAGE.name, e.g. "abb"
    EXTENSIONS: tuple[str, ...]     # LANGUAGE.extensions, file name endings it writes, e.g. (".mod",)
    write(program, *, robot=None, **options) -> PostOutput   # {file name: text}, .notes
    read(files: Mapping[str, str]) -> Program                # parses what write() produced

``write`` makes user names legal for the controller (identifier characters, length, reserved
words) and lists every change, conversion (e.g. a circle written as line segments) and split (a
long program cut into sub-programs) in ``PostOutput.notes``. Output is deterministic: the same
program gives byte-identical text. ``robot`` (a ``robsim.robots`` model) is needed only when a
target lacks the configuration flags of the language's brand; the post then derives them from the
target's joint solution (``robsim.robots.flags``).

Registry (``robsim.post._language``: the package's modules are found, not listed)::

    robsim.post.names()                               # the language names
    robsim.post.LANGUAGES["abb"]                      # the module (imported on first use)
    robsim.post.language("abb")                       # its Language declaration
    robsim.post.default_language("generic")           # the language written for a robot brand
    robsim.post.register(module_or_language)          # a language from outside the package
    robsim.post.write(program, "kuka")                # -> PostOutput
    robsim.post.write_files(program, "kuka", out_dir) # atomic; -> list of written paths
    robsim.post.read(files, "kuka")                   # -> Program
    robsim.post.read_files(paths_or_dir, "kuka")      # -> Program
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from types import ModuleType
from typing import Any

from robsim._io import stage
from robsim.errors import InputError
from robsim.post._language import Capabilities, Language, Limits, registry

__all__ = ["LANGUAGES", "PostOutput", "Language", "Limits", "Capabilities", "names", "module", "language",
           "languages", "default_language", "register", "unregister", "write", "read", "write_files", "save",
           "read_files"]


class PostOutput(dict):  # type: ignore[type-arg]
    """``{file name: text}`` written by a post, plus ``notes``: every renaming, conversion and split."""

    def __init__(self, files: Mapping[str, str] | None = None, notes: Iterable[str] = ()) -> None:
        super().__init__(files or {})
        self.notes: list[str] = list(notes)


LANGUAGES: Mapping[str, ModuleType] = registry
"""Registry of the controller languages: name -> post module (lazy)."""


def names() -> list[str]:
    """The registered language names: the package's, sorted, then those added with :func:`register`."""
    return registry.names()


def module(lang: str) -> ModuleType:
    """The post module for ``lang`` (InputError if unknown or not available in this installation)."""
    return registry[lang]


def language(lang: str) -> Language:
    """The :class:`Language` declaration of ``lang`` (InputError if unknown)."""
    return registry.language(lang)


def languages() -> list[Language]:
    """Every language's declaration, in the order of :func:`names`."""
    return registry.languages()


def default_language(brand: str) -> str:
    """The language written by default for a robot of ``brand`` (``Language.default_for``)."""
    return registry.default_for(brand)


def register(source: ModuleType | Language) -> Language:
    """Add a controller language from outside the package: a module that declares ``LANGUAGE``
    (with ``module=__name__``) and has ``write`` and ``read``, or a :class:`Language` with its
    ``writer`` and ``reader``. Its brand's flag rule must be known (``robsim.robots.flags.register``)."""
    return registry.register(source)


def unregister(lang: str) -> None:
    """Remove a language added with :func:`register`."""
    registry.unregister(lang)


def write(program: Any, lang: str, *, robot: Any = None, **options: Any) -> PostOutput:
    """Write ``program`` in language ``lang``; see the module docstring."""
    out: PostOutput = language(lang).write(program, robot=robot, **options)
    return out


def read(files: Mapping[str, str], lang: str) -> Any:
    """Parse ``{file name: text}`` written in ``lang`` back into a Program."""
    if not files:
        raise InputError(f"no {lang} program files to read.")
    return language(lang).read(files)


def write_files(program: Any, lang: str, out_dir: str | os.PathLike[str], *, robot: Any = None,
                **options: Any) -> list[Path]:
    """Write the program files into ``out_dir`` atomically; return the paths written
    (:func:`write` then :func:`save`)."""
    return save(write(program, lang, robot=robot, **options), out_dir)


def save(files: Mapping[str, str], out_dir: str | os.PathLike[str]) -> list[Path]:
    """Put already written program files ``{name: text}`` into ``out_dir``; return their paths.

    Every file is first written to a temporary name beside its target and all are renamed into
    place only when all of them are complete, so a failure never leaves a half-written program.
    """
    d = Path(out_dir)
    d.mkdir(parents=True, exist_ok=True)
    temps: list[tuple[Path, Path]] = []
    try:
        for fname, text in files.items():
            target = d / fname
            target.parent.mkdir(parents=True, exist_ok=True)
            temps.append((stage(target, text), target))
        for tmp, target in temps:
            os.replace(tmp, target)
    except BaseException:
        for tmp, _ in temps:
            tmp.unlink(missing_ok=True)
        raise
    return [t for _, t in temps]


def read_files(paths: str | os.PathLike[str] | Iterable[str | os.PathLike[str]], lang: str) -> Any:
    """Read program files (a directory, one file or several) written in ``lang``.

    A directory is read with every file whose name ends with one of the language's extensions
    (recursively, for languages that write folders). Names in the dict given to ``read`` are
    relative to the directory.
    """
    lng = language(lang)
    exts = tuple(e.lower() for e in lng.extensions)
    files: dict[str, str] = {}
    if isinstance(paths, (str, os.PathLike)) and Path(paths).is_dir():
        root = Path(paths)
        for p in sorted(root.rglob("*")):
            if p.is_file() and p.name.lower().endswith(exts) and not p.name.startswith(".robsim-"):
                files[p.relative_to(root).as_posix()] = p.read_text(encoding="utf-8")
    else:
        plist = [paths] if isinstance(paths, (str, os.PathLike)) else list(paths)
        for given in plist:
            pp = Path(given)
            if not pp.is_file():
                raise InputError(f"program file {str(pp)!r} does not exist.")
            files[pp.name] = pp.read_text(encoding="utf-8")
    if not files:
        raise InputError(f"no {lang} program files ({', '.join(exts)}) found in {str(paths)!r}.")
    return lng.read(files)
