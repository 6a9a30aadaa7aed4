"""``echofusion probe-geometry VOLUME [--json]``: the sector apex, fields of view and the virtual camera."""

from __future__ import annotations

HELP = "sector apex, angles and the virtual camera of one volume (or of a sequence's first frames)"
DESCRIPTION = (
    "Finds the ultrasound sector of a scan-converted 3D volume (the paper's threshold, closing, Canny and "
    "Hough on the two central slices through the beam axis) and places the virtual camera at its apex. "
    "Prints apex_mm, azimuth_fov_deg, elevation_fov_deg, beam_axis and the camera, in the volume frame "
    "(mm, degrees); each face is fitted on its own, so tilted fans and oblique beams (beam_direction, "
    "azimuth_tilt_deg, elevation_tilt_deg) come out as they are. A sequence (folder, 4D file) is measured on "
    "its first frames, checked for consistency; a sequence.json probe entry or --sector FILE.json is "
    "reported (with its overlap with the data) instead of detecting. A volume without a sector is an error "
    "(exit status 2).")


def add_arguments(p) -> None:
    from echofusion.cli.sector_options import add_sector_arguments

    p.add_argument("volume", help="a 3D volume file (NIfTI, NRRD, MHA, DICOM), or a sequence (folder, 4D file)")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_sector_arguments(p)
    p.add_argument("--width-px", type=int, default=480, help="the virtual camera's image width = height (480)")
    p.add_argument("--frames", type=int, default=3, help="for a sequence: how many first frames to measure (3)")
    p.add_argument("--threshold", type=float, default=0.0,
                   help="voxels above this value belong to the sector (default 0: non-zero)")


def run(args) -> int:
    import json
    from pathlib import Path

    from echofusion.cli.sector_options import beam_axis_of, sector_policy_of
    from echofusion.errors import InputError

    if args.width_px < 2:
        raise InputError("--width-px must be at least 2")
    if args.frames < 1:
        raise InputError("--frames must be at least 1")
    path = Path(args.volume)
    sector, source, overlap = _measure(path, sector_policy_of(args), beam_axis_of(args), args.frames, args.threshold)
    report = geometry_report(sector, args.width_px)
    report.update(source=source, overlap=overlap)
    if args.json:
        print(json.dumps(report, indent=1))
    else:
        cam = report["camera"]
        print(f"        beam_axis: {report['beam_axis']}")
        print(f"          apex_mm: {_fmt(report['apex_mm'])}")
        print(f"  azimuth_fov_deg: {report['azimuth_fov_deg']:.2f}")
        print(f"elevation_fov_deg: {report['elevation_fov_deg']:.2f}")
        print(f"  apex offsets mm: azimuth {sector.azimuth_offset_mm:.2f}, elevation {sector.elevation_offset_mm:.2f}")
        print(f"   beam direction: {_fmt(sector.axes()[0])}, tilts azimuth {sector.azimuth_tilt_deg:.2f}, "
              f"elevation {sector.elevation_tilt_deg:.2f} deg; radii {sector.radius_min_mm:.1f}-"
              f"{sector.radius_max_mm:.1f} mm")
        print(f"           source: {source}; overlap with the data {overlap:.3f}")
        print(f"  camera position: {_fmt(cam['position_mm'])} mm, view angle {cam['view_angle_deg']:.2f} deg, "
              f"focal {cam['focal_px']:.2f} px, {cam['width_px']}x{cam['height_px']}")
    return 0


def geometry_report(sector, width_px: int = 480) -> dict:
    """The JSON of ``probe-geometry``: the issue's keys, plus ``sector`` (the whole geometry, as in
    ``sequence.json``'s ``probe``)."""
    from echofusion.probe.camera import camera_from_sector

    camera = camera_from_sector(sector, width_px)
    return {"apex_mm": [float(c) for c in sector.apex_mm], "azimuth_fov_deg": float(sector.azimuth_fov_deg),
            "elevation_fov_deg": float(sector.elevation_fov_deg), "beam_axis": sector.beam_axis,
            "camera": camera.to_json(), "sector": sector.to_json()}


def _measure(path, policy: str, beam_axis, frames: int, threshold: float = 0.0):
    """(sector, where it came from, its overlap with the first volume's non-zero region)."""
    from echofusion.probe.sector_detect import SectorDetectConfig, choose_sector, fan_overlap

    config = SectorDetectConfig(threshold=threshold)
    if _is_sequence(path):
        from echofusion.io.sequence import read_sequence

        seq = read_sequence(path)
        n, probe, volume = min(frames, len(seq)), seq.probe, seq.volume
    else:
        from echofusion.io.volume import read_volume

        first = read_volume(path)
        n, probe, volume = 1, None, (lambda i: first)
    source = ("sequence.json probe" if policy == "auto" and probe is not None else
              "detected" if policy in ("auto", "detect") else str(policy))
    sector = choose_sector(policy, probe, volume, n, beam_axis, frames=n, config=config)
    return sector, source, fan_overlap(volume(0), sector, threshold)


def _is_sequence(path) -> bool:
    """A folder with sequence.json, volume files or 3D DICOM volumes, or a 4D / Slicer / DICOM
    multi-frame file."""
    from echofusion.io.dicom import is_multiframe_volume

    if path.is_dir():
        return ((path / "sequence.json").exists() or not _is_dicom_folder(path)
                or any(is_multiframe_volume(p) for p in path.iterdir() if p.is_file()))
    if path.is_file() and is_multiframe_volume(path):
        return True
    name = path.name.lower()
    if name.endswith(".seq.nrrd"):
        return True
    if name.endswith((".nii", ".nii.gz", ".nrrd", ".mha", ".mhd")) and path.exists():
        try:
            import SimpleITK as sitk

            reader = sitk.ImageFileReader()
            reader.SetFileName(str(path))
            reader.ReadImageInformation()
            return reader.GetDimension() == 4
        except RuntimeError:
            return False
    return False


def _is_dicom_folder(path) -> bool:
    import SimpleITK as sitk

    try:
        return bool(sitk.ImageSeriesReader.GetGDCMSeriesIDs(str(path)))
    except RuntimeError:
        return False


def _fmt(values) -> str:
    return "[" + ", ".join(f"{v:.2f}" for v in values) + "]"
