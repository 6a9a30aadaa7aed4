"""The run folder: sequence frame indices in fragments.json."""

import types

import numpy as np

from echofusion.evaluate.robustness import robustness
from echofusion.pipeline import _fragments_doc


def test_fragments_doc_uses_the_sequences_frame_indices():
    records = [types.SimpleNamespace(index=k, status=s, fragment=0, reason="")
               for k, s in enumerate(["initial", "tracked", "tracked"])]
    tracker = types.SimpleNamespace(records=records, fragments=[types.SimpleNamespace(id=0, first=0, last=2, poses={0: 1, 1: 1, 2: 1})])
    doc = _fragments_doc(tracker, np.array([0.0, 0.25, 0.5]), "relocalise", [1, 2, 3])
    assert [f["index"] for f in doc["frames"]] == [1, 2, 3]
    assert (doc["fragments"][0]["first"], doc["fragments"][0]["last"]) == (1, 3)
    # with the sequence's own indices the evaluation sees every visible frame in the main model
    assert robustness(doc, visible_indices=[1, 2, 3])["fraction_localised_in_main_model"] == 1.0
