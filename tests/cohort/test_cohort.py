"""echofusion cohort on a local Dask cluster: three small simulated sequences, one of them broken
(a corrupt volume), a rerun after a killed cohort, and the pieces (sequence discovery, the
completeness test, Table 2 statistics)."""

import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("distributed")

from echofusion.cli.main import main  # noqa: E402
from echofusion.cohort import TaskOptions, find_cohort_sequences, run_cohort, run_is_complete  # noqa: E402
from echofusion.cohort.cluster import local_plan  # noqa: E402
from echofusion.cohort.table import describe, format_cells  # noqa: E402
from echofusion.errors import InputError  # noqa: E402
from echofusion.io import run_folder as rf  # noqa: E402
from echofusion.pipeline import PipelineConfig  # noqa: E402

RUN_OUTPUTS = (rf.TRAJECTORY, rf.FRAGMENTS, rf.MESH, rf.COMPOUNDED, rf.COVERED, rf.METRICS, rf.RECORD, rf.REPORT,
               rf.EVALUATION)

FRAMES = 4
FAST = ["--segmenter", "oracle", "--image-size", "64", "--quiet"]


@pytest.fixture(scope="module")
def cohort_folder(tmp_path_factory):
    """``a`` and ``b``: 4-frame fetal-head sweeps, 64^3 at 2 mm (seeds 20000, 20001: never used in
    training); ``broken``: a copy of ``a`` whose third volume is not a NIfTI file."""
    from echofusion.simulate import SimulationConfig, simulate_sequence

    root = tmp_path_factory.mktemp("cohort") / "seqs"
    for name, seed in (("a", 20000), ("b", 20001)):
        simulate_sequence(SimulationConfig(preset="fetal-head", frames=FRAMES, seed=seed, size=64, spacing_mm=2.0),
                          root / name, progress=False)
    shutil.copytree(root / "a", root / "broken")
    (root / "broken" / "volumes" / "0002.nii.gz").write_bytes(b"not a volume")
    (root / "notes.txt").write_text("not a sequence")   # ignored: neither a folder nor a volume file
    return root


def _options():
    return TaskOptions(segmenter="oracle", config=PipelineConfig(image_size_px=64, progress=False))


def test_cohort_of_three_with_a_broken_sequence(cohort_folder, tmp_path):
    """On an existing scheduler (a LocalCluster started here, as --scheduler ADDRESS): the broken
    sequence is a row with its error, the others are complete run folders as 'run' writes them."""
    from distributed import LocalCluster

    out = tmp_path / "out"
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        result = run_cohort(cohort_folder, out, _options(), scheduler=cluster.scheduler_address, progress=False)
    assert [r["name"] for r in result.rows] == ["a", "b", "broken"]
    assert result.complete == 2 and result.failed == 1 and result.workers == 2
    rows = {r["name"]: r for r in csv.DictReader((out / "cohort.csv").open())}
    assert rows["broken"]["status"] == "failed" and "0002.nii.gz" in rows["broken"]["error"]
    assert rows["broken"]["frames"] == "" and rows["broken"]["ate_rmse_mm"] == ""
    for name in ("a", "b"):
        run = out / "runs" / name
        assert {p.name for p in run.iterdir()} == set(RUN_OUTPUTS)   # every output of run + evaluate, nothing else
        evaluation = json.loads((run / "evaluation.json").read_text())
        metrics = json.loads((run / "metrics.json").read_text())
        row = rows[name]
        assert row["status"] == "complete" and row["error"] == "" and row["reused"] == "False"
        assert int(row["frames"]) == FRAMES == metrics["frames"]
        assert int(row["tracking_losses"]) == evaluation["tracking_losses"]
        assert int(row["longest_tracked_run"]) == evaluation["longest_tracked_run"]
        assert float(row["ate_rmse_mm"]) == pytest.approx(evaluation["ate_rmse_mm"], rel=1e-5)
        assert float(row["seconds_per_frame"]) == pytest.approx(metrics["seconds_per_frame"]["total"], rel=1e-5)
        assert row["report"] == f"runs/{name}/report.html"
    # Table 2 over the two complete runs, next to the paper's
    longest = [float(rows[n]["longest_tracked_run"]) for n in ("a", "b")]
    assert result.summary["frames"]["mean"] == FRAMES and result.summary["frames"]["n"] == 2
    assert result.summary["longest_tracked_run"]["median"] == pytest.approx(np.median(longest))
    page = (out / "cohort.html").read_text()
    assert "98.11(54.65)" in page and "5.16(3.67)" in page and "40.86(30.85)" in page
    assert "href='runs/a/report.html'" in page and "href='runs/b/report.html'" in page
    assert page.count("href='runs/") == 2 and "data:image/png;base64," in page
    assert "0002.nii.gz" in page


