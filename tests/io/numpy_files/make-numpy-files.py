#!/usr/bin/python3
"""Writes the NumPy fixtures of read_numpy_files_test.cpp with NumPy itself
(np.save, np.savez, np.savez_compressed; SciPy for the matrices): five fixed rotations as matrices,
quaternions and rotation vectors in several dtypes and memory orders, and
matrices.csv, the same matrices as text (17 digits) for the text reader.
Run from this folder; the output is byte-identical on re-run."""
import numpy as np
from scipy.spatial.transform import Rotation

rng = np.random.default_rng(13)
q = rng.normal(size=(5, 4))
q /= np.linalg.norm(q, axis=1, keepdims=True)
R = Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix()  # SciPy's quaternions are x,y,z,w
angle = 2 * np.arctan2(np.linalg.norm(q[:, 1:], axis=1), q[:, 0])
rotvec = q[:, 1:] / np.linalg.norm(q[:, 1:], axis=1, keepdims=True) * angle[:, None]

np.savetxt("matrices.csv", R.reshape(5, 9), fmt="%.17g", delimiter=",")
np.savetxt("quaternions.csv", q, fmt="%.17g", delimiter=",")
np.savetxt("rotvecs.csv", rotvec, fmt="%.17g", delimiter=",")
np.save("n33_f8.npy", R)
np.save("33n_f8_fortran.npy", np.asfortranarray(np.moveaxis(R, 0, 2)))
np.save("n33_f8_big.npy", R.astype(">f8"))
np.save("n4_f8.npy", q)
np.save("n3_f8_fortran.npy", np.asfortranarray(rotvec))
np.savez("stored.npz", R=R, weights=np.arange(1.0, 6.0))
np.savez_compressed("deflated.npz", q=q, time=np.linspace(0, 0.008, 5))
# float32: the text reference is the float32 values, printed exactly.
np.save("n33_f4.npy", R.astype("<f4"))
np.savetxt("matrices_f4.csv", R.astype("<f4").astype(float).reshape(5, 9), fmt="%.17g",
           delimiter=",")
