"""Geometry: rigid poses (``se3``) and the ultrasound sector model (``sector``); the sector detection,
the virtual camera and the depth image are the probe stage (:mod:`echofusion.probe`)."""
