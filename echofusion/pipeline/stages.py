"""The pipeline's stages, one function each, over the stage objects, timed by one helper.

Per frame: :func:`segment` (the segmenter, the label kept for ``segmentations/``) ->
:func:`depth` (the near-surface depth image from the volume's virtual camera) -> :func:`label`
(the label's boundary for the volumetric alignment) -> :func:`track` (localise and fuse) ->
:func:`compound` (a frame of the main model into the compounded volume). The
first three need no state of earlier frames, so they may run ahead in a background thread
(:func:`prepare`); :func:`track` runs in frame order. :func:`make_geometry` builds the stage
objects once the sector is known (sector -> camera -> depth renderer, tracker, label observer).

Times: every stage adds its seconds to the frame's ``seconds`` dict through :func:`timed`
(the tracker reports its own sub-stages: raycast, track, integrate, relocalise, volumetric).
"""

from __future__ import annotations

import contextlib
import dataclasses
import time

import numpy as np

from echofusion.geometry import se3
from echofusion.io.volume import Volume
from echofusion.segment.base import SegmentationResult

STAGES = ("segment", "geometry", "depth", "label", "track", "integrate", "raycast", "relocalise", "volumetric",
          "refine", "compound", "output")
TRACKER_STAGES = ("raycast", "track", "integrate", "relocalise", "volumetric")


@contextlib.contextmanager
def timed(seconds: dict, stage: str):
    """Add the seconds the block takes to ``seconds[stage]``."""
    start = time.perf_counter()
    try:
        yield
    finally:
        seconds[stage] = seconds.get(stage, 0.0) + time.perf_counter() - start


def zero_seconds() -> dict:
    return {s: 0.0 for s in STAGES}


@dataclasses.dataclass
class Frame:
    """One frame in flight: ``number`` is its place in the run (0-based, the order given),
    ``frame_index`` the sequence's index, ``time_s`` its time; the stages fill in the rest."""

    number: int
    frame_index: int
    time_s: float
    volume: Volume | None
    source: object = None          # a function reading the volume again (None: the pipeline keeps it)
    seconds: dict = dataclasses.field(default_factory=zero_seconds)
    segmentation: SegmentationResult | None = None
    depth_mm: np.ndarray | None = None
    seen: bool = False
    label: object = None
    structures: object = None         # the internal structures' observation (slam.label_observation)


@dataclasses.dataclass
class Geometry:
    """The stage objects that depend on the sector: camera, depth renderer, tracker, label observers
    (the outline's and the internal structures')."""

    sector: object
    camera: object
    renderer: object
    tracker: object
    labels: object
    structures: object = None

    @property
    def T_camera_from_volume(self) -> np.ndarray:
        return se3.invert(self.camera.T_volume_from_camera)


def make_geometry(sector, config) -> Geometry:
    """The stage objects of a run with ``sector`` (volume frame) and ``config`` (PipelineConfig).
    The model frame of each fragment is the volume frame of its first frame."""
    from echofusion.probe.depth import DepthRenderer
    from echofusion.probe.camera import camera_from_sector
    from echofusion.slam.tracker import Tracker

    camera = camera_from_sector(sector, config.image_size_px)
    T = camera.T_volume_from_camera
    tracker = Tracker(camera.K(), camera.width_px, camera.height_px, config.tracking, T, T_volume_from_camera=T)
    volumetric = config.tracking.volumetric.enabled
    labels = LabelObserver(sector, config.tracking.volumetric) if volumetric else None
    structures = LabelObserver(sector, config.tracking.structures) if volumetric and config.tracking.structures.enabled else None
    return Geometry(sector, camera, DepthRenderer(camera), tracker, labels, structures)


def segment(frame: Frame, segmenter, store=None) -> None:
    """The segmenter on the frame's volume; the label into ``store`` (None: not kept)."""
    with timed(frame.seconds, "segment"):
        frame.segmentation = segmenter.segment(frame.volume, frame_index=frame.number)
    if store is not None:
        with timed(frame.seconds, "output"):
            store.write_label(frame.number, frame.segmentation.mask, frame.volume)


