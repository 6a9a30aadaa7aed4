"""Reading and writing: volumes (any SimpleITK format), sequences, TUM trajectories, meshes."""

from echofusion.io.volume import Volume, read_volume, write_volume
from echofusion.io.sequence import Frame, Sequence, SequenceWriter, read_sequence
from echofusion.io.trajectory import read_tum, write_tum

__all__ = ["Volume", "read_volume", "write_volume", "Frame", "Sequence", "SequenceWriter",
           "read_sequence", "read_tum", "write_tum"]
