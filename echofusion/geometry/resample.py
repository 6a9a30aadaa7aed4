"""Resampling a volume onto another grid: the one place that calls SimpleITK's resampling.

A :class:`Resampler` is one ``sitk.ResampleImageFilter`` set up once (output grid, transform,
interpolator, default value, output pixel type) and run on any number of images, so that images
resampled together (the compounder's weighted data and its weight) see exactly the same
interpolation and border handling. Grids are given in SimpleITK's order: size, origin, spacing
in (x, y, z), the direction a 3x3 matrix whose columns are the grid's axes in the physical frame.

The transform is ``T_source_from_output`` (4x4, mm): it takes a point of the output grid's
physical frame to the source image's physical frame, which is what SimpleITK's ``Resample``
expects (the inverse of the pose that places the source in the output frame).

Users: :mod:`echofusion.compound.compounder` (volumes into the model-frame grid),
:func:`resample_to_spacing` and :func:`resample_onto` (the network's input and output grids),
:func:`echofusion.slam.grid.resample_linear` (the label model, in index space).
"""

from __future__ import annotations

import numpy as np
import SimpleITK as sitk

from echofusion.errors import InputError
from echofusion.io.volume import Volume

INTERPOLATORS = {"linear": sitk.sitkLinear, "nearest": sitk.sitkNearestNeighbor}


class Resampler:
    """Resample images onto one output grid: ``size_xyz``, ``origin_xyz`` (mm), ``spacing_xyz``
    (mm), ``direction`` (3x3); ``T_source_from_output`` (4x4 affine, None: identity);
    ``interpolation`` ``linear`` or ``nearest``; ``default``: the value outside the source;
    ``pixel_type``: a SimpleITK pixel type, None: the input's."""

    def __init__(self, size_xyz, origin_xyz, spacing_xyz, direction=None, T_source_from_output=None,
                 interpolation: str = "linear", default: float = 0.0, pixel_type=sitk.sitkFloat32):
        if interpolation not in INTERPOLATORS:
            raise InputError(f"interpolation must be one of {', '.join(INTERPOLATORS)}, got '{interpolation}'")
        f = sitk.ResampleImageFilter()
        f.SetSize([int(n) for n in size_xyz])
        f.SetOutputOrigin([float(v) for v in origin_xyz])
        f.SetOutputSpacing([float(v) for v in spacing_xyz])
        f.SetOutputDirection(np.eye(3).ravel().tolist() if direction is None
                             else np.asarray(direction, float).ravel().tolist())
        if T_source_from_output is not None:
            T = np.asarray(T_source_from_output, float)
            f.SetTransform(sitk.AffineTransform(T[:3, :3].ravel().tolist(), T[:3, 3].tolist()))
        f.SetInterpolator(INTERPOLATORS[interpolation])
        f.SetDefaultPixelValue(float(default))
        self._pixel_type = pixel_type
        self._filter = f

    @classmethod
    def onto(cls, grid: Volume, T_source_from_output=None, interpolation: str = "linear", default: float = 0.0,
             pixel_type=sitk.sitkFloat32) -> "Resampler":
        """A resampler onto the grid of ``grid`` (its array is not used)."""
        return cls(grid.shape[::-1], grid.origin_xyz_mm, grid.spacing_xyz_mm, grid.direction, T_source_from_output,
                   interpolation, default, pixel_type)

    def __call__(self, image: sitk.Image) -> sitk.Image:
        self._filter.SetOutputPixelType(image.GetPixelID() if self._pixel_type is None else self._pixel_type)
        return self._filter.Execute(image)


def resample_onto(array: np.ndarray, source: Volume, target: Volume, interpolation: str = "linear") -> np.ndarray:
    """(Z, Y, X) ``array`` on the grid of ``source`` resampled onto the grid of ``target`` (same
    physical frame), in the array's pixel type, 0 outside."""
    image = source.with_array(array).to_sitk()
    return sitk.GetArrayFromImage(Resampler.onto(target, interpolation=interpolation, pixel_type=None)(image))


def resample_to_spacing(volume: Volume, spacing_mm: float, label: bool = False) -> Volume:
    """``volume`` resampled to isotropic ``spacing_mm`` over the same extent (linear for images,
    nearest neighbour for labels). Returned unchanged when already on that spacing."""
    if np.allclose(volume.spacing_zyx_mm, spacing_mm, rtol=1e-4):
        return volume
    image = volume.to_sitk()
    size = [max(1, int(round(n * s / spacing_mm))) for n, s in zip(image.GetSize(), image.GetSpacing())]
    resampler = Resampler(size, image.GetOrigin(), (spacing_mm,) * 3, np.reshape(image.GetDirection(), (3, 3)),
                          interpolation="nearest" if label else "linear", pixel_type=None)
    return Volume.from_sitk(resampler(image))
