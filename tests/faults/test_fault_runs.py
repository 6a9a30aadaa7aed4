"""The run folder: a rerun never deletes a complete run, an unfinished run is never taken as
finished, one overwrite rule, a lock against two writers, stale partials of dead processes cleaned
(issue 13, items 4, 5, 6, 9, 13, 14)."""

import json
import os
import signal
import subprocess
import sys

import pytest
from fault_helpers import one_line_error, partials, run_cli

from echofusion.cli.main import main
from echofusion.errors import InputError, OutputError
from echofusion.io.output import claim_output, clean_stale_partials, staged_folder
from echofusion.io.run_folder import RECORD, read_run


def record_of(run):
    return json.loads((run / RECORD).read_text())


def test_a_complete_run_has_its_record(complete_run, sequence):
    run = read_run(complete_run)
    assert run.record.frame_indices == tuple(range(6)) and run.record.mesh_vertices > 0
    listed = set(run.record.files)
    assert {"trajectory.tum", "fragments.json", "mesh.ply", "compounded.nii.gz", "metrics.json"} <= listed
    assert all((complete_run / name).stat().st_size == size for name, size in run.record.files.items())
    metrics = json.loads((complete_run / "metrics.json").read_text())
    assert metrics["mesh_vertices"] == run.record.mesh_vertices


def test_a_failing_rerun_keeps_the_complete_run(run_copy, sequence, tmp_path):
    before = record_of(run_copy)
    bad = tmp_path / "bad.toml"
    bad.write_text("[compound]\nspacing_mm = 0\n")
    rc, _, err = run_cli("run", sequence, run_copy, "--segmenter", "oracle", "--config", bad, "--overwrite")
    assert one_line_error(rc, err), err
    assert record_of(run_copy) == before and read_run(run_copy)


def test_a_rerun_failing_mid_way_keeps_the_complete_run(run_copy, sequence, small_config, monkeypatch, capsys):
    import echofusion.slam.tracker as tracker

    before = record_of(run_copy)
    calls = {"n": 0}
    original = tracker.Tracker.track

    def failing(self, *a, **k):
        calls["n"] += 1
        if calls["n"] == 3:
            raise OutputError("simulated failure at frame 3")
        return original(self, *a, **k)

    monkeypatch.setattr(tracker.Tracker, "track", failing)
    assert main(["run", str(sequence), str(run_copy), "--segmenter", "oracle", "--config", str(small_config),
                 "--overwrite", "--quiet"]) == 2
    assert record_of(run_copy) == before and read_run(run_copy)
    assert not partials(run_copy.parent)


def test_one_overwrite_rule(run_copy, sequence, tmp_path):
    """Without --overwrite an existing OUT is refused by every command; compound never writes onto an input."""
    rc, _, err = run_cli("run", sequence, run_copy, "--segmenter", "oracle")
    assert one_line_error(rc, err) and "--overwrite" in err, err
    volume = sequence / "volumes" / "0001.nii.gz"
    size = volume.stat().st_size
    for extra in ([], ["--overwrite"]):
        rc, _, err = run_cli("compound", sequence, volume, "--poses", sequence / "groundtruth.tum", *extra)
        assert one_line_error(rc, err), err
    assert volume.stat().st_size == size
    existing = tmp_path / "c.nii.gz"
    existing.write_text("mine")
    rc, _, err = run_cli("compound", sequence, existing, "--poses", sequence / "groundtruth.tum")
    assert one_line_error(rc, err) and "--overwrite" in err, err
    assert existing.read_text() == "mine"


def kill_at(kill_point: str, args: list) -> int:
    """Run ``echofusion ARGS`` in a process that SIGKILLs itself at ``kill_point``: "frame3" (in the
    tracker's 4th frame) or "record" (every output written but the completion record)."""
    code = f"""
import os, signal, sys
import echofusion.slam.tracker as tracker
import echofusion.io.run_folder as run_folder
point = {kill_point!r}
if point == "frame3":
    original, n = tracker.Tracker.track, [0]
    def track(self, *a, **k):
        n[0] += 1
        if n[0] == 4:
            os.kill(os.getpid(), signal.SIGKILL)
        return original(self, *a, **k)
    tracker.Tracker.track = track
else:
    def seal(*a, **k):
        os.kill(os.getpid(), signal.SIGKILL)
    run_folder.seal = seal      # the pipeline seals through run_folder.seal
from echofusion.cli.main import main
sys.exit(main({[str(a) for a in args]!r}))
"""
    return subprocess.run([sys.executable, "-c", code], capture_output=True, timeout=300).returncode


