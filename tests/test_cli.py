"""The command line: bad input gives one line on stderr and exit status 2, never a traceback."""

import subprocess
import sys

import numpy as np
import pytest

from echofusion.cli.main import COMMANDS, build_parser, main
from echofusion.io.volume import Volume, write_volume


def _run(*args):
    return subprocess.run([sys.executable, "-m", "echofusion", *args], capture_output=True, text=True, timeout=300)


def test_help_lists_commands():
    text = build_parser().format_help()
    assert "info" in text and "convert" in text


def test_every_command_module_has_the_interface():
    import importlib
    import importlib.util

    for module in COMMANDS.values():
        name = f"echofusion.cli.{module}"
        if importlib.util.find_spec(name):
            m = importlib.import_module(name)
            assert callable(m.add_arguments) and callable(m.run) and m.HELP


def _bad_path_commands():
    """Every registered command that takes an input path first."""
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    out = []
    for name, p in sub.choices.items():
        positionals = [a for a in p._actions if not a.option_strings and a.dest != "help"]
        if positionals and name not in ("demo", "simulate", "simulate-dataset"):
            out.append((name, len(positionals)))
    return out


@pytest.mark.parametrize("command,n_positional", _bad_path_commands())
def test_bad_path_exit_2_one_line(tmp_path, command, n_positional):
    args = [str(tmp_path / "does-not-exist")] + [str(tmp_path / f"out{i}") for i in range(1, n_positional)]
    extra = ["--poses", str(tmp_path / "nope.tum")] if command == "compound" else []
    result = _run(command, *args, *extra)
    assert result.returncode == 2, result.stderr
    lines = [l for l in result.stderr.splitlines() if l.strip()]
    assert len(lines) == 1, result.stderr
    assert "Traceback" not in result.stderr


def test_info_and_convert(tmp_path, capsys):
    folder = tmp_path / "plain"
    for i in range(2):
        write_volume(Volume(np.full((4, 5, 6), i, np.uint8)), folder / f"{i}.nii.gz")
    assert main(["info", str(folder), "--json"]) == 0
    assert '"frames": 2' in capsys.readouterr().out
    assert main(["convert", str(folder), str(tmp_path / "s.seq.nrrd")]) == 0
    assert main(["convert", str(folder), str(tmp_path / "s.seq.nrrd")]) == 2  # exists
    assert main(["info", str(tmp_path / "s.seq.nrrd")]) == 0


def test_2d_image_and_nan_via_cli(tmp_path):
    import SimpleITK as sitk

    sitk.WriteImage(sitk.GetImageFromArray(np.zeros((10, 12), np.uint8)), str(tmp_path / "flat.nrrd"))
    result = _run("info", str(tmp_path / "flat.nrrd"))
    assert result.returncode == 2 and "Traceback" not in result.stderr


def test_compound_refuses_zero_spacing(tmp_path, capsys):
    """--spacing-mm 0 is an error (it once fell back silently to the 0.75 mm default)."""
    from echofusion.io.trajectory import write_tum

    folder = tmp_path / "plain"
    for i in range(2):
        write_volume(Volume(np.full((8, 8, 8), 50 * i, np.uint8)), folder / f"{i}.nii.gz")
    write_tum(tmp_path / "poses.tum", [0.0, 1.0], [np.eye(4), np.eye(4)])
    assert main(["compound", str(folder), str(tmp_path / "c.nii.gz"), "--poses", str(tmp_path / "poses.tum"),
                 "--spacing-mm", "0", "--sector", "none"]) == 2
    assert "spacing" in capsys.readouterr().err
    assert not (tmp_path / "c.nii.gz").exists()


def test_run_help_documents_the_exit_status_of_a_run_without_the_target(capsys):
    import pytest

    from echofusion.cli.main import main

    with pytest.raises(SystemExit):
        main(["run", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "Exit status: 0 done, 2 bad input or settings, 3 done but the target was localised in no frame" in text
