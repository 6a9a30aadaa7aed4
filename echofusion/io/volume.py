"""One 3D volume with its physical frame, read and written through SimpleITK.

The volume frame is the physical frame SimpleITK reports (origin, spacing, direction; ITK's LPS).
Arrays are (Z, Y, X) as ``sitk.GetArrayFromImage`` gives them; ``spacing_zyx_mm`` is in the same
order as the array axes; ``origin_xyz_mm`` and ``direction`` are physical (x, y, z) quantities.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path

import numpy as np
import SimpleITK as sitk

from echofusion.errors import InputError, OutputError
from echofusion.io.atomic import atomic_path

# A direction matrix whose columns are not orthonormal within this is sheared (or scaled).
ORTHONORMAL_TOLERANCE = 1e-4


@dataclasses.dataclass
class Volume:
    """A 3D image: ``array`` (Z, Y, X), spacing (z, y, x) in mm, origin (x, y, z) in mm, 3x3 direction."""

    array: np.ndarray
    spacing_zyx_mm: tuple[float, float, float] = (1.0, 1.0, 1.0)
    origin_xyz_mm: tuple[float, float, float] = (0.0, 0.0, 0.0)
    direction: np.ndarray = dataclasses.field(default_factory=lambda: np.eye(3))

    def __post_init__(self):
        self.array = np.asarray(self.array)
        if self.array.ndim != 3:
            raise InputError(f"a volume must be 3D, got an array of shape {self.array.shape}")
        self.spacing_zyx_mm = tuple(float(s) for s in self.spacing_zyx_mm)
        self.origin_xyz_mm = tuple(float(s) for s in self.origin_xyz_mm)
        self.direction = np.asarray(self.direction, dtype=np.float64).reshape(3, 3)

    @property
    def shape(self) -> tuple[int, int, int]:
        return self.array.shape

    @property
    def spacing_xyz_mm(self) -> tuple[float, float, float]:
        return tuple(reversed(self.spacing_zyx_mm))

    def T_volume_from_index(self) -> np.ndarray:
        """4x4 map from a continuous index (i, j, k) = (x, y, z) voxel coordinates to the volume frame (mm)."""
        T = np.eye(4)
        T[:3, :3] = self.direction @ np.diag(self.spacing_xyz_mm)
        T[:3, 3] = self.origin_xyz_mm
        return T

    def physical_points(self, index_xyz: np.ndarray) -> np.ndarray:
        """(N, 3) continuous indices (x, y, z order) -> (N, 3) points in the volume frame, mm."""
        T = self.T_volume_from_index()
        return np.asarray(index_xyz, float) @ T[:3, :3].T + T[:3, 3]

    def with_array(self, array: np.ndarray) -> "Volume":
        """The same grid holding another array of the same shape."""
        if np.shape(array) != self.array.shape:
            raise InputError(f"array shape {np.shape(array)} does not match the grid {self.array.shape}")
        return dataclasses.replace(self, array=np.asarray(array))

    def same_grid(self, other: "Volume", atol: float = 1e-4) -> bool:
        return (self.shape == other.shape and np.allclose(self.spacing_zyx_mm, other.spacing_zyx_mm, atol=atol)
                and np.allclose(self.origin_xyz_mm, other.origin_xyz_mm, atol=atol)
                and np.allclose(self.direction, other.direction, atol=atol))

    def to_sitk(self) -> sitk.Image:
        image = sitk.GetImageFromArray(np.ascontiguousarray(self.array))
        image.SetSpacing(self.spacing_xyz_mm)
        image.SetOrigin(self.origin_xyz_mm)
        image.SetDirection(self.direction.flatten().tolist())
        return image

    @classmethod
    def from_sitk(cls, image: sitk.Image, where: str = "image") -> "Volume":
        if image.GetDimension() != 3:
            raise InputError(f"{where}: expected a 3D volume, got a {image.GetDimension()}D image")
        if min(image.GetSize()) < 2:
            raise InputError(f"{where}: expected a 3D volume, got size {image.GetSize()} (a 2D image?)")
        if image.GetNumberOfComponentsPerPixel() > 1:
            # RGB(A) ultrasound exports: take the luminance (mean of colour channels).
            array = sitk.GetArrayFromImage(image).astype(np.float32)[..., :3].mean(axis=-1)
        else:
            array = sitk.GetArrayFromImage(image)
        if np.issubdtype(array.dtype, np.floating) and not np.all(np.isfinite(array)):
            raise InputError(f"{where}: the volume contains NaN or infinite values")
        direction = np.array(image.GetDirection()).reshape(3, 3)
        if not np.allclose(direction.T @ direction, np.eye(3), atol=ORTHONORMAL_TOLERANCE):
            raise InputError(f"{where}: the direction matrix is not orthonormal (a sheared grid); "
                             "resample the volume to an orthogonal grid first")
        return cls(array=array, spacing_zyx_mm=tuple(reversed(image.GetSpacing())),
                   origin_xyz_mm=image.GetOrigin(), direction=direction)


def read_sitk_image(path: str | Path) -> sitk.Image:
    """Read any SimpleITK-readable file (or a DICOM series folder) as a SimpleITK image."""
    path = Path(path)
    if not path.exists():
        raise InputError(f"no such file or folder: {path}")
    try:
        if path.is_dir():
            ids = sitk.ImageSeriesReader.GetGDCMSeriesIDs(str(path))
            if not ids:
                raise InputError(f"{path} is a folder with no DICOM series in it")
            reader = sitk.ImageSeriesReader()
            reader.SetFileNames(sitk.ImageSeriesReader.GetGDCMSeriesFileNames(str(path), ids[0]))
            return reader.Execute()
        nifti = _nifti_header(path)       # None for other formats
        image = sitk.ReadImage(str(path))
        _check_nifti_finite(path, nifti)
        return image
    except RuntimeError as exc:
        reason = str(exc).strip().splitlines()
        detail = next((line.strip() for line in reason if "rror" in line or "nable" in line), reason[-1] if reason else "")
        raise InputError(f"cannot read image {path}: {detail[:200]}") from None


# NIfTI-1 floating-point data types (header field ``datatype``): FLOAT32, FLOAT64
_NIFTI_FLOATS = {16: "f4", 64: "f8"}


def _check_nifti_finite(path: Path, info) -> None:
    """ITK's NIfTI reader turns NaN and infinite voxels into 0, so the check in
    :meth:`Volume.from_sitk` never sees them: look at the raw floating-point data instead
    (``info``: :func:`_nifti_header` of the file)."""
    if info is None or info[1] not in _NIFTI_FLOATS:
        return
    endian, datatype, vox_offset, n = info
    import gzip

    opener = gzip.open if path.name.lower().endswith(".gz") else open
    try:
        with opener(path, "rb") as f:
            f.seek(int(vox_offset))
            data = np.frombuffer(f.read(n * np.dtype(_NIFTI_FLOATS[datatype]).itemsize),
                                 dtype=endian + _NIFTI_FLOATS[datatype])
    except (OSError, EOFError) as exc:
        raise InputError(f"cannot read image {path}: {exc}") from None
    if not np.all(np.isfinite(data)):
        raise InputError(f"{path}: the volume contains NaN or infinite values")


def _nifti_header(path: Path):
    """``(endian, datatype, vox_offset, voxel count)`` of a NIfTI-1 file, after checking that the
    data is as long as the header promises (ITK reads a truncated NIfTI without complaint, padding
    the missing voxels); None for other files."""
    name = path.name.lower()
    if not name.endswith((".nii", ".nii.gz")):
        return None
    import gzip
    import struct
    import zlib

    try:
        if name.endswith(".gz"):
            length, header = 0, b""
            inflater = zlib.decompressobj(16 + zlib.MAX_WBITS)
            with open(path, "rb") as f:
                while chunk := f.read(1 << 20):
                    while chunk:
                        out = inflater.decompress(chunk)
                        if len(header) < 352:
                            header += out[: 352 - len(header)]
                        length += len(out)
                        # concatenated gzip members (bgzip): go on with the next member
                        chunk = inflater.unused_data if inflater.eof else b""
                        if chunk:
                            inflater = zlib.decompressobj(16 + zlib.MAX_WBITS)
            if not inflater.eof:
                raise InputError(f"cannot read image {path}: the compressed file is truncated")
        else:
            length = path.stat().st_size
            with open(path, "rb") as f:
                header = f.read(352)
    except (OSError, zlib.error, gzip.BadGzipFile) as exc:
        raise InputError(f"cannot read image {path}: {exc}") from None
    parsed = _parse_nifti_header(header, path)
    if parsed is None:
        return None  # NIfTI-2 or not NIfTI at all: let ITK decide
    endian, datatype, vox_offset, n, expected, _ = parsed
    if n and length < expected:
        raise InputError(f"cannot read image {path}: truncated ({length} of {expected} bytes)")
    return endian, datatype, vox_offset, n


def _parse_nifti_header(header: bytes, path: Path):
    """``(endian, datatype, vox_offset, voxel count, data end in bytes, size (x, y, z, ...))`` of a
    NIfTI-1 header; None when it is not one."""
    import struct

    if len(header) < 348:
        raise InputError(f"cannot read image {path}: shorter than a NIfTI header")
    for endian in "<>":
        if struct.unpack(endian + "i", header[:4])[0] == 348:
            break
    else:
        return None
    dims = struct.unpack(endian + "8h", header[40:56])
    datatype = struct.unpack(endian + "h", header[70:72])[0]
    bitpix = struct.unpack(endian + "h", header[72:74])[0]
    vox_offset = struct.unpack(endian + "f", header[108:112])[0]
    size = tuple(max(d, 1) for d in dims[1 : dims[0] + 1]) if 0 < dims[0] <= 7 else ()
    n = int(np.prod(size)) if size else 0
    return endian, datatype, vox_offset, n, int(vox_offset) + n * bitpix // 8, size


def _written_nifti_size(path: Path) -> tuple[int, ...]:
    """The size (x, y, z, ...) of a NIfTI-1 file just written, checked whole without decompressing it:
    the data length the header promises against the file's length, or for ``.nii.gz`` against the
    gzip trailer's ISIZE (ITK writes one gzip member), which a short file does not end with."""
    import struct
    import zlib

    with open(path, "rb") as f:
        head = f.read(1 << 16)
        f.seek(-4, os.SEEK_END)
        isize = struct.unpack("<I", f.read(4))[0]
    gz = path.name.lower().endswith(".gz")
    try:
        header = zlib.decompressobj(16 + zlib.MAX_WBITS).decompress(head, 352) if gz else head[:352]
    except zlib.error as exc:
        raise InputError(f"not a gzip file ({exc})") from None
    parsed = _parse_nifti_header(header, path)
    if parsed is None:
        raise InputError("not a NIfTI-1 file")
    expected, size = parsed[4], parsed[5]
    if gz and isize != expected % 2**32:
        raise InputError(f"the compressed data does not end with its {expected} bytes")
    if not gz and path.stat().st_size < expected:
        raise InputError(f"holds {path.stat().st_size} of {expected} bytes")
    return size