@pytest.mark.parametrize("kill_point", ["frame3", "record"])
def test_a_killed_run_is_never_taken_as_finished(sequence, small_config, tmp_path, kill_point):
    out = tmp_path / "run"
    rc = kill_at(kill_point, ["run", sequence, out, "--segmenter", "oracle", "--config", small_config, "--quiet"])
    assert rc == -signal.SIGKILL
    assert not out.exists()                          # OUT appears only once complete
    left = partials(tmp_path)
    assert left                                       # the killed process's staging folder
    if kill_point == "record":                        # every output but the record was written there
        assert (left[0] / "mesh.ply").is_file() and (left[0] / "metrics.json").is_file()
        with pytest.raises(InputError, match="not a complete run"):
            read_run(left[0])
        rc, _, err = run_cli("evaluate", sequence, left[0])
        assert one_line_error(rc, err) and "not a complete run" in err, err
    # the next run cleans the dead process's leftovers and completes
    assert main(["run", str(sequence), str(out), "--segmenter", "oracle", "--config", str(small_config),
                 "--quiet"]) == 0
    assert read_run(out) and not partials(tmp_path)


def test_a_killed_rerun_keeps_the_complete_run(run_copy, sequence, small_config):
    before = record_of(run_copy)
    rc = kill_at("frame3", ["run", sequence, run_copy, "--segmenter", "oracle", "--config", small_config,
                            "--overwrite", "--quiet"])
    assert rc == -signal.SIGKILL
    assert record_of(run_copy) == before and read_run(run_copy)


def test_evaluate_refuses_runs_without_a_record_or_with_a_truncated_mesh(run_copy, sequence):
    mesh = run_copy / "mesh.ply"
    data = mesh.read_bytes()
    mesh.write_bytes(data[: len(data) // 3])       # a truncated mesh: a few vertices only
    rc, _, err = run_cli("evaluate", sequence, run_copy)
    assert one_line_error(rc, err) and "mesh.ply" in err, err
    mesh.write_bytes(data)
    assert run_cli("evaluate", sequence, run_copy)[0] == 0
    (run_copy / RECORD).unlink()                     # what a run of an older EchoFusion, or a killed one, looks like
    rc, _, err = run_cli("evaluate", sequence, run_copy)
    assert one_line_error(rc, err) and "not a complete run" in err, err


def test_evaluate_refuses_a_mesh_the_run_did_not_record(run_copy, sequence):
    """Another whole mesh of the same byte size but other counts than the record is not the run's."""
    doc = record_of(run_copy)
    doc["mesh_vertices"] += 1
    (run_copy / RECORD).write_text(json.dumps(doc))
    rc, _, err = run_cli("evaluate", sequence, run_copy)
    assert one_line_error(rc, err) and "not the run's mesh" in err, err


def test_a_second_writer_into_one_out_refuses(sequence, small_config, tmp_path):
    out = tmp_path / "run"
    with claim_output(out, folder=True):
        rc, _, err = run_cli("run", sequence, out, "--segmenter", "oracle", "--config", small_config)
        assert one_line_error(rc, err) and "another echofusion process" in err and str(os.getpid()) in err, err
        with pytest.raises(OutputError, match="another echofusion process"):
            with claim_output(out, folder=True):
                pass
    assert not (tmp_path / ".run.lock").exists()
    with claim_output(out, folder=True):         # free again
        pass


def test_stale_partials_of_dead_processes_are_cleaned(tmp_path):
    out = tmp_path / "labels"
    code = ("import os, signal, sys\nfrom echofusion.io.output import staged_folder\n"
            f"with staged_folder({str(out)!r}) as s:\n"
            "    (s / '0000.nii.gz').write_text('half')\n"
            "    os.kill(os.getpid(), signal.SIGKILL)\n")
    assert subprocess.run([sys.executable, "-c", code]).returncode == -signal.SIGKILL
    stale = partials(tmp_path)
    assert len(stale) == 1 and stale[0].name.startswith(".labels.partial-")
    with staged_folder(tmp_path / "other") as s:   # a partial of a live process is kept
        assert clean_stale_partials(s) == [] and s.exists()
    assert clean_stale_partials(out) == stale and not partials(tmp_path)


def test_segment_killed_leaves_nothing_a_rerun_keeps(tmp_path):
    """A SIGKILLed `segment` leaves its hidden staging folder; the rerun removes it."""
    import numpy as np

    from echofusion.io.volume import Volume, write_volume

    seq = tmp_path / "vols"
    for i in range(3):
        write_volume(Volume(np.zeros((16, 16, 16), np.uint8)), seq / f"{i}.nii.gz")
    out = tmp_path / "labels"
    code = f"""
import os, signal, sys
import echofusion.segment.inference as inference
original = inference.load_segmenter
def load(*a, **k):
    seg = original(*a, **k)
    inner, n = seg.segment, [0]
    def segment(volume, **kw):
        n[0] += 1
        if n[0] == 2:
            os.kill(os.getpid(), signal.SIGKILL)
        return inner(volume, **kw)
    seg.segment = segment
    return seg
inference.load_segmenter = load
from echofusion.cli.main import main
sys.exit(main(["segment", {str(seq)!r}, {str(out)!r}, "--backend", "torch"]))
"""
    assert subprocess.run([sys.executable, "-c", code], capture_output=True).returncode == -signal.SIGKILL
    assert partials(tmp_path) and not out.exists()
    assert main(["segment", str(seq), str(out), "--backend", "torch"]) == 0
    assert not partials(tmp_path) and len(list(out.glob("*.nii.gz"))) == 3
