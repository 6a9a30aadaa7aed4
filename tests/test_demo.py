"""`echofusion demo`: the README's main job, end to end on a tiny sequence with the shipped weights."""

import json

from echofusion.cli.main import main


def test_demo_writes_every_output(tmp_path, capsys):
    out = tmp_path / "demo"
    assert main(["demo", str(out), "--frames", "4", "--size", "96"]) == 0
    text = capsys.readouterr().out
    assert "EchoFusion demo" in text and "trajectory error" in text
    for name in ("sequence/sequence.json", "sequence/groundtruth.tum", "run/trajectory.tum", "run/fragments.json",
                 "run/mesh.ply", "run/compounded.nii.gz", "run/compounded_covered.nii.gz", "run/metrics.json",
                 "run/report.html", "run/evaluation.json"):
        assert (out / name).is_file(), name
    metrics = json.loads((out / "run" / "metrics.json").read_text())
    assert metrics["frames"] == 4 and metrics["tracked_frames"] >= 1  # the shipped U-Net finds the head
    evaluation = json.loads((out / "run" / "evaluation.json").read_text())
    assert "ate_rmse_mm" in evaluation
    # the network's labels are kept, and the evaluation scores them against the full labels
    assert len(list((out / "run" / "segmentations").glob("*.nii.gz"))) == 4
    assert evaluation["dice_mean"] is not None and evaluation["dice_mean"] > 0.8
    # a second run into the same folder is refused without --overwrite (exit 2)
    assert main(["demo", str(out), "--frames", "4", "--size", "96"]) == 2
