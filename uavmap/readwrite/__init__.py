"""Models in and out of files: TOML (``[model]`` tables), UAI (``MARKOV`` + ``.evid``), pgmpy.

Like pgmpy's ``readwrite/``: the model (:mod:`uavmap.mrf`) knows nothing of formats; each format is
one module here, and :func:`load_model` picks the reader from a model's name.

- :mod:`uavmap.readwrite.toml_model`: ``model_from_toml``, ``model_to_toml``, ``model_from_dict``;
- :mod:`uavmap.readwrite.uai`: ``read_uai``, ``write_uai``, ``read_evid``, ``write_evid``;
- :mod:`uavmap.readwrite.pgmpy_model`: ``to_pgmpy``, ``from_pgmpy``;
- :mod:`uavmap.readwrite.soft_evidence`: ``read_soft_evidence``, ``write_soft_evidence`` (likelihoods
  of noisy readings, for ``uavmap infer --soft-evidence``).
"""

from __future__ import annotations

from pathlib import Path

from uavmap.errors import InputError
from uavmap.field import Field
from uavmap.mrf import PRESETS, PairwiseMRF, preset
from uavmap.readwrite.pgmpy_model import from_pgmpy, to_pgmpy, var_name
from uavmap.readwrite.toml_model import model_from_dict, model_from_toml, model_to_toml
from uavmap.readwrite.uai import read_evid, read_uai, write_evid, write_uai

__all__ = ["from_pgmpy", "load_model", "model_from_dict", "model_from_toml", "model_to_toml",
           "read_evid", "read_uai", "to_pgmpy", "var_name", "write_evid", "write_uai"]

def load_model(spec: str, field: Field | None = None) -> PairwiseMRF:
    """A model from a preset name, a TOML file or a UAI file.

    Parameters
    ----------
    spec : str
        ``"M1"`` / ``"M2"`` (on ``field``, or the paper's field), a ``.toml`` file with ``[field]``
        and ``[model]`` (:func:`model_from_toml`), or a ``.uai`` file (:func:`uavmap.readwrite.uai.read_uai`).
    field : Field, optional
        Field for presets, or for a TOML file without ``[field]``.

    Raises
    ------
    InputError
        If ``spec`` is none of these, or the file is bad.
    """
    if spec.upper() in PRESETS:
        return preset(spec, field)
    p = Path(spec)
    suffix = p.suffix.lower()
    if suffix == ".uai":
        mrf = read_uai(p)
        return mrf.with_field(field) if field is not None else mrf
    if suffix == ".toml":
        return model_from_toml(p, field)
    raise InputError(f"unknown model {spec!r}: give a preset ({', '.join(PRESETS)}), a .toml or a .uai file")
