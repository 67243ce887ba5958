"""Cases a client may run: references resolved inside configured roots, and uploaded case bundles.

A reference is a path inside a root: absolute, relative to the API's working directory (the paths the CLI
takes, ``sumo_scenarios/hazards/...``) or relative to a root. It never leaves the roots (``..``, absolute paths
elsewhere and symlinks out are all refused with the same message, which names the roots, so a client learns
nothing about files outside), and neither may any file its .sumocfg names.

An upload is a zip of a ``.sumocfg`` and its files: unpacked with every member checked (no absolute paths, no
``..``, no links, a cap on members and on the bytes actually written, whatever the headers claim, gzipped
members counted as they decompress), then every case in it must read and write nothing outside the bundle
(:func:`leapad_service.sim.case.check_contained`: includes, additional files and DTDs are checked where they
point before anything parses them, and outputs are refused) and load with the case loader, before it is moved
into the uploads folder.
"""

from __future__ import annotations

import gzip
import re
import shutil
import stat
import tempfile
import zipfile
import zlib
from pathlib import Path, PurePosixPath

from leapad_service.config import APISettings
from leapad_service.resources import scenarios_dir
from leapad_service.sim.case import CaseError, check_contained, config_files, load_case
from leapad_service.sim.case_files import OutsideError

#: the bundled benchmark (towns, route sets, hazards) next to the package in a checkout or an image
BUNDLE_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$")
_CHUNK = 1 << 16
_GZIP_MAGIC = b"\x1f\x8b"
#: the .sumocfg files of a folder a run names that are checked for files outside the roots
MAX_FOLDER_CASES = 5_000
_ABSOLUTE_PATH = re.compile(r"(?<![\w.])/[^\s:,'\"]+")


class CaseRefError(CaseError):
    """A case reference that is not a case inside the roots (the message never says which part failed)."""


class BundleError(CaseError):
    """An upload that is not an acceptable case bundle; the message says why."""


class BundleExistsError(BundleError):
    """A bundle of that name was uploaded before."""


class CaseRoots:
    """Where a run's cases may come from."""

    def __init__(self, cfg: APISettings) -> None:
        self.uploads = Path(cfg.uploads_dir).resolve()
        self.uploads.mkdir(parents=True, exist_ok=True)
        roots = cfg.case_roots if cfg.case_roots is not None else [str(scenarios_dir()), str(self.uploads)]
        self.roots = [Path(r).resolve() for r in roots]

    def resolve(self, ref: str) -> Path:
        """The case file or folder ``ref`` names, inside a root; :class:`CaseRefError` otherwise.

        ``ref`` is absolute, relative to a root, or relative to the working directory (as the CLI takes it);
        the files its .sumocfg (or those of the folder) name must lie inside the roots too.
        """
        given = Path(ref)
        candidates = [given] if given.is_absolute() else [*(root / ref for root in self.roots), given.absolute()]
        for cand in candidates:
            try:
                path = cand.resolve()
                if not any(path.is_relative_to(root) for root in self.roots):
                    continue
                if path.is_dir() or (path.is_file() and path.name.endswith(".sumocfg")):
                    self._check_inside(path, ref)
                    return path
            except (OSError, RuntimeError):  # a name too long, a loop of links: not a case
                continue
        raise CaseRefError(f"{ref[:200]!r} is not a case (.sumocfg or folder of them) inside the case roots: "
                           f"{', '.join(map(str, self.roots))} (absolute, relative to a root, or relative to "
                           "the API's working directory)")

    def _check_inside(self, path: Path, ref: str) -> None:
        # only files outside are refused here: a config that does not load fails in its run, with SUMO's reason
        configs = [path] if path.is_file() else sorted(path.rglob("*.sumocfg"))
        if len(configs) > MAX_FOLDER_CASES:
            raise CaseRefError(f"{ref[:200]!r} holds more than {MAX_FOLDER_CASES} cases: name a smaller folder")
        for cfg_file in configs:
            try:
                config_files(cfg_file, self.roots)
            except OutsideError as exc:
                shown = cfg_file.relative_to(next(r for r in self.roots if cfg_file.is_relative_to(r)))
                raise CaseRefError(f"case {shown}: {_outside_hidden(str(exc), self.roots)}") from exc
            except CaseError:
                continue

    def accept_bundle(self, archive: Path, name: str, cfg: APISettings) -> list[Path]:
        """Unpack and validate a zip bundle into ``uploads/name``; returns its case files."""
        if not BUNDLE_NAME.match(name):
            raise BundleError("name must be 1-64 letters, digits, '-' or '_', starting with a letter or digit")
        final = self.uploads / name
        if final.exists():
            raise BundleExistsError(f"a case bundle named {name!r} exists already")
        staging = Path(tempfile.mkdtemp(prefix=".upload-", dir=self.uploads))
        try:
            unpack(archive, staging, cfg.max_unpacked_bytes, cfg.max_upload_files)
            configs = validate_bundle(staging, name)
            try:
                staging.rename(final)
            except OSError as exc:
                raise BundleExistsError(f"a case bundle named {name!r} exists already") from exc
        finally:
            shutil.rmtree(staging, ignore_errors=True)
        return [final / c.relative_to(staging) for c in configs]


