"""DICOM files for the tests, written with pydicom following the standard: Enhanced US Volume
(PS3.3 A.59: multi-frame, geometry in the Pixel Measures, Plane Orientation (Volume) and Plane
Position (Volume) functional groups, time in Frame Content / Temporal Position), and a 2D
ultrasound multi-frame object with a vendor's private tags."""

import numpy as np
import pydicom
from pydicom.dataset import Dataset, FileMetaDataset
from pydicom.sequence import Sequence as DicomSequence
from pydicom.uid import ExplicitVRLittleEndian, generate_uid

from echofusion.io.dicom import ENHANCED_US_VOLUME
from echofusion.io.volume import Volume

US_MULTIFRAME = "1.2.840.10008.5.1.4.1.1.3.1"


def _base(sop_class: str, rows: int, cols: int, n_frames: int) -> Dataset:
    meta = FileMetaDataset()
    meta.MediaStorageSOPClassUID = sop_class
    meta.MediaStorageSOPInstanceUID = generate_uid()
    meta.TransferSyntaxUID = ExplicitVRLittleEndian
    ds = Dataset()
    ds.file_meta = meta
    ds.SOPClassUID, ds.SOPInstanceUID = sop_class, meta.MediaStorageSOPInstanceUID
    ds.PatientName, ds.PatientID = "Phantom^Fetal", "EF0001"
    ds.StudyInstanceUID, ds.SeriesInstanceUID = generate_uid(), generate_uid()
    ds.StudyDate, ds.StudyTime, ds.Modality = "20261215", "101500", "US"
    ds.InstanceNumber = 1
    ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
    ds.Rows, ds.Columns, ds.NumberOfFrames = rows, cols, n_frames
    ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 8, 8, 7, 0
    return ds


def enhanced_us_volume(volumes: list[Volume], offsets_s=None, frame_time_ms=None, acquisition_datetime=None,
                       shuffle_seed=None) -> Dataset:
    """An Enhanced US Volume dataset holding ``volumes`` (one grid, uint8) as its temporal positions.

    ``offsets_s``: Temporal Position Time Offset of each volume (s); ``frame_time_ms``: Frame Time
    (ms) instead; ``shuffle_seed``: store the frames in a random order (the reader must sort them).
    """
    first = volumes[0]
    nz, ny, nx = first.shape
    n_frames = nz * len(volumes)
    ds = _base(ENHANCED_US_VOLUME, ny, nx, n_frames)
    ds.ImageType = ["ORIGINAL", "PRIMARY", "VOLUME", "NONE"]
    ds.FrameOfReferenceUID = ds.VolumeFrameOfReferenceUID = generate_uid()
    ds.DimensionOrganizationType = "3D_TEMPORAL" if len(volumes) > 1 else "3D"
    ds.ContentQualification, ds.Manufacturer = "RESEARCH", "EchoFusion tests"
    if frame_time_ms is not None:
        ds.FrameTime = f"{frame_time_ms:.6f}"
    if acquisition_datetime is not None:
        ds.AcquisitionDateTime = acquisition_datetime
    D = first.direction
    dz, dy, dx = first.spacing_zyx_mm
    measures = Dataset()
    measures.PixelSpacing = [f"{dy:.10g}", f"{dx:.10g}"]   # row spacing, column spacing
    measures.SliceThickness = measures.SpacingBetweenSlices = f"{dz:.10g}"
    orientation = Dataset()
    orientation.ImageOrientationVolume = [float(c) for c in (*D[:, 0], *D[:, 1])]  # row, column directions
    shared = Dataset()
    shared.PixelMeasuresSequence = DicomSequence([measures])
    shared.PlaneOrientationVolumeSequence = DicomSequence([orientation])
    ds.SharedFunctionalGroupsSequence = DicomSequence([shared])
    order = [(t, k) for t in range(len(volumes)) for k in range(nz)]
    if shuffle_seed is not None:
        order = [order[i] for i in np.random.default_rng(shuffle_seed).permutation(len(order))]
    per_frame, pixels = [], []
    for t, k in order:
        item = Dataset()
        position = Dataset()
        position.ImagePositionVolume = [float(c) for c in np.asarray(first.origin_xyz_mm) + k * dz * D[:, 2]]
        item.PlanePositionVolumeSequence = DicomSequence([position])
        content = Dataset()
        content.TemporalPositionIndex = t + 1
        content.DimensionIndexValues = [t + 1, k + 1]
        item.FrameContentSequence = DicomSequence([content])
        if offsets_s is not None:
            temporal = Dataset()
            temporal.TemporalPositionTimeOffset = float(offsets_s[t])
            item.TemporalPositionSequence = DicomSequence([temporal])
        per_frame.append(item)
        pixels.append(np.ascontiguousarray(volumes[t].array[k], dtype=np.uint8))
    ds.PerFrameFunctionalGroupsSequence = DicomSequence(per_frame)
    ds.PixelData = np.stack(pixels).tobytes()
    return ds


def vendor_private_cine(vendor: str) -> Dataset:
    """A 2D ultrasound multi-frame object whose 3D data a vendor keeps in private tags."""
    ds = _base(US_MULTIFRAME, 16, 20, 4)
    ds.Manufacturer = {"philips": "Philips Medical Systems", "ge": "GE Healthcare", "none": "Acme"}[vendor]
    if vendor == "philips":
        ds.add_new((0x200D, 0x0010), "LO", "Philips US Imaging DD 033")
        ds.add_new((0x200D, 0x1003), "OB", b"\0" * 64)
    elif vendor == "ge":
        ds.add_new((0x7FE1, 0x0010), "LO", "GEMS_Ultrasound_MovieGroup_001")
    ds.PixelData = np.zeros((4, 16, 20), np.uint8).tobytes()
    return ds


def save(ds: Dataset, path) -> None:
    pydicom.dcmwrite(str(path), ds, enforce_file_format=True)
