"""The paper's robustness quantities (Table 2) from a run's ``fragments.json``.

Frame statuses: ``initial`` | ``tracked`` | ``relocalised`` (localised in the fragment named by
``fragment``), ``lost`` (not localised), ``reset`` (tracking was lost and a new fragment starts
at this frame; localised in that new fragment when ``fragment`` is set).

* A tracking loss is a frame whose status is ``lost`` or ``reset`` right after a localised frame
  (the number of transitions into loss).
* A tracked run is a maximal stretch of consecutive localised frames; a ``reset`` frame ends the
  run before it and starts a new one.
"""

from __future__ import annotations

import numpy as np

from echofusion.errors import InputError

LOCALISED = ("initial", "tracked", "relocalised")
STATUSES = LOCALISED + ("lost", "reset")


def _frames(fragments: dict) -> list[dict]:
    frames = fragments.get("frames") if isinstance(fragments, dict) else None
    if not isinstance(frames, list):
        raise InputError("fragments.json has no 'frames' list")
    for f in frames:
        if not isinstance(f, dict) or f.get("status") not in STATUSES:
            raise InputError(f"fragments.json: frame {f!r} has no valid status ({', '.join(STATUSES)})")
        if isinstance(f.get("index"), bool) or not isinstance(f.get("index"), int):
            raise InputError(f"fragments.json: frame {f!r} has no integer 'index'")
    return sorted(frames, key=lambda f: int(f["index"]))


def is_localised(frame: dict) -> bool:
    """True when a fragments.json frame entry holds a pose in some fragment."""
    return frame["status"] in LOCALISED or (frame["status"] == "reset" and frame.get("fragment") is not None)


def robustness(fragments: dict, visible_indices=None) -> dict:
    """Table 2 quantities of a run.

    fragments: the parsed ``fragments.json``. visible_indices: frame indices in which the target is
    visible (None: every frame). Returns ``frames``, ``localised_frames``, ``tracking_losses``,
    ``losses_per_100_frames``, ``tracking_losses_in_view`` (losses at frames where the target is
    visible: not those of a probe turned away) and ``losses_in_view_per_100_visible_frames``,
    ``longest_tracked_run``, ``relocalisations``, ``fragments``,
    ``main_fragment``, ``fraction_localised_in_main_model`` (of the visible frames) and
    ``visible_frames``.
    """
    frames = _frames(fragments)
    main = fragments.get("main_fragment", 0)
    visible = set(int(f["index"]) for f in frames) if visible_indices is None else set(int(i) for i in visible_indices)
    losses = losses_in_view = 0
    longest = run = 0
    prev_localised = False
    for f in frames:
        status, localised = f["status"], is_localised(f)
        if status in ("lost", "reset") and prev_localised:
            losses += 1
            losses_in_view += int(f["index"]) in visible
        if status == "reset":
            run = 0
        run = run + 1 if localised else 0
        longest = max(longest, run)
        prev_localised = localised
    n = len(frames)
    in_main = {int(f["index"]) for f in frames if is_localised(f) and f.get("fragment") == main}
    return {
        "frames": n,
        "localised_frames": sum(is_localised(f) for f in frames),
        "tracking_losses": losses,
        "losses_per_100_frames": 100.0 * losses / n if n else float("nan"),
        "tracking_losses_in_view": losses_in_view,
        "losses_in_view_per_100_visible_frames": 100.0 * losses_in_view / len(visible) if visible else float("nan"),
        "longest_tracked_run": longest,
        "relocalisations": sum(f["status"] == "relocalised" for f in frames),
        "fragments": len(fragments.get("fragments") or []) or len({f.get("fragment") for f in frames} - {None}),
        "main_fragment": main,
        "visible_frames": len(visible),
        "fraction_localised_in_main_model": (len(in_main & visible) / len(visible)) if visible else float("nan"),
    }


def main_fragment_indices(fragments: dict) -> np.ndarray:
    """Frame indices localised in the main fragment, in order."""
    main = fragments.get("main_fragment", 0)
    return np.array([int(f["index"]) for f in _frames(fragments) if is_localised(f) and f.get("fragment") == main], int)
