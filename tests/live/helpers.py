"""Shared by the live tests: a writer thread that exports volumes into a folder as a scanner would,
and a recording stand-in for the Pipeline (to test the live layer alone)."""

from __future__ import annotations

import json
import os
import threading
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from echofusion.io.volume import Volume, write_volume


def encoded(volume: Volume, tmp: Path) -> bytes:
    """The bytes of ``volume`` as a .nii.gz file."""
    write_volume(volume, tmp)
    data = tmp.read_bytes()
    tmp.unlink()
    return data


class Exporter(threading.Thread):
    """Writes ``volumes`` into ``folder`` as ``NNNN.nii.gz``: by default under a temporary name,
    then renamed; frame ``slow`` under its final name in two halves with ``pause_s`` between them,
    and, during that pause, the next frame complete (so the slow one must hold it back);
    ``then_stop``: create ``folder/STOP`` after the last one."""

    def __init__(self, folder: Path, volumes, slow: int | None = None, pause_s: float = 1.0, gap_s: float = 0.05,
                 then_stop: bool = False):
        super().__init__(daemon=True)
        self.folder, self.volumes, self.slow, self.pause_s, self.gap_s = Path(folder), list(volumes), slow, pause_s, gap_s
        self.then_stop = then_stop
        self.error = None

    def _renamed(self, k: int, data: bytes) -> None:
        part = self.folder / f"{k:04d}.nii.gz.part"
        part.write_bytes(data)
        os.rename(part, self.folder / f"{k:04d}.nii.gz")

    def run(self):
        try:
            scratch = self.folder.parent / f".{self.folder.name}-scratch.nii.gz"
            data = [encoded(v, scratch) for v in self.volumes]
            k = 0
            while k < len(data):
                if k == self.slow:
                    with open(self.folder / f"{k:04d}.nii.gz", "wb") as f:
                        f.write(data[k][: len(data[k]) // 2])
                        f.flush()
                        if k + 1 < len(data):
                            self._renamed(k + 1, data[k + 1])
                        time.sleep(self.pause_s)
                        f.write(data[k][len(data[k]) // 2:])
                    k += 2
                else:
                    self._renamed(k, data[k])
                    k += 1
                time.sleep(self.gap_s)
            if self.then_stop:
                (self.folder / "STOP").touch()
        except BaseException as exc:  # noqa: BLE001 - reported by the test
            self.error = exc


class RecordingPipeline:
    """Stands in for :class:`echofusion.Pipeline` in the tests of the live layer: keeps every
    volume it is given; the pose of frame k is a translation by k mm; the fused surface grows by a
    cap of a sphere per frame; :meth:`finish` writes a complete, minimal run folder."""

    def __init__(self):
        self.volumes, self.times, self.results = [], [], []

    def process(self, volume, time_s=None, frame_index=None):
        k = len(self.volumes)
        self.volumes.append(volume)
        self.times.append(time_s)
        T = np.eye(4)
        T[0, 3] = k
        result = SimpleNamespace(index=k, frame_index=frame_index, time_s=time_s, status="tracked", reason="",
                                 fragment=0, T_model_from_volume=T, seconds={}, segmentation=None)
        self.results.append(result)
        return result

    def snapshot(self):
        import open3d as o3d

        m = o3d.geometry.TriangleMesh.create_sphere(radius=30.0, resolution=40)
        v, t = np.asarray(m.vertices), np.asarray(m.triangles)
        z = v[t].mean(axis=1)[:, 2] / 30.0
        keep = t[z > 1 - 2 * min(len(self.volumes) / 10, 1)]
        return SimpleNamespace(vertices=v, triangles=keep)

    def finish(self, out, overwrite=False):
        from echofusion.io.mesh import write_mesh
        from echofusion.io.run_folder import seal, write_run
        from echofusion.io.trajectory import write_tum

        with write_run(out, overwrite=overwrite) as run:
            n = len(self.volumes)
            poses = [np.eye(4) for _ in range(n)]
            for k, T in enumerate(poses):
                T[0, 3] = k
            write_tum(run.trajectory, self.times, poses)
            run.fragments.write_text(json.dumps({"policy": "relocalise", "main_fragment": 0, "frames": [
                {"index": k, "time_s": t, "status": "tracked", "fragment": 0} for k, t in enumerate(self.times)],
                "fragments": [{"id": 0, "trajectory": "trajectory.tum"}]}))
            write_mesh(run.mesh, np.zeros((0, 3)), np.zeros((0, 3), int))
            run.metrics.write_text(json.dumps({"frames": n, "tracked_frames": n, "tracking_losses": 0}))
            seal(run, frame_indices=range(n), mesh_vertices=0, mesh_triangles=0)
        return {"frames": n, "tracked_frames": n, "tracking_losses": 0}


def random_volumes(n: int, shape=(12, 14, 16), seed: int = 0) -> list[Volume]:
    rng = np.random.default_rng(seed)
    return [Volume(rng.random(shape, dtype=np.float32), spacing_zyx_mm=(1.0, 1.5, 2.0)) for _ in range(n)]


class Scanner(threading.Thread):
    """An OpenIGTLink server as PLUS or Slicer runs it, on loopback: sends ``volumes`` as IMAGE
    messages (RAS) one at a time, each after the status (STRING) of the one before came back, and
    collects what comes back: ``replies`` = [(frame k, STRING text, None or (the TRANSFORM's matrix
    as sent (RAS), the pose it holds in LPS, its time stamp))]."""

    def __init__(self, server, volumes, timestamps, status_name="EchoFusionStatus", transform_name="HeadToVolume",
                 reply_timeout_s=120.0):
        super().__init__(daemon=True)
        self.server, self.volumes, self.timestamps = server, list(volumes), list(timestamps)
        self.status_name, self.transform_name, self.reply_timeout_s = status_name, transform_name, reply_timeout_s
        self.replies, self.error = [], None

    def run(self):
        from echofusion.io.igtl import image_message, pose_from_transform_message

        try:
            deadline = time.monotonic() + self.reply_timeout_s
            while not self.server.is_connected():
                if time.monotonic() > deadline:
                    raise TimeoutError("the client did not connect")
                time.sleep(0.02)
            for k, (volume, stamp) in enumerate(zip(self.volumes, self.timestamps)):
                self.server.send_message(image_message(volume, "Image_Reference", timestamp=stamp), wait=True)
                status = self.server.wait_for_message(self.status_name, timeout=self.reply_timeout_s)
                if status is None:
                    raise TimeoutError(f"no status for frame {k}")
                transform = self.server.wait_for_message(self.transform_name, timeout=0)
                self.replies.append((k, status.string, None if transform is None else
                                     (np.asarray(transform.matrix, float), pose_from_transform_message(transform),
                                      transform.timestamp)))
        except BaseException as exc:  # noqa: BLE001 - reported by the test
            self.error = exc


def free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]
