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
``average(..., groups=keys)`` gives one result per group of samples
(:class:`GroupedResults`, as ``rotavg average --group-by ... --json``).
``read`` loads a data set file as arrays; ``markers`` fits a marker capture's
rigid cluster frame by frame (:class:`MarkerFit`, as ``rotavg markers``).
Bad input raises :class:`InputError` with the command line's
``FILE:LINE:COL: message``.
"""

import copy as _copy
import os as _os
from collections.abc import Mapping as _Mapping
from collections.abc import Sequence as _Sequence

import numpy as _np

from . import _rotavg
from ._rotavg import InputError, __version__

__all__ = ["average", "read", "markers", "options", "methods", "Results", "Result",
           "GroupedResults", "MarkerFit", "InputError"]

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
    key = property(lambda self: _copy.copy(self._doc.get("key")))  # of a group, else None
    dispersion = property(lambda self: _copy.deepcopy(self._doc.get("dispersion")))
    outliers = property(lambda self: _copy.deepcopy(self._doc.get("outliers")))

    def to_dict(self):
        """The document ``rotavg average --json`` prints for the same input."""
        return _copy.deepcopy(self._doc)

    def __repr__(self):
        return "Results(%s)" % ", ".join(
            "%s: %s" % (m["id"], m["status"]) for m in self._doc["methods"]
        )


class GroupedResults(_Sequence):
    """The groups of ``average(..., groups=...)``, in the order of their first
    sample: each a :class:`Results` with its ``key`` (column -> cell text);
    ``group(*cells)`` finds one by its key; ``to_dict()`` is the document
    ``rotavg average --group-by ... --json`` prints."""

    def __init__(self, doc, warnings):
        self._doc = doc
        self.warnings = list(warnings)
        self._groups = [Results(g, ()) for g in doc["groups"]]
        names = doc["input"]["key_columns"]
        self._by_key = {tuple(g.key[c] for c in names): g for g in self._groups}

    def __getitem__(self, i):
        return self._groups[i]

    def __len__(self):
        return len(self._groups)

    input = property(lambda self: _copy.deepcopy(self._doc["input"]))
    key_columns = property(lambda self: list(self._doc["input"]["key_columns"]))

    def group(self, *cells):
        """The group whose key cells (as text, one per key column) are `cells`."""
        return self._by_key[tuple(str(c) for c in cells)]

    def to_dict(self):
        """The document ``rotavg average --group-by ... --json`` prints."""
        return _copy.deepcopy(self._doc)

    def __repr__(self):
        return "GroupedResults(%d groups by %s)" % (len(self), ",".join(self.key_columns))


def _is_column(c):
    return hasattr(c, "__len__") and not isinstance(c, (str, bytes))


def _group_columns(groups, rows):
    """(names, [[str] per column]) of the keys average() was given: a dict of
    columns, an object with .columns (a pandas DataFrame), an (N,) or (N, K)
    array, a sequence of K columns of N keys, a sequence of N tuples of K keys,
    or one sequence of N keys."""
    name = None
    if isinstance(groups, _Mapping):
        names, cols = list(map(str, groups.keys())), list(groups.values())
    elif hasattr(groups, "columns") and not isinstance(groups, _np.ndarray):
        names = [str(c) for c in groups.columns]
        cols = [groups[c] for c in groups.columns]
    else:
        names, name = None, getattr(groups, "name", None)
        if isinstance(groups, _np.ndarray) and groups.ndim == 2:
            if groups.shape[0] != rows and groups.shape[1] == rows:
                groups = groups.T  # (K, N): K columns
            cols = [groups[:, k] for k in range(groups.shape[1])]
        elif isinstance(groups, _np.ndarray) and groups.ndim != 1:
            raise ValueError("groups: one key per rotation (N,), or columns of them (N, K)")
        else:
            items = list(groups)
            if items and all(_is_column(c) for c in items):
                by_row = len(items) == rows and any(len(c) != rows for c in items)
                cols = [list(c) for c in zip(*items)] if by_row else items
            else:
                cols = [items]
    if names is None:
        names = [str(name)] if len(cols) == 1 and name else (
            ["group"] if len(cols) == 1 else ["group%d" % (k + 1) for k in range(len(cols))])
    keys = [[str(v) for v in (c.tolist() if hasattr(c, "tolist") else c)] for c in cols]
    return names, keys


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
            confidence=None, bootstrap=None, seed=None, groups=None, **options):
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
        if groups is None:
            return _results(_rotavg.average_path(_os.fspath(rotations), opts))
        if not isinstance(groups, str):
            groups = ",".join(map(str, groups))  # key column names or numbers
        opts["group_by"] = groups
        return _grouped(_rotavg.average_groups_path(_os.fspath(rotations), opts))
    a, opts["format"] = _array_of(rotations, format)
    if groups is None:
        return _results(_rotavg.average_array(a, weights, opts))
    names, keys = _group_columns(groups, a.shape[0] if a.ndim else 0)
    return _grouped(_rotavg.average_groups_array(a, weights, names, keys, opts))


def _results(out):
    return Results(out["doc"], out["warnings"])


def _grouped(out):
    return GroupedResults(out["doc"], out["warnings"])


class MarkerFit:
    """A marker capture's rigid cluster fitted frame by frame (``rotavg
    markers``): ``rotations`` (N, 4) unit quaternions (w, x, y, z) of the kept
    frames, ``times`` (N,) s, ``rms_mm`` (N,) each fit's RMS residual,
    ``weights`` (N,) 1/RMS^2 with ``weights="fit"``, else None; ``markers``,
    ``relative_to`` (the parent cluster or None), ``reference`` ("mean" or
    "first"), ``frames`` (in the file), ``dropped`` (frames without 3 seen,
    non-collinear markers), ``rigidity`` (median RMS / the cluster's RMS
    radius), ``caveat`` (of a cluster let through by allow_nonrigid, or None),
    ``warnings``."""

    def __init__(self, d):
        self.__dict__.update(d)

    def as_scipy(self):
        """The rotations as a ``scipy.spatial.transform.Rotation``."""
        from scipy.spatial.transform import Rotation

        return Rotation.from_quat(self.rotations[:, [1, 2, 3, 0]])

    def __len__(self):
        return len(self.rotations)

    def __repr__(self):
        return "MarkerFit(%d of %d frames, markers %s%s)" % (
            len(self), self.frames, ",".join(self.markers),
            "" if self.relative_to is None else ", relative to " + ",".join(self.relative_to))


def _names(v):
    return v if v is None or isinstance(v, str) else ",".join(v)


def markers(path, markers=None, *, reference="mean", relative_to=None, **options):
    return MarkerFit(_rotavg.markers(_os.fspath(path), dict(
        options, markers=_names(markers), marker_reference=reference,
        relative_to=_names(relative_to))))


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
`groups`: one analysis per group of samples -> GroupedResults (as ``rotavg
average --group-by ... --json``): for an array, the key of each rotation (an
(N,) sequence or array), or several key columns (a dict name -> column, a
pandas DataFrame, a sequence of columns or an (N, K) array); keys are compared
as text (str()), groups come in the order of their first rotation. For a file,
the key columns' names or 1-based numbers ("Subject,Joint" or a list).
The GIL is released while the core works; Ctrl-C stops it (KeyboardInterrupt).

Keyword options (the command line's, from the same tables: key (type; flag): help):
""" + _options_doc(("read", "selection", "methods", "confidence"))
read.__doc__ += "\n" + _options_doc(("read",))
markers.__doc__ = """The rotations of a marker capture's rigid cluster (C3D, TRC, marker
CSV), one least-squares rigid fit per frame, as ``rotavg markers PATH`` writes
them -> MarkerFit.

`markers`: the cluster's marker names (a list, or "M1,M2,M3"; default: every
marker of the file); `reference`: "mean" (the mean shape in the mean pose) or
"first" (the first frame that sees every marker); `relative_to`: a parent
cluster (the rotations are then the cluster's in the parent's frame). Reading
options as keywords; InputError for a file that is not a marker file, an
unknown marker, a cluster that is not rigid, with the command line's message.

Keyword options (key (type; flag): help):
""" + _options_doc(("read",))
