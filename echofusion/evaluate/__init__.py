"""Evaluation: trajectory errors (as evo computes them), robustness (the paper's Table 2),
surface error and compounding coverage against the true surface, Dice."""

from echofusion.evaluate.robustness import robustness
from echofusion.evaluate.segmentation import dice
from echofusion.evaluate.similarity import ncc
from echofusion.evaluate.surface import coverage, surface_distances, surface_error
from echofusion.evaluate.trajectory import associate, ate, rpe, umeyama_rigid
from echofusion.evaluate.run import evaluate_run

__all__ = ["associate", "ate", "rpe", "umeyama_rigid", "robustness", "dice", "ncc", "coverage", "surface_distances",
           "surface_error", "evaluate_run"]
