"""A run's results as the files 3D Slicer, ITK and PLUS read, written into one folder.

:func:`write_interop_files` takes plain results (the sequence, each localised frame's
``T_model_from_volume``, the mesh and compounded volume files, the evaluation's
``T_target_from_model``) and a folder; it does not know the run folder's layout, so the run
folder's owner can call it when a run completes. It writes:

```
slicer/volumes.seq.nrrd          the frames (Slicer volume sequence, time index in s)
slicer/labels.seq.nrrd           the sequence's labels, as a Slicer label-map sequence (when it has them)
slicer/segmentations.seq.nrrd    the run's own segmentations (the network's), label-map sequence
slicer/VolumeToModel.seq.mha     T_model_from_volume of each localised frame (Slicer transform sequence)
slicer/transforms/VolumeToModel_KKKK.tfm   the same, one ITK transform file per localised frame K
slicer/TargetToModel.tfm         T_model_from_target (ground truth known): puts the true surface in place
slicer/mesh.ply, compounded.nii.gz         copies of the run's mesh and compounded volume (model frame)
slicer/target_surface.ply        copy of the true surface (target frame; under TargetToModel.tfm)
slicer/scene.mrml                a Slicer scene: compounded volume, mesh, true surface under TargetToModel
slicer/load_in_slicer.py         loads all of it in place, sequences included, from Slicer's Python console
plus/frames.igs.mha              every slice of every localised frame with ImageToReferenceTransform
plus/VolumeReconstructor.xml     the PLUS configuration for VolumeReconstructor
```
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from echofusion.errors import InputError
from echofusion.io import formats4d
from echofusion.io.atomic import atomic_path, write_text
from echofusion.io.plus import plus_frames_of_volumes, write_plus_sequence, write_volume_reconstructor_config
from echofusion.io.slicer import write_itk_transform, write_scene, write_transform_sequence

_LOADER = '''"""Load an EchoFusion run in place in 3D Slicer: paste into Slicer's Python console, or
exec(open(r"PATH/load_in_slicer.py").read())."""
import os
import slicer

here = os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else os.getcwd()


def path(name):
    return os.path.join(here, name)


if os.path.exists(path("compounded.nii.gz")):
    slicer.util.loadVolume(path("compounded.nii.gz"))
if os.path.exists(path("mesh.ply")):
    slicer.util.loadModel(path("mesh.ply"))
if os.path.exists(path("TargetToModel.tfm")) and os.path.exists(path("target_surface.ply")):
    target_to_model = slicer.util.loadTransform(path("TargetToModel.tfm"))
    surface = slicer.util.loadModel(path("target_surface.ply"))
    surface.SetAndObserveTransformNodeID(target_to_model.GetID())
volumes = slicer.util.loadNodeFromFile(path("volumes.seq.nrrd"), "SequenceFile")
transforms = slicer.util.loadNodeFromFile(path("VolumeToModel.seq.mha"), "SequenceFile")
browser = slicer.mrmlScene.GetFirstNodeByClass("vtkMRMLSequenceBrowserNode")
for node in (volumes, transforms):
    if browser is not None and node is not None and node.IsA("vtkMRMLSequenceNode"):
        browser.AddSynchronizedSequenceNode(node)
if browser is not None:
    volume_proxy = browser.GetProxyNode(volumes) if volumes is not None and volumes.IsA("vtkMRMLSequenceNode") else None
    transform_proxy = browser.GetProxyNode(transforms) if transforms is not None and transforms.IsA("vtkMRMLSequenceNode") else None
    if volume_proxy is not None and transform_proxy is not None:
        volume_proxy.SetAndObserveTransformNodeID(transform_proxy.GetID())
'''


def write_interop_files(folder: str | Path, sequence, T_model_from_volume: dict[int, np.ndarray],
                        mesh_path: str | Path | None = None, compounded_path: str | Path | None = None,
                        T_target_from_model: np.ndarray | None = None, plus_slice_step: int = 1,
                        plus_spacing_mm: float | None = None, segmentations: list | None = None) -> list[str]:
    """Write the Slicer/ITK and PLUS files of a run into ``folder``; return their paths relative to it.

    sequence: the :class:`~echofusion.io.sequence.Sequence` that was run. T_model_from_volume: frame
    position in the sequence (0..N-1) -> 4x4 pose (mm) of each localised frame. T_target_from_model:
    the alignment of the model to the ground truth (``evaluation.json``), or None.
    plus_slice_step: write every k-th z-slice to the PLUS file; plus_spacing_mm: the reconstruction's
    output spacing (default: the finest voxel spacing of the frames). segmentations: the run's label
    of each frame (one :class:`~echofusion.io.volume.Volume` per frame), or None.
    """
    folder = Path(folder)
    if not T_model_from_volume:
        raise InputError("no localised frame: nothing to place in the model frame")
    n = len(sequence)
    if any(not 0 <= i < n for i in T_model_from_volume):
        raise InputError("T_model_from_volume names a frame the sequence does not have")
    slicer, plus = folder / "slicer", folder / "plus"
    written: list[Path] = []
    localised = sorted(T_model_from_volume)
    times = np.asarray(sequence.times_s, float)
    poses = [np.asarray(T_model_from_volume[i], float) for i in localised]

    volumes = [sequence.volume(i) for i in range(n)]
    if all(volumes[0].same_grid(v) for v in volumes[1:]):
        formats4d.write_4d(volumes, times, slicer / "volumes.seq.nrrd")
        written.append(slicer / "volumes.seq.nrrd")
        if sequence.has_labels():
            formats4d.write_4d([sequence.label(i) for i in range(n)], times, slicer / "labels.seq.nrrd", labelmap=True)
            written.append(slicer / "labels.seq.nrrd")
        if segmentations is not None:
            if len(segmentations) != n or any(s is None or not s.same_grid(v) for s, v in zip(segmentations, volumes)):
                raise InputError("one segmentation per frame, on the frame's grid")
            formats4d.write_4d(segmentations, times, slicer / "segmentations.seq.nrrd", labelmap=True)
            written.append(slicer / "segmentations.seq.nrrd")
    write_transform_sequence(slicer / "VolumeToModel.seq.mha", times[localised], poses)
    written.append(slicer / "VolumeToModel.seq.mha")
    for i, T in zip(localised, poses):
        name = slicer / "transforms" / f"VolumeToModel_{sequence.frames[i].index:04d}.tfm"
        write_itk_transform(name, T)
        written.append(name)
    if T_target_from_model is not None:
        write_itk_transform(slicer / "TargetToModel.tfm", np.linalg.inv(np.asarray(T_target_from_model, float)))
        written.append(slicer / "TargetToModel.tfm")
        surface = sequence.meta.get("target_surface")
        if isinstance(surface, str) and sequence.root is not None and (sequence.root / surface).is_file():
            written.append(_copy(sequence.root / surface, slicer / "target_surface.ply"))
    for src, name in ((mesh_path, "mesh.ply"), (compounded_path, "compounded.nii.gz")):
        if src is not None and Path(src).is_file():
            written.append(_copy(Path(src), slicer / name))
    write_text(slicer / "load_in_slicer.py", _LOADER)
    written.append(slicer / "load_in_slicer.py")
    there = {p.name for p in written}
    models = {name: (f"{name}.ply", parent) for name, parent in (("mesh", None), ("target_surface", "TargetToModel"))
              if f"{name}.ply" in there and (parent is None or "TargetToModel.tfm" in there)}
    write_scene(slicer / "scene.mrml", {"compounded": "compounded.nii.gz"} if "compounded.nii.gz" in there else {},
                models, {"TargetToModel": "TargetToModel.tfm"} if "TargetToModel.tfm" in there else {})
    written.append(slicer / "scene.mrml")

    localised_volumes = [volumes[i] for i in localised]
    frames, T_reference_from_image, frame_times = plus_frames_of_volumes(localised_volumes, poses, times[localised],
                                                                          slice_step=plus_slice_step)
    write_plus_sequence(plus / "frames.igs.mha", frames, T_reference_from_image, frame_times)
    spacing = plus_spacing_mm or float(min(min(v.spacing_zyx_mm) for v in localised_volumes))
    write_volume_reconstructor_config(plus / "VolumeReconstructor.xml", spacing, (frames.shape[2], frames.shape[1]))
    written += [plus / "frames.igs.mha", plus / "VolumeReconstructor.xml"]
    return [str(p.relative_to(folder)) for p in written]


def _copy(src: Path, dst: Path) -> Path:
    with atomic_path(dst) as tmp:
        shutil.copyfile(src, tmp)
    return dst
