#!/usr/bin/python3
"""Writes the NumPy seeds of the fuzz corpus (corpus/array_*): two option bytes
(corpus_options.hpp) and then a .npy or .npz written by NumPy. Run from this
folder; byte-identical on re-run."""
import io
import zipfile

import numpy as np
from scipy.spatial.transform import Rotation

rng = np.random.default_rng(5)
q = rng.normal(size=(3, 4))
q /= np.linalg.norm(q, axis=1, keepdims=True)
R = Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix()  # SciPy's quaternions are x,y,z,w

AUTO, QUAT_WXYZ, QUAT_XYZW, ROTVEC = 0, 2, 3, 4
DEGREES, ORTHONORMALIZE = 32, 64
WEIGHT = 1  # byte 1: weights column "weight"


def npy(a):
    b = io.BytesIO()
    np.save(b, a)
    return b.getvalue()


def npz(compressed, **arrays):
    b = io.BytesIO()
    (np.savez_compressed if compressed else np.savez)(b, **arrays)
    return b.getvalue()


def seed(name, b0, b1, data):
    with open("corpus/" + name, "wb") as f:
        f.write(bytes([b0, b1]) + data)


bent = R.copy()
bent[1, 0, 0] += 0.01
seed("array_n33.npy", AUTO, 0, npy(R))
seed("array_33n_fortran_f4_big.npy", AUTO, 0,
     npy(np.asfortranarray(np.moveaxis(R, 0, 2)).astype(">f4")))
seed("array_quat_xyzw.npy", QUAT_XYZW, 0, npy(q[:, [1, 2, 3, 0]]))
seed("array_rotvec_degrees.npy", ROTVEC | DEGREES, 0, npy(np.degrees(q[:, 1:])))
seed("array_orthonormalize.npy", AUTO | ORTHONORMALIZE, 0, npy(bent))
seed("array_not_orthonormal.npy", AUTO, 0, npy(bent))
seed("array_truncated.npy", AUTO, 0, npy(R)[:-20])
seed("array_int_dtype.npy", AUTO, 0, npy(np.arange(9).reshape(1, 9)))
seed("array_weights_stored.npz", AUTO, WEIGHT, npz(False, R=R, weight=np.array([1.0, 2.0, 0.5])))
seed("array_deflated.npz", QUAT_WXYZ, 0, npz(True, q=q, time=np.array([0.0, 0.002, 0.004])))
