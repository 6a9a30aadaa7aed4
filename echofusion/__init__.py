"""EchoFusion: image-based tracking and reconstruction of the fetal head in 4D freehand ultrasound.

Stages (see ``DESIGN.md``): ``segment`` (residual 3D U-Net) -> ``geometry`` (sector detection,
virtual camera) -> ``depth`` (near-surface depth image) -> ``slam`` (TSDF, raycast, ICP) ->
``compound`` and ``evaluate``. ``simulate`` makes sequences with ground truth; ``io`` reads and
writes volumes, sequences and trajectories.
"""

from echofusion.errors import EchoFusionError

__version__ = "0.1.0"
__all__ = ["EchoFusionError", "__version__"]
