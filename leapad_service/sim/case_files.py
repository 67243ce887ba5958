"""Reading the files a SUMO case is made of the way SUMO reads them, and no further: plain or gzipped XML,
``<include>``d files, comma-separated file lists and SUMO's time values.

Case files may come from an upload, so every file is streamed through expat within bounds:

* no DTD at all (``<!DOCTYPE``): SUMO's files need none, and a DTD is how entities (internal ones that
  expand a kilobyte into gigabytes, external ones that read other files) get in;
* the bytes a file decompresses to are counted while it streams, so a gzip bomb stops at the cap;
* one token (a tag with its attributes, a comment) may not grow past :data:`MAX_TOKEN_BYTES` and one
  top-level element past :data:`MAX_ELEMENT_BYTES`, nor nest deeper than :data:`MAX_DEPTH`; text content is
  not kept (SUMO reads attributes only);
* with ``roots``, every file a case names (``<include href>`` among them) must lie inside one of them. That is
  checked on the name before the file is opened, with one message whether or not it exists, so an upload
  learns nothing about the files outside.
"""

from __future__ import annotations

import gzip
import xml.etree.ElementTree as ET
import xml.parsers.expat as expat
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import IO, cast

from sumolib.miscutils import parseTime

from leapad_service.errors import LeapadError

#: a .sumocfg holds a few dozen options: a megabyte of one is an attack, not a case
MAX_CONFIG_BYTES = 1 << 20
#: what one route, additional or included file may decompress to (uploads are capped by their bundle's size)
MAX_FILE_BYTES = 8 << 30
MAX_TOKEN_BYTES = 1 << 20
MAX_ELEMENT_BYTES = 8 << 20
MAX_DEPTH = 32
#: includes per file read (fan-out counts: a file including another twice, which includes a third twice, ...)
MAX_INCLUDES = 256
MAX_INCLUDE_DEPTH = 8
#: files in one SUMO list option
MAX_LIST_FILES = 256
_CHUNK = 1 << 16
_GZIP_MAGIC = b"\x1f\x8b"
#: an element's rough footprint in memory besides its attributes (object, attribute dict, list slot)
_NODE_BYTES = 256


class CaseError(LeapadError, ValueError):
    """A case that cannot be run; the message says what to fix. Also the base of the case errors (references,
    selections, uploads: see :mod:`leapad_service.errors`), every one a ``ValueError``."""


class OutsideError(CaseError):
    """A case that names a file outside the folders it is confined to."""


def confine(path: Path, roots: Sequence[Path] | None, what: str, written: str) -> Path:
    """``path`` resolved; with ``roots``, :class:`CaseError` unless it lies inside one of them.

    The check looks at the name only (symlinks resolved), before anything opens the file, and the message
    is the same whether the file exists or not. ``written`` is the name as the case wrote it. SUMO expands
    ``${VAR}`` in file names, so a name with ``$`` could point anywhere once expanded: it is refused too.
    """
    try:
        resolved = path.resolve()
    except (OSError, RuntimeError) as exc:
        raise CaseError(f"{what} '{written[:200]}' cannot be resolved: {type(exc).__name__}") from exc
    if roots is None:
        return resolved
    if "$" in written or not any(resolved.is_relative_to(root) for root in roots):
        raise OutsideError(f"{what} '{written[:200]}' is outside the case's folder: every file a case names must "
                        "be inside it (no absolute paths elsewhere, no '..' out of it, no links out, no '$')")
    return resolved


def split_file_list(value: str, base: Path, roots: Sequence[Path] | None = None, what: str = "file") -> list[Path]:
    """The files of a SUMO list option, resolved against ``base`` (the folder of the file that names them).

    SUMO splits these lists on commas only and strips the blanks around each name, so ``a.xml, b.xml`` is two
    files and ``my routes.xml`` one. With ``roots`` each must lie inside them (see :func:`confine`).
    """
    names = [part.strip() for part in value.split(",") if part.strip()]
    if len(names) > MAX_LIST_FILES:
        raise CaseError(f"a list of {len(names)} {what}s is more than the {MAX_LIST_FILES} a case may name")
    return [confine(base / name, roots, what, name) for name in names]


