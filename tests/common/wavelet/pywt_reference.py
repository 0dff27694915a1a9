"""PyWavelets side of the wtex-dwt agreement test.

forward: IN.npy -> coeffs_to_array(wavedecn(IN, mode='periodization')) as OUT.npy
inverse: COEF.npy (that layout) -> waverecn(array_to_coeffs(COEF)) as OUT.npy
The output keeps the input dtype, as wtex-dwt does.
"""
import argparse
import warnings

import numpy as np
import pywt


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("direction", choices=["forward", "inverse"])
    ap.add_argument("input")
    ap.add_argument("output")
    ap.add_argument("--wavelet", required=True)
    ap.add_argument("--levels", type=int, required=True)
    ap.add_argument("--axes", required=True, help="comma-separated")
    args = ap.parse_args()
    axes = tuple(int(a) for a in args.axes.split(","))
    x = np.load(args.input)
    # pywt warns when levels exceed its boundary-free maximum; periodization
    # is still exact there, and the C++ side accepts it too.
    warnings.simplefilter("ignore", UserWarning)
    if args.direction == "forward":
        coeffs = pywt.wavedecn(x, args.wavelet, mode="periodization", level=args.levels, axes=axes)
        out, _ = pywt.coeffs_to_array(coeffs, axes=axes)
    else:
        # The slices depend only on shape, wavelet and levels.
        template = pywt.wavedecn(np.zeros_like(x), args.wavelet, mode="periodization", level=args.levels, axes=axes)
        _, slices = pywt.coeffs_to_array(template, axes=axes)
        coeffs = pywt.array_to_coeffs(x, slices, output_format="wavedecn")
        out = pywt.waverecn(coeffs, args.wavelet, mode="periodization", axes=axes)
    np.save(args.output, out.astype(x.dtype, copy=False))


if __name__ == "__main__":
    main()
