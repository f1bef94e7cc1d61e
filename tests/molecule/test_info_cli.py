import json
import subprocess
import sys

import pytest

from molstyle.cli.main import main


def info(capsys, *args):
    status = main(["info", *map(str, args)])
    out, err = capsys.readouterr()
    return status, out, err


def test_json_has_the_keys_scripts_rely_on(bundled, capsys):
    status, out, err = info(capsys, "--json", bundled / "caffeine.sdf")
    summary = json.loads(out)
    assert status == 0 and err == ""
    assert {k: summary[k] for k in ("format", "atoms", "bonds", "frames")} == \
        {"format": "sdf", "atoms": 24, "bonds": 25, "frames": 1}
    assert summary["elements"] == {"C": 8, "H": 10, "N": 4, "O": 2}
    assert summary["bbox"]["min"] == pytest.approx([-3.1271, -3.1973, -0.8992], abs=1e-4)
    assert summary["bbox"]["size"] == pytest.approx(
        [hi - lo for lo, hi in zip(summary["bbox"]["min"], summary["bbox"]["max"])])
    assert summary["bond_source"] == "file"


def test_json_for_a_trajectory_and_a_crystal(shared, capsys):
    trajectory = json.loads(info(capsys, "--json", shared / "water_trajectory.xyz.gz")[1])
    assert (trajectory["atoms"], trajectory["frames"], trajectory["elements"]) == (297, 100, {"H": 198, "O": 99})
    crystal = json.loads(info(capsys, "--json", shared / "nacl_rocksalt_3x3x3.extxyz")[1])
    assert crystal["format"] == "extxyz" and crystal["cell"][0] == pytest.approx([16.92, 0, 0])


def test_text_output(bundled, capsys):
    status, out, _ = info(capsys, bundled / "4hhb.pdb")
    assert status == 0
    lines = out.splitlines()
    assert lines[0] == str(bundled / "4hhb.pdb")
    assert "  atoms:    4779" in lines and "  bonds:    4636 (file+perceived)" in lines
    assert "  chains:   4" in lines
    assert any(line.startswith("  elements: C 2954, Fe 4, N 780, O 1027") for line in lines)
    assert any(line.startswith("  bbox:     min (") for line in lines)


def test_warnings_go_to_stderr(bundled, tmp_path, capsys):
    path = tmp_path / "two.sdf"
    path.write_text((bundled / "caffeine.sdf").read_text() * 2)
    status, out, err = info(capsys, "--json", path)
    assert status == 0 and json.loads(out)["records"] == 2
    assert err == "molview: warning: 2 records in the file; showing the first\n"


def test_bad_file_in_process_is_exit_2_and_one_line(tmp_path, capsys):
    path = tmp_path / "bad.xyz"
    path.write_text("5\ncomment\nC 0 0 0\n")
    status, out, err = info(capsys, "--json", path)
    assert (status, out) == (2, "")
    assert err.count("\n") == 1 and err.startswith(f"molview: error: {path}: ")


def test_bad_file_in_a_real_process(tmp_path):
    path = tmp_path / "broken.sdf"
    path.write_bytes(b"title\n\n\n  2  1  0  0  0  0            999 V2000\n\xff\xfe\n")
    result = subprocess.run([sys.executable, "-m", "molstyle", "info", str(path)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and result.stdout == ""
    assert "Traceback" not in result.stderr
    assert result.stderr.splitlines() == [f"molview: error: {path}: line 5: not UTF-8 text (byte 0xff)"]


def test_json_reports_polymer_chains_residues_and_secondary_structure(bundled, capsys, tmp_path):
    crambin = json.loads(info(capsys, "--json", bundled / "1crn.pdb")[1])
    assert (crambin["polymer_chains"], crambin["polymer_residues"]) == (1, 46)
    assert crambin["secondary_structure"] == {"helices": 2, "strands": 2, "source": "file"}
    hemoglobin = json.loads(info(capsys, "--json", bundled / "4hhb.pdb")[1])
    assert hemoglobin["polymer_chains"] == 4 and hemoglobin["polymer_residues"] == 574
    assert hemoglobin["residues"] > 574   # hemes, phosphate, waters
    bare = tmp_path / "bare.pdb"
    bare.write_text("".join(line for line in (bundled / "1crn.pdb").read_text().splitlines(True)
                            if not line.startswith(("HELIX", "SHEET"))))
    computed = json.loads(info(capsys, "--json", bare)[1])["secondary_structure"]
    assert computed["source"] == "computed" and computed["helices"] == 2
    assert "secondary_structure" not in json.loads(info(capsys, "--json", bundled / "caffeine.sdf")[1])
    status, text, _ = info(capsys, bundled / "1crn.pdb")
    assert "2 helices, 2 strands (file)" in text
