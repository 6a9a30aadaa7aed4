"""Training smoke test on a tiny synthetic set: the loss decreases, checkpoints resume, and the
sampler/augmentations follow the paper's recipe."""

import json

import numpy as np
import pytest
import torch

from echofusion.config import check
from echofusion.errors import ConfigError, InputError
from echofusion.segment.data import (PatchSampler, SequenceEntry, find_sequences, load_frames, patch_transforms,
                                     split_by_sequence)
from echofusion.segment.checkpoint import (checkpoint_model_tensors, optimizer_from_tensors, optimizer_to_tensors,
                                           snapshot_path)
from echofusion.segment.train import TrainConfig, make_loss, train

from segment_synthetic import write_synthetic_dataset


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    return write_synthetic_dataset(tmp_path_factory.mktemp("data"), sequences=3, frames=3, n=48)


def test_split_is_by_sequence(dataset):
    entries = find_sequences(dataset)
    assert [e.name for e in entries] == ["seq_00", "seq_01", "seq_02"]
    train_e, val_e = split_by_sequence(entries, 0.34, seed=0)
    assert len(val_e) == 1 and len(train_e) == 2
    assert not {e.name for e in train_e} & {e.name for e in val_e}
    # a dataset's own split is kept, test sequences are left out
    marked = [SequenceEntry("a", dataset, "train"), SequenceEntry("b", dataset, "val"), SequenceEntry("c", dataset, "test")]
    t, v = split_by_sequence(marked)
    assert [e.name for e in t] == ["a"] and [e.name for e in v] == ["b"]


def test_balanced_sampler_ratio():
    """pos=1 neg=1: half the patch centres lie on target voxels, although the target is ~3% of the volume."""
    from monai.transforms import RandCropByPosNegLabeld

    n = 64
    label = np.zeros((1, n, n, n), np.uint8)
    label[0, 20:30, 20:30, 20:30] = 1                      # 1000 of 262144 voxels
    image = np.zeros((1, n, n, n), np.float32)
    crop = RandCropByPosNegLabeld(keys=["image", "label"], label_key="label", spatial_size=(1, 1, 1), pos=1, neg=1)
    crop.set_random_state(0)
    hits = [float(crop({"image": image, "label": label})[0]["label"].sum()) for _ in range(600)]
    assert np.mean(hits) == pytest.approx(0.5, abs=0.07)
    # the project's transform is built with that crop, at 64^3
    t = patch_transforms(64)
    names = [type(x).__name__ for x in t.transforms]
    assert "RandCropByPosNegLabeld" in names
    c = t.transforms[names.index("RandCropByPosNegLabeld")]
    assert c.cropper.spatial_size == (64, 64, 64) and c.cropper.pos_ratio == 0.5


