"""Stage 1: the tissue discriminator (residual 3D U-Net), its training, inference and weak labels."""