def _open(path: Path, what: str) -> IO[bytes]:
    if not path.is_file():
        raise CaseError(f"{what} not found: {path}")
    raw = path.open("rb")
    # gzip is recognised by its magic bytes, as SUMO does, whatever the file is called
    if raw.read(2) == _GZIP_MAGIC:
        raw.seek(0)
        return cast(IO[bytes], gzip.GzipFile(fileobj=raw, mode="rb"))
    raw.seek(0)
    return raw


class _Collector:
    """expat handlers that build the elements at ``depth`` (with their children, without text) and queue them
    as each one completes; every bound of the module docstring is checked here."""

    def __init__(self, what: str, path: Path, depth: int) -> None:
        self.what, self.path, self.keep = what, path, depth
        self.depth = 0
        self.stack: list[ET.Element] = []
        self.done: list[ET.Element] = []
        self.size = 0
        self.active = True  #: a handler ran since the last look (see :meth:`_parse`)

    def fail(self, message: str) -> CaseError:
        return CaseError(f"{self.what} {self.path}: {message}")

    def start(self, tag: str, attrs: dict[str, str]) -> None:
        self.active = True
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise self.fail(f"elements nest deeper than {MAX_DEPTH} levels")
        if self.depth < self.keep:
            return
        el = ET.Element(tag, attrs) if self.depth == self.keep else ET.SubElement(self.stack[-1], tag, attrs)
        if self.depth == self.keep:
            self.size = 0
        self.size += _NODE_BYTES + len(tag) + sum(len(k) + len(v) for k, v in attrs.items())
        if self.size > MAX_ELEMENT_BYTES:
            raise self.fail(f"an element <{self.stack[0].tag if self.stack else tag}> is larger than "
                            f"{MAX_ELEMENT_BYTES >> 20} MiB")
        self.stack.append(el)

    def end(self, _tag: str) -> None:
        self.active = True
        if self.depth >= self.keep:
            el = self.stack.pop()
            if self.depth == self.keep:
                self.done.append(el)
        self.depth -= 1

    def seen(self, *_args: object) -> None:
        self.active = True

    def no_dtd(self, *_args: object) -> None:
        raise self.fail("declares a DTD (<!DOCTYPE>): SUMO's files need none, and entities are not read")

    def no_entity(self, *_args: object) -> int:
        raise self.fail("refers to an external entity: entities are not read")


def _parse(path: Path, what: str, depth: int, max_bytes: int) -> Iterator[ET.Element]:
    """The elements at ``depth`` of one file, each complete when it is yielded (1: the root, 2: the top level)."""
    collector = _Collector(what, path, depth)
    parser = expat.ParserCreate()
    parser.StartElementHandler = collector.start
    parser.EndElementHandler = collector.end
    # text arrives chunk by chunk and is dropped; comments and PIs arrive whole: each one proves progress
    parser.CharacterDataHandler = parser.CommentHandler = parser.ProcessingInstructionHandler = collector.seen
    parser.StartDoctypeDeclHandler = parser.EntityDeclHandler = collector.no_dtd
    parser.ExternalEntityRefHandler = collector.no_entity
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    read = since = 0
    try:
        with _open(path, what) as fh:
            while chunk := fh.read(_CHUNK):
                read += len(chunk)
                if read > max_bytes:
                    raise collector.fail(f"decompresses to more than {max_bytes} bytes")
                parser.Parse(chunk, False)
                # expat buffers an unfinished token: no handler for this long means one token is that big
                since = 0 if collector.active else since + len(chunk)
                collector.active = False
                if since > MAX_TOKEN_BYTES:
                    raise collector.fail(f"holds an XML token (a tag, a comment) longer than {MAX_TOKEN_BYTES} bytes")
                yield from collector.done
                collector.done.clear()
            parser.Parse(b"", True)
            yield from collector.done
    except expat.ExpatError as exc:
        raise CaseError(f"{what} is not valid XML: {path}: {exc}") from exc
    except (OSError, EOFError, gzip.BadGzipFile) as exc:
        raise CaseError(f"{what} cannot be read: {path}: {exc}") from exc


def parse_root(path: Path, what: str, max_bytes: int = MAX_CONFIG_BYTES) -> ET.Element:
    """The root element of a small XML file (a ``.sumocfg``), plain or gzipped, without its text."""
    for root in _parse(path, what, 1, max_bytes):
        return root
    raise CaseError(f"{what} is not valid XML: {path}: no root element")