def test_augmentations_noise_sigma_and_flips():
    n = 32
    image = np.full((1, n, n, n), 100 / 255, np.float32)   # normalised input (the sampler normalises frames)
    image[0, :, :, : n // 2] = 200 / 255                   # asymmetric along x: a flip is visible
    label = np.zeros((1, n, n, n), np.uint8)
    label[0, 8:24, 8:24, 8:24] = 1
    t = patch_transforms(n, augmentation="paper")
    t.set_random_state(1)
    flipped_x, sigmas = 0, []
    for _ in range(40):
        out = t({"image": image, "label": label})[0]
        im = np.asarray(out["image"][0])
        base = np.where(im.mean(axis=(0, 1)) > 150 / 255, 200, 100) / 255   # the noise-free patch
        sigmas.append((im - base[None, None, :]).std())
        flipped_x += im[:, :, 0].mean() < im[:, :, -1].mean()
    assert np.mean(sigmas) == pytest.approx(0.02, rel=0.05)                # sigma 0.02 on [0, 1] intensities
    assert 10 <= flipped_x <= 30                                           # flip probability 0.5 on x
    flips = [x for x in t.transforms if type(x).__name__ == "RandFlipd"]
    assert sorted(f.flipper.spatial_axis for f in flips) == [0, 1, 2] and all(f.prob == 0.5 for f in flips)


def test_domain_augmentations_change_intensities_and_keep_labels_aligned():
    """The domain augmentations vary contrast, scale and geometry from patch to patch, and move image
    and label together: the labelled cube stays brighter than the rest in every patch."""
    n = 32
    label = np.zeros((1, n, n, n), np.uint8)
    label[0, 8:24, 8:24, 8:24] = 1
    image = np.where(label > 0, 0.8, 0.2).astype(np.float32)
    t = patch_transforms(n, augmentation="domain")
    t.set_random_state(3)
    means, contrasts, moved = [], [], 0
    for _ in range(30):
        out = t({"image": image, "label": label})[0]
        im, lab = np.asarray(out["image"][0]), np.asarray(out["label"][0]) > 0
        assert lab.any() and (~lab).any()
        assert im[lab].mean() > im[~lab].mean() + 0.2
        means.append(float(im.mean()))
        contrasts.append(float(im[lab].mean() - im[~lab].mean()))
        moved += not np.array_equal(lab, label[0] > 0)
    assert np.std(means) > 0.02 and np.std(contrasts) > 0.02      # intensities differ from patch to patch
    assert moved >= 10                                            # flips, rotations and scaling move the label
    with pytest.raises(InputError):
        patch_transforms(n, augmentation="fancy")


def test_weak_labels_by_default_and_full_on_request(dataset):
    e = find_sequences(dataset)[0]
    weak = load_frames(e, "weak")
    full = load_frames(e, "full")
    assert not np.array_equal(weak[0].label, full[0].label)
    assert np.array_equal(weak[0].full_label, full[0].label)
    with pytest.raises(InputError):
        load_frames(e, "sparse")


def test_optimizer_state_round_trip_without_pickle():
    net = torch.nn.Linear(3, 2)
    opt = torch.optim.Adam(net.parameters(), lr=1e-3, weight_decay=1e-5)
    net(torch.randn(4, 3)).sum().backward()
    opt.step()
    tensors, rest = optimizer_to_tensors(opt)
    json.dumps(rest)
    opt2 = torch.optim.Adam(torch.nn.Linear(3, 2).parameters(), lr=1.0)
    optimizer_from_tensors(opt2, tensors, json.loads(json.dumps(rest)))
    s1, s2 = opt.state_dict(), opt2.state_dict()
    assert s2["param_groups"][0]["lr"] == 1e-3
    for k in s1["state"]:
        assert torch.equal(s1["state"][k]["exp_avg"], s2["state"][k]["exp_avg"])


def test_smoke_training_loss_decreases_and_resumes(dataset, tmp_path):
    out = tmp_path / "run"
    cfg = TrainConfig(patch_size=32, batch_size=2, max_steps=40, log_every=10, val_every=20, checkpoint_every=20,
                      val_fraction=0.34, device="cpu")
    s = train(dataset, out, cfg, progress=False)
    assert s["steps"] == 40
    assert s["last_loss"] < 0.8 * s["first_loss"]
    assert (out / "model.safetensors").is_file() and (out / "model.json").is_file()
    info = json.loads((out / "model.json").read_text())
    assert info["training"]["labels"] == "weak" and info["spacing_mm"] == 1.0
    assert info["training"]["val_sequences"] and not set(info["training"]["val_sequences"]) & set(info["training"]["train_sequences"])
    with pytest.raises(InputError, match="resume"):
        train(dataset, out, cfg, progress=False)
    ck = json.loads((out / "checkpoint.json").read_text())
    assert ck["step"] == 40
    s2 = train(dataset, out, TrainConfig(**{**cfg.__dict__, "max_steps": 50}), resume=True, progress=False)
    assert s2["steps"] == 50
    assert json.loads((out / "checkpoint.json").read_text())["step"] == 50
    log = [json.loads(line) for line in (out / "train_log.jsonl").read_text().splitlines()]
    assert [r["step"] for r in log if r["event"] == "step"][-1] == 50
    assert {"loss", "patches_per_s"} <= set(log[0])
    assert any("val_dice" in r for r in log)


def test_cosine_schedule_runs_from_lr_to_floor_over_the_budget():
    from echofusion.segment.train import learning_rate_at

    cfg = TrainConfig(learning_rate=1e-3, lr_schedule="cosine", min_lr_fraction=0.1, max_steps=100)
    assert learning_rate_at(cfg, 0, 0.0) == pytest.approx(1e-3)
    assert learning_rate_at(cfg, 50, 0.0) == pytest.approx(0.55e-3)
    assert learning_rate_at(cfg, 100, 0.0) == pytest.approx(1e-4)
    timed = TrainConfig(**{**cfg.__dict__, "max_steps": 10_000, "max_minutes": 10.0})
    assert learning_rate_at(timed, 10, 5.0) == pytest.approx(0.55e-3)   # minutes end first
    assert learning_rate_at(TrainConfig(), 5000, 60.0) == 1e-3           # the paper: constant
    with pytest.raises(InputError, match="lr_schedule"):
        train("unused", "unused", TrainConfig(lr_schedule="step"), progress=False)


def test_fine_tuning_starts_from_the_given_weights(dataset, tmp_path):
    from echofusion.segment.weights import load_tensors

    cfg = TrainConfig(patch_size=32, batch_size=2, max_steps=20, log_every=10, val_every=20, checkpoint_every=20,
                      val_fraction=0.34, device="cpu")
    train(dataset, tmp_path / "a", cfg, progress=False)
    first = load_tensors(tmp_path / "a" / "model.safetensors")
    zero = TrainConfig(**{**cfg.__dict__, "max_steps": 1, "learning_rate": 1e-12, "lr_schedule": "cosine",
                          "init_weights": str(tmp_path / "a" / "model.safetensors"), "seed": 5})
    train(dataset, tmp_path / "b", zero, progress=False)
    tuned = load_tensors(tmp_path / "b" / "model.safetensors")
    conv = [k for k in first if k.endswith("conv.weight")][0]
    # a step at a vanishing learning rate leaves the initial weights (a random init would differ entirely)
    assert np.allclose(tuned[conv].numpy(), first[conv].numpy(), atol=1e-6)
    assert json.loads((tmp_path / "b" / "model.json").read_text())["training"]["init_weights"] == "model.safetensors"
    # or from another run's last state (its checkpoint)
    last = checkpoint_model_tensors(load_tensors(tmp_path / "a" / "checkpoint.safetensors"))
    train(dataset, tmp_path / "d", TrainConfig(**{**zero.__dict__, "init_weights": str(tmp_path / "a" / "checkpoint.safetensors")}),
          progress=False)
    assert np.allclose(load_tensors(tmp_path / "d" / "model.safetensors")[conv].numpy(), last[conv].numpy(), atol=1e-6)
    # into a network with the context branch: the same function at the start
    ctx = TrainConfig(**{**zero.__dict__, "patch_size": 32, "network": type(cfg.network)(context_levels=1)})
    train(dataset, tmp_path / "e", ctx, progress=False)
    grown = load_tensors(tmp_path / "e" / "model.safetensors")
    assert np.allclose(grown[conv].numpy(), first[conv].numpy(), atol=1e-6) and any(".context." in k for k in grown)
    other = TrainConfig(**{**zero.__dict__, "network": type(cfg.network)(channels=(8, 16, 32, 64))})
    with pytest.raises(InputError, match="is not the one"):
        train(dataset, tmp_path / "c", other, progress=False)
    assert not (tmp_path / "c").exists()        # a failed start leaves no empty OUT behind


def test_mixed_spacings_need_an_explicit_spacing(tmp_path):
    a = write_synthetic_dataset(tmp_path / "a", sequences=2, frames=1, n=32)
    b = write_synthetic_dataset(tmp_path / "b", sequences=1, frames=1, n=32, spacing=1.5)
    mixed = tmp_path / "mixed"
    mixed.mkdir()
    for root in (a, b):
        for seq in sorted(p for p in root.iterdir() if (p / "sequence.json").is_file()):
            (mixed / f"{root.name}_{seq.name}").symlink_to(seq.resolve())
    with pytest.raises(InputError, match="mixes voxel spacings"):
        train(mixed, tmp_path / "run", TrainConfig(patch_size=16, max_steps=1, val_fraction=0.34, device="cpu"),
              progress=False)


def test_validation_with_foreground_on_empty_frames_is_not_kept_as_best(dataset, tmp_path):
    """No validation can pass a negative bound: nothing is kept as best during the run, and the
    final weights are written only because there are none (step = the last step)."""
    cfg = TrainConfig(patch_size=32, batch_size=2, max_steps=20, log_every=10, val_every=10, checkpoint_every=20,
                      val_fraction=0.34, device="cpu", max_empty_foreground=-1.0)
    train(dataset, tmp_path / "run", cfg, progress=False)
    log = [json.loads(line) for line in (tmp_path / "run" / "train_log.jsonl").read_text().splitlines()]
    assert [r["best"] for r in log if r["event"] == "val"] == [-1.0, -1.0]
    assert json.loads((tmp_path / "run" / "model.json").read_text())["training"]["step"] == 20


def test_snapshots_hold_every_validations_weights(dataset, tmp_path):
    """With snapshots, each validation's weights are written beside the log, loadable as shipped
    weights, with that validation's figures; the last equals the final weights (no step between)."""
    from echofusion.segment.weights import load_network, load_tensors

    out = tmp_path / "run"
    cfg = TrainConfig(patch_size=32, batch_size=2, max_steps=20, log_every=10, val_every=10, checkpoint_every=20,
                      val_fraction=0.34, device="cpu", max_empty_foreground=-1.0, snapshots=True)
    train(dataset, out, cfg, progress=False)
    vals = {r["step"]: r for r in map(json.loads, (out / "train_log.jsonl").read_text().splitlines())
            if r["event"] == "val"}
    assert sorted(vals) == [10, 20]
    assert sorted(p.name for p in (out / "snapshots").iterdir()) == [
        "step_000010.json", "step_000010.safetensors", "step_000020.json", "step_000020.safetensors"]
    for step, record in vals.items():
        _, info = load_network(snapshot_path(out, step))
        assert info.training["step"] == step
        assert info.training["validation"]["dice_mean"] == pytest.approx(record["val_dice"])
    first, last, final = (load_tensors(p) for p in (snapshot_path(out, 10), snapshot_path(out, 20),
                                                      out / "model.safetensors"))
    assert all(torch.equal(last[k], final[k]) for k in final)
    assert not all(torch.equal(first[k], last[k]) for k in final)


def test_the_end_of_a_run_keeps_its_weights_only_if_they_score_higher(dataset, tmp_path, monkeypatch):
    """The kept weights maximise ``validation_score`` (with structures: the mean of the target's and
    the structures' Dice), at the run's end too: a last validation with a higher target Dice but a
    lower score does not replace the best (it once compared the Dice with the score)."""
    import echofusion.segment.train as train_module

    scripted = iter([{"dice_mean": 0.90, "structure_dice_mean": 0.50},     # step 10: score 0.70
                     {"dice_mean": 0.80, "structure_dice_mean": 0.40},     # step 20: score 0.60
                     {"dice_mean": 0.95, "structure_dice_mean": 0.10}])    # the end: score 0.525
    monkeypatch.setattr(train_module, "evaluate_frames", lambda *a, **k: {
        **next(scripted), "dice_std": 0.0, "empty_foreground_fraction": 0.0, "raw_empty_foreground_fraction": 0.0})
    cfg = TrainConfig(patch_size=32, batch_size=2, max_steps=20, log_every=10, val_every=10, checkpoint_every=20,
                      val_fraction=0.34, device="cpu")
    train(dataset, tmp_path / "run", cfg, progress=False)
    kept = json.loads((tmp_path / "run" / "model.json").read_text())["training"]
    assert kept["step"] == 10 and kept["validation"]["dice_mean"] == 0.90
    end = [json.loads(line) for line in (tmp_path / "run" / "train_log.jsonl").read_text().splitlines()][-1]
    assert end["event"] == "end" and end["best"] == pytest.approx(0.70)


def test_resumed_run_keeps_the_total_time_budget(dataset, tmp_path):
    cfg = TrainConfig(patch_size=32, batch_size=2, max_steps=10, log_every=10, val_every=100, checkpoint_every=10,
                      val_fraction=0.34, device="cpu")
    train(dataset, tmp_path / "run", cfg, progress=False)
    ck = json.loads((tmp_path / "run" / "checkpoint.json").read_text())
    # the first part already used more than the whole budget: the resumed run stops at once
    s = train(dataset, tmp_path / "run", TrainConfig(**{**cfg.__dict__, "max_steps": 1000,
                                                         "max_minutes": ck["seconds"] / 60.0 / 2}),
              resume=True, progress=False)
    assert s["steps"] == 10


def test_a_grown_network_keeps_the_two_class_outputs():
    """Growing a 2-class network to 3 classes (the internal structures) keeps the background and
    target logits exactly and starts the new class as a copy of the target's."""
    from echofusion.segment.network import NetworkConfig, build_network
    from echofusion.segment.init_weights import grow_output

    torch.manual_seed(0)
    old = build_network(NetworkConfig(channels=(4, 8, 16, 32))).eval()
    new = build_network(NetworkConfig(channels=(4, 8, 16, 32), out_channels=3)).eval()
    for m in old.modules():
        if isinstance(m, torch.nn.BatchNorm3d):          # non-trivial statistics in the grown layers
            m.running_mean.uniform_(-0.5, 0.5)
            m.running_var.uniform_(0.5, 2.0)
    new.load_state_dict(grow_output(old.state_dict(), new.state_dict()))
    x = torch.randn(1, 1, 16, 16, 16)
    with torch.no_grad():
        a, b = old(x), new(x)
    assert torch.allclose(a, b[:, :2], atol=1e-6)
    assert torch.allclose(b[:, 2], b[:, 1], atol=1e-6)


def test_the_structure_class_trains_from_two_class_weights_and_segments(tmp_path):
    """A 3-class network (target + internal structures) fine-tuned from 2-class weights: the
    training labels carry class 2 inside the target, validation reports the structures' Dice, and
    the segmenter returns the structures inside its mask."""
    from echofusion.io.sequence import read_sequence
    from echofusion.segment.inference import load_segmenter
    from echofusion.segment.network import NetworkConfig

    data = write_synthetic_dataset(tmp_path / "data", sequences=3, frames=3, n=48, structures=True)
    frames = load_frames(find_sequences(data)[0], "full", structures=True)
    inner = read_sequence(data / "seq_00").extra_volume(0, "structure_label").array > 0
    assert set(np.unique(frames[0].label)) == {0, 1, 2} and np.array_equal(frames[0].label == 2, inner)
    base = TrainConfig(patch_size=32, batch_size=2, max_steps=20, log_every=10, val_every=20, checkpoint_every=20,
                       val_fraction=0.34, device="cpu", network=NetworkConfig(channels=(4, 8, 16, 32)))
    train(data, tmp_path / "two", base, progress=False)
    grown = TrainConfig(**{**base.__dict__, "network": NetworkConfig(channels=(4, 8, 16, 32), out_channels=3),
                           "init_weights": str(tmp_path / "two" / "model.safetensors"), "max_steps": 40,
                           "val_every": 40, "checkpoint_every": 40})
    train(data, tmp_path / "three", grown, progress=False)
    log = [json.loads(line) for line in (tmp_path / "three" / "train_log.jsonl").read_text().splitlines()]
    assert any(r.get("event") == "val" and "structure_dice" in r for r in log)
    segmenter = load_segmenter(tmp_path / "three", backend="torch")
    assert segmenter.gives_structures
    seq = read_sequence(data / "seq_00")
    result = segmenter.segment(seq.volume(0))
    assert result.structures is not None and result.structures.shape == result.mask.shape
    assert not (result.structures.astype(bool) & ~result.mask.astype(bool)).any()
    from echofusion.cli.main import main
    from echofusion.io.volume import read_volume

    out = tmp_path / "labels"
    assert main(["segment", str(data / "seq_00"), str(out), "--weights", str(tmp_path / "three"),
                 "--backend", "openvino"]) == 0
    name = seq.frames[0].volume.split("/")[-1]
    inner, label = read_volume(out / "structures" / name).array > 0, read_volume(out / name).array > 0
    assert not (inner & ~label).any()
    with pytest.raises(InputError, match="structure_label"):        # a 3-class network needs them
        train(write_synthetic_dataset(tmp_path / "plain", sequences=3, frames=3), tmp_path / "x", grown,
              progress=False)


def test_dice_ce_loss_penalises_oversized_structures_that_weighted_cross_entropy_favours():
    """The known answer behind ``loss = "dice_ce"``: with the structures' class weighted 10 in the
    cross-entropy, calling a thin structure's whole neighbourhood "structure" (4x its size) costs
    less than missing half of it; the soft Dice term of MONAI's DiceCELoss reverses that order, and a
    perfect prediction has (nearly) no Dice term."""
    from echofusion.segment.network import NetworkConfig

    labels = torch.zeros(1, 16, 16, 16, dtype=torch.long)
    labels[:, 2:14, 2:14, 2:14] = 1                      # the target
    labels[:, 7:9, 4:12, 4:12] = 2                       # a thin structure inside it: 128 voxels

    def logits_for(classes):
        return 20.0 * torch.nn.functional.one_hot(classes, 3).permute(0, 4, 1, 2, 3).float() - 10.0

    oversized = labels.clone()
    oversized[:, 5:11, 3:13, 3:13] = 2                   # 4.7x the structure, all of it covered
    half = labels.clone()
    half[:, 8:9, 4:12, 4:12] = 1                         # half of it missed
    config = dict(structure_weight=10.0, network=NetworkConfig(out_channels=3))
    ce = make_loss(TrainConfig(loss="ce", **config), "cpu")
    dice_ce = make_loss(TrainConfig(loss="dice_ce", **config), "cpu")
    assert ce(logits_for(oversized), labels) < ce(logits_for(half), labels)
    assert dice_ce(logits_for(oversized), labels) > dice_ce(logits_for(half), labels)
    perfect = dice_ce(logits_for(labels), labels)
    assert perfect < 0.01 and perfect < ce(logits_for(half), labels)
    with pytest.raises(ConfigError, match="loss: must be one of"):
        check(TrainConfig(loss="focal"))


def test_the_context_branch_learns_at_its_own_rate():
    from echofusion.segment.network import NetworkConfig, build_network
    from echofusion.segment.train import parameter_groups

    config = TrainConfig(context_lr_factor=10.0, network=NetworkConfig(channels=(4, 8, 16, 32), context_levels=1))
    net = build_network(config.network)
    rest, context = parameter_groups(net, config)
    names = {id(p): n for n, p in net.named_parameters()}
    assert context["lr_factor"] == 10.0 and rest["lr_factor"] == 1.0
    assert all(".context." in names[id(p)] for p in context["params"])
    assert len(rest["params"]) + len(context["params"]) == len(list(net.parameters()))
    assert len(parameter_groups(build_network(NetworkConfig()), config)) == 1      # no branch, one group


def test_the_scale_augmentation_changes_the_target_size_by_up_to_its_range():
    """A ball filling the patch's centre: scaling up to ``scale_range`` (every patch, ``affine_prob``
    1) spreads its volume over roughly (1 +- range)^3; with no scaling, rotation alone keeps it."""
    n = 48
    z, y, x = np.mgrid[:n, :n, :n] - (n - 1) / 2
    ball = (np.sqrt(x * x + y * y + z * z) < 12)[None].astype(np.float32)
    frame = {"image": ball.copy(), "label": ball}

    def volumes(scale_range):
        t = patch_transforms(patch_size=n, scale_range=scale_range, affine_prob=1.0, flip_prob=0.0)
        t.set_random_state(seed=3)
        return np.array([float((t(dict(frame))[0]["label"] > 0.5).sum()) for _ in range(12)]) / ball.sum()

    wide, none = volumes(0.3), volumes(0.0)
    assert np.ptp(wide) > 0.5 and wide.min() > 0.7 ** 3 - 0.05 and wide.max() < 1.3 ** 3 + 0.05
    assert np.ptp(none) < 0.05