def read_volume(path: str | Path) -> Volume:
    """Read one 3D volume (NIfTI, NRRD, MHA, DICOM file or series folder, an enhanced multi-frame
    DICOM such as an Enhanced US Volume, ...) into a :class:`Volume`."""
    path = Path(path)
    if path.is_file():
        from echofusion.io import dicom

        dicom.check_not_vendor_private(path)
        if dicom.is_multiframe_volume(path):
            return dicom.read_dicom_volume(path)
    return Volume.from_sitk(read_sitk_image(path), where=str(path))


def write_volume(volume: Volume, path: str | Path, compress: bool = True) -> None:
    """Write ``volume`` to ``path`` (format from the extension) atomically. Detached-header formats
    (.mhd, .nhdr) are refused: their data file would keep the temporary name; use .mha or .nrrd."""
    if str(path).lower().endswith((".mhd", ".nhdr")):
        raise InputError(f"{path}: detached-header formats are not written; use .mha or .nrrd")
    with atomic_path(path, verify=lambda tmp: verify_image_file(tmp, volume.shape, path)) as tmp:
        try:
            sitk.WriteImage(volume.to_sitk(), str(tmp), compress)
        except RuntimeError as exc:
            raise OutputError(f"cannot write {path}: {_itk_reason(exc)}") from None


