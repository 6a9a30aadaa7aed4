"""``echofusion train`` under ``torchrun --nproc_per_node 2`` (gloo on the CPU): both ranks end with
the same weights, those rank 0 writes, and the loss follows the single-process run's.

Both runs start from the same weights and rank 0 draws the single run's patches; the data-parallel
run's gradient also averages rank 1's (other) patches, so its losses move away from the single
run's only slowly: at step 1 they are equal, at every step within 5 % (measured: 1 % after 8 steps).
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from echofusion.segment.checkpoint import checkpoint_model_tensors, weights_digest
from echofusion.segment.weights import load_tensors

from segment_synthetic import write_synthetic_dataset

ROOT = Path(__file__).resolve().parents[2]
STEPS = 8


def _train(data, out, config, nproc=None):
    flags = ["train", str(data), str(out), "--max-steps", str(STEPS), "--batch-size", "1", "--patch-size", "16",
             "--val-fraction", "0", "--device", "cpu", "--augmentation", "paper", "--config", str(config), "--quiet"]
    launcher = [sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node", str(nproc)] \
        if nproc else [sys.executable]
    env = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1"}
    result = subprocess.run(launcher + ["-m", "echofusion"] + flags, capture_output=True, text=True, env=env,
                            timeout=500)
    assert result.returncode == 0, result.stderr[-3000:]
    summaries = [json.loads(line) for line in result.stdout.splitlines() if line.startswith("{")]
    losses = [r["loss"] for r in map(json.loads, (out / "train_log.jsonl").read_text().splitlines())
              if r["event"] == "step"]
    return summaries, losses


@pytest.mark.slow
def test_two_process_training_matches_single_process(tmp_path):
    data = write_synthetic_dataset(tmp_path / "data", sequences=1, frames=2, n=16, absent_every=0)
    config = tmp_path / "train.toml"
    config.write_text("log_every = 1\nval_every = 1000\ncheckpoint_every = 1000\n")
    single, single_losses = _train(data, tmp_path / "single", config)
    ranks, ddp_losses = _train(data, tmp_path / "ddp", config, nproc=2)

    assert sorted((r["rank"], r["world_size"]) for r in ranks) == [(0, 2), (1, 2)]
    assert all(r["steps"] == STEPS for r in ranks)
    assert ranks[0]["weights_sha256"] == ranks[1]["weights_sha256"]            # the same weights on both ranks
    written = checkpoint_model_tensors(load_tensors(tmp_path / "ddp" / "checkpoint.safetensors"))
    assert weights_digest(written) == ranks[0]["weights_sha256"]               # ... the ones rank 0 wrote
    assert ranks[0]["weights_sha256"] != single[0]["weights_sha256"]           # rank 1's patches took part

    assert len(single_losses) == len(ddp_losses) == STEPS
    assert ddp_losses[0] == pytest.approx(single_losses[0], rel=1e-6)        # same start, same first patch
    for a, b in zip(ddp_losses, single_losses):
        assert a == pytest.approx(b, rel=0.05)
    assert ddp_losses[-1] < ddp_losses[0] and single_losses[-1] < single_losses[0]
