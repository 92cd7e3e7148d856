"""rotavg.markers() is `rotavg markers` (the core's rigid fit of a marker
cluster, frame by frame) on the real captures of tests/data/capture and the
shared capture folder: the same rotations bit for bit (the CLI writes 17
digits), the same times and fit RMS to its digits, --relative-to and
--marker-reference; average() of a marker file equals `rotavg average
--markers --json`; refusals raise InputError with the command line's text."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import rotavg
from conftest import DATASETS, EXE, SOURCE, cli_json, comparable

SHARED = Path(os.environ.get("ROTAVG_CAPTURE_DATA", SOURCE.parent / "shared" / "data" / "capture"))
COPIES = SOURCE / "tests" / "data" / "capture"

# (file, --markers, --relative-to or None, --marker-reference)
CASES = [
    ("opensim_sideCutting_MotionAnalysisCortex.c3d", "R.TH1,R.TH2,R.TH3,R.TH4", None, "mean"),
    ("opensim_sideCutting_MotionAnalysisCortex.c3d", "R.SH1,R.SH2,R.SH3",
     "R.TH1,R.TH2,R.TH3,R.TH4", "mean"),
    ("opensim_sideCutting_MotionAnalysisCortex.c3d", "R.SH1,R.SH2,R.SH3",
     "R.TH1,R.TH2,R.TH3,R.TH4", "first"),
    ("Eb015pr.c3d", "RTH1,RTH2,RTH3,RTH4", None, "first"),
    ("opensim_walking2_ViconNexus.c3d", "RTB1,RTB2,RTB3", "RTH1,RTH2,RTH3", "mean"),
    ("opensim-models_subject01_walk1.trc", "R.Thigh.Upper,R.Thigh.Front,R.Thigh.Rear", None,
     "mean"),
]


def capture(name):
    for folder in (SHARED, COPIES):
        if (folder / name).exists():
            return folder / name
    return None


def cli_args(markers, relative_to, reference):
    args = ["--markers", markers, "--marker-reference", reference]
    return args + (["--relative-to", relative_to] if relative_to else [])


def cli_fit(path, *args):
    """The rows of `rotavg markers PATH ARGS`: (header, [cells])."""
    out = subprocess.run([EXE, "markers", str(path), *args], check=True, capture_output=True,
                         text=True).stdout
    lines = [l for l in out.splitlines() if not l.startswith("#")]
    return lines[0].split(","), [l.split(",") for l in lines[1:]]


def test_the_capture_files_are_there():
    # The copies of tests/data/capture are always there; the shared folder adds the rest.
    found = [c for c in CASES if capture(c[0]) is not None]
    assert len(found) >= 4
    if SHARED.is_dir():
        assert len(found) == len(CASES)


@pytest.mark.parametrize("name,markers,relative_to,reference", CASES)
def test_fit_equals_rotavg_markers(name, markers, relative_to, reference):
    path = capture(name)
    if path is None:
        pytest.skip(name + " is only in the shared capture folder")
    fit = rotavg.markers(path, markers.split(","), reference=reference, relative_to=relative_to)
    head, rows = cli_fit(path, *cli_args(markers, relative_to, reference))
    assert head == ["time", "qw", "qx", "qy", "qz", "rms_mm"]
    assert len(fit) == len(rows) > 10
    want = np.array([[float(c) for c in r[1:5]] for r in rows])
    assert np.array_equal(fit.rotations, want)  # 17 digits: the same doubles
    assert ["%.10g" % t for t in fit.times] == [r[0] for r in rows]
    assert ["%.6g" % e for e in fit.rms_mm] == [r[5] for r in rows]
    assert fit.markers == markers.split(",")
    assert fit.relative_to == (relative_to.split(",") if relative_to else None)
    assert fit.reference == reference
    assert fit.frames >= len(fit) and fit.dropped == fit.frames - len(fit)
    assert 0 < fit.rigidity < 0.05 and fit.caveat is None and fit.weights is None


def test_fit_weights_equal_the_clis_weight_column():
    path = capture("opensim_sideCutting_MotionAnalysisCortex.c3d")
    fit = rotavg.markers(path, "R.TH1,R.TH2,R.TH3,R.TH4", weights="fit")
    head, rows = cli_fit(path, "--markers", "R.TH1,R.TH2,R.TH3,R.TH4", "--weights", "fit")
    assert head[-1] == "weight"
    assert ["%.6g" % w for w in fit.weights] == [r[6] for r in rows]


def test_the_default_cluster_is_every_marker_of_the_file():
    path = DATASETS / "pendulum-markers.trc"
    fit = rotavg.markers(path)
    head, rows = cli_fit(path)
    assert fit.markers == ["M1", "M2", "M3", "M4", "M5"]
    assert np.array_equal(fit.rotations, np.array([[float(c) for c in r[1:5]] for r in rows]))
    assert fit.as_scipy().as_quat().shape == (len(rows), 4)


def test_average_of_a_marker_file_equals_the_cli():
    path = capture("opensim_sideCutting_MotionAnalysisCortex.c3d")
    args = cli_args("R.SH1,R.SH2,R.SH3", "R.TH1,R.TH2,R.TH3,R.TH4", "first")
    got = rotavg.average(path, markers="R.SH1,R.SH2,R.SH3", marker_reference="first",
                         relative_to="R.TH1,R.TH2,R.TH3,R.TH4").to_dict()
    assert comparable(got) == comparable(cli_json(path, *args))


def cli_refusal(*args):
    r = subprocess.run([EXE, "markers", *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stderr.startswith("rotavg: ")
    return r.stderr[len("rotavg: "):].strip()


@pytest.mark.parametrize("markers", ["M1,M2,X9", "M1,M2"])
def test_a_bad_cluster_is_refused_with_the_clis_message(markers):
    path = DATASETS / "pendulum-markers.c3d"
    with pytest.raises(rotavg.InputError) as e:
        rotavg.markers(path, markers.split(","))
    assert str(e.value) == cli_refusal(path, "--markers", markers)


def test_a_whole_body_is_refused_as_not_rigid_unless_allowed():
    path = capture("opensim_sideCutting_MotionAnalysisCortex.c3d")
    body = "R.Shoulder,L.Shoulder,R.ASIS,R.Knee,R.Ankle,R.Heel"
    with pytest.raises(rotavg.InputError) as e:
        rotavg.markers(path, body)
    assert "are not one rigid body" in str(e.value)
    assert str(e.value) == cli_refusal(path, "--markers", body)
    fit = rotavg.markers(path, body, allow_nonrigid=True)
    assert fit.caveat and fit.rigidity > 0.05


def test_a_file_without_markers_is_refused_as_the_cli_refuses_it():
    path = DATASETS / "case1.csv"
    with pytest.raises(rotavg.InputError) as e:
        rotavg.markers(path)
    assert str(e.value) == cli_refusal(path)
    with pytest.raises(ValueError, match="marker_reference"):
        rotavg.markers(DATASETS / "pendulum-markers.c3d", reference="median")
