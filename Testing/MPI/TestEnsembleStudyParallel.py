# SPDX-License-Identifier: BSD-3-Clause
"""mpiexec -n 2 pvbatch: the Ensemble Study's runs split over two processes give the same table,
row for row and digit for digit, as on one process (Temporary/ensemble-1.csv, written by
Python.EnsembleStudy)."""

import mrnav
import mrnav_ensemble as ensemble_setup
import mrnav_testing as mt

mrnav.load_plugin()
from paraview import simple  # noqa: E402

mt.require_ranks(simple, 2)
_, _, table = ensemble_setup.run(simple)
mt.check(mt.field(table, "Processes") == 2, "the runs were split over two processes")
ensemble_setup.write(table, "ensemble-2.csv")
serial, parallel = ensemble_setup.read("ensemble-1.csv"), ensemble_setup.read("ensemble-2.csv")
mt.check(len(parallel) == 24, f"24 rows gathered once ({len(parallel)})")
mt.check(parallel == serial, "the two-process table equals the one-process table exactly")
mt.finish()
