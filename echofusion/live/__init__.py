"""Live mode: ``echofusion run --follow DIR OUT`` and ``echofusion run --igtl HOST:PORT OUT``.

Frames from a source (:mod:`~echofusion.live.folder`: the complete files of a watched folder,
:mod:`~echofusion.live.watch`; :mod:`~echofusion.live.igtl_link`: OpenIGTLink IMAGE messages) go
one at a time through one :class:`echofusion.Pipeline` (:mod:`~echofusion.live.session`), until a
stop condition (:mod:`~echofusion.live.stop`); the live view (:mod:`~echofusion.live.view`) shows
the coverage of the target's surface (:mod:`~echofusion.live.coverage`). docs/live.md describes it.
"""
