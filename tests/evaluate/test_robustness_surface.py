"""Robustness counts from fragments.json, Dice, surface error and coverage on analytic shapes."""

import numpy as np
import pytest

from echofusion.evaluate import coverage, dice, robustness, surface_error
from echofusion.evaluate.robustness import main_fragment_indices
from echofusion.errors import InputError
from echofusion.geometry import se3
from echofusion.io.volume import Volume


def fragments_doc(statuses, fragments_of=None, policy="relocalise"):
    frames = []
    for i, s in enumerate(statuses):
        frag = None if s == "lost" else (fragments_of[i] if fragments_of else 0)
        frames.append({"index": i, "time_s": 0.1 * i, "status": s, "fragment": frag})
    return {"policy": policy, "main_fragment": 0, "frames": frames, "fragments": []}


def test_relocalise_policy_counts():
    s = ["initial"] + ["tracked"] * 9 + ["lost"] * 3 + ["relocalised"] + ["tracked"] * 5 + ["lost", "relocalised"]
    r = robustness(fragments_doc(s))
    assert r["frames"] == 21
    assert r["tracking_losses"] == 2
    assert r["losses_per_100_frames"] == pytest.approx(200 / 21)
    assert r["longest_tracked_run"] == 10
    assert r["relocalisations"] == 2
    assert r["fraction_localised_in_main_model"] == pytest.approx(17 / 21)
    # only frames 0..14 show the target: 3 of them lost
    assert robustness(fragments_doc(s), visible_indices=range(15))["fraction_localised_in_main_model"] == \
        pytest.approx(12 / 15)


def test_reset_policy_counts_and_main_fragment():
    s = ["initial"] + ["tracked"] * 4 + ["reset"] + ["tracked"] * 7 + ["reset"] + ["tracked"] * 2
    frag = [0] * 5 + [1] * 8 + [2] * 3
    r = robustness(fragments_doc(s, frag, "reset"))
    assert r["tracking_losses"] == 2
    assert r["longest_tracked_run"] == 8  # the reset frame starts the run of fragment 1
    assert r["fraction_localised_in_main_model"] == pytest.approx(5 / 16)
    assert main_fragment_indices(fragments_doc(s, frag, "reset")).tolist() == list(range(5))


def test_lost_from_the_start_is_not_a_loss():
    r = robustness(fragments_doc(["lost", "lost", "initial", "tracked", "lost"]))
    assert r["tracking_losses"] == 1 and r["longest_tracked_run"] == 2


def test_bad_fragments_raise():
    with pytest.raises(InputError):
        robustness({"frames": [{"index": 0, "status": "flying"}]})
    with pytest.raises(InputError):
        robustness({})


def test_dice_known_overlap():
    a = np.zeros((10, 10, 10), np.uint8)
    b = np.zeros_like(a)
    a[:, :, :5] = 1  # 500 voxels
    b[:, :, 3:8] = 1  # 500 voxels, 200 shared
    assert dice(a, b) == pytest.approx(0.4)
    assert dice(a, a) == 1.0 and dice(np.zeros(3), np.zeros(3)) == 1.0
    with pytest.raises(InputError):
        dice(a, b[:5])


def sphere(radius_mm, resolution=120):
    import open3d as o3d

    m = o3d.geometry.TriangleMesh.create_sphere(radius=radius_mm, resolution=resolution)
    return np.asarray(m.vertices), np.asarray(m.triangles)


def test_surface_error_of_an_inflated_sphere_in_another_frame():
    """Mesh = the true sphere inflated by 0.5 mm, expressed in a model frame with a known pose."""
    ref_v, ref_t = sphere(30.0)
    est_v, _ = sphere(30.5)
    T_model_from_target = se3.from_rotvec_deg([30, 10, -50], [4.0, 9.0, -2.0])
    est_model = se3.apply(T_model_from_target, est_v)
    s = surface_error(est_model, ref_v, ref_t, se3.invert(T_model_from_target))
    assert s["median_mm"] == pytest.approx(0.5, abs=0.03)
    assert s["p95_mm"] == pytest.approx(0.5, abs=0.05)
    same = surface_error(ref_v, ref_v, ref_t)
    assert same["median_mm"] < 1e-4
    wrong = surface_error(est_model, ref_v, ref_t)  # without the alignment: far off
    assert wrong["median_mm"] > 2.0


def test_coverage_of_half_a_sphere():
    ref_v, ref_t = sphere(20.0, 60)
    T_model_from_target = se3.make_pose(translation_mm=(50.0, 0.0, 0.0))
    # a compounded grid in the model frame covering x_model in [30, 80] (all of the sphere) but with
    # data only where x_target >= 0 (x_model >= 50)
    grid = np.zeros((50, 50, 51), np.float32)
    grid[:, :, 25:] = 7.0
    vol = Volume(grid, (1.0, 1.0, 1.0), (25.0, -25.0, -25.0))
    c = coverage(vol, ref_v, ref_t, se3.invert(T_model_from_target), spacing_mm=1.0)
    assert c == pytest.approx(0.5, abs=0.03)
    full = coverage(vol.with_array(np.ones_like(grid)), ref_v, ref_t, se3.invert(T_model_from_target), 1.0)
    assert full == pytest.approx(1.0)
    # an anechoic (0-valued) compounded region that volumes did reach counts with the coverage mask
    dark = vol.with_array(np.where(np.arange(51) < 40, grid, 0.0).astype(np.float32))
    assert coverage(dark, ref_v, ref_t, se3.invert(T_model_from_target), 1.0) < 0.45
    reached = vol.with_array((grid > 0).astype(np.uint8))
    assert coverage(dark, ref_v, ref_t, se3.invert(T_model_from_target), 1.0, covered=reached) == pytest.approx(c)


def test_ncc_known_values():
    from echofusion.evaluate import ncc

    rng = np.random.default_rng(0)
    a = rng.normal(size=(8, 8, 8))
    assert ncc(a, 3 * a + 7) == pytest.approx(1.0)
    assert ncc(a, -a) == pytest.approx(-1.0)
    mask = np.zeros(a.shape, bool)
    mask[:4] = True
    b = a.copy()
    b[4:] = rng.normal(size=(4, 8, 8))  # differs only outside the mask
    assert ncc(a, b, mask) == pytest.approx(1.0) and ncc(a, b) < 0.9
