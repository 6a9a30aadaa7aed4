"""The OpenIGTLink loop on loopback with a recording stand-in for the Pipeline: IMAGE messages in
(RAS), the volumes arrive whole and in LPS, TRANSFORM (RAS) and STRING messages come back."""

import numpy as np
import pytest

from echofusion.geometry import se3
from echofusion.live.session import LiveRun, run_live
from echofusion.live.stop import StopConditions, StopWatch

from .helpers import RecordingPipeline, Scanner, random_volumes


def test_images_in_poses_and_status_out(igtl_server, tmp_path, oblique_volume):
    from echofusion.io.run_folder import read_run
    from echofusion.live.igtl_link import IgtlSource

    server, port = igtl_server
    volumes = [oblique_volume.with_array(v.array[:6, :7, :8]) for v in random_volumes(4)]
    stamps = [1000.0 + 0.2 * k for k in range(4)]
    scanner = Scanner(server, volumes, stamps)
    scanner.start()
    pipeline = RecordingPipeline()
    run = LiveRun(pipeline, tmp_path / "run", view_every=2, progress=False)
    metrics, why = run_live(IgtlSource("127.0.0.1", port), run, StopWatch(StopConditions(max_frames=4)), poll_s=0.01)
    scanner.join(60)
    assert scanner.error is None and why == "frame budget of 4 reached"
    for got, sent in zip(pipeline.volumes, volumes):
        assert got.same_grid(sent, atol=1e-4)                       # LPS, as the volume was before it was sent
        np.testing.assert_array_equal(got.array, sent.array)
    assert pipeline.times == pytest.approx([0.0, 0.2, 0.4, 0.6])     # from the messages' time stamps
    assert len(scanner.replies) == 4
    F = np.diag([-1.0, -1.0, 1.0, 1.0])
    for k, text, (matrix, T_lps, stamp) in scanner.replies:
        assert text.startswith(f"frame={k} status=tracked localised={k + 1} coverage=")
        T_model_from_volume = np.eye(4)
        T_model_from_volume[0, 3] = k                                # the stand-in's pose of frame k
        np.testing.assert_allclose(matrix, F @ se3.invert(T_model_from_volume) @ F, atol=1e-5)   # RAS on the wire
        np.testing.assert_allclose(T_lps, se3.invert(T_model_from_volume), atol=1e-5)
        assert stamp == pytest.approx(stamps[k], abs=1e-6)
    assert read_run(tmp_path / "run").record.frames == 4
