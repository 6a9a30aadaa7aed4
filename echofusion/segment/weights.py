"""Network weights on disk: a ``.safetensors`` file and a JSON config beside it (same stem, ``.json``).

The JSON records the architecture (:class:`NetworkConfig`), the voxel spacing the network was
trained at (``spacing_mm``), the intensity normalisation, the training data (seeds, presets), the
training recipe and the git commit of the training code. Loading reads only safetensors and JSON:
nothing is ever unpickled, and a pickle (``torch.save``) file is refused with :class:`WeightsError`.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import subprocess
from pathlib import Path
from typing import Any

from echofusion.errors import OutputError, WeightsError
from echofusion.io.atomic import atomic_path, write_text
from echofusion.segment.network import NetworkConfig, Normalisation

SHIPPED_DIR = Path(__file__).resolve().parent.parent / "weights"
FORMAT = "echofusion-unet-weights"

# Magic numbers of files that would need unpickling: pickle protocol 2+ and torch.save's zip.
_PICKLE_MAGIC = (b"\x80\x02", b"\x80\x03", b"\x80\x04", b"\x80\x05", b"PK\x03\x04")


@dataclasses.dataclass
class WeightsInfo:
    """The JSON config stored beside a weights file."""

    network: NetworkConfig = dataclasses.field(default_factory=NetworkConfig)
    spacing_mm: float = 1.0
    normalisation: Normalisation = dataclasses.field(default_factory=Normalisation)
    target: str = "fetal-head"
    training: dict[str, Any] = dataclasses.field(default_factory=dict)

    def to_json(self) -> dict:
        return {"format": FORMAT, "version": 1, "target": self.target, "network": self.network.to_json(),
                "spacing_mm": self.spacing_mm, "normalisation": self.normalisation.to_json(),
                "training": self.training}

    @classmethod
    def from_json(cls, d: dict, where: str = "weights config") -> "WeightsInfo":
        if not isinstance(d, dict) or d.get("format") != FORMAT:
            raise WeightsError(f"{where} is not an {FORMAT} config")
        try:
            spacing_mm = float(d.get("spacing_mm", 1.0))
            normalisation = Normalisation.from_json(d.get("normalisation", {}))
            training = dict(d.get("training", {}))
        except (TypeError, ValueError, AttributeError) as exc:
            raise WeightsError(f"{where}: malformed entry ({exc})") from None
        if not (math.isfinite(spacing_mm) and spacing_mm > 0) or not (
                math.isfinite(normalisation.scale) and normalisation.scale != 0 and math.isfinite(normalisation.offset)):
            raise WeightsError(f"{where}: spacing_mm must be a positive number and the normalisation finite, "
                               f"got {d.get('spacing_mm')!r} and {d.get('normalisation')!r}")
        return cls(network=NetworkConfig.from_json(d.get("network", {}), where=f"{where}: network"),
                   spacing_mm=spacing_mm, normalisation=normalisation,
                   target=str(d.get("target", "fetal-head")), training=training)


def config_path(weights_path: str | Path) -> Path:
    """The JSON config beside ``weights_path`` (``x.safetensors`` -> ``x.json``)."""
    return Path(weights_path).with_suffix(".json")


def shipped_weights(target: str = "fetal-head") -> Path:
    """Path of the weights shipped in ``echofusion/weights/`` for ``target`` (fetal-head or phantom)."""
    path = SHIPPED_DIR / f"{target}.safetensors"
    if not path.is_file():
        known = shipped_targets()
        raise WeightsError(f"no shipped weights for target '{target}' (shipped: {', '.join(known) or 'none'})")
    return path


def weights_file(weights: str | Path | None = None, target: str = "fetal-head") -> Path:
    """The .safetensors file that ``weights`` names: the file itself, ``model.safetensors`` in a
    training output folder, or (None) the weights shipped for ``target``."""
    if weights is None:
        return shipped_weights(target)
    path = Path(weights)
    if path.is_dir():
        path = path / "model.safetensors"
    if not path.is_file():
        raise WeightsError(f"no such weights file: {path}")
    return path


def file_sha256(path: str | Path) -> str:
    """The hex sha256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def shipped_targets() -> list[str]:
    """The targets that weights are shipped for (``fetal-head``, ``phantom``)."""
    return sorted(p.stem for p in SHIPPED_DIR.glob("*.safetensors"))


