#!/usr/bin/env bash
# Set up EchoFusion in .venv/ (idempotent; quick when already done).
#  - installs missing system libraries (libusb-1.0-0 for Open3D) via apt-get when run as root
#  - creates .venv/ with torch 2.13.0 (CPU) and the package with its [fast,dev,cluster,live,quantize] extras
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
PY=${PYTHON:-python3}

if ! ldconfig -p 2>/dev/null | grep -q "libusb-1.0.so.0"; then
  if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null; then
    echo "setup: installing libusb-1.0-0 (needed by Open3D)"
    apt-get update -qq >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libusb-1.0-0 >/dev/null
  else
    echo "setup: warning: libusb-1.0.so.0 not found; Open3D will not import (apt-get install libusb-1.0-0)" >&2
  fi
fi

# Debian's chromium: the test that renders report.html headless (tests/report/test_report_chromium.py)
if ! command -v chromium >/dev/null 2>&1; then
  if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null; then
    echo "setup: installing chromium (headless check of report.html)"
    apt-get update -qq >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  else
    echo "setup: warning: chromium not found; the report's browser test will not run (apt-get install chromium)" >&2
  fi
fi

[ -x .venv/bin/python ] || "$PY" -m venv .venv
STAMP=.venv/.echofusion-setup
HASH=$(cat pyproject.toml scripts/setup.sh | sha256sum | cut -d' ' -f1)
if [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$HASH" ] && .venv/bin/python -c "import echofusion" 2>/dev/null; then
  exit 0
fi
echo "setup: installing Python packages into .venv (first run takes a few minutes)"
.venv/bin/python -m pip install -q --upgrade pip wheel setuptools 2>&1 | grep -v "is ignored" || true
# torch first, pinned: the CPU build on this machine's disk (an unpinned torch pulls a CUDA build)
.venv/bin/python -m pip install -q "torch==2.13.0" 2>&1 | grep -v "is ignored" || true
.venv/bin/python -m pip install -q -e ".[fast,dev,cluster,live,quantize]" 2>&1 | grep -v "is ignored" || true
.venv/bin/python -c "import echofusion, torch, monai, open3d, SimpleITK, openvino, distributed, pyigtl, nncf" \
  || { echo "setup: installation failed" >&2; exit 1; }
echo "$HASH" > "$STAMP"
echo "setup: ready in $ROOT/.venv"
