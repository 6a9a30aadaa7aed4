"""Whole-volume inference: padding, resampling to the training spacing, torch vs OpenVINO agreement,
shipped weights, and the segment / annotate-interpolate commands."""

import json

import numpy as np
import pytest
import torch

from echofusion.cli.main import main
from echofusion.errors import WeightsError
from echofusion.io.sequence import read_sequence
from echofusion.io.volume import Volume, read_volume, write_volume
from echofusion.segment.inference import OpenVINORunner, TorchRunner, UNetSegmenter, load_segmenter, pad_to_multiple
from echofusion.segment.probability import ProbabilityNet
from echofusion.segment.weights import SHIPPED_DIR

from segment_synthetic import ellipsoid_frame, write_synthetic_dataset


def _dice(a, b):
    a, b = a > 0, b > 0
    return 2 * (a & b).sum() / max(1, a.sum() + b.sum())


def test_pad_to_multiple():
    a = np.ones((50, 44, 61), np.float32)
    p, crop = pad_to_multiple(a, 8)
    assert p.shape == (56, 48, 64) and p[crop].shape == a.shape and p.sum() == a.sum()


@pytest.mark.parametrize("classes", [2, 3])
def test_probability_net_gives_the_softmax_of_the_target_and_the_structures(classes):
    logits = torch.from_numpy(np.random.default_rng(0).normal(size=(1, classes, 4, 5, 6)).astype(np.float32) * 5)
    p = ProbabilityNet(torch.nn.Identity(), classes)(logits)[0].numpy()
    ref = torch.softmax(logits[0], dim=0).numpy()
    assert p.shape == (classes - 1, 4, 5, 6)
    assert np.allclose(p[0], ref[1:].sum(axis=0), atol=1e-6)          # the target: every class but background
    if classes == 3:
        assert np.allclose(p[1], ref[2], atol=1e-6)


def test_torch_and_openvino_agree(calibrated_net):
    rng = np.random.default_rng(1)
    image, _ = ellipsoid_frame(rng, 48)
    x = (image / 255.0).astype(np.float32)[None, None]
    p_torch = TorchRunner(ProbabilityNet(calibrated_net))(x)[0]
    p_ov = OpenVINORunner(ProbabilityNet(calibrated_net))(x)[0]
    assert np.abs(p_torch - p_ov).max() < 1e-3
    assert p_torch.std() > 1e-3                                   # not a constant output
    assert _dice(p_torch >= np.median(p_torch), p_ov >= np.median(p_torch)) > 0.99


def test_segmenter_keeps_the_input_grid_and_resamples_other_spacings(weights_file):
    seg = load_segmenter(weights_file, backend="torch")
    rng = np.random.default_rng(2)
    image, _ = ellipsoid_frame(rng, 48)
    vol = Volume(image[:45, :42, :47], spacing_zyx_mm=(1.0, 1.0, 1.0), origin_xyz_mm=(-5, 0, 3))
    res = seg.segment(vol)
    assert res.probability.shape == vol.shape and res.mask.shape == vol.shape
    assert res.probability.dtype == np.float32 and res.mask.dtype == np.uint8
    assert np.array_equal(res.mask, (res.probability >= 0.5).astype(np.uint8))
    # the same content at half the spacing (twice the voxels): the net sees a 1 mm version of it
    import SimpleITK as sitk

    fine = sitk.Resample(vol.to_sitk(), [94, 84, 90], sitk.Transform(), sitk.sitkLinear, vol.origin_xyz_mm,
                         (0.5, 0.5, 0.5), vol.direction.flatten().tolist())
    fine_vol = Volume.from_sitk(fine)
    res_fine = seg.segment(fine_vol)
    assert res_fine.probability.shape == fine_vol.shape
    back = sitk.GetArrayFromImage(sitk.Resample(fine_vol.with_array(res_fine.probability).to_sitk(), vol.to_sitk()))
    inner = (slice(4, -4),) * 3
    assert np.corrcoef(back[inner].ravel(), res.probability[inner].ravel())[0, 1] > 0.9


def test_weights_errors(tmp_path):
    with pytest.raises(WeightsError):
        load_segmenter(tmp_path / "none.safetensors")
    with pytest.raises(WeightsError):
        load_segmenter(target="no-such-target")


