"""rotavg: the average of a set of 3-D rotations by every method of Sharf, Wolf
and Rubin (2010), from NumPy arrays or files, over the same core as the
``rotavg`` command line.

    >>> import numpy as np, rotavg
    >>> q = np.array([[1.0, 0.0, 0.0, 0.0], [0.99875, 0.04998, 0.0, 0.0]])
    >>> r = rotavg.average(q, methods="ri-rv,eu-svd")
    >>> r["ri-rv"].status
    'ok'

``average`` returns a :class:`Results` (method id -> :class:`Result`);
``Results.to_dict()`` is the document ``rotavg average --json`` prints.
``read`` loads a data set file as arrays. Bad input raises
:class:`InputError` with the command line's ``FILE:LINE:COL: message``.
Markers and groups of samples are not here yet.
"""

import copy as _copy
import os as _os
from collections.abc import Mapping as _Mapping

import numpy as _np

from . import _rotavg
from ._rotavg import InputError, __version__

__all__ = ["average", "read", "options", "methods", "Results", "Result", "InputError"]

_OPTIONS = _rotavg.option_entries()


def options():
    """The keyword options of ``average`` and ``read``: one dict per entry of the
    request's option tables (group, key, flag, kind, type_name, help, default,
    needs), as ``rotavg average --help`` lists them."""
    return _copy.deepcopy(_OPTIONS)


def methods():
    """The averaging methods: [{"id", "name", "equation"}]."""
    return _rotavg.method_catalog()


def _vector(v, shape=None):
    if v is None:
        return None
    a = _np.array(v, dtype=float)
    return a if shape is None else a.reshape(shape)


class Result:
    """One method's average: the fields of its entry in the JSON document.

    ``quat_wxyz``, ``matrix``, ``rotvec``, ``axis`` are arrays (None where
    undefined: a failed method, or the axis-only hinge-axis), ``angle`` in
    radians, ``residuals`` the geodesic residuals in degrees (rms, median,
    max), ``confidence`` the region (a dict) or None."""

    __slots__ = ("_d",)

    def __init__(self, entry):
        self._d = entry

    id = property(lambda self: self._d["id"])
    name = property(lambda self: self._d["name"])
    equation = property(lambda self: self._d["equation"])
    status = property(lambda self: self._d["status"])
    message = property(lambda self: self._d["message"])
    warnings = property(lambda self: list(self._d["warnings"]))
    quat_wxyz = property(lambda self: _vector(self._d["quat_wxyz"]))
    matrix = property(lambda self: _vector(self._d["matrix"], (3, 3)))
    rotvec = property(lambda self: _vector(self._d["rotvec"]))
    axis = property(lambda self: _vector(self._d["axis"]))
    angle = property(lambda self: self._d["angle_rad"])
    angle_deg = property(lambda self: self._d.get("angle_deg"))
    residuals = property(lambda self: _copy.copy(self._d["residual_deg"]))
    iterations = property(lambda self: self._d["iterations"])
    confidence = property(lambda self: _copy.deepcopy(self._d["confidence"]))
    time_ms = property(lambda self: self._d["time_ms"])

    def as_scipy(self):
        """The average as a ``scipy.spatial.transform.Rotation``; ValueError when
        the method gave no rotation (failed, or an axis only)."""
        q = self._d["quat_wxyz"]
        if q is None:
            raise ValueError(self.id + " gave no rotation (" + self.status + ")")
        from scipy.spatial.transform import Rotation

        return Rotation.from_quat([q[1], q[2], q[3], q[0]])

    def to_dict(self):
        """The method's entry of the JSON document."""
        return _copy.deepcopy(self._d)

    def __repr__(self):
        q = self._d["quat_wxyz"]
        return "Result(%s, %s, quat_wxyz=%s)" % (self.id, self.status, q)


