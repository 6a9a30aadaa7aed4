"""The Pipeline API (issue 12): frame by frame on a simulated 64^3 sequence with the oracle
segmenter, poses against the ground truth, threaded against sequential, the sector detected from
the first volumes, snapshot and finish."""

import dataclasses
import itertools
import json

import numpy as np
import pytest

from echofusion import FrameResult, Pipeline, PipelineConfig
from echofusion.geometry import se3
from echofusion.io.run_folder import read_run
from echofusion.io.sequence import read_sequence
from echofusion.segment.oracle import OracleSegmenter

CONFIG = PipelineConfig(image_size_px=96, report=False, progress=False)


@pytest.fixture(scope="module")
def sequence(tmp_path_factory):
    from echofusion.simulate import SimulationConfig, simulate_sequence

    out = tmp_path_factory.mktemp("api") / "seq"
    simulate_sequence(SimulationConfig(preset="fetal-head", frames=8, seed=5, size=64, spacing_mm=1.5), out,
                      progress=False)
    return read_sequence(out)


def pose_errors(sequence, results):
    """Per localised frame: (translation mm, rotation deg) of T_model_from_volume against the truth
    G_first^-1 G_i (the model frame is the first frame's volume frame)."""
    first = next(r for r in results if r.localised)
    G0 = sequence.groundtruth_pose(first.index)
    errors = []
    for r in results:
        if r.localised and r.fragment == 0:
            truth = se3.invert(G0) @ sequence.groundtruth_pose(r.index)
            delta = se3.invert(truth) @ r.T_model_from_volume
            errors.append((np.linalg.norm(delta[:3, 3]), se3.rotation_angle_deg(delta)))
    return np.array(errors)


@pytest.fixture(scope="module")
def sequential(sequence):
    """One frame after the other, every stage in the calling thread, via process()."""
    pipe = Pipeline(dataclasses.replace(CONFIG, lookahead=0), OracleSegmenter(sequence), sector=sequence.probe)
    return pipe, [pipe.process(sequence.volume(i), sequence.frames[i].time_s, sequence.frames[i].index)
                  for i in range(len(sequence))]


def test_process_gives_poses_near_the_truth(sequence, sequential):
    _, results = sequential
    assert all(isinstance(r, FrameResult) for r in results)
    assert [r.index for r in results] == list(range(len(sequence)))
    assert results[0].status == "initial"
    np.testing.assert_allclose(results[0].T_model_from_volume, np.eye(4), atol=1e-9)
    assert sum(r.localised for r in results) == len(sequence)
    errors = pose_errors(sequence, results)
    assert errors[:, 0].max() < 2.0 and errors[:, 1].max() < 2.0, errors
    r = results[3]
    assert r.segmentation.mask.shape == sequence.volume(3).shape
    assert {"segment", "depth", "track", "integrate"} <= set(r.seconds) and r.seconds["segment"] > 0


def assert_same_run(a, b):
    """The same statuses, the same labels, the same poses up to Open3D's own spread: the first run
    in a process can differ from the next ones by a few hundredths of a mm (more with a network's
    labels), since Open3D's ray casting grows a process-wide buffer on its first casts
    (slam/engine.py); later runs agree to 1e-6 mm (measured). The label alignment stops at steps of
    0.01 mm / 0.05 deg (VolumetricConfig), so such a start difference can survive it: 0.073 mm seen
    once in a clean-clone CI run; the bound is 0.15 mm / 0.1 deg, a tenth of the accuracy goal."""
    assert [r.status for r in a] == [r.status for r in b]
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x.segmentation.mask, y.segmentation.mask)
        delta = se3.invert(x.T_model_from_volume) @ y.T_model_from_volume
        assert np.linalg.norm(delta[:3, 3]) < 0.15 and se3.rotation_angle_deg(delta) < 0.1


def test_threaded_lookahead_gives_the_sequential_poses(sequence, sequential):
    _, results = sequential
    pipe = Pipeline.for_sequence(sequence, dataclasses.replace(CONFIG, lookahead=2), OracleSegmenter(sequence))
    assert_same_run(list(pipe.process_sequence()), results)