def iter_top_level(path: Path, what: str, roots: Sequence[Path] | None = None, *,
                   max_bytes: int = MAX_FILE_BYTES) -> Iterator[ET.Element]:
    """Stream the elements directly below the root of a route or additional file, plain or gzipped.

    ``<include href="..."/>`` elements are replaced by the top-level elements of the file they name (relative
    to the including file), as SUMO does; with ``roots`` each must lie inside them, checked before it is
    opened. Each element is complete (children included) when it is yielded and dropped afterwards, so a file
    of millions of trips is read in constant memory.
    """
    for _, el in iter_with_files(path, what, roots, max_bytes=max_bytes):
        yield el


def iter_with_files(path: Path, what: str, roots: Sequence[Path] | None = None, *,
                    max_bytes: int = MAX_FILE_BYTES) -> Iterator[tuple[Path, ET.Element]]:
    """:func:`iter_top_level` with the file each element is written in (included ones name their own), the base
    of the relative file names it holds."""
    yield from _top_level(path.resolve(), what, roots, max_bytes, (), [MAX_INCLUDES])


def _top_level(path: Path, what: str, roots: Sequence[Path] | None, max_bytes: int, stack: tuple[Path, ...],
               budget: list[int]) -> Iterator[tuple[Path, ET.Element]]:
    if path in stack:
        raise CaseError(f"{what} includes itself: {' -> '.join(str(p) for p in (*stack, path))}")
    if len(stack) >= MAX_INCLUDE_DEPTH:
        raise CaseError(f"{what} {path}: includes nest deeper than {MAX_INCLUDE_DEPTH} files")
    for el in _parse(path, what, 2, max_bytes):
        href = el.get("href")
        if el.tag != "include" or not href:
            yield path, el
            continue
        budget[0] -= 1
        if budget[0] < 0:
            raise CaseError(f"{what} {stack[0] if stack else path}: more than {MAX_INCLUDES} includes")
        target = confine(path.parent / href, roots, "included file", href)
        yield from _top_level(target, "included file", roots, max_bytes, (*stack, path), budget)


def sumo_time(value: str | None, what: str, begin: float | None = None) -> float | None:
    """A SUMO time value in seconds (``12.5``, ``14:17:00``, ``1:02:00:00``; ``begin`` for the value ``begin``);
    None for the values decided at run time (``triggered``, ``containerTriggered``, ``split``) and a missing one."""
    if value == "begin":
        return begin
    if value is None or value in ("triggered", "containerTriggered", "split"):
        return None
    try:
        return cast(float | None, parseTime(value))  # sumolib is untyped; None for its special time strings
    except (ValueError, IndexError) as exc:
        raise CaseError(f"{what}: '{value}' is not a time") from exc


#: elements whose ``file`` attribute names definitions SUMO reads, not an output it writes
_READS_FILE = frozenset({"rerouter", "variableSpeedSign", "VSS"})
#: attributes naming a file SUMO or sumo-gui reads (images, 3D models, includes)
_INPUT_ATTRS = frozenset({"imgFile", "osgFile", "href"})
#: output names that write nothing
_NO_OUTPUT = frozenset({"NUL", "nul", "/dev/null"})


def file_names(el: ET.Element) -> Iterator[tuple[str, str, bool]]:
    """(tag, file name, whether SUMO writes it) for every file ``el`` and its children name.

    Outputs are named by attributes (``file`` of detectors and edge/lane data, ``output`` of calibrators,
    ``dest`` of timed events, anything ending in ``file`` or ``output``) and by generic parameters
    (``<param key="device.ssm.file" .../>``, an actuated light's ``<param key="file" .../>``). The rule is
    broad on purpose: an attribute that might name a file is a file.
    """
    for node in el.iter():
        for name, value in node.attrib.items():
            lower = name.lower()
            if name in _INPUT_ATTRS or (lower == "file" and node.tag in _READS_FILE):
                yield node.tag, value, False
            elif (lower == "dest" or lower.endswith(("file", "output"))) and value not in _NO_OUTPUT:
                yield node.tag, value, True
        key = node.get("key", "").lower()
        if node.tag == "param" and key.endswith(("file", "output")) and node.get("value") not in _NO_OUTPUT:
            yield f"param {key}", node.get("value", ""), True
