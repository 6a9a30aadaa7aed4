"""Geometry: rigid poses (``se3``), the ultrasound sector (``sector``), the virtual camera."""