def _itk_reason(exc: RuntimeError) -> str:
    lines = [line.strip() for line in str(exc).strip().splitlines() if line.strip()]
    return next((line for line in lines if "rror" in line or "nable" in line), lines[-1] if lines else "")[:200]


def verify_image_file(path: Path, shape_zyx: tuple[int, ...], final: str | Path | None = None) -> None:
    """Check that the image file just written at ``path`` is whole: SimpleITK's writers do not report a
    short write (a full disk), so read it back (a NIfTI: the data length against its header, which
    ITK does not check; other formats: a full read) and compare its size ((T,) Z, Y, X) with
    ``shape_zyx``. Raises :class:`OutputError`."""
    final = final or path
    try:
        if path.name.lower().endswith((".nii", ".nii.gz")):
            size = _written_nifti_size(path)[::-1]
        else:
            reader = sitk.ImageFileReader()
            reader.SetFileName(str(path))
            reader.ReadImageInformation()
            size = tuple(reader.GetSize())[::-1]
            reader.Execute()      # reads (and decompresses) the data: a short file fails here
    except (InputError, RuntimeError, OSError) as exc:
        raise OutputError(f"cannot write {final}: the written file does not read back whole (disk full?): "
                          f"{str(exc).splitlines()[0][:160] if str(exc) else ''}") from None
    if size != tuple(shape_zyx):
        raise OutputError(f"cannot write {final}: the written file holds {size} voxels, not {tuple(shape_zyx)}")
