"""Streaming SDF records: one at a time from the file, errors at the file's own line."""
import gzip
import os
import threading

import pytest

from molstyle.errors import MolstyleError
from molstyle.molecule.readers.records import count_records, iter_records, parse_record, parse_text
from tests.batch.conftest import broken, sample_records, titled, write_library
from tests.conftest import BUNDLED_MOLECULES


def test_every_record_in_order_with_its_title_and_first_line(tmp_path):
    library = write_library(tmp_path / "lib.sdf", 5)
    records = list(iter_records(library))
    assert [r.number for r in records] == [1, 2, 3, 4, 5]
    assert [r.title for r in records] == [f"mol-{k}" for k in range(1, 6)]
    lines = library.read_text().split("\n")
    for record in records:
        assert lines[record.line - 1] == record.title
    molecules = [parse_record(r, str(library)) for r in records]
    formulas = [m.element_counts() for m in molecules]
    caffeine, anthracene = {"C": 8, "H": 10, "N": 4, "O": 2}, {"C": 14, "H": 10}
    assert formulas == [caffeine, anthracene, caffeine, anthracene, caffeine]
    assert molecules[0].n_bonds > 0 and molecules[0].source == str(library)


def test_records_arrive_before_the_file_is_complete(tmp_path):
    # a FIFO: the writer holds back the rest until the reader has the first record
    fifo = tmp_path / "library.sdf"
    os.mkfifo(fifo)
    first, second = (titled(t, n) for t, n in zip(sample_records(), ("one", "two")))
    got_first = threading.Event()

    def writer():
        with open(fifo, "w") as handle:
            handle.write(first + "$$$$\n")
            handle.flush()
            assert got_first.wait(20), "the reader never yielded the first record"
            handle.write(second + "$$$$\n")

    thread = threading.Thread(target=writer)
    thread.start()
    titles = []
    for record in iter_records(fifo):
        titles.append(record.title)
        got_first.set()
    thread.join()
    assert titles == ["one", "two"]


def test_a_broken_record_names_the_line_in_the_library(tmp_path):
    library = write_library(tmp_path / "lib.sdf", 3, broken_at=1)
    records = list(iter_records(library))
    good = parse_record(records[0], str(library))
    with pytest.raises(MolstyleError) as caught:
        parse_record(records[1], str(library))
    counts_line = records[1].line + 3
    assert str(caught.value).startswith(f"{library}: line {counts_line}: record 2: ")
    assert parse_record(records[2], str(library)).n_atoms > 0 and good.n_atoms > 0


def test_a_record_that_is_not_utf8_fails_alone(tmp_path):
    library = tmp_path / "lib.sdf"
    a, b = sample_records()
    library.write_bytes(a.encode() + b"$$$$\n" + b"caf\xe9\n" + b.split("\n", 1)[1].encode()
                        + b"$$$$\n" + a.encode() + b"$$$$\n")
    records = list(iter_records(library))
    assert len(records) == 3 and records[0].error is None and records[2].error is None
    with pytest.raises(MolstyleError, match=rf"{library}: line {records[1].line}: not UTF-8 text \(byte 0xe9\)"):
        parse_record(records[1], str(library))


@pytest.mark.parametrize("ending", ["$$$$\n", "$$$$", "", "$$$$\n\n\n", "$$$$\r\n"])
def test_count_matches_the_records_read(tmp_path, ending):
    a, b = sample_records()
    library = tmp_path / "lib.sdf"
    library.write_text(a + "$$$$\n" + b + ending, newline="")
    assert count_records(library) == len(list(iter_records(library))) == 2


def test_gzip_libraries_stream_too(tmp_path):
    plain = write_library(tmp_path / "lib.sdf", 4)
    packed = tmp_path / "lib.sdf.gz"
    packed.write_bytes(gzip.compress(plain.read_bytes()))
    assert [r.text for r in iter_records(packed)] == [r.text for r in iter_records(plain)]
    assert count_records(packed) == 4


def test_a_single_mol_file_is_one_record():
    records = list(iter_records(BUNDLED_MOLECULES / "caffeine.sdf"))
    assert len(records) == 1 and records[0].title == "2519"


def test_parse_text_reads_any_format():
    text = (BUNDLED_MOLECULES / "water.xyz").read_text()
    molecule = parse_text(text, "water.xyz", "lib/water.xyz")
    assert molecule.n_atoms == 3 and molecule.source == "lib/water.xyz"
    with pytest.raises(MolstyleError, match="unknown molecule format"):
        parse_text("hello\n", "notes.dat", "notes.dat")


def test_broken_helper_really_breaks_the_record():
    with pytest.raises(MolstyleError):
        from molstyle.molecule.readers import sdf
        sdf.read(broken(sample_records()[0]), "x")


def test_records_from_an_open_stream(tmp_path):
    import io
    from molstyle.molecule.readers.records import read_records
    library = write_library(tmp_path / "lib.sdf", 3)
    records = list(read_records(io.BytesIO(library.read_bytes()), "<stdin>"))
    assert [r.title for r in records] == ["mol-1", "mol-2", "mol-3"]
    assert parse_record(records[2], "<stdin>").n_atoms == 24