def _member_parts(info: zipfile.ZipInfo) -> tuple[str, ...]:
    name = info.filename.replace("\\", "/")
    parts = PurePosixPath(name).parts
    if not parts or name.startswith("/") or ".." in parts or ":" in parts[0]:
        raise BundleError(f"unsafe path in the bundle: {info.filename[:200]!r}")
    if stat.S_ISLNK(info.external_attr >> 16):
        raise BundleError(f"links are not allowed in a bundle: {info.filename[:200]!r}")
    return parts


def unpack(archive: Path, dest: Path, max_bytes: int, max_files: int) -> None:
    """Extract a zip into ``dest`` safely (see the module docstring); :class:`BundleError` on anything unsafe."""
    try:
        zf = zipfile.ZipFile(archive)
    except (zipfile.BadZipFile, OSError) as exc:
        raise BundleError(f"not a zip archive: {exc}") from exc
    with zf:
        infos = zf.infolist()
        if len(infos) > max_files:
            raise BundleError(f"the bundle holds {len(infos)} members, more than {max_files}")
        if sum(i.file_size for i in infos) > max_bytes:
            raise BundleError(f"the bundle unpacks to more than {max_bytes} bytes")
        written = inflated = 0
        root = dest.resolve()
        for info in infos:
            target = root.joinpath(*_member_parts(info))
            if not target.resolve().is_relative_to(root):
                raise BundleError(f"unsafe path in the bundle: {info.filename[:200]!r}")
            try:
                if info.is_dir():
                    target.mkdir(parents=True, exist_ok=True)
                    continue
                target.parent.mkdir(parents=True, exist_ok=True)
                with zf.open(info) as src, target.open("wb") as out:
                    while chunk := src.read(_CHUNK):
                        written += len(chunk)
                        if written > max_bytes:  # headers can lie: count what is really written
                            raise BundleError(f"the bundle unpacks to more than {max_bytes} bytes")
                        out.write(chunk)
                # SUMO (and the checks) read a gzipped file decompressed, whatever it is called: that size counts
                inflated += _gunzipped_size(target, max_bytes - written - inflated, info.filename)
            except (zipfile.BadZipFile, NotImplementedError, RuntimeError, EOFError, OSError) as exc:
                # OSError: a name too long, a member that is a file and a folder, a full disk
                raise BundleError(f"cannot unpack {info.filename[:200]!r}: {_outside_hidden(str(exc), [root])}") from exc


def _gunzipped_size(path: Path, budget: int, name: str) -> int:
    """What a gzipped file decompresses to, streamed, :class:`BundleError` past ``budget``; 0 for other files."""
    with path.open("rb") as raw:
        if raw.read(2) != _GZIP_MAGIC:
            return 0
        raw.seek(0)
        size = 0
        try:
            with gzip.GzipFile(fileobj=raw) as gz:
                while chunk := gz.read(_CHUNK):
                    size += len(chunk)
                    if size > budget:
                        raise BundleError(f"the bundle unpacks to more than the allowed bytes ({name[:200]!r} "
                                          "decompresses past them)")
        except (gzip.BadGzipFile, EOFError, zlib.error) as exc:
            raise BundleError(f"{name[:200]!r} is not a valid gzip file: {exc}") from exc
        return size


def _outside_hidden(message: str, roots: list[Path], shown_as: str | None = None) -> str:
    """A message with the server's own paths out: the roots' by their names, any other absolute path masked."""
    for root in roots:
        message = message.replace(str(root), shown_as or root.name)
    return _ABSOLUTE_PATH.sub("<a path outside the bundle>", message)


def validate_bundle(root: Path, name: str) -> list[Path]:
    """Every ``.sumocfg`` in the bundle loads and uses only files inside it; returns them."""
    configs = sorted(root.rglob("*.sumocfg"))
    if not configs:
        raise BundleError("the bundle holds no .sumocfg")
    root = root.resolve()
    for cfg_file in configs:
        shown = f"{name}/{cfg_file.relative_to(root)}"
        try:
            # first where every file points, with nothing outside opened; then what the loop itself reads
            check_contained(cfg_file, [root])
            load_case(cfg_file, roots=[root])
        except CaseError as exc:
            # paths inside the bundle are shown by their bundle name; the server's other paths never
            raise BundleError(f"{shown}: {_outside_hidden(str(exc), [root], name)}") from exc
    return configs
