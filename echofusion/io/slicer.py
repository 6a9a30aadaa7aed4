"""Files that 3D Slicer and ITK read: rigid poses as ITK transform files, a Slicer linear-transform
sequence, and single segmentations as ``.seg.nrrd`` (slicerio).

Conventions, as Slicer's own readers apply them:

* An ITK transform file (``.tfm`` text, ``.h5`` HDF5; SimpleITK) holds the *resampling* transform in
  LPS: for a child placed in a parent frame by ``T_parent_from_child`` it holds
  ``T_child_from_parent`` (what ``sitk.Resample`` needs to bring the child onto a parent grid).
  Slicer reads it as the node's "from parent" transform and converts LPS to RAS itself, so a volume
  under it appears in place.
* A Slicer linear-transform sequence (``.seq.mha``, read by ``vtkMRMLLinearTransformSequenceStorageNode``)
  is a MetaImage header without voxels (``DimSize = 0 0 N``) whose per-frame fields
  ``Seq_FrameKKKK_<Name>Transform`` hold the 4x4 "to parent" matrix row by row, taken as is (Slicer's
  scene is RAS, so we write ``F T_parent_from_child F`` with ``F = diag(-1, -1, 1, 1)``), with
  ``..TransformStatus = OK`` and ``Seq_FrameKKKK_Timestamp`` (the sequence's index, seconds).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import SimpleITK as sitk

from echofusion.errors import InputError, MissingDependencyError
from echofusion.geometry import se3
from echofusion.io.atomic import atomic_path, write_text
from echofusion.io.volume import Volume

LPS_FROM_RAS = np.diag([-1.0, -1.0, 1.0, 1.0])  # its own inverse


def ras_from_lps(T_lps: np.ndarray) -> np.ndarray:
    """A 4x4 transform between LPS frames expressed between the matching RAS frames."""
    return LPS_FROM_RAS @ np.asarray(T_lps, float) @ LPS_FROM_RAS


def write_itk_transform(path: str | Path, T_parent_from_child: np.ndarray) -> None:
    """Write ``T_parent_from_child`` (4x4 rigid, mm, LPS) as an ITK transform file (``.tfm``/``.h5``),
    in ITK's resampling convention (the file holds its inverse); atomic."""
    T = np.asarray(T_parent_from_child, float)
    if not se3.is_pose(T, atol=1e-5):
        raise InputError("an ITK rigid transform needs a rigid 4x4 pose")
    T_child_from_parent = se3.invert(T)
    transform = sitk.AffineTransform(3)
    transform.SetMatrix(T_child_from_parent[:3, :3].flatten().tolist())
    transform.SetTranslation(T_child_from_parent[:3, 3].tolist())
    with atomic_path(path) as tmp:
        sitk.WriteTransform(transform, str(tmp))


