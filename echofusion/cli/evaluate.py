"""``echofusion evaluate SEQ OUT``: compare a run folder with the sequence's ground truth."""

from __future__ import annotations

HELP = "compare a run (trajectory, fragments, mesh, compounded volume) with the sequence's ground truth"
DESCRIPTION = (
    "Reads the run folder OUT written by 'echofusion run' (a complete one: an unfinished or truncated run is "
    "refused) and the sequence SEQ, and writes "
    "OUT/evaluation.json: ATE (RMSE after rigid Umeyama alignment, mm and degrees) and RPE per frame as "
    "evo computes them, the paper's Table 2 quantities (frames, tracking losses, longest run without "
    "loss), the fraction of target-visible frames localised in the main model, surface error (median "
    "and 95th percentile, mesh to true target surface), compounding coverage and Dice where available. "
    "A run that was not made from SEQ (another frame count or other frame indices) is refused.")

SUMMARY_KEYS = ("frames", "tracking_losses", "longest_tracked_run", "fraction_localised_in_main_model",
                "ate_rmse_mm", "ate_rmse_deg", "ate_origin_rmse_mm", "ate_origin_rmse_deg", "rpe_trans_mm",
                "rpe_rot_deg", "surface_error_mm",
                "surface_error_p95_mm", "compounding_coverage", "dice_mean")


def add_arguments(p) -> None:
    p.add_argument("sequence", metavar="SEQ", help="the sequence the run was made from (with ground truth)")
    p.add_argument("out", metavar="OUT", help="the run folder (echofusion run SEQ OUT)")
    p.add_argument("--json", action="store_true", help="print the whole evaluation as JSON")


def run(args) -> int:
    import json
    from pathlib import Path

    from echofusion.evaluate.run import write_evaluation
    from echofusion.io.sequence import read_sequence

    sequence = read_sequence(args.sequence)
    result = write_evaluation(sequence, Path(args.out))
    if args.json:
        print(json.dumps(result, indent=1))
    else:
        for key in SUMMARY_KEYS:
            value = result.get(key)
            shown = "n/a" if value is None else (f"{value:.3f}" if isinstance(value, float) else value)
            print(f"{key:>34}: {shown}")
        print(f"{'written':>34}: {Path(args.out) / 'evaluation.json'}")
    return 0
