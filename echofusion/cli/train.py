"""``echofusion train DATA OUT``: train the tissue discriminator with the paper's recipe."""

from __future__ import annotations

HELP = "train the tissue discriminator (residual 3D U-Net) on simulated or annotated sequences"
DESCRIPTION = (
    "Train the residual 3D U-Net with the paper's recipe: 64^3 patches centred equally often on target and "
    "background voxels, cross-entropy, Adam (lr 1e-3, weight decay), Gaussian noise 0.02 and random flips; "
    "split by sequence; weak labels for training, full labels for validation. DATA is a folder made by "
    "'echofusion simulate-dataset' (dataset.json), a folder of sequence folders or one sequence folder. "
    "OUT receives model.safetensors/model.json (best validation Dice), checkpoint.* (resume with --resume) "
    "and train_log.jsonl. Under torchrun (WORLD_SIZE > 1) it trains data-parallel.")


def add_arguments(p) -> None:
    p.add_argument("data", help="dataset folder (dataset.json), folder of sequences, or one sequence")
    p.add_argument("out", help="output folder for weights, checkpoints and the log")
    p.add_argument("--labels", choices=["weak", "full"], default=None, help="training labels (default: weak)")
    p.add_argument("--max-steps", type=int, default=None, help="stop after this many optimizer steps (default 20000)")
    p.add_argument("--max-minutes", type=float, default=None, help="stop after this many minutes of training")
    p.add_argument("--batch-size", type=int, default=None, help="patches per step (default 2)")
    p.add_argument("--patch-size", type=int, default=None, help="patch edge in voxels (default 64)")
    p.add_argument("--lr", type=float, default=None, help="Adam learning rate (default 1e-3)")
    p.add_argument("--lr-schedule", choices=["constant", "cosine"], default=None,
                   help="constant (the paper, default) or cosine decay over --max-steps/--max-minutes")
    p.add_argument("--init", default=None, metavar="WEIGHTS",
                   help="start from these weights (.safetensors with its JSON) instead of random ones: fine-tuning")
    p.add_argument("--weight-decay", type=float, default=None, help="L2 regularisation (default 1e-5)")
    p.add_argument("--val-every", type=int, default=None, help="validate every N steps (default 250)")
    p.add_argument("--val-fraction", type=float, default=None, help="fraction of sequences for validation (0.2)")
    p.add_argument("--spacing", type=float, default=None, help="training voxel spacing in mm (default: the data's)")
    p.add_argument("--device", default=None, help="auto (CUDA when present), cpu or cuda")
    p.add_argument("--seed", type=int, default=None, help="random seed (default 0)")
    p.add_argument("--config", default=None, help="TOML/JSON file overlaying the training config")
    p.add_argument("--resume", action="store_true", help="continue from OUT/checkpoint.*")
    p.add_argument("--normalisation", choices=["percentile", "linear"], default=None,
                   help="input intensities: percentile (in-sector percentiles, any encoding; default) or linear "
                        "(grey / 255, the first weights')")
    p.add_argument("--augmentation", choices=["domain", "paper"], default=None,
                   help="domain (MONAI intensity and spatial augmentations; default) or paper (noise and flips)")
    p.add_argument("--snapshots", action="store_true",
                   help="also write every validation's weights as OUT/snapshots/step_NNNNNN.safetensors (+ JSON), "
                        "to choose the kept weights by another measure")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")


def run(args) -> int:
    import json

    from echofusion.config import load_config, overlay
    from echofusion.segment.train import TrainConfig, train

    config = load_config(TrainConfig(), args.config)
    flags = {"labels": args.labels, "max_steps": args.max_steps, "max_minutes": args.max_minutes,
             "batch_size": args.batch_size, "patch_size": args.patch_size, "learning_rate": args.lr,
             "lr_schedule": args.lr_schedule, "init_weights": args.init,
             "weight_decay": args.weight_decay, "val_every": args.val_every, "val_fraction": args.val_fraction,
             "spacing_mm": args.spacing, "device": args.device, "seed": args.seed,
             "normalisation": args.normalisation, "augmentation": args.augmentation,
             "snapshots": args.snapshots or None}
    config = overlay(config, {k: v for k, v in flags.items() if v is not None}, where="command line")
    summary = train(args.data, args.out, config, resume=args.resume, progress=not args.quiet)
    print(json.dumps(summary))
    return 0
