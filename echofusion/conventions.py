"""The words every module uses: frames, units, axis orders.

* Lengths in millimetres, angles in degrees at interfaces (files, CLI, JSON), radians inside.
* Poses are 4x4 float64 ``T_dst_from_src`` matrices; they chain right to left.
* Frames: ``volume`` (one US volume, SimpleITK's physical frame, LPS), ``camera`` (the virtual
  pinhole camera of a volume: x right, y down, z forward along the beams), ``model`` (the TSDF
  reconstruction), ``target`` (the tracked object).
* Arrays from SimpleITK are (Z, Y, X); spacings given with an array are in the same order.
* Depth images are z-depth in mm along the camera's optical axis, 0 where there is no surface.
"""

FRAMES = ("volume", "camera", "model", "target")

# Beam axes: name -> unit vector in the volume frame (x, y, z).
BEAM_AXES = {
    "+x": (1.0, 0.0, 0.0),
    "-x": (-1.0, 0.0, 0.0),
    "+y": (0.0, 1.0, 0.0),
    "-y": (0.0, -1.0, 0.0),
    "+z": (0.0, 0.0, 1.0),
    "-z": (0.0, 0.0, -1.0),
}
DEFAULT_BEAM_AXIS = "+y"

SEQUENCE_FORMAT = "echofusion-sequence"

# The run folder's file names (``echofusion run OUT``) are owned by echofusion.io.run_folder.
SEQUENCE_VERSION = 1

# Default virtual camera image size (the paper: 480 x 480).
DEFAULT_IMAGE_SIZE_PX = 480
