"""Inputs: SDF records, folders, globs and path lists, named uniquely; bad arguments stop early."""
import gzip
import shutil

import pytest

from molstyle.batch.inputs import UniqueNames, count_molecules, expand, iter_entries
from molstyle.cli.main import main
from tests.batch.conftest import write_library
from tests.conftest import BUNDLED_MOLECULES


def entries(*inputs):
    files = expand([str(i) for i in inputs])
    return list(iter_entries(files, count_molecules(files)))


@pytest.fixture
def folder(tmp_path):
    """lib/ with an SDF of 3, a gzipped XYZ, a PDB in a subfolder and a note that is no molecule."""
    lib = tmp_path / "lib"
    (lib / "sub").mkdir(parents=True)
    write_library(lib / "three.sdf", 3)
    (lib / "water.xyz.gz").write_bytes(gzip.compress((BUNDLED_MOLECULES / "water.xyz").read_bytes()))
    shutil.copy(BUNDLED_MOLECULES / "4hhb.pdb", lib / "sub" / "4hhb.pdb")
    (lib / "README.md").write_text("not a molecule\n")
    return lib


def test_a_folder_is_every_molecule_file_under_it(folder):
    found = entries(folder)
    assert [(e.name, e.record) for e in found] == [
        ("4hhb", None), ("mol-1", 1), ("mol-2", 2), ("mol-3", 3), ("water", None)]
    assert all(e.text and e.error is None for e in found)


def test_a_glob_and_a_path_list(folder, tmp_path):
    assert [e.name for e in entries(str(folder / "**" / "*.pdb"))] == ["4hhb"]
    listing = tmp_path / "list.txt"
    listing.write_text("# the library\nlib/water.xyz.gz\n\nlib/sub/4hhb.pdb\nlib/missing.xyz\n")
    found = entries(listing)
    assert [e.name for e in found] == ["water", "4hhb", "missing"]
    assert found[2].error == f"{tmp_path / 'lib' / 'missing.xyz'}: no such file" and not found[2].text


def test_a_csv_list_uses_its_path_column(folder, tmp_path):
    listing = tmp_path / "list.csv"
    listing.write_text("id,path,note\n1,lib/three.sdf,x\n2,lib/water.xyz.gz,y\n")
    assert [e.name for e in entries(listing)] == ["mol-1", "mol-2", "mol-3", "water"]


def test_names_come_from_titles_or_file_names_and_are_unique(tmp_path):
    write_library(tmp_path / "a.sdf", 4, titles=["aspirin", "Aspirin", "", "x/y z"])
    write_library(tmp_path / "one.sdf", 1, titles=["the title"])
    shutil.copy(BUNDLED_MOLECULES / "water.xyz", tmp_path / "aspirin.xyz")
    found = entries(tmp_path / "a.sdf", tmp_path / "one.sdf", tmp_path / "aspirin.xyz")
    # a file of several records: titles; of one record: the file's name
    assert [e.name for e in found] == ["aspirin", "Aspirin-2", "a-3", "x-y-z", "one", "aspirin-3"]


def test_unique_names_never_repeat():
    names = UniqueNames()
    taken = [names.take(n) for n in ["a", "a-2", "a", "A", "", ""]]
    assert taken == ["a", "a-2", "a-3", "A-4", "x", "x-2"]
    assert len({t.lower() for t in taken}) == len(taken)


def test_the_same_file_twice_is_read_once(tmp_path):
    library = write_library(tmp_path / "lib.sdf", 2)
    assert len(entries(library, library, tmp_path)) == 2


@pytest.mark.parametrize("argument,expected", [
    ("nothing-here.sdf", "nothing-here.sdf: no such file or folder"),
    ("nothing-*.sdf", "nothing-*.sdf: no molecule file matches this pattern"),
])
def test_bad_arguments_stop_before_any_work(tmp_path, capsys, monkeypatch, argument, expected):
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "out"
    assert main(["batch", argument, "-o", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err == f"molview: error: {expected}\n"
    assert not out.exists()


def test_an_empty_folder_and_a_bad_style_are_errors(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    assert main(["batch", str(tmp_path / "empty"), "-o", str(tmp_path / "out")]) == 2
    assert "no molecule files in this folder" in capsys.readouterr().err
    library = write_library(tmp_path / "lib.sdf", 1)
    assert main(["batch", str(library), "-o", str(tmp_path / "out"), "--style", "eduction"]) == 2
    err = capsys.readouterr().err
    assert 'did you mean "education"' in err and err.count("\n") == 1


@pytest.mark.parametrize("args,expected", [
    (["--margin", "0.5"], "--margin 0.5: expected a framing margin from 1 to 4"),
    (["--fit", "--margin", "2"], "--fit and --margin: give one or the other"),
    (["--workers", "0"], "--workers 0: expected at least 1"),
    (["--scheduler", "tcp://127.0.0.1:1", "--executor", "process"], "needs --executor dask"),
    (["--size", "10x10"], "--size '10x10'"),
    (["--style", "default", "--style", "default"], "--style default: given twice"),
    (["--chunk", "0"], "--chunk 0: expected at least 1"),
    (["--supersample", "40"], "--supersample 40: needs a whole number from 1 to 32 at 256x256"),
])
def test_bad_options(tmp_path, capsys, args, expected):
    library = write_library(tmp_path / "lib.sdf", 1)
    assert main(["batch", str(library), "-o", str(tmp_path / "out"), "--quiet", *args]) == 2
    err = capsys.readouterr().err
    assert expected in err and err.count("\n") == 1, err
