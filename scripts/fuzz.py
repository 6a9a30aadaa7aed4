"""The hostile-input sweep: every fault of issue 13 as one ``echofusion`` command, and a table.

    python scripts/fuzz.py [--keep DIR] [--json PATH] [--code CHECKOUT]

Builds a small simulated sequence, a complete run of it and one hostile input per case (a full
disk, paths out of the sequence folder, oversized options, bad config values, killed and repeated
runs, NaN voxels, ...) in a scratch folder, runs each case's command in a fresh process and prints
one row per case: exit status, whether a traceback was printed, and the files the command left
(new or changed files anywhere in the scratch folder, temporary ones included). A case is ``ok``
when it ended with exit status 2, one error line, no traceback and no file left. The exit status of
the script is 1 when any case is not ok. The full-disk and read-only cases need root (a tmpfs);
without it they are listed as skipped. ``--code`` runs another checkout's echofusion (e.g. an older
main, to see what the sweep caught).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]     # the checkout whose echofusion is run (--code)


def echofusion(*args, timeout=600) -> tuple[int, str]:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    r = subprocess.run([sys.executable, "-m", "echofusion", *map(str, args)], capture_output=True, text=True,
                       timeout=timeout, env=env)
    return r.returncode, r.stderr


def snapshot(folder: Path) -> dict[str, tuple[int, int]]:
    out = {}
    for p in folder.rglob("*"):
        if p.is_file() or p.is_symlink():
            try:
                st = p.lstat()
            except OSError:
                continue
            out[str(p.relative_to(folder))] = (st.st_size, st.st_mtime_ns)
    return out


def mount_tmpfs(folder: Path, options: str) -> bool:
    folder.mkdir(parents=True, exist_ok=True)
    if os.geteuid() != 0:
        return False
    return subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(folder)],
                          capture_output=True).returncode == 0


def edited(seq: Path, dst: Path, change) -> Path:
    shutil.copytree(seq, dst)
    doc = json.loads((dst / "sequence.json").read_text())
    change(doc)
    (dst / "sequence.json").write_text(json.dumps(doc))
    return dst


def build(work: Path, mounts: list) -> list:
    """The inputs in ``work`` and the cases: (name, args or a callable returning (rc, stderr), why
    skipped or None); the tmpfs mounted are appended to ``mounts``."""
    import numpy as np
    import SimpleITK as sitk

    from echofusion.cli.main import main
    from echofusion.segment.weights import shipped_weights
    from echofusion.simulate import SimulationConfig, simulate_sequence

    seq = work / "seq"
    simulate_sequence(SimulationConfig(preset="fetal-head", frames=6, seed=3, size=48, spacing_mm=2.0), seq,
                      progress=False)
    small = work / "small.toml"
    small.write_text("image_size_px = 64\nreport = false\n[compound]\nspacing_mm = 2.0\n")
    done = work / "done"
    assert main(["run", str(seq), str(done), "--segmenter", "oracle", "--config", str(small), "--quiet"]) == 0
    gt = seq / "groundtruth.tum"
    oracle = ["--segmenter", "oracle", "--config", small, "--quiet"]

    (work / "elsewhere").mkdir()
    shutil.copyfile(seq / "volumes" / "0000.nii.gz", work / "elsewhere" / "x.nii.gz")
    (work / "outside").mkdir()
    (work / "outside" / "secret.txt").write_text("secret")
    nest = work / "n1" / "n2"
    nest.mkdir(parents=True)
    s_abs = edited(seq, nest / "abs", lambda d: d["frames"][1].update(volume=str(work / "elsewhere" / "x.nii.gz")))
    s_up = edited(seq, nest / "up", lambda d: d["frames"][1].update(volume="../../../elsewhere/x.nii.gz"))
    s_link = edited(seq, nest / "link", lambda d: None)
    (s_link / "volumes" / "0002.nii.gz").unlink()
    (s_link / "volumes" / "0002.nii.gz").symlink_to(work / "elsewhere" / "x.nii.gz")
    s_gt = edited(seq, nest / "gt", lambda d: d.update(groundtruth="/etc/passwd"))
    s_surf = edited(seq, nest / "surf", lambda d: d.update(target_surface="/etc/passwd"))
    s_notes = edited(seq, nest / "notes", lambda d: d.update(notes="../../../outside/secret.txt"))
    s_key = edited(seq, nest / "key", lambda d: d["frames"][0].update({"../../../../evil": "volumes/0000.nii.gz"}))
    s_nan_t = edited(seq, nest / "nantime", lambda d: d["frames"][2].update(time_s=float("nan")))
    s_apex = edited(seq, nest / "apex", lambda d: d["probe"].pop("apex_mm"))
    s_radius = edited(seq, nest / "radius", lambda d: d["probe"].update(radius_min_mm=-5.0))
    deep = work / "deep"
    deep.mkdir()
    (deep / "sequence.json").write_text('{"format": "echofusion-sequence", "frames": ' + "[" * 100_000
                                        + "]" * 100_000 + "}")

    nan_vol = work / "nan.nii.gz"
    a = np.ones((16, 16, 16), np.float32)
    a[3, 4, 5] = np.nan
    sitk.WriteImage(sitk.GetImageFromArray(a), str(nan_vol))
    sheared = work / "sheared"
    sheared.mkdir()
    for i in range(3):
        image = sitk.ReadImage(str(seq / "volumes" / f"{i:04d}.nii.gz"))
        image.SetDirection([1.0, 0.3, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0])
        sitk.WriteImage(image, str(sheared / f"{i}.nrrd"))

    configs = {}
    for name, text in {"voxel_abc": '[tracking.tsdf]\nvoxel_size_mm = "abc"\n',
                       "icp_abc": '[tracking.icp]\niterations = "abc"\n',
                       "vol_spacing0": "[tracking.volumetric]\nspacing_mm = 0\n",
                       "compound_spacing0": "[compound]\nspacing_mm = 0\n"}.items():
        configs[name] = work / f"{name}.toml"
        configs[name].write_text(text)
    (work / "list.json").write_text("[1, 2]")

    weights = {}
    src = shipped_weights("fetal-head")
    for key, value in (("spacing_mm", "abc"), ("channels", "abc")):
        w = work / f"w_{key}" / "w.safetensors"
        w.parent.mkdir()
        shutil.copyfile(src, w)
        doc = json.loads(src.with_suffix(".json").read_text())
        (doc["network"] if key == "channels" else doc)[key] = value
        w.with_suffix(".json").write_text(json.dumps(doc))
        weights[key] = w

    truncated = work / "truncated"
    shutil.copytree(done, truncated)
    mesh = (truncated / "mesh.ply").read_bytes()
    (truncated / "mesh.ply").write_bytes(mesh[: len(mesh) // 3])
    unfinished = work / "unfinished"
    shutil.copytree(done, unfinished)
    (unfinished / "run.json").unlink(missing_ok=True)      # (a checkout without run records has none)
    (work / "afile").write_text("a file, not a folder")
    sparse = np.zeros((64, 64, 64), np.uint8)
    sparse[:, 10:54:8] = 1
    sitk.WriteImage(sitk.GetImageFromArray(sparse), str(work / "sparse.nii.gz"))
    (work / "dir.nii.gz").mkdir()

    full = work / "full"
    readonly = work / "readonly"
    have_full = mount_tmpfs(full, "size=256k")
    have_ro = mount_tmpfs(readonly, "ro,size=64k")
    mounts += [m for m, ok in ((full, have_full), (readonly, have_ro)) if ok]
    skip = None if have_full else "needs root (tmpfs)"

    def second_writer():
        try:
            from echofusion.io.output import claim_output
        except ImportError:      # a checkout without output claims: nothing holds OUT
            return echofusion("run", seq, work / "locked", *oracle)
        with claim_output(work / "locked", folder=True):
            return echofusion("run", seq, work / "locked", *oracle)

    def killed_then_evaluate():
        code = ("import os, signal, sys\nimport echofusion.pipeline as p\n"
                "p.seal = lambda *a, **k: os.kill(os.getpid(), signal.SIGKILL)\n"
                "from echofusion.cli.main import main\n"
                f"sys.exit(main(['run', {str(seq)!r}, {str(work / 'killed')!r}, '--segmenter', 'oracle', "
                f"'--config', {str(small)!r}, '--quiet']))\n")
        env = {**os.environ, "PYTHONPATH": str(ROOT)}
        subprocess.run([sys.executable, "-c", code], capture_output=True, env=env)
        staging = [p for p in work.iterdir() if p.name.startswith(".killed.partial-")]
        if not staging:
            return 0, "no staging folder of the killed run"
        rc, err = echofusion("evaluate", seq, staging[0])
        shutil.rmtree(staging[0])        # the killed process's leftovers are the kill's, not evaluate's
        (work / ".killed.lock").unlink(missing_ok=True)
        return rc, err

    cases = [
        ("full disk: compound", ["compound", seq, full / "c.nii.gz", "--poses", gt, "--spacing-mm", "0.5"], skip),
        ("full disk: run", ["run", seq, full / "run", *oracle], skip),
        ("full disk: annotate-interpolate", ["annotate-interpolate", work / "sparse.nii.gz", full / "l.nii",
                                              "--axis", "1"], skip),
        ("read-only OUT: run", ["run", seq, readonly / "run", *oracle], None if have_ro else "needs root (tmpfs)"),
        ("OUT's parent is a file", ["compound", seq, work / "afile" / "c.nii.gz", "--poses", gt], None),
        ("input is a folder", ["info", work / "dir.nii.gz"], None),
        ("volume path absolute: info", ["info", s_abs], None),
        ("volume path ../: run", ["run", s_up, work / "o_up", *oracle], None),
        ("volume path ../: convert", ["convert", s_up, work / "o_upc"], None),
        ("volume a symlink out", ["info", s_link], None),
        ("groundtruth /etc/passwd", ["info", s_gt], None),
        ("target_surface /etc/passwd: evaluate", ["evaluate", s_surf, done], None),
        ("notes ../outside: convert", ["convert", s_notes, work / "o_notes"], None),
        ("frame key ../: convert", ["convert", s_key, work / "o_key"], None),
        ("train --patch-size 1000", ["train", seq, work / "o_train", "--patch-size", "1000"], None),
        ("run --image-size 100000", ["run", seq, work / "o_img", "--image-size", "100000", *oracle], None),
        ("train --lr nan", ["train", seq, work / "o_lr", "--lr", "nan"], None),
        ("config voxel_size_mm = 'abc'", ["run", seq, work / "o_c1", "--segmenter", "oracle", "--config",
                                           configs["voxel_abc"]], None),
        ("config icp.iterations = 'abc'", ["run", seq, work / "o_c2", "--segmenter", "oracle", "--config",
                                            configs["icp_abc"]], None),
        ("config volumetric.spacing_mm = 0", ["run", seq, work / "o_c3", "--segmenter", "oracle", "--config",
                                               configs["vol_spacing0"]], None),
        ("config compound.spacing_mm = 0", ["run", seq, work / "o_c4", "--segmenter", "oracle", "--config",
                                             configs["compound_spacing0"]], None),
        ("config a JSON list", ["run", seq, work / "o_c5", "--config", work / "list.json"], None),
        ("weights spacing_mm 'abc'", ["segment", work / "elsewhere" / "x.nii.gz", work / "o_w1.nii.gz",
                                      "--weights", weights["spacing_mm"]], None),
        ("weights channels 'abc'", ["segment", work / "elsewhere" / "x.nii.gz", work / "o_w2.nii.gz",
                                    "--weights", weights["channels"]], None),
        ("sequence.json nested 100000 deep", ["info", deep], None),
        ("time_s NaN: run", ["run", s_nan_t, work / "o_nan", *oracle], None),
        ("NaN voxel in NIfTI", ["info", nan_vol], None),
        ("sheared direction: info", ["info", sheared], None),
        ("sheared direction: probe-geometry", ["probe-geometry", sheared / "0.nrrd"], None),
        ("probe without apex_mm: run", ["run", s_apex, work / "o_apex", *oracle], None),
        ("probe radius_min_mm < 0", ["info", s_radius], None),
        ("compound --margin-mm nan", ["compound", seq, work / "o_m.nii.gz", "--poses", gt, "--margin-mm", "nan"],
         None),
        ("compound OUT = an input volume", ["compound", seq, seq / "volumes" / "0001.nii.gz", "--poses", gt,
                                            "--overwrite"], None),
        ("convert OUT = its input", ["convert", seq, seq, "--overwrite"], None),
        ("rerun, bad config, over a complete run", ["run", seq, done, "--segmenter", "oracle", "--config",
                                                    configs["compound_spacing0"], "--overwrite"], None),
        ("rerun without --overwrite", ["run", seq, done, *oracle], None),
        ("evaluate a truncated mesh", ["evaluate", seq, truncated], None),
        ("evaluate a run without its record", ["evaluate", seq, unfinished], None),
        ("evaluate a run killed before its record", killed_then_evaluate, None),
        ("second writer into one OUT", second_writer, None),
    ]
    return cases


def main_(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keep", type=Path, default=None, help="build the cases in this folder and keep it")
    parser.add_argument("--json", type=Path, default=None, help="also write the table as JSON here")
    parser.add_argument("--code", type=Path, default=None, help="the checkout to run (default: this one)")
    parser.add_argument("--skip", action="append", default=[], metavar="TEXT",
                        help="skip the cases whose name contains TEXT (e.g. 'patch-size' on a checkout that "
                             "would grow without bound)")
    args = parser.parse_args(argv)
    global ROOT
    ROOT = (args.code or ROOT).resolve()
    sys.path.insert(0, str(ROOT))
    work = args.keep or Path(tempfile.mkdtemp(prefix="echofusion-fuzz-"))
    work.mkdir(parents=True, exist_ok=True)
    mounts = []
    rows = []
    try:
        cases = build(work, mounts)
        for name, command, skip in cases:
            skip = skip or next((f"--skip {t}" for t in args.skip if t in name), None)
            if skip:
                rows.append({"case": name, "exit": None, "traceback": None, "files_left": None, "ok": None,
                             "note": skip})
                continue
            before = snapshot(work)
            rc, err = command() if callable(command) else echofusion(*command)
            after = snapshot(work)
            left = sorted(k for k, v in after.items() if before.get(k) != v)
            errors = [line for line in err.splitlines() if line.startswith("echofusion ") and ": error: " in line]
            traceback = "Traceback" in err
            ok = rc == 2 and not traceback and len(errors) == 1 and not left
            rows.append({"case": name, "exit": rc, "traceback": traceback, "files_left": left, "ok": ok,
                         "note": (errors[-1].split(": error: ", 1)[1] if errors else err.strip()[-160:])[:110]})
    finally:
        for m in mounts:
            subprocess.run(["umount", "-l", str(m)], capture_output=True)
        if args.keep is None:
            shutil.rmtree(work, ignore_errors=True)
    width = max(len(r["case"]) for r in rows)
    print(f"{'case':<{width}}  exit  traceback  files left  ok   message")
    for r in rows:
        if r["ok"] is None:
            print(f"{r['case']:<{width}}  {'-':>4}  {'-':>9}  {'-':>10}  skip {r['note']}")
            continue
        print(f"{r['case']:<{width}}  {r['exit']:>4}  {'yes' if r['traceback'] else 'no':>9}  "
              f"{len(r['files_left']):>10}  {'ok' if r['ok'] else 'FAIL':<4} {r['note']}")
    bad = [r for r in rows if r["ok"] is False]
    ran = [r for r in rows if r["ok"] is not None]
    print(f"\n{len(ran) - len(bad)} of {len(ran)} cases ok (exit 2, one line, no traceback, no file left); "
          f"{len(rows) - len(ran)} skipped")
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main_())
