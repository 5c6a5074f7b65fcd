#!/usr/bin/env python3
"""Post-processes `quadtune export DIR --format coco --out OUT` (or `--format bbob-biobj`, the
multi-objective runs) with cocopp.

    python3 scripts/cocopp_quadtune.py OUT/pso OUT/nlopt-LN_SBPLX ...

The export writes suite = 'quadtune', which cocopp does not know: its testbedsettings map only the
BBOB suites to a testbed class, and GECCOBBOBTestbed.filter() refuses data of any other suite. The
small subclass below accepts every data set, switches the reference algorithm off, and is
registered for the suite name; the rest (targets 1e2..1e-8 on f - f_opt, the figures and tables)
is GECCOBBOBTestbed's. This is the recipe the project's format notes verified with cocopp's
snapshot (2b13ce7) on synthetic data; it was not run in quadtune's own CI, which has no cocopp.

The bi-objective export writes suite = 'quadtune-biobj', registered the same way on cocopp's
GECCOBiObjBBOBTestbed (its targets on the hypervolume gap, 1e0 down to 1e-5); that recipe follows
cocopp's reader and has not been run with cocopp at all.
"""
import sys

import cocopp
from cocopp import testbedsettings


class QuadtuneTestbed(testbedsettings.GECCOBBOBTestbed):
    """quadtune's problems: the quadrotor PID tuning problems and the test functions."""

    def __init__(self, target_values):
        super().__init__(target_values)
        self.name = "quadtune"
        self.reference_algorithm_filename = None
        self.reference_algorithm_displayname = None

    def filter(self, dsl):
        return list(dsl)


class QuadtuneBiobjTestbed(testbedsettings.GECCOBiObjBBOBTestbed):
    """quadtune's multi-objective problems mo:P, their (J, effort) hypervolume gaps."""

    def __init__(self, target_values):
        super().__init__(target_values)
        self.name = "quadtune-biobj"
        self.reference_algorithm_filename = None
        self.reference_algorithm_displayname = None

    def filter(self, dsl):
        return list(dsl)


testbedsettings.QuadtuneTestbed = QuadtuneTestbed
testbedsettings.suite_to_testbed["quadtune"] = "QuadtuneTestbed"
testbedsettings.QuadtuneBiobjTestbed = QuadtuneBiobjTestbed
testbedsettings.suite_to_testbed["quadtune-biobj"] = "QuadtuneBiobjTestbed"

if __name__ == "__main__":
    cocopp.main(sys.argv[1:])