def test_threaded_network_segmentation_is_the_sequential_one(sequence):
    """The shipped network (OpenVINO when installed) in the background thread gives the labels and
    probabilities it gives in the calling thread, frame by frame. (The poses are not compared here:
    with a network's labels this short 64^3 sequence tracks chaotically, and Open3D's parallel
    sums make runs differ by up to millimetres whatever the threading; see docs/architecture.md.)"""
    from echofusion.pipeline import make_segmenter

    segmenter = make_segmenter("unet", sequence)
    config = dataclasses.replace(CONFIG, write_segmentations=False, compound_enabled=False, lookahead=2)
    pipe = Pipeline.for_sequence(sequence, config, segmenter)
    threaded = list(itertools.islice(pipe.process_sequence(), 4))
    assert [r.index for r in threaded] == [0, 1, 2, 3] and all(r.status != "pending" for r in threaded)
    for r in threaded:
        alone = segmenter.segment(sequence.volume(r.index))
        assert alone.mask.sum() > 1000
        np.testing.assert_array_equal(r.segmentation.mask, alone.mask)
        np.testing.assert_array_equal(r.segmentation.probability, alone.probability)


def test_sector_detected_from_the_first_volumes(sequence):
    config = dataclasses.replace(CONFIG, sector="detect", sector_frames=3)
    seen = []
    pipe = Pipeline(config, OracleSegmenter(sequence), on_result=seen.append)
    first = [pipe.process(sequence.volume(i), sequence.frames[i].time_s) for i in range(3)]
    assert [r.status for r in first[:2]] == ["pending", "pending"] and first[2].status != "pending"
    assert [r.index for r in seen] == [0, 1, 2] and seen[0].status == "initial"
    # the held frames' labels come with their results as they are decided
    for r in seen:
        np.testing.assert_array_equal(r.segmentation.mask, sequence.label(r.index).array > 0)
    for i in range(3, len(sequence)):
        pipe.process(sequence.volume(i), sequence.frames[i].time_s)
    probe, found = sequence.probe, pipe.geometry.sector
    assert np.linalg.norm(np.subtract(found.apex_mm, probe.apex_mm)) < 3.0
    assert abs(found.azimuth_fov_deg - probe.azimuth_fov_deg) < 3.0
    errors = pose_errors(sequence, pipe.results)
    assert len(errors) == len(sequence) and errors[:, 0].max() < 2.5, errors


def test_results_kept_by_the_pipeline_hold_no_labels(sequence, sequential):
    """What the pipeline keeps per frame stays small (a long scan's labels would fill the memory):
    its results are those returned, without the label."""
    pipe, results = sequential
    assert all(r.segmentation is not None for r in results)
    assert all(kept.segmentation is None for kept in pipe.results)
    assert [(k.index, k.status, k.fragment) for k in pipe.results] == [(r.index, r.status, r.fragment) for r in results]
    for kept, r in zip(pipe.results, results):
        np.testing.assert_array_equal(kept.T_model_from_volume, r.T_model_from_volume)


def test_snapshot_and_finish_write_a_complete_run(sequence, sequential, tmp_path):
    pipe, results = sequential
    snap = pipe.snapshot(compound=True)
    assert len(snap.vertices) > 100 and len(snap.triangles) > 100
    assert 0.05 < snap.coverage_fraction < 1.0
    assert snap.frames == snap.localised_frames == len(sequence)
    assert snap.compounded is not None and snap.compounded.array.max() > 0
    metrics = pipe.finish(tmp_path / "run")
    run = read_run(tmp_path / "run")
    assert run.record.frame_indices == tuple(f.index for f in sequence.frames)
    assert metrics["tracked_frames"] == len(sequence) and metrics["mesh_vertices"] == run.record.mesh_vertices
    assert metrics["input"] is None and metrics["segmenter"]["kind"] == "oracle"
    assert not (tmp_path / "run" / "segmentations").exists()   # the oracle's labels are the sequence's
    assert json.loads(run.fragments.read_text())["frames"][0]["status"] == "initial"
    assert run.compounded.is_file() and run.covered.is_file()


