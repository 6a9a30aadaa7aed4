"""Memory estimates of settings, checked before anything is allocated.

A size option that would need more memory than the machine has is refused with a
:class:`~echofusion.errors.ResourceError` that says how much it would need, instead of growing
until the kernel kills the process or ending in an allocation traceback. The estimates are upper
bounds measured on this project's pipeline (``docs/faults.md``), not exact figures.
"""

from __future__ import annotations

import os

from echofusion.errors import ResourceError

GIB = 2**30

# `run`: peak bytes per pixel of the virtual camera's image (rays, depth renderer buffers, Open3D's
# raycast and ICP pyramid). Measured: peak RSS 476 MiB at 96 px, 491 at 480, 513 at 960, 592 at
# 1440 (a 64^3 sequence, oracle labels), i.e. about 60 bytes per pixel; twice that as the bound.
RUN_BYTES_PER_PIXEL = 128
RUN_BASE_BYTES = 512 * 2**20      # libraries, the TSDF model and one volume (476 MiB measured at 96 px)

# `train`: float32 activations the U-Net keeps for the backward pass, per level l with
# `channels[l] / 8**l` feature maps per input voxel. Measured (CPU, Adam, the default network):
# peak RSS grew 233 MiB for a 2 x 64^3 batch, 466 bytes per voxel; 12 tensors per level give
# 1020 bytes per voxel for the default channels, about twice that, as the bound.
TRAIN_TENSORS_PER_LEVEL = 12
TRAIN_BASE_BYTES = 512 * 2**20    # libraries and the network (481 MiB measured before the first step)


def available_memory_bytes() -> int:
    """Memory the machine can give now (``MemAvailable`` of /proc/meminfo; else the free pages)."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError):
        return 1 << 62   # unknown: do not refuse


def require_memory(needed_bytes: float, what: str, available_bytes: int | None = None) -> None:
    """Raise :class:`ResourceError` when ``needed_bytes`` exceed the memory available (``what`` names
    the setting in the message)."""
    available = available_memory_bytes() if available_bytes is None else available_bytes
    if needed_bytes > available:
        raise ResourceError(f"{what} would need about {needed_bytes / GIB:.1f} GiB of memory, "
                            f"{available / GIB:.1f} GiB are available: choose a smaller setting")


def run_memory_bytes(image_size_px: int) -> float:
    """Estimated peak memory of ``echofusion run`` with a square virtual camera image of this size."""
    return RUN_BASE_BYTES + RUN_BYTES_PER_PIXEL * float(image_size_px) ** 2


def train_memory_bytes(patch_size: int, batch_size: int, channels) -> float:
    """Estimated memory of one training step: activations of the U-Net for ``batch_size`` patches
    of ``patch_size``^3 voxels (float32), kept for the backward pass."""
    per_voxel = sum(c / 8.0**level for level, c in enumerate(channels)) * TRAIN_TENSORS_PER_LEVEL * 4
    return TRAIN_BASE_BYTES + float(batch_size) * float(patch_size) ** 3 * per_voxel