def choose_target(asked: str | None, sequence_target: str | None, weights: str | Path | None = None) -> str:
    """The target whose shipped weights segment a sequence: ``asked`` (``--target``) when given, else
    the sequence's own ``target`` when weights are shipped for it, else ``fetal-head``. Explicit
    ``weights`` are used as they are; a target they were not trained for is an error only when
    ``--target`` names another one."""
    if asked is not None and asked not in shipped_targets() and weights is None:
        raise WeightsError(f"no shipped weights for target '{asked}' (shipped: {', '.join(shipped_targets())})")
    if weights is not None:
        trained_for = read_info(Path(weights) / "model.safetensors" if Path(weights).is_dir() else weights).target
        if asked is not None and asked != trained_for:
            raise WeightsError(f"--target {asked}, but the weights {weights} were trained for '{trained_for}'")
        return trained_for
    if asked is not None:
        return asked
    return sequence_target if sequence_target in shipped_targets() else "fetal-head"


def git_commit(repo: Path | None = None) -> str | None:
    """The current git commit of the code (``None`` outside a git checkout)."""
    repo = repo or Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=repo, capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    if out.returncode != 0:
        return None
    return out.stdout.strip() or None


def save_tensors(path: str | Path, tensors: dict, metadata: dict[str, str] | None = None) -> None:
    """Write a dict of torch tensors as safetensors, atomically."""
    from safetensors.torch import save_file

    tensors = {k: v.detach().contiguous().cpu() for k, v in tensors.items()}
    def verify(tmp: Path) -> None:   # read the written file back: a short write (full disk) fails here
        from safetensors import SafetensorError, safe_open

        try:
            with safe_open(str(tmp), framework="pt") as f:
                keys = set(f.keys())
                for key in keys:
                    f.get_slice(key)
            size_ok = tmp.stat().st_size >= sum(t.numel() * t.element_size() for t in tensors.values())
        except (SafetensorError, OSError, ValueError) as exc:
            raise OutputError(f"cannot write {path}: the written file does not read back ({exc})") from None
        if keys != set(tensors) or not size_ok:
            raise OutputError(f"cannot write {path}: the written file is incomplete (disk full?)")

    from safetensors import SafetensorError

    with atomic_path(path, verify=verify) as tmp:
        try:
            save_file(tensors, str(tmp), metadata=metadata)
        except SafetensorError as exc:   # e.g. "I/O error: No space left on device"
            raise OutputError(f"cannot write {path}: {str(exc)[:200]}") from None


def load_tensors(path: str | Path) -> dict:
    """Read a safetensors file into a dict of CPU torch tensors; refuse anything else."""
    from safetensors import SafetensorError
    from safetensors.torch import load_file

    path = Path(path)
    if not path.is_file():
        raise WeightsError(f"no such weights file: {path}")
    with open(path, "rb") as f:
        head = f.read(8)
    if head.startswith(_PICKLE_MAGIC):
        raise WeightsError(f"{path} is a pickle/torch.save file; EchoFusion loads only .safetensors weights "
                           "(pickles can run code when loaded)")
    try:
        return load_file(str(path), device="cpu")
    except (SafetensorError, OSError, ValueError) as exc:
        raise WeightsError(f"{path} is not a valid safetensors file: {exc}") from None


def save_weights(path: str | Path, state_dict: dict, info: WeightsInfo) -> Path:
    """Write ``state_dict`` (a network's) as ``path`` (.safetensors) and ``info`` as the JSON beside it."""
    path = Path(path)
    if path.suffix != ".safetensors":
        raise WeightsError(f"weights must be written as .safetensors, got {path.name}")
    save_tensors(path, state_dict, metadata={"format": FORMAT})
    write_text(config_path(path), json.dumps(info.to_json(), indent=1) + "\n")
    return path


def read_info(path: str | Path) -> WeightsInfo:
    cfg = config_path(path)
    if not cfg.is_file():
        raise WeightsError(f"the weights {path} have no config {cfg.name} beside them")
    try:
        doc = json.loads(cfg.read_text())
    except (ValueError, UnicodeDecodeError, RecursionError) as exc:
        raise WeightsError(f"{cfg} is not valid JSON: {exc}") from None
    return WeightsInfo.from_json(doc, where=str(cfg))


def load_network(path: str | Path):
    """Build the network that ``path`` describes and load its weights. Returns ``(module, info)``,
    the module in eval mode on the CPU."""
    from echofusion.segment.network import build_network

    info = read_info(path)
    tensors = load_tensors(path)
    net = build_network(info.network)
    try:
        net.load_state_dict(tensors, strict=True)
    except RuntimeError as exc:
        first = str(exc).strip().splitlines()
        raise WeightsError(f"{path} does not match the network in its config: {first[0][:200]}") from None
    net.eval()
    return net, info
