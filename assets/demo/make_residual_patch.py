"""Generates assets/demo/residual_patch.npy, the bundled demo tensor.

Shape (3, 16, 16, 36), float32: (colour channel, texel v, texel u, view).
It imitates what the paper's residual I_residual(x, y, t) looks like on one
16x16 face seen from 36 turntable views (10 degrees apart): a smooth, low
amplitude shading error, a specular highlight the reflection model misses
that slides across the face as the object turns (strongest near the views
facing the light), and a little sensor noise. Fixed seed, so the file is
reproducible: /usr/bin/python3 assets/demo/make_residual_patch.py
"""
import os

import numpy as np

CHANNELS, SIZE, VIEWS = 3, 16, 36


def main():
    rng = np.random.default_rng(20240613)
    v, u = np.meshgrid(np.arange(SIZE), np.arange(SIZE), indexing="ij")
    t = np.arange(VIEWS)
    angle = 2 * np.pi * t / VIEWS  # turntable angle of each view
    out = np.zeros((CHANNELS, SIZE, SIZE, VIEWS), dtype=np.float64)
    tint = [1.0, 0.85, 0.7]  # highlight colour of a slightly warm light
    for c in range(CHANNELS):
        # Smooth shading error: low-order in space, periodic in view.
        smooth = 0.02 * np.cos(np.pi * u[..., None] / SIZE) * (1 + 0.5 * np.cos(angle + 0.3 * c))
        # Highlight centre moves across u with the view angle; it exists only
        # over the half turn facing the light.
        centre_u = SIZE / 2 + 10 * np.sin(angle)
        centre_v = 6 + 2 * np.cos(angle)
        facing = np.clip(np.cos(angle), 0, None) ** 2
        d2 = (u[..., None] - centre_u) ** 2 + (v[..., None] - centre_v) ** 2
        highlight = 0.25 * tint[c] * facing * np.exp(-d2 / (2 * 1.8**2))
        noise = 0.004 * rng.standard_normal((SIZE, SIZE, VIEWS))
        out[c] = smooth + highlight + noise
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "residual_patch.npy")
    np.save(path, out.astype(np.float32))
    print(f"wrote {path}: shape {out.shape}, float32, {os.path.getsize(path)} bytes")


if __name__ == "__main__":
    main()