class Results(_Mapping):
    """Method id -> :class:`Result`, in the order asked for; plus ``input``,
    ``dispersion`` (the spread about ri-rv, or None), ``outliers`` (flags about
    ri-trim, when computed, or None) and ``warnings`` (the reader's)."""

    def __init__(self, doc, warnings):
        self._doc = doc
        self._index = {m["id"]: i for i, m in enumerate(doc["methods"])}
        self.warnings = list(warnings)

    def __getitem__(self, method_id):
        return Result(self._doc["methods"][self._index[method_id]])

    def __iter__(self):
        return iter(self._index)

    def __len__(self):
        return len(self._index)

    input = property(lambda self: _copy.deepcopy(self._doc["input"]))
    dispersion = property(lambda self: _copy.deepcopy(self._doc.get("dispersion")))
    outliers = property(lambda self: _copy.deepcopy(self._doc.get("outliers")))

    def to_dict(self):
        """The document ``rotavg average --json`` prints for the same input."""
        return _copy.deepcopy(self._doc)

    def __repr__(self):
        return "Results(%s)" % ", ".join(
            "%s: %s" % (m["id"], m["status"]) for m in self._doc["methods"]
        )


def _array_of(rotations, fmt):
    """The array and format of what average() was given (an array, a list, or a
    scipy Rotation, duck-typed by as_quat(): scalar last)."""
    if not isinstance(rotations, _np.ndarray) and hasattr(rotations, "as_quat"):
        if fmt not in (None, "quat-xyzw"):
            raise ValueError("a Rotation gives quaternions (quat-xyzw), not format " + fmt)
        q = _np.asarray(rotations.as_quat())
        return (q[None, :] if q.ndim == 1 else q), "quat-xyzw"
    a = rotations if isinstance(rotations, _np.ndarray) else _np.asarray(rotations)
    if fmt is None:
        fmt = "quat-wxyz" if a.ndim == 2 and a.shape[1] == 4 else "auto"
    if a.dtype.kind == "f" and (
        not (a.flags.c_contiguous or a.flags.f_contiguous) or not a.dtype.isnative
    ):
        a = _np.ascontiguousarray(a, dtype=a.dtype.newbyteorder("="))  # the one copy
    return a, fmt


def average(rotations, *, format=None, degrees=False, weights=None, methods="all",
            confidence=None, bootstrap=None, seed=None, **options):
    opts = options
    opts["degrees"] = degrees
    opts["methods"] = methods if isinstance(methods, str) else ",".join(methods)
    if confidence is not None:
        opts["confidence"] = confidence
    if bootstrap is not None:
        opts["bootstrap"] = bootstrap
    if seed is not None:
        opts["seed"] = seed
    if isinstance(rotations, (str, _os.PathLike)):
        if format is not None:
            opts["format"] = format
        if weights is not None:
            if not isinstance(weights, str):
                raise TypeError("weights of a file: the name or 1-based number of a column, "
                                "as a str")
            opts["weights"] = weights
        out = _rotavg.average_path(_os.fspath(rotations), opts)
    else:
        a, opts["format"] = _array_of(rotations, format)
        out = _rotavg.average_array(a, weights, opts)
    return Results(out["doc"], out["warnings"])


def read(path, **options):
    """The samples of a data set file, read as ``rotavg average PATH`` reads it
    (CSV/TSV, .npy/.npz, .mat, C3D, TRC, marker CSV): ``(rotations, weights,
    times, labels)``, rotations an (N, 4) array of unit quaternions (w, x, y, z),
    weights and times (N,) arrays or None, labels a list of str or None.
    Keywords: the reading options (see below); InputError for bad input."""
    return _rotavg.read(_os.fspath(path), options)


def _options_doc(groups):
    lines = []
    for o in _OPTIONS:
        if o["group"] in groups:
            kind = "bool" if o["kind"] == "flag" else o["type_name"]
            lines.append("    %s (%s; %s): %s" % (o["key"], kind, o["flag"], o["help"]))
    return "\n".join(lines)


average.__doc__ = """The average of `rotations` by each method asked for -> Results.

`rotations`: an (N, 4) array of quaternions (quat-wxyz unless `format` says
quat-xyzw or axis-angle), (N, 3, 3) matrices, (N, 3) rotation vectors or Euler
angles (`format`), float64 or float32 (read where it is when C or Fortran
contiguous, no copy); a scipy.spatial.transform.Rotation; or the path of a data
set file, read as ``rotavg average PATH`` reads it (then ``to_dict()`` equals its
``--json`` output, timings aside).
`weights`: an (N,) array of non-negative weights (of a file: its column's name).
The GIL is released while the core works; Ctrl-C stops it (KeyboardInterrupt).

Keyword options (the command line's, from the same tables: key (type; flag): help):
""" + _options_doc(("read", "selection", "methods", "confidence"))
read.__doc__ += "\n" + _options_doc(("read",))