def test_cohort_resumes_after_being_killed(cohort_folder, tmp_path):
    """Kill a cohort (its whole process group) once its first run is complete: no summary is left;
    the rerun keeps that run as it was and completes the others."""
    seqs = tmp_path / "seqs"
    seqs.mkdir()
    for name in ("a", "b"):
        (seqs / name).symlink_to(cohort_folder / name)
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    proc = subprocess.Popen([sys.executable, "-m", "echofusion", "cohort", str(seqs), str(out), "--workers", "1",
                             *FAST], env=env, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 400
        while time.monotonic() < deadline and proc.poll() is None:
            if any(run_is_complete(out / "runs" / n) for n in ("a", "b")):
                break
            time.sleep(0.2)
        assert proc.poll() is None, "the cohort ended before it could be killed"
        first = next(n for n in ("a", "b") if run_is_complete(out / "runs" / n))
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert not (out / "cohort.csv").exists() and not (out / "cohort.html").exists()
    stamps = {p.name: p.stat().st_mtime_ns for p in (out / "runs" / first).iterdir()}
    result = run_cohort(seqs, out, _options(), workers=1, progress=False)
    assert result.complete == 2 and result.ran == 1
    by_name = {r["name"]: r for r in result.rows}
    assert by_name[first]["reused"] is True
    assert {p.name: p.stat().st_mtime_ns for p in (out / "runs" / first).iterdir()} == stamps   # not redone
    other = "b" if first == "a" else "a"
    assert by_name[other]["reused"] is False and run_is_complete(out / "runs" / other)
    # a third run has nothing left to do
    again = run_cohort(seqs, out, _options(), progress=False)
    assert again.ran == 0 and again.workers == 0 and all(r["reused"] for r in again.rows)


def test_exit_status_every_sequence_failed_and_bad_input(tmp_path, capsys):
    seqs = tmp_path / "seqs"
    (seqs / "empty").mkdir(parents=True)                # a folder with nothing: that sequence fails
    (seqs / "junk.nii.gz").write_bytes(b"junk")         # an unreadable file: that one too
    assert main(["cohort", str(seqs), str(tmp_path / "out"), "--workers", "1", *FAST]) == 1
    rows = list(csv.DictReader((tmp_path / "out" / "cohort.csv").open()))
    assert [r["status"] for r in rows] == ["failed", "failed"] and all(r["error"] for r in rows)
    capsys.readouterr()
    assert main(["cohort", str(tmp_path / "nowhere"), str(tmp_path / "out2"), *FAST]) == 2
    assert "no such sequences folder" in capsys.readouterr().err


def test_sequence_discovery(tmp_path, cohort_folder):
    entries = find_cohort_sequences(cohort_folder)
    assert [e.name for e in entries] == ["a", "b", "broken"]
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / "dataset.json").write_text(json.dumps(
        {"sequences": [{"path": str(cohort_folder / "b"), "name": "second"}, {"path": str(cohort_folder / "a")}]}))
    assert [(e.name, e.path.name) for e in find_cohort_sequences(tmp_path / "d" / "dataset.json")] == \
        [("second", "b"), ("a", "a")]
    assert find_cohort_sequences(tmp_path / "d") == find_cohort_sequences(tmp_path / "d" / "dataset.json")
    files = tmp_path / "files"
    files.mkdir()
    for name in ("x.seq.nrrd", "y.nii.gz", "readme.md"):
        (files / name).write_bytes(b"")
    (files / "out").mkdir()
    assert [e.name for e in find_cohort_sequences(files, exclude=files / "out")] == ["x", "y"]
    (files / "x.nii").write_bytes(b"")
    with pytest.raises(InputError, match="share the run folder name"):
        find_cohort_sequences(files)
    with pytest.raises(InputError, match="one sequence"):
        find_cohort_sequences(cohort_folder / "a")


def test_run_is_complete_needs_both_records_valid(tmp_path):
    """Complete = a sealed run folder (its record vouches for every file) plus a valid evaluation."""
    import numpy as np

    from echofusion.io.mesh import write_mesh

    run = tmp_path / "run"
    run.mkdir()
    assert not run_is_complete(run) and not run_is_complete(tmp_path / "missing")
    (run / "metrics.json").write_text('{"frames": 4}')
    (run / "fragments.json").write_text('{"policy": "relocalise", "frames": []}')
    (run / "trajectory.tum").write_text("")
    write_mesh(run / "mesh.ply", np.eye(3), [[0, 1, 2]])
    (run / "evaluation.json").write_text('{"frames": 4}')
    assert not run_is_complete(run)                                    # no completion record
    rf.seal(rf.RunFolder(run), range(4))
    assert run_is_complete(run)
    (run / "evaluation.json").write_text('{"frames": 4, "ate_rmse')   # cut off while written
    assert not run_is_complete(run)
    (run / "evaluation.json").write_text('{"frames": 4}')
    (run / "metrics.json").write_text('{"frames": 44}')               # a file the record does not vouch for
    assert not run_is_complete(run)


def test_local_plan_never_oversubscribes():
    assert local_plan(10, cores=16) == local_plan(10, None, 16)
    for tasks, workers, cores in ((10, None, 16), (3, None, 16), (50, None, 2), (5, 4, 2), (1, None, 8)):
        plan = local_plan(tasks, workers, cores)
        assert plan.workers == (workers or min(tasks, cores))
        assert plan.workers * plan.threads_per_task <= max(cores, plan.workers)
    assert local_plan(3, cores=16).threads_per_task == 5
    with pytest.raises(InputError):
        local_plan(3, workers=0)


def test_table2_statistics_as_the_paper_writes_them():
    s = describe([21, 91, 277, None, float("nan")])
    assert s["n"] == 3 and s["mean"] == pytest.approx(129.6667, abs=1e-4)
    assert s["std"] == pytest.approx(np.std([21, 91, 277], ddof=1)) and s["median"] == 91
    assert format_cells(s) == ("129.67(132.31)", "91", "[21, 277]")
    assert format_cells(describe([4])) == ("4.00", "4", "[4, 4]")     # one value: no std
    assert format_cells(describe([])) == ("n/a", "n/a", "n/a")
