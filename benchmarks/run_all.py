"""Run every benchmark in this folder, one after the other, and print their tables.

    .venv/bin/python benchmarks/run_all.py            # all
    .venv/bin/python benchmarks/run_all.py depth segment   # some, by name

Each benchmark prints its own table and writes it as JSON to benchmarks/results/<name>.json;
this script also writes benchmarks/results/machine.json (CPU, cores, versions) so the figures
carry the machine they came from.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def machine() -> dict:
    cpu = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    versions = {}
    for name in ("numpy", "torch", "monai", "open3d", "SimpleITK", "openvino"):
        try:
            module = __import__(name)
            versions[name] = getattr(module, "__version__", getattr(module, "Version", lambda: "?")) if name != "SimpleITK" else module.Version_VersionString()
        except Exception:  # noqa: BLE001 - a missing optional package is just not listed
            continue
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(), "versions": versions,
            "date": time.strftime("%Y-%m-%d")}


def main(argv: list[str]) -> int:
    names = argv or sorted(p.stem for p in HERE.glob("*.py") if p.stem not in ("run_all", "__init__") and not p.stem.startswith("_"))
    (HERE / "results").mkdir(exist_ok=True)
    (HERE / "results" / "machine.json").write_text(json.dumps(machine(), indent=1))
    failed = []
    for name in names:
        print(f"\n=== {name} ===", flush=True)
        started = time.perf_counter()
        code = subprocess.call([sys.executable, str(HERE / f"{name}.py")])
        print(f"--- {name}: exit {code}, {time.perf_counter() - started:.0f} s", flush=True)
        if code:
            failed.append(name)
    if failed:
        print("failed: " + ", ".join(failed), file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