def read_itk_transform(path: str | Path) -> np.ndarray:
    """``T_parent_from_child`` (4x4, LPS) of an ITK transform file in the resampling convention
    (the inverse of what the file holds; any linear 3D transform)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such transform file: {path}")
    try:
        transform = sitk.ReadTransform(str(path))
    except RuntimeError as exc:
        raise InputError(f"cannot read transform {path}: {str(exc).strip().splitlines()[-1][:200]}") from None
    if transform.GetDimension() != 3 or not transform.IsLinear():
        raise InputError(f"{path}: expected a 3D linear transform")
    # Any linear ITK transform (Affine, Euler, Versor, composite...): its values at 0 and the unit axes.
    origin = np.array(transform.TransformPoint((0.0, 0.0, 0.0)))
    T_child_from_parent = np.eye(4)
    for axis in range(3):
        T_child_from_parent[:3, axis] = np.array(transform.TransformPoint(tuple(np.eye(3)[axis]))) - origin
    T_child_from_parent[:3, 3] = origin
    return np.linalg.inv(T_child_from_parent)


def write_transform_sequence(path: str | Path, times_s, T_parent_from_child: list[np.ndarray],
                             name: str = "VolumeToModel") -> None:
    """A Slicer linear-transform sequence (``.seq.mha``): ``Seq_FrameKKKK_<name>Transform`` =
    ``T_parent_from_child[k]`` in RAS (Slicer's scene), with its status and timestamp; atomic."""
    if not str(path).lower().endswith((".seq.mha", ".mha")):
        raise InputError("a Slicer transform sequence is a .seq.mha file")
    if len(times_s) != len(T_parent_from_child):
        raise InputError("one time per transform")
    lines = ["ObjectType = Image", "NDims = 3", "AnatomicalOrientation = RAI", "BinaryData = True",
             "CompressedData = False", f"DimSize = 0 0 {len(times_s)}", "ElementSpacing = 1 1 1",
             "Offset = 0 0 0", "TransformMatrix = 1 0 0 0 1 0 0 0 1", "ElementType = MET_UCHAR",
             "Kinds = domain domain list"]
    for k, (t, T) in enumerate(zip(times_s, T_parent_from_child)):
        matrix = " ".join(f"{v:.10g}" for v in ras_from_lps(T).flatten())
        lines += [f"Seq_Frame{k:04d}_{name}Transform = {matrix}", f"Seq_Frame{k:04d}_{name}TransformStatus = OK",
                  f"Seq_Frame{k:04d}_Timestamp = {float(t):.6f}"]
    lines.append("ElementDataFile = LOCAL")
    write_text(path, "\n".join(lines) + "\n")


def read_transform_sequence(path: str | Path, name: str = "VolumeToModel") -> tuple[np.ndarray, np.ndarray]:
    """``(times_s (N,), T_parent_from_child (N, 4, 4) in LPS)`` of a transform sequence written by
    :func:`write_transform_sequence` (frames whose status is not OK are left out)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such transform sequence: {path}")
    fields = {}
    for line in path.read_text(errors="replace").splitlines():
        key, sep, value = line.partition("=")
        if not sep:
            continue
        if key.strip() == "ElementDataFile":
            break
        fields[key.strip()] = value.strip()
    times, poses = [], []
    k = 0
    while f"Seq_Frame{k:04d}_Timestamp" in fields:
        prefix = f"Seq_Frame{k:04d}_{name}Transform"
        if prefix in fields and fields.get(prefix + "Status", "OK") == "OK":
            values = [float(v) for v in fields[prefix].split()]
            if len(values) != 16:
                raise InputError(f"{path}: {prefix} is not 16 numbers")
            times.append(float(fields[f"Seq_Frame{k:04d}_Timestamp"]))
            poses.append(ras_from_lps(np.array(values).reshape(4, 4)))
        k += 1
    return np.array(times), np.array(poses).reshape(-1, 4, 4)


def write_seg_nrrd(path: str | Path, label: Volume, name: str = "target", color=(0.9, 0.6, 0.2)) -> None:
    """A single segmentation as a Slicer ``.seg.nrrd`` (slicerio): voxels ``label.array > 0`` as one
    segment called ``name``, on the label's grid (LPS); atomic."""
    slicerio = _slicerio()
    ijk_to_lps = label.T_volume_from_index()
    mask = np.ascontiguousarray(label.array.transpose(2, 1, 0) > 0)  # (i, j, k) = (x, y, z)
    segmentation = slicerio.create_segmentation(mask.shape, ijk_to_lps)
    slicerio.add_segment(segmentation, mask, {"id": name, "name": name, "color": list(color)})  # in place
    with atomic_path(path) as tmp:
        slicerio.write_segmentation(str(tmp), segmentation)


def read_seg_nrrd(path: str | Path, name: str = "target") -> Volume:
    """The segment ``name`` of a ``.seg.nrrd`` as a uint8 :class:`Volume` (1 inside)."""
    slicerio = _slicerio()
    try:
        segmentation = slicerio.read_segmentation(str(path))
        mask = slicerio.segment_mask(segmentation, name)
    except Exception as exc:  # slicerio raises several types for broken or foreign files
        raise InputError(f"cannot read segment {name!r} of {path}: {str(exc).splitlines()[0][:200]}") from None
    ijk_to_lps = np.asarray(segmentation["ijkToLPS"], float)
    spacing_xyz = np.linalg.norm(ijk_to_lps[:3, :3], axis=0)
    return Volume(np.ascontiguousarray(mask.transpose(2, 1, 0)).astype(np.uint8), tuple(spacing_xyz[::-1]),
                  tuple(ijk_to_lps[:3, 3]), ijk_to_lps[:3, :3] / spacing_xyz)


def _slicerio():
    try:
        import slicerio
    except ImportError:
        raise MissingDependencyError("slicerio is needed for .seg.nrrd files: pip install slicerio") from None
    return slicerio


def write_scene(path: str | Path, volumes: dict[str, str], models: dict[str, tuple[str, str | None]],
                transforms: dict[str, str]) -> None:
    """A minimal 3D Slicer scene (``.mrml``) that loads files beside it (names relative to the scene's
    folder, as Slicer writes them): ``volumes`` name -> image file; ``models`` name -> (mesh file in
    LPS, name of its parent transform or None); ``transforms`` name -> ITK transform file. Node tags,
    ids and references (``storageNodeRef``, ``displayNodeRef``, ``transformNodeRef``) follow
    Slicer's MRML readers (``vtkMRMLScalarVolumeNode`` "Volume", ``vtkMRMLModelNode`` "Model",
    ``vtkMRMLLinearTransformNode`` "LinearTransform" and their storage/display nodes)."""
    import xml.etree.ElementTree as ET

    root = ET.Element("MRML", version="Slicer4.4.0", userTags="")
    transform_ids = {}
    for k, (name, file_name) in enumerate(transforms.items(), 1):
        storage = f"vtkMRMLTransformStorageNode{k}"
        ET.SubElement(root, "TransformStorage", id=storage, name=f"{name}_storage", fileName=file_name)
        transform_ids[name] = f"vtkMRMLLinearTransformNode{k}"
        ET.SubElement(root, "LinearTransform", id=transform_ids[name], name=name, storageNodeRef=storage,
                      references=f"storage:{storage};")
    for k, (name, file_name) in enumerate(volumes.items(), 1):
        storage, display = f"vtkMRMLVolumeArchetypeStorageNode{k}", f"vtkMRMLScalarVolumeDisplayNode{k}"
        ET.SubElement(root, "VolumeArchetypeStorage", id=storage, name=f"{name}_storage", fileName=file_name,
                      UseOrientationFromFile="1")
        ET.SubElement(root, "VolumeDisplay", id=display, name=f"{name}_display", colorNodeRef="vtkMRMLColorTableNodeGrey",
                      autoWindowLevel="1", visibility="true")
        ET.SubElement(root, "Volume", id=f"vtkMRMLScalarVolumeNode{k}", name=name, storageNodeRef=storage,
                      displayNodeRef=display, references=f"display:{display};storage:{storage};")
    colours = ("0.85 0.7 0.55", "0.3 0.8 0.4", "0.4 0.6 0.9")
    for k, (name, (file_name, parent)) in enumerate(models.items(), 1):
        storage, display = f"vtkMRMLModelStorageNode{k}", f"vtkMRMLModelDisplayNode{k}"
        ET.SubElement(root, "ModelStorage", id=storage, name=f"{name}_storage", fileName=file_name, coordinateSystem="LPS")
        ET.SubElement(root, "ModelDisplay", id=display, name=f"{name}_display", color=colours[(k - 1) % len(colours)],
                      opacity="1" if parent is None else "0.6", visibility="true", sliceIntersectionVisibility="true")
        attributes = {"id": f"vtkMRMLModelNode{k}", "name": name, "storageNodeRef": storage, "displayNodeRef": display}
        references = f"display:{display};storage:{storage};"
        if parent is not None:
            if parent not in transform_ids:
                raise InputError(f"model {name}: no transform called {parent}")
            attributes["transformNodeRef"] = transform_ids[parent]
            references += f"transform:{transform_ids[parent]};"
        ET.SubElement(root, "Model", **attributes, references=references)
    ET.indent(root)
    with atomic_path(path) as tmp:
        ET.ElementTree(root).write(tmp, encoding="utf-8", xml_declaration=True)
