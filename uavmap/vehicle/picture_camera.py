"""A noisy camera over a ground-truth map: a picture's footprint, each plot read through a confusion matrix.

The footprint and the confusion matrix of the altitude come from a :class:`uavmap.camera.CameraModel`;
each covered plot's reading is drawn from ``P(observed | true)`` by inverting its cumulative row at a
uniform number fixed per (level, plot) by the seed: a mission is reproducible by seed, a resumed
mission reads what the uninterrupted one would have read, and a plot pictured again from the same
level gets the same reading (the camera model's rule: classifier errors are systematic). Like
:class:`uavmap.vehicle.camera.SemanticCamera` it answers from a position, whatever vehicle reports it.
"""

from __future__ import annotations

import numpy as np

from uavmap.camera import CameraModel
from uavmap.field import Field
from uavmap.vehicle.base import Sensor, VehicleError


class NoisyCamera(Sensor):
    """Pictures of ``truth`` through ``camera``.

    Parameters
    ----------
    field : Field
        Geometry used to find the plot under a point and the footprint.
    truth : numpy.ndarray
        ``(N,)`` true classes ``0..K-1``.
    camera : CameraModel
        Footprints and confusion matrices per level.
    seed : int
        Seed of the readings.
    n_classes : int
        K (default: one more than the largest true class, at least 2).
    """

    def __init__(self, field: Field, truth: np.ndarray, camera: CameraModel, seed: int = 0,
                 n_classes: int | None = None) -> None:
        if len(truth) != field.n_plots:
            raise ValueError(f"truth has {len(truth)} plots, the field {field.n_plots}")
        self.field = field
        self.truth = np.asarray(truth, dtype=np.int64)
        self.camera = camera
        self.seed = int(seed)
        self.k = int(n_classes) if n_classes is not None else max(2, int(self.truth.max()) + 1)
        self.reads = 0
        self._u = np.random.default_rng([self.seed, 16]).random((camera.n_levels, field.n_plots))

    def picture(self, x: float, y: float, level: int) -> list[tuple[int, int]]:
        """``(plot, class read)`` for every plot a picture from ``level`` at ``(x, y)`` covers."""
        plot = self.field.plot_at(x, y)
        if plot is None:
            raise VehicleError(f"the camera at ({x:.1f}, {y:.1f}) m sees no plot of the field")
        conf = self.camera.confusion(level, self.k)
        self.reads += 1
        covered = self.camera.footprint(self.field, plot, level)
        u = self._u[level, covered]
        cdf = np.cumsum(conf[self.truth[covered]], axis=1)
        reads = np.minimum((u[:, None] >= cdf).sum(axis=1), self.k - 1)
        return [(int(p), int(o)) for p, o in zip(covered, reads)]

    def read(self, x: float, y: float) -> int:
        """The reading of the plot under ``(x, y)`` from the lowest level."""
        plot = self.field.plot_at(x, y)
        return dict(self.picture(x, y, 0))[plot] if plot is not None else self.picture(x, y, 0)[0][1]
