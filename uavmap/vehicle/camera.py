"""The semantic camera: the abundance class of the plot under the vehicle, from a ground-truth map.

This is the paper's MORSE semantic camera. It is a sensor apart from the vehicle: it is given a
position (from whatever vehicle, kinematic or MAVLink) and answers from the true map.
"""

from __future__ import annotations

import numpy as np

from uavmap.field import Field
from uavmap.vehicle.base import Sensor, VehicleError


class SemanticCamera(Sensor):
    """Read classes from ``truth`` (one class per plot, in field order).

    Parameters
    ----------
    field : Field
        Geometry used to find the plot under a point.
    truth : numpy.ndarray
        ``(N,)`` true classes ``0..K-1``.
    """

    def __init__(self, field: Field, truth: np.ndarray) -> None:
        if len(truth) != field.n_plots:
            raise ValueError(f"truth has {len(truth)} plots, the field {field.n_plots}")
        self.field = field
        self.truth = np.asarray(truth, dtype=np.int64)
        self.reads = 0

    def read(self, x: float, y: float) -> int:
        plot = self.field.plot_at(x, y)
        if plot is None:
            raise VehicleError(f"the camera at ({x:.1f}, {y:.1f}) m sees no plot of the field")
        self.reads += 1
        return int(self.truth[plot])
