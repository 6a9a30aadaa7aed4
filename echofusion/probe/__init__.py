"""Stage 2: how the probe sees a volume. The sector from the image (``sector_detect``: each face
of the fan fitted in 3D, ``sector_faces``; the paper's Hough step as the baseline,
``sector_hough``), the virtual pinhole camera at its apex (``camera``) and the depth image of the
segmentation's near surface as that camera sees it (``depth``). The sector model itself
(:class:`~echofusion.geometry.sector.SectorGeometry`) is plain geometry, in ``geometry/``."""
