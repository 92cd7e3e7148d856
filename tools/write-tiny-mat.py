#!/usr/bin/env python3
"""Writes a MATLAB v5 MAT-file by hand (the MAT-File Format's 128-byte header
and one miMATRIX element): variable `phi`, two rotation vectors (2x3 double,
column-major), for tools/check-install.sh, which needs no NumPy or MATLAB.
  write-tiny-mat.py OUT.mat"""
import struct
import sys


def element(kind, data):
    pad = (8 - len(data) % 8) % 8
    return struct.pack("<II", kind, len(data)) + data + b"\0" * pad


MI_INT8, MI_INT32, MI_UINT32, MI_DOUBLE, MI_MATRIX, MX_DOUBLE_CLASS = 1, 5, 6, 9, 14, 6
rows = [(0.0, 0.0, 0.1), (0.0, 0.0, 0.2)]
body = (element(MI_UINT32, struct.pack("<II", MX_DOUBLE_CLASS, 0)) +
        element(MI_INT32, struct.pack("<ii", len(rows), 3)) + element(MI_INT8, b"phi") +
        element(MI_DOUBLE, struct.pack("<6d", *[r[c] for c in range(3) for r in rows])))
header = b"MATLAB 5.0 MAT-file, written by rotavg's tools/write-tiny-mat.py".ljust(116)
with open(sys.argv[1], "wb") as out:
    out.write(header + b"\0" * 8 + struct.pack("<H", 0x0100) + b"IM")
    out.write(struct.pack("<II", MI_MATRIX, len(body)) + body)