def depth(frame: Frame, geometry: Geometry) -> None:
    """The depth image of the segmentation (z-depth mm, 0 = none; all 0 when the target is not seen)."""
    with timed(frame.seconds, "depth"):
        image = geometry.renderer.render(frame.segmentation, frame.volume)
    frame.seen = not image.empty
    frame.depth_mm = image.depth_mm if frame.seen else np.zeros_like(image.depth_mm)


def label(frame: Frame, geometry: Geometry) -> None:
    """The label's observation for the volumetric alignment (when on and the target is seen), and
    that of the internal structures when the segmenter gives them."""
    with timed(frame.seconds, "label"):
        if geometry.labels is not None and frame.seen:
            frame.label = geometry.labels(frame.segmentation.mask, frame.volume, frame.segmentation.probability)
            inner = frame.segmentation.structures
            if geometry.structures is not None and inner is not None:
                frame.structures = geometry.structures(inner, frame.volume, frame.segmentation.structure_probability)


def prepare(frame: Frame, segmenter, geometry: Geometry, store=None) -> Frame:
    """The stages of a frame that need no earlier frame: segment, depth, label."""
    segment(frame, segmenter, store)
    depth(frame, geometry)
    label(frame, geometry)
    return frame


def track(frame: Frame, geometry: Geometry):
    """Localise and fuse the frame (in frame order); returns the tracker's FrameRecord."""
    tracker = geometry.tracker
    record = tracker.track(frame.depth_mm, frame.label, frame.structures)
    for stage in TRACKER_STAGES:
        frame.seconds[stage] += tracker.timings.get(stage, 0.0)
    return record


def refine(results: list, geometry: Geometry, compounder) -> None:
    """Once the last frame is in: the tracker's main-model frames aligned again against its final
    models (:meth:`~echofusion.slam.tracker.Tracker.refine`); their poses replaced in ``results``
    (the pipeline's :class:`FrameResult` list, by frame number) and in ``compounder`` (None: none)."""
    position = {r.index: k for k, r in enumerate(results)}
    for number, T_model_from_camera in geometry.tracker.refine().items():
        T = T_model_from_camera @ geometry.T_camera_from_volume
        results[position[number]] = dataclasses.replace(results[position[number]], T_model_from_volume=T)
        if compounder is not None:
            compounder.move(number, T)


def compound(frame: Frame, T_model_from_volume: np.ndarray, compounder) -> None:
    """The frame, localised in the main model, into the compounding (its canvas placed around the
    first frame's target: :class:`~echofusion.compound.incremental.IncrementalCompounder`)."""
    from echofusion.compound.incremental import target_box_mm

    with timed(frame.seconds, "compound"):
        box = target_box_mm(frame.segmentation.mask, frame.volume, T_model_from_volume) \
            if compounder.canvas is None and compounder.incremental else None
        compounder.add(frame.number, frame.volume, T_model_from_volume, *(box or (None, None)))


class LabelObserver:
    """Per frame: the label's boundary points and signed distance for the volumetric alignment; the
    sector's edge distance is computed once per volume grid."""

    def __init__(self, sector, config):
        self.sector, self.config = sector, config
        self._edge = None
        self._grid = None

    def __call__(self, mask: np.ndarray, volume: Volume, probability: np.ndarray | None = None):
        from echofusion.slam.label_observation import observation_edge_mm, observe_label

        grid = (volume.shape, volume.spacing_zyx_mm, tuple(volume.origin_xyz_mm), volume.direction.tobytes())
        if grid != self._grid:
            self._edge = observation_edge_mm(self.sector.contains, volume.T_volume_from_index(), volume.shape,
                                             volume.spacing_zyx_mm, self.config)
            self._grid = grid
        return observe_label(np.asarray(mask) > 0, self._edge, volume.T_volume_from_index(), volume.spacing_zyx_mm,
                             self.config, probability)
