"""Reading and writing: volumes (any SimpleITK format), sequences, run folders, TUM trajectories,
meshes; every output through :mod:`echofusion.io.atomic` (verified, renamed when complete) and
:mod:`echofusion.io.output` (the one rule for a command's OUT)."""

from echofusion.io.volume import Volume, read_volume, write_volume
from echofusion.io.sequence import Frame, Sequence, SequenceWriter, read_sequence
from echofusion.io.run_folder import RunFolder, read_run, write_run
from echofusion.io.trajectory import read_tum, write_tum

__all__ = ["Volume", "read_volume", "write_volume", "Frame", "Sequence", "SequenceWriter",
           "read_sequence", "RunFolder", "read_run", "write_run", "read_tum", "write_tum"]
