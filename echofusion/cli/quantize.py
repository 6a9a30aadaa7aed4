"""``echofusion quantize WEIGHTS DATA``: the INT8 OpenVINO model of a network, calibrated on data."""

from __future__ import annotations

HELP = "make the INT8 OpenVINO model of network weights (NNCF post-training quantization)"
DESCRIPTION = (
    "Post-training INT8 quantization (NNCF) of the tissue discriminator for the OpenVINO backend. WEIGHTS is a "
    ".safetensors file (JSON beside it) or a training OUT folder; DATA a sequence folder, a folder of them or a "
    "dataset folder with dataset.json, whose frames calibrate the quantization (prepared as at inference). "
    "Writes <stem>.int8.xml, <stem>.int8.bin and <stem>.int8.json (the record: sha256 of the weights, the "
    "calibration frames, nncf and openvino versions) beside the weights; segment/run then use it with "
    "--precision auto (when the sha256 matches) or int8. Needs nncf: pip install 'echofusion[quantize]'.")


def add_arguments(p) -> None:
    p.add_argument("weights", help="a .safetensors file (JSON beside it) or a training OUT folder")
    p.add_argument("data", help="calibration data: a sequence folder, a folder of them or a dataset folder")
    p.add_argument("--frames", type=int, default=24, metavar="N",
                   help="calibration frames, spread evenly over all frames of DATA (default 24)")
    p.add_argument("--out", default=None, metavar="STEM",
                   help="write STEM.int8.xml/.bin/.json (default: beside the weights, their stem)")


def run(args) -> int:
    from echofusion.segment.quantize import quantize_weights

    xml = quantize_weights(args.weights, args.data, frames=args.frames, out=args.out)
    print(f"wrote {xml}")
    return 0
