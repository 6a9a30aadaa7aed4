"""Many sequences at once: ``run`` + ``evaluate`` per sequence as one Dask task each, the cohort's
``cohort.csv`` (one row per sequence) and ``cohort.html`` (the paper's Table 2 for our figures
next to the paper's). Dask distributed is optional: ``pip install 'echofusion[cluster]'``."""

from echofusion.cohort.runner import CohortResult, run_cohort
from echofusion.cohort.sequences import CohortEntry, find_cohort_sequences
from echofusion.cohort.task import TaskOptions, run_is_complete

__all__ = ["CohortEntry", "CohortResult", "TaskOptions", "find_cohort_sequences", "run_cohort", "run_is_complete"]
