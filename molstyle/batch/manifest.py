"""The manifest: one row per molecule and style, journalled as the run goes.

While a run works, finished rows are appended (in input order) to
DIR/manifest.csv.part and flushed, so a killed run leaves what it did. At the
end the journal becomes manifest.csv (a rename) and manifest.json (streamed
from it). `--resume` reads both files for the hashes of images already made.
Nothing here holds a whole library in memory.
"""
import csv
import json
import os
from pathlib import Path
from typing import Dict, Iterator, List, Set

from molstyle.batch.files import replacing
from molstyle.batch.job import HASH_LENGTH

CSV, JSON, PART = "manifest.csv", "manifest.json", "manifest.csv.part"
FIELDS = ("index", "name", "style", "input", "record", "output", "status", "error", "ms", "hash")
OK, SKIPPED, ERROR = "ok", "skipped", "error"   # skipped: made by an earlier run, same hash
DONE = (OK, SKIPPED)


class Journal:
    """manifest.csv.part, appended row by row."""

    def __init__(self, out_dir: Path):
        self.path = Path(out_dir) / PART
        self._handle = open(self.path, "w", encoding="utf-8", newline="")
        self._writer = csv.DictWriter(self._handle, FIELDS, lineterminator="\n")
        self._writer.writeheader()
        self.counts = {OK: 0, SKIPPED: 0, ERROR: 0}

    def write(self, rows: List[Dict]) -> None:
        for row in rows:
            self._writer.writerow(row)
            self.counts[row["status"]] += 1

    def flush(self) -> None:
        """Into the kernel's hands: a killed run keeps it (no fsync: power loss is not the case
        to pay a disk sync per chunk for)."""
        self._handle.flush()

    def close(self) -> None:
        if not self._handle.closed:
            self._handle.close()


def read_rows(path: Path) -> Iterator[Dict]:
    """The rows of a manifest CSV; a row cut short by a kill is left out."""
    try:
        handle = open(path, encoding="utf-8", newline="")
    except FileNotFoundError:
        return
    with handle:
        reader = csv.DictReader(handle)
        if tuple(reader.fieldnames or ()) != FIELDS:
            return
        for row in reader:
            if None not in row and None not in row.values() and len(row["hash"]) == HASH_LENGTH:
                yield row


def previous_hashes(out_dir: Path) -> Set[str]:
    """Hashes of every image an earlier (finished or killed) run made in out_dir."""
    found = set()
    for name in (CSV, PART):
        found.update(row["hash"] for row in read_rows(Path(out_dir) / name) if row["status"] in DONE)
    return found


def finish(journal: Journal, tmp: Path, header: Dict) -> Path:
    """The journal becomes manifest.csv; manifest.json holds the same rows and the run's header."""
    journal.close()
    out_dir = journal.path.parent
    with replacing(out_dir / JSON, tmp) as handle:
        text = json.dumps(header, indent=1)
        handle.write(text[:text.rindex("}")].rstrip() + ',\n "items": [')
        for k, row in enumerate(read_rows(journal.path)):
            handle.write(("\n  " if k == 0 else ",\n  ") + json.dumps(typed(row)))
        handle.write("\n ]\n}\n")
    os.replace(journal.path, out_dir / CSV)
    return out_dir / CSV


def typed(row: Dict) -> Dict:
    """A CSV row with numbers as numbers and empty cells as null (for JSON readers)."""
    out = dict(row)
    out["index"] = int(row["index"])
    out["record"] = int(row["record"]) if row["record"] else None
    out["ms"] = float(row["ms"]) if row["ms"] else None
    for key in ("error", "output"):
        out[key] = row[key] or None
    return out