def test_volumes_beyond_the_memory_budget_are_spilled_and_read_back(sequence, tmp_path):
    from echofusion.pipeline.frames import FrameStore

    store = FrameStore(keep_volumes_mb=0, work_dir=tmp_path)
    volume = sequence.volume(2)
    store.keep(0, volume, None)
    assert list(tmp_path.glob(".echofusion-frames-*/*.npy"))
    again = store.volume(0)
    np.testing.assert_array_equal(again.array, volume.array)
    np.testing.assert_allclose(again.T_volume_from_index(), volume.T_volume_from_index())
    store.close()
    assert not list(tmp_path.iterdir())




def test_the_run_records_the_segmenters_test_time_flips(sequence):
    from echofusion.pipeline import make_segmenter
    from echofusion.pipeline.outputs import _describe_segmenter

    segmenter = make_segmenter("unet", sequence, flips=2)
    assert segmenter.flips == 2
    described = _describe_segmenter(segmenter)
    assert described["flips"] == 2 and described["postprocess"] == "ball" and described["kind"] == "unet"  # the fetal head's own
    from echofusion.segment.inference import DEFAULT_FLIPS

    assert _describe_segmenter(make_segmenter("unet", sequence))["flips"] == DEFAULT_FLIPS


@pytest.mark.parametrize("refine", [True, False])
def test_finish_writes_and_compounds_the_refined_poses(sequence, tmp_path, refine):
    """With ``tracking.refine`` (the default) :meth:`Pipeline.finish` aligns the main model's frames
    again against the final label models: ``trajectory.tum``, the results the pipeline keeps and the
    compounding all hold the refined poses, which stay near the truth; without it the tracked ones."""
    from echofusion.io.trajectory import read_tum

    config = dataclasses.replace(CONFIG, lookahead=0,
                                 tracking=dataclasses.replace(CONFIG.tracking, refine=refine))
    pipe = Pipeline.for_sequence(sequence, config, OracleSegmenter(sequence))
    tracked = [r.T_model_from_volume for r in pipe.process_sequence()]
    assert pipe.geometry.tracker.structure_sdf is not None      # the oracle gives the structures
    metrics = pipe.finish(tmp_path / "run")
    final = [r.T_model_from_volume for r in pipe.results]
    _, written = read_tum(read_run(tmp_path / "run").trajectory)
    np.testing.assert_allclose(written, final, atol=1e-4)
    for number, T in pipe.compounder.poses.items():
        np.testing.assert_allclose(T, final[number], atol=1e-9)
    moved = [se3.rotation_angle_deg(se3.invert(a) @ b) + np.linalg.norm(a[:3, 3] - b[:3, 3])
             for a, b in zip(tracked, final)]
    np.testing.assert_array_equal(final[0], tracked[0])       # the model frame's own frame stays put
    rebased = se3.rotation_angle_deg(pipe.geometry.tracker.T_model_from_fused)
    assert metrics["model_frame_rebased"]["deg"] == pytest.approx(rebased)
    if refine:
        assert max(moved) > 1e-3 and metrics["seconds_per_frame"]["refine"] > 0
        assert 0 < rebased < 1.0 and metrics["model_frame_rebased"]["mm"] < 1.0   # the oracle's first frame fits
        errors = pose_errors(sequence, pipe.results)
        assert errors[:, 0].max() < 2.0 and errors[:, 1].max() < 2.0, errors
    else:
        np.testing.assert_array_equal(final, tracked)
        assert metrics["model_frame_rebased"] == {"deg": 0.0, "mm": 0.0}


def test_finish_refines_without_compounding(sequence, tmp_path):
    """With ``compound_enabled`` off no frame is added to the compounding, so the refined poses go
    to the trajectory alone, not to a compounder that holds no frame (whose ``move`` raises
    ``KeyError``); no compounded volume is written."""
    from echofusion.io.trajectory import read_tum

    config = dataclasses.replace(CONFIG, lookahead=0, compound_enabled=False)
    pipe = Pipeline.for_sequence(sequence, config, OracleSegmenter(sequence))
    tracked = [r.T_model_from_volume for r in pipe.process_sequence()]
    pipe.finish(tmp_path / "run")
    run = read_run(tmp_path / "run")
    _, written = read_tum(run.trajectory)
    final = [r.T_model_from_volume for r in pipe.results]
    np.testing.assert_allclose(written, final, atol=1e-4)
    assert max(np.abs(a - b).max() for a, b in zip(tracked, final)) > 1e-6      # refined
    assert not pipe.compounder.poses and not run.compounded.exists()
