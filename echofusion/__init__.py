"""EchoFusion: image-based tracking and reconstruction of the fetal head in 4D freehand ultrasound.

Stages (see ``DESIGN.md``): ``segment`` (residual 3D U-Net) -> ``geometry`` (sector detection,
virtual camera) -> ``depth`` (near-surface depth image) -> ``slam`` (TSDF, raycast, ICP) ->
``compound`` and ``evaluate``. The API: ``from echofusion import Pipeline, PipelineConfig, FrameResult``
(:mod:`echofusion.pipeline`). ``simulate`` makes sequences with ground truth; ``io`` reads and
writes volumes, sequences and trajectories.
"""

from echofusion.errors import EchoFusionError

__version__ = "0.1.0"
__all__ = ["EchoFusionError", "Pipeline", "PipelineConfig", "FrameResult", "Snapshot", "run_pipeline",
           "__version__"]
_PIPELINE = ("Pipeline", "PipelineConfig", "FrameResult", "Snapshot", "run_pipeline")


def __getattr__(name):
    """``from echofusion import Pipeline`` (and the other names of the API), imported on first use so
    that ``import echofusion.io...`` and the CLI's start stay light."""
    if name in _PIPELINE:
        import echofusion.pipeline as pipeline

        return getattr(pipeline, name)
    raise AttributeError(f"module 'echofusion' has no attribute {name!r}")