@pytest.mark.parametrize("target", ["fetal-head", "phantom"])
def test_shipped_weights_load_and_both_backends_agree(target):
    assert (SHIPPED_DIR / f"{target}.safetensors").is_file(), "shipped weights missing from echofusion/weights/"
    size = sum(p.stat().st_size for p in SHIPPED_DIR.iterdir())
    assert size <= 10 * 2 ** 20
    info = json.loads((SHIPPED_DIR / f"{target}.json").read_text())
    assert info["target"] == target and info["training"]["git_commit"] and info["training"]["seeds"]
    rng = np.random.default_rng(4)
    image, _ = ellipsoid_frame(rng, 64)
    vol = Volume(image)
    a = load_segmenter(target=target, backend="torch").segment(vol)
    b = load_segmenter(target=target, backend="openvino", precision="f32").segment(vol)
    assert np.abs(a.probability - b.probability).max() < 1e-3
    if info["network"].get("out_channels", 2) == 3:         # the structures' probability, their mask from it
        assert a.structure_probability.shape == vol.shape
        assert np.array_equal(a.structures, ((a.structure_probability >= 0.5) & (a.mask > 0)).astype(np.uint8))
    else:
        assert a.structure_probability is None and a.structures is None
    if a.mask.sum() + b.mask.sum() > 100:
        assert _dice(a.mask, b.mask) > 0.99
    else:
        assert np.abs(a.mask.astype(int) - b.mask).sum() <= 10


def test_segment_cli_on_a_sequence_and_a_volume(weights_file, tmp_path):
    data = write_synthetic_dataset(tmp_path / "d", sequences=1, frames=2, n=40)
    seq_dir = data / "seq_00"
    out = tmp_path / "labels"
    assert main(["segment", str(seq_dir), str(out), "--weights", str(weights_file), "--backend", "torch",
                 "--probability"]) == 0
    seq = read_sequence(seq_dir)
    for i, frame in enumerate(seq.frames):
        name = frame.volume.split("/")[-1]
        lab = read_volume(out / name)
        assert lab.same_grid(seq.volume(i)) and lab.array.dtype == np.uint8
        assert (out / "probability" / name).is_file()
    # again without --overwrite: refused with exit 2
    assert main(["segment", str(seq_dir), str(out), "--weights", str(weights_file)]) == 2
    single = tmp_path / "one.nii.gz"
    assert main(["segment", str(seq_dir / seq.frames[0].volume), str(single), "--weights", str(weights_file),
                 "--backend", "openvino"]) == 0
    assert np.array_equal(read_volume(single).array, read_volume(out / seq.frames[0].volume.split("/")[-1]).array)
    assert main(["segment", str(tmp_path / "missing.nii.gz"), str(tmp_path / "x")]) == 2


def test_annotate_interpolate_cli(tmp_path):
    z, y, x = np.mgrid[:40, :40, :40]
    ball = ((z - 20) ** 2 + (y - 20) ** 2 + (x - 20) ** 2 <= 12 ** 2).astype(np.uint8)
    sparse = np.zeros_like(ball)
    for k in (8, 12, 16, 20, 24, 28, 32):
        sparse[:, k] = ball[:, k]
    write_volume(Volume(sparse, spacing_zyx_mm=(0.5, 0.5, 0.5)), tmp_path / "sparse.nii.gz")
    assert main(["annotate-interpolate", str(tmp_path / "sparse.nii.gz"), str(tmp_path / "full.nii.gz"),
                 "--axis", "1"]) == 0
    full = read_volume(tmp_path / "full.nii.gz")
    assert full.spacing_zyx_mm == (0.5, 0.5, 0.5)
    assert _dice(full.array, ball) > 0.95
    assert main(["annotate-interpolate", str(tmp_path / "nothing.nii.gz"), str(tmp_path / "o.nii.gz")]) == 2


def test_largest_component_removes_small_false_detections():
    from echofusion.segment.postprocess import restrict_probability

    prob = np.zeros((32, 32, 32), np.float32)
    prob[10:25, 10:25, 10:25] = 0.9          # the target
    prob[2:4, 2:4, 2:4] = 0.8                # a small false blob near the probe
    prob[10:25, 10:25, 9] = 0.3              # sub-threshold rim of the target: kept
    p, m = restrict_probability(prob, mode="largest")
    assert m.sum() == 15 ** 3 and not m[2:4, 2:4, 2:4].any()
    assert p[2:4, 2:4, 2:4].max() == 0.0
    assert np.array_equal(p[8:27, 8:27, 8:27], prob[8:27, 8:27, 8:27])
    empty_p, empty_m = restrict_probability(np.zeros((8, 8, 8), np.float32))
    assert empty_m.sum() == 0


