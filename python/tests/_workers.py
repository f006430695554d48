"""Functions the process-pool tests run in worker processes (importable by spawned children)."""

import numpy as np

import bccspline


def values_in_worker(task):
    """f̃ of a pickled volume at points, in a fresh context of the worker."""
    volume, filter_name, points = task
    return bccspline.Reconstructor(bccspline.Context(), filter_name, volume, method="table").values(points)


def values_with_parent_context(task):
    """f̃ through a Reconstructor made on the default context, which a forked child inherits."""
    volume, filter_name, points = task
    return bccspline.Reconstructor(None, filter_name, volume, method="table").values(np.asarray(points))
