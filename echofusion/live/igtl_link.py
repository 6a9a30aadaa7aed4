"""The source of ``echofusion run --igtl HOST:PORT OUT``: 3D IMAGE messages from an OpenIGTLink
server (PLUS, 3D Slicer's OpenIGTLinkIF in server mode, a scanner's research interface), and, back
to it after each frame:

* ``TRANSFORM`` named ``HeadToVolume`` (``transform_name``): ``T_volume_from_model`` of the frame,
  i.e. where the fused head model lies in the frame's image, mm, RAS (the inverse of the pose in
  ``trajectory.tum``, converted from LPS by :mod:`echofusion.io.igtl`); sent for localised frames
  only, with the image's time stamp. In Slicer, a model placed under this transform follows the
  head in the live image.
* ``STRING`` named ``EchoFusionStatus`` (``status_name``) for every frame:
  ``frame=K status=S localised=N coverage=F`` (F: the fraction of the surface seen, or ``-``).

Messages are those of pyigtl (``pip install 'echofusion[live]'``). pyigtl keeps the newest
message of each device: when images come faster than they are processed, the newest is taken and
the ones in between are dropped (live, not a recording: ``run --follow`` reads every file).
"""

from __future__ import annotations

import numpy as np

from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io import igtl
from echofusion.live.session import LiveFrame

DEFAULT_PORT = 18944
TRANSFORM_NAME = "HeadToVolume"
STATUS_NAME = "EchoFusionStatus"


def parse_address(text: str) -> tuple[str, int]:
    """``HOST:PORT`` (or ``HOST``: port 18944, OpenIGTLink's) -> ``(host, port)``."""
    host, sep, port = str(text).rpartition(":")
    if not sep:
        host, port = text, str(DEFAULT_PORT)
    try:
        number = int(port)
    except ValueError:
        number = -1
    if not host or not 0 < number < 65536:
        raise InputError(f"--igtl wants HOST:PORT (e.g. localhost:18944), got {text!r}")
    return host, number


class IgtlSource:
    """A pyigtl client connected to ``host:port`` (it reconnects by itself when the server
    restarts). ``image_name``: take only IMAGE messages of this device (None: any)."""

    def __init__(self, host: str, port: int, image_name: str | None = None, transform_name: str = TRANSFORM_NAME,
                 status_name: str = STATUS_NAME):
        pyigtl = igtl.pyigtl()
        self.image_name, self.transform_name, self.status_name = image_name, transform_name, status_name
        self.client = pyigtl.OpenIGTLinkClient(host=host, port=port, start_now=True)
        self._image_type = pyigtl.ImageMessage
        self._first_timestamp = None
        self.received = 0

    def next_frame(self) -> LiveFrame | None:
        images = [m for m in self.client.get_latest_messages() if isinstance(m, self._image_type)
                  and (self.image_name is None or m.device_name == self.image_name)]
        if not images:
            return None
        message = max(images, key=lambda m: m.timestamp)
        volume = igtl.volume_from_message(message)
        if self._first_timestamp is None:
            self._first_timestamp = message.timestamp
        self.received += 1
        return LiveFrame(volume, float(message.timestamp - self._first_timestamp), message.device_name,
                         timestamp=message.timestamp)

    def reply(self, frame: LiveFrame, result, run) -> None:
        if result.T_model_from_volume is not None:
            T_volume_from_model = se3.invert(np.asarray(result.T_model_from_volume, float))
            self.client.send_message(igtl.transform_message(T_volume_from_model, self.transform_name,
                                                            frame.timestamp), wait=False)
        coverage = run.coverage_fraction
        text = (f"frame={result.index} status={result.status} localised={run.localised} "
                f"coverage={'-' if coverage is None else f'{coverage:.3f}'}")
        self.client.send_message(igtl.status_message(text, self.status_name, frame.timestamp), wait=False)

    def close(self) -> None:
        self._flush()
        self.client.stop()

    def _flush(self, timeout_s: float = 2.0) -> None:
        """Let the client's thread send what is queued (the last frame's answer) before it stops."""
        import time

        end = time.monotonic() + timeout_s
        while self.client.is_connected() and time.monotonic() < end:
            with self.client.lock_outgoing_messages:
                if not self.client.outgoing_messages:
                    return
            time.sleep(0.01)