def test_segment_cli_interrupted_sequence_leaves_no_partial_output(weights_file, tmp_path, monkeypatch):
    """A failure on the second volume leaves OUT without labels (nor a staging folder), and a
    probability file left from before counts as an existing output."""
    import echofusion.segment.inference as inference

    data = write_synthetic_dataset(tmp_path / "d", sequences=1, frames=3, n=40)
    seq_dir, out = data / "seq_00", tmp_path / "labels"
    calls = {"n": 0}
    original = inference.load_segmenter

    def failing_loader(*a, **k):
        seg = original(*a, **k)
        inner = seg.segment

        def segment(volume, **kw):
            calls["n"] += 1
            if calls["n"] == 2:
                raise KeyboardInterrupt   # as if the user stopped it
            return inner(volume, **kw)

        seg.segment = segment
        return seg

    monkeypatch.setattr(inference, "load_segmenter", failing_loader)
    assert main(["segment", str(seq_dir), str(out), "--weights", str(weights_file), "--backend", "torch"]) == 130
    assert not out.exists() or not any(out.rglob("*.nii.gz"))
    assert not list(tmp_path.glob(".labels.partial-*"))
    monkeypatch.setattr(inference, "load_segmenter", original)
    (out / "probability").mkdir(parents=True, exist_ok=True)
    name = read_sequence(seq_dir).frames[0].volume.split("/")[-1]
    (out / "probability" / name).write_bytes(b"old")
    assert main(["segment", str(seq_dir), str(out), "--weights", str(weights_file), "--probability"]) == 2


def test_clean_postprocessing_detaches_a_bridged_blob_and_fills_holes():
    """A head-like ball joined to a fluid blob by a 1-voxel bridge, with a hole inside: ``largest``
    keeps the blob, ``clean`` drops it and fills the hole; a plain ball comes back unchanged."""
    from echofusion.segment.postprocess import clean_mask

    z, y, x = np.meshgrid(*(np.arange(48),) * 3, indexing="ij")
    ball = (z - 24) ** 2 + (y - 24) ** 2 + (x - 18) ** 2 <= 11 ** 2
    blob = (z - 24) ** 2 + (y - 24) ** 2 + (x - 39) ** 2 <= 5 ** 2
    bridge = (z == 24) & (y == 24) & (x >= 28) & (x <= 35)
    hole = (z - 24) ** 2 + (y - 24) ** 2 + (x - 18) ** 2 <= 3 ** 2
    mask = (ball | blob | bridge) & ~hole
    assert clean_mask(mask, "largest").sum() == mask.sum()                 # one component: all kept
    cleaned = clean_mask(mask, "clean")
    assert not cleaned[blob].any() and cleaned[hole].all()
    assert _dice(cleaned, ball) > 0.99
    assert np.array_equal(clean_mask(ball, "clean"), ball)
    assert np.array_equal(clean_mask(mask, "none"), mask)


def test_the_target_picks_the_shipped_weights(tmp_path):
    """``run`` and ``segment`` load the weights shipped for the sequence's target (the phantom's for
    a phantom sequence), ``--target`` overrides it, and explicit weights say what they were trained for."""
    from echofusion.segment.weights import choose_target, read_info, shipped_weights

    assert choose_target(None, "phantom") == "phantom"
    assert choose_target(None, "fetal-head") == "fetal-head"
    assert choose_target(None, "target") == "fetal-head"               # unknown target: the default
    assert choose_target("phantom", "fetal-head") == "phantom"
    phantom = shipped_weights("phantom")
    assert choose_target(None, "fetal-head", phantom) == read_info(phantom).target == "phantom"
    with pytest.raises(WeightsError):
        choose_target("fetal-head", None, phantom)
    with pytest.raises(WeightsError):
        choose_target("liver", None)
    from echofusion.io.sequence import Sequence
    from echofusion.pipeline import make_segmenter

    assert make_segmenter("unet", Sequence(frames=[], root=tmp_path, target="phantom")).info.target == "phantom"
    assert make_segmenter("unet", Sequence(frames=[], root=tmp_path, target="phantom"),
                          target="fetal-head").info.target == "fetal-head"
    assert load_segmenter(target="phantom").postprocess == "parts"      # each target's own post-processing
    assert load_segmenter(target="fetal-head").postprocess == "ball"
    assert load_segmenter(target="fetal-head", postprocess="largest").postprocess == "largest"


def test_segment_cli_writes_a_slicer_segmentation(weights_file, tmp_path):
    """OUT ending in .seg.nrrd: one segment named after the target, the same mask and grid as the
    plain label file, read back with slicerio."""
    import slicerio

    data = write_synthetic_dataset(tmp_path / "d", sequences=1, frames=1, n=40)
    volume = data / "seq_00" / read_sequence(data / "seq_00").frames[0].volume
    for out in ("one.nii.gz", "one.seg.nrrd"):
        assert main(["segment", str(volume), str(tmp_path / out), "--weights", str(weights_file),
                     "--backend", "torch"]) == 0
    plain = read_volume(tmp_path / "one.nii.gz")
    seg = slicerio.read_segmentation(str(tmp_path / "one.seg.nrrd"))
    assert slicerio.segment_names(seg) == ["fetal-head"]
    np.testing.assert_array_equal(slicerio.segment_mask(seg, "fetal-head"), plain.array.transpose(2, 1, 0) > 0)
    np.testing.assert_allclose(seg["ijkToLPS"], plain.T_volume_from_index(), atol=1e-6)


