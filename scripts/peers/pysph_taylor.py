#!/usr/bin/env python3
"""PySPH's own 2D elastic-plastic Taylor bar (pysph.examples.solid_mech.taylor_bar: von Mises
plasticity, Mie-Grueneisen EOS, Monaghan viscosity, XSPH, a boundary-force plate, Wendland quintic
kernel with h = 2 dx, predictor-corrector integration) at a chosen spacing, for a fixed number of
steps. Prints the particles and the 'Run took' time. Used by scripts/peers/compare_pysph.py.

    python3 scripts/peers/pysph_taylor.py --spacing 1.9e-4 --max-steps 200 --openmp --disable-output
"""
import sys

import pysph.examples.solid_mech.taylor_bar as bar


def main():
    args = sys.argv[1:]
    if "--spacing" in args:
        k = args.index("--spacing")
        dx = float(args[k + 1])
        del args[k:k + 2]
        # The example reads its spacing from module constants: set them and the ones derived.
        bar.dx = bar.dy = dx
        bar.h = bar.hdx * dx
        bar.m0 = dx * dx * bar.r0
    app = bar.TaylorBar()
    app.run(args)


if __name__ == "__main__":
    main()
