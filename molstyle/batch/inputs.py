"""A batch run's inputs: files, folders, globs and path lists, streamed as molecule texts.

Each input is a molecule file (an SDF is every one of its records), a folder
(every molecule file under it), a glob ('lib/**/*.pdb') or a .txt/.csv list of
paths (one a line, or a CSV's `path` column; relative to the list's folder).
Arguments are checked at once (a missing one is exit 2 before any work);
a bad entry inside a list is an error line in the manifest instead.
Molecules come out one at a time, their text read only when their turn comes.
"""
import csv
import glob
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Iterator, List, Optional, Sequence

from molstyle.errors import MolstyleError
from molstyle.molecule.readers import EXTENSIONS
from molstyle.molecule.readers.common import read_text
from molstyle.molecule.readers.records import count_records, is_sdf, iter_records
from molstyle.batch.job import slug

LIST_SUFFIXES = (".txt", ".csv", ".lst", ".list")
PATH_COLUMNS = ("path", "file", "filename")


@dataclass(frozen=True)
class Entry:
    """One molecule of the library, before it is parsed."""
    input: str                # the file it is in
    record: Optional[int]     # its record number in an SDF (from 1), else None
    name: str                 # unique in the run, file-name safe
    text: str                 # the record's or file's text ("" where it could not be read)
    line: int = 1             # the record's first line in the file
    error: Optional[str] = None


def expand(inputs: Sequence[str]) -> List[Path]:
    """The molecule files the arguments name, in order, each once."""
    files, seen = [], set()
    for argument in inputs:
        for path in _argument_files(str(argument)):
            key = path.resolve() if path.exists() else path
            if key not in seen:
                seen.add(key)
                files.append(path)
    if not files:
        raise MolstyleError("batch: no input molecules")
    return files


def _argument_files(argument: str) -> List[Path]:
    path = Path(argument)
    if path.is_dir():
        found = sorted(p for p in path.rglob("*") if p.is_file() and is_molecule_file(p))
        if not found:
            raise MolstyleError(f"{argument}: no molecule files in this folder "
                                f"({', '.join(sorted(EXTENSIONS))}, optionally .gz)")
        return found
    if path.is_file():
        return read_list(path) if path.suffix.lower() in LIST_SUFFIXES else [path]
    if glob.has_magic(argument):
        found = sorted(Path(p) for p in glob.glob(argument, recursive=True))
        found = [p for p in found if p.is_file() and is_molecule_file(p)]
        if not found:
            raise MolstyleError(f"{argument}: no molecule file matches this pattern")
        return found
    raise MolstyleError(f"{argument}: no such file or folder")


def is_molecule_file(path: Path) -> bool:
    name = path.name.lower()
    name = name[:-3] if name.endswith(".gz") else name
    return Path(name).suffix in EXTENSIONS


def read_list(path: Path) -> List[Path]:
    """The paths in a list file: plain lines ('#' comments), or a CSV with a path column."""
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as error:
        raise MolstyleError(f"{path}: cannot read the list of molecule files ({error})") from None
    rows = [row for row in csv.reader(text.splitlines()) if row and row[0].strip()
            and not row[0].lstrip().startswith("#")]
    column = 0
    if rows and path.suffix.lower() == ".csv":
        header = [cell.strip().lower() for cell in rows[0]]
        named = [k for k, cell in enumerate(header) if cell in PATH_COLUMNS]
        if named:
            column, rows = named[0], rows[1:]
    paths = []
    for number, row in enumerate(rows, start=1):
        if column >= len(row) or not row[column].strip():
            raise MolstyleError(f"{path}: entry {number}: no path in column {column + 1}")
        paths.append(path.parent / row[column].strip())
    if not paths:
        raise MolstyleError(f"{path}: the list of molecule files is empty")
    return paths


def count_molecules(files: Sequence[Path]) -> Dict[Path, int]:
    """Molecules per file (SDF records counted in one fast pass; unreadable files count 1)."""
    counts = {}
    for path in files:
        try:
            counts[path] = max(1, count_records(path)) if is_sdf(path) else 1
        except MolstyleError:
            counts[path] = 1
    return counts


def iter_entries(files: Sequence[Path], counts: Dict[Path, int]) -> Iterator[Entry]:
    """Every molecule of every file, in order, named uniquely."""
    names = UniqueNames()
    for path in files:
        single = counts.get(path, 1) == 1
        for record, base, text, line, error in _file_molecules(path, single):
            yield Entry(str(path), record, names.take(base), text, line, error)


def _file_molecules(path: Path, single: bool):
    """(record, name, text, first line, error) for each molecule in one file."""
    stem = _stem(path)
    if not is_sdf(path):
        try:
            yield None, stem, read_text(path), 1, None
        except MolstyleError as error:
            yield None, stem, "", 1, str(error)
        return
    number = 0
    try:
        for record in iter_records(path):
            number = record.number
            base = stem if single else (record.title or f"{stem}-{record.number}")
            yield record.number, base, record.text, record.line, record.error
    except MolstyleError as error:        # unreadable file or corrupt gzip part-way
        yield number + 1, stem if single else f"{stem}-{number + 1}", "", 1, str(error)


def _stem(path: Path) -> str:
    name = path.name[:-3] if path.name.lower().endswith(".gz") else path.name
    return Path(name).stem


class UniqueNames:
    """'aspirin', 'aspirin-2', ...: unique whatever the case (for case-blind file systems)."""

    def __init__(self):
        self._taken = set()

    def take(self, base: str) -> str:
        name = slug(base)
        candidate, n = name, 1
        while candidate.lower() in self._taken:
            n += 1
            candidate = f"{name}-{n}"
        self._taken.add(candidate.lower())
        return candidate