@pytest.mark.parametrize("mode", ["largest", "clean", "parts", "ball"])
def test_restrict_probability_on_the_box_equals_the_whole_grid(mode):
    """The post-processing runs on the raw mask's bounding box; the answer is the whole-grid one
    (written out here: clean the full mask, dilate it by 2, zero the probability elsewhere, hold
    removed voxels next to the kept mask just below the threshold)."""
    from scipy import ndimage

    from echofusion.segment.postprocess import clean_mask, restrict_probability

    rng = np.random.default_rng(4)
    prob = np.zeros((40, 44, 48), np.float32)
    z, y, x = np.ogrid[:40, :44, :48]
    prob[((z - 20) ** 2 + (y - 22) ** 2 + (x - 20) ** 2) < 80] = 0.9         # the target
    prob[30:33, 5:8, 40:44] = 0.7                                            # a false detection
    prob += rng.random(prob.shape, dtype=np.float32) * 0.3                 # below the threshold
    prob[0, 0, 0] = 0.6                                                      # at the grid's corner
    raw = prob >= 0.5
    keep = clean_mask(raw, mode)
    near = ndimage.binary_dilation(keep, iterations=2)
    expected = np.where(near, prob, 0.0).astype(np.float32)
    expected[keep] = np.maximum(expected[keep], np.float32(0.5))
    expected[~keep & (expected >= 0.5)] = np.nextafter(np.float32(0.5), np.float32(0))
    got_prob, got_mask = restrict_probability(prob, 0.5, mode)
    np.testing.assert_array_equal(got_mask, keep.astype(np.uint8))
    np.testing.assert_array_equal(got_prob, expected)
    np.testing.assert_array_equal(got_mask, got_prob >= 0.5)           # the depth image sees the mask
    assert got_mask[0, 0, 0] == 0 and got_mask[20, 22, 20] == 1


def test_flip_sets_enumerate_the_mirrorings_of_the_first_axes():
    from echofusion.errors import InputError
    from echofusion.segment.inference import flip_sets

    assert flip_sets(0) == [()]
    assert flip_sets(1) == [(), (2,)]                       # X of (Z, Y, X)
    assert sorted(flip_sets(2)) == sorted([(), (2,), (1,), (2, 1)])
    sets = flip_sets(3)
    assert len(sets) == 8 and len(set(sets)) == 8 and sets[0] == ()
    with pytest.raises(InputError):
        flip_sets(4)


def test_flip_averaging_mirrors_each_output_back(weights_file):
    """A runner that answers with each voxel's X index (a position the input's content cannot move)
    averages, over the input and its X mirror, to the grid's centre everywhere; a runner that
    answers with the input itself (equivariant) is unchanged by any level."""
    from echofusion.segment.inference import flip_averaged

    x = np.random.default_rng(0).random((1, 1, 6, 5, 7)).astype(np.float32)
    ramp = np.broadcast_to(np.arange(7, dtype=np.float32), (2, 6, 5, 7))
    assert np.allclose(flip_averaged(lambda _: ramp, x, 1), 3.0)
    assert np.allclose(flip_averaged(lambda _: ramp, x, 0), ramp)
    echo = lambda v: np.concatenate([v[0], 1 - v[0]])       # noqa: E731  (K=2, Z, Y, X)
    for level in (1, 2, 3):
        assert np.allclose(flip_averaged(echo, x, level), echo(x), atol=1e-6)
    # in the segmenter: the probability with one flip is the mean of the net's on the volume and its mirror
    seg = load_segmenter(weights_file, backend="torch", flips=0)
    flipped = load_segmenter(weights_file, backend="torch", flips=1)
    image, _ = ellipsoid_frame(np.random.default_rng(3), 40)
    vol = Volume(image, spacing_zyx_mm=(1.0, 1.0, 1.0))
    mirror = vol.with_array(np.ascontiguousarray(image[:, :, ::-1]))
    expected = (seg.probability(vol) + seg.probability(mirror)[:, :, ::-1]) / 2
    assert np.abs(flipped.probability(vol) - expected).max() < 1e-4
    assert not np.allclose(seg.probability(vol), expected, atol=1e-3)   # the net is not mirror-symmetric
