#!/usr/bin/env python3
"""The hostile corpus: issue 23's classes of bad numbers, formats, options and
output paths, written into a fresh directory and run against the built
`rotavg`. Every case must be a right answer or a clear refusal: no signal, no
"internal error", the exit code and message it promises, every file it reads
byte for byte unchanged, and within its time and memory budget.

usage: hostile_cases.py ROTAVG [--keep DIR] [--only SUBSTRING]
"""
import argparse
import hashlib
import json
import os
import resource
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zipfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
DATASETS = os.path.join(HERE, "..", "..", "resources", "datasets")


class Case:
    def __init__(self, name, args, exit_code, says=(), reads=(), stdin=None, stdout=None,
                 check=None, seconds=60, max_rss_mb=None, needs=None):
        self.name = name
        self.args = args
        self.exit_code = exit_code
        self.says = [says] if isinstance(says, str) else list(says)
        self.reads = list(reads)  # files whose bytes must not change
        self.stdin = stdin
        self.stdout = stdout  # a path to send stdout to (e.g. /dev/full)
        self.check = check  # f(stdout) -> "" or what is wrong
        self.seconds = seconds
        self.max_rss_mb = max_rss_mb
        self.needs = needs  # a program that must be next to rotavg (rotavg-render)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def run_case(rotavg, case, workdir):
    before = {p: digest(p) for p in case.reads}
    stdin = open(case.stdin, "rb") if case.stdin else subprocess.DEVNULL
    stdout = open(case.stdout, "wb") if case.stdout else subprocess.PIPE
    env = dict(os.environ, TMPDIR=workdir)
    start = time.monotonic()
    proc = subprocess.Popen([rotavg] + case.args, stdin=stdin, stdout=stdout,
                            stderr=subprocess.PIPE, env=env, cwd=workdir)
    try:
        out, err = proc.communicate(timeout=case.seconds)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        return ["no answer within %d s" % case.seconds], float(case.seconds)
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    elapsed = time.monotonic() - start
    out = (out or b"").decode("utf-8", "replace")
    err = err.decode("utf-8", "replace")
    problems = []
    if proc.returncode < 0:
        problems.append("killed by signal %d" % -proc.returncode)
    if "internal error" in err:
        problems.append("an internal error: " + err.strip()[:300])
    if proc.returncode != case.exit_code:
        problems.append("exit %d, expected %d" % (proc.returncode, case.exit_code))
    for text in case.says:
        if text not in err:
            problems.append("stderr lacks %r" % text)
    for path, d in before.items():
        if not os.path.exists(path) or digest(path) != d:
            problems.append("%s was changed" % path)
    if case.check and not problems:
        why = case.check(out)
        if why:
            problems.append(why)
    if case.max_rss_mb and usage.ru_maxrss / 1024 > case.max_rss_mb:
        problems.append("peak memory of a run so far %.0f MB > %d MB" %
                        (usage.ru_maxrss / 1024, case.max_rss_mb))
    if problems:
        problems.append("stderr: " + err.strip()[:400])
    return problems, elapsed


# ----- the corpus: files --------------------------------------------------------------------

def write(dirpath, name, data):
    path = os.path.join(dirpath, name)
    with open(path, "wb" if isinstance(data, bytes) else "w") as f:
        f.write(data)
    return path


def npy_bytes(shape, dtype="<f8", body=b""):
    header = "{'descr': '%s', 'fortran_order': False, 'shape': %s, }" % (dtype, repr(shape))
    header += " " * ((64 - (10 + len(header) + 1) % 64) % 64) + "\n"
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + body


def zero_bomb_npz(path, rows):
    """An .npz whose one entry declares rows x 4 float64 zeros, deflated to almost nothing."""
    head = npy_bytes((rows, 4))
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as z:
        with z.open("q.npy", "w", force_zip64=True) as f:
            f.write(head)
            block = b"\0" * (1 << 20)
            left = rows * 32
            while left > 0:
                n = min(left, len(block))
                f.write(block[:n])
                left -= n


def quat_rows(angles_deg, axis=(0.0, 0.0, 1.0)):
    import math
    rows = ["qw,qx,qy,qz"]
    for a in angles_deg:
        h = math.radians(a) / 2
        rows.append("%.17g,%.17g,%.17g,%.17g" % (math.cos(h), axis[0] * math.sin(h),
                                                 axis[1] * math.sin(h), axis[2] * math.sin(h)))
    return "\n".join(rows) + "\n"


# ----- checks on stdout ---------------------------------------------------------------------

def methods_of(out):
    return {m["id"]: m for m in json.loads(out)["methods"]}


def rva_caveated(out):
    m = methods_of(out)
    if not any("180-degree shell" in w for w in m["rva"]["warnings"]):
        return "rva is not caveated: " + json.dumps(m["rva"])[:300]
    if abs(m["ri-rv"]["angle_deg"] - 180) > 1.5:
        return "ri-rv is %g deg, not 180" % m["ri-rv"]["angle_deg"]
    return ""


def same_results_as(reference_out):
    ref = methods_of(reference_out)

    def check(out):
        got = methods_of(out)
        for mid, r in ref.items():
            if got[mid]["quat_wxyz"] != r["quat_wxyz"]:
                return "%s differs from the unweighted mean: %s vs %s" % (
                    mid, got[mid]["quat_wxyz"], r["quat_wxyz"])
        return ""
    return check


def near_unweighted(reference_out, degrees):
    ref = methods_of(reference_out)

    def check(out):
        got = methods_of(out)
        a, b = ref["ri-rv"]["angle_deg"], got["ri-rv"]["angle_deg"]
        return "" if abs(a - b) < degrees else "ri-rv %g deg, unweighted %g deg" % (b, a)
    return check


def corpus(d, rotavg):
    """The cases, one list per class; files are written into d."""
    def data(name, as_name=None):
        to = os.path.join(d, as_name or name)
        shutil.copyfile(os.path.join(DATASETS, name), to)
        return to

    cases = []
    # -- data lost: no output may be a file the command reads -----------------------------
    csv = data("case3.csv")
    c3d = data("pendulum-markers.c3d")
    png_named_data = data("pendulum.csv", "pendulum.png")
    link_in = os.path.join(d, "link-in.csv")
    os.symlink(csv, link_in)
    link_out = os.path.join(d, "link-out")
    os.symlink(csv, link_out)
    c3d_link = os.path.join(d, "link.c3d")
    os.symlink(c3d, c3d_link)
    stored = subprocess.run([rotavg, "average", csv, "--json"], capture_output=True,
                            check=True).stdout
    expected = write(d, "q.json", stored)
    for name, args in [
        ("average --samples = input", ["average", csv, "--samples", csv]),
        ("average --samples = link to input", ["average", csv, "--samples", link_out]),
        ("average input via link, --samples = input", ["average", link_in, "--samples", csv]),
        ("average stdin from the input", ["average", "-", "--samples", csv]),
        ("average --samples = --expect", ["average", csv, "--expect", expected,
                                          "--samples", expected]),
        ("markers -o = input", ["markers", c3d, "-o", c3d]),
        ("markers -o = link to input", ["markers", c3d, "-o", c3d_link]),
        ("markers input via link", ["markers", c3d_link, "-o", c3d]),
        ("render -o = input", ["render", csv, "-o", csv, "--format", "png"]),
        ("plot -o = input", ["plot", png_named_data, "-o", png_named_data]),
        ("average --results-csv = input", ["average", csv, "--results-csv", csv]),
        ("average --group-by --results-csv = input",
         ["average", csv, "--group-by", "1", "--results-csv", csv]),
    ]:
        cases.append(Case("data lost: " + name, args, 2, "(the output would replace it)",
                          reads=[csv, c3d, expected, png_named_data],
                          stdin=csv if "-" in args else None,
                          needs="rotavg-render" if args[0] in ("render", "plot") else None))
    # The difference image of render --reference and compare --diff.
    figure = os.path.join(d, "figure.png")
    subprocess.run([rotavg, "render", csv, "-o", figure, "--size", "64x48"], capture_output=True)
    if os.path.exists(figure):
        as_diff = data("case3.csv", "fig.diff.png")
        cases.append(Case("data lost: render --reference, OUT.diff.png = input",
                          ["render", as_diff, "-o", os.path.join(d, "fig.png"),
                           "--reference", figure], 2, "(the output would replace it)",
                          reads=[as_diff, figure], needs="rotavg-render"))
        cases.append(Case("data lost: compare --diff = an image compared",
                          ["compare", figure, figure, "--diff", figure], 2,
                          "(the output would replace it)", reads=[figure],
                          needs="rotavg-render"))
    cases.append(Case("data lost: markers > /dev/full", ["markers", c3d], 1,
                      "standard output: write failed", reads=[c3d], stdout="/dev/full"))

    # -- wrong answers called ok -----------------------------------------------------------
    plain = subprocess.run([rotavg, "average", c3d, "--marker-reference", "first", "--json",
                            "--methods", "ri-rv"], capture_output=True, check=True).stdout
    cases.append(Case("wrong ok: --marker-reference first --weights fit",
                      ["average", c3d, "--marker-reference", "first", "--weights", "fit",
                       "--json", "--methods", "ri-rv"], 0, reads=[c3d],
                      check=near_unweighted(plain, 0.5)))
    for name, angles in [("rva across 180 (pair)", [179, -179]),
                         ("rva across 180 (six)", [178.8, 179.3, 179.8, -179.7, -179.2, -178.9])]:
        f = write(d, name.replace(" ", "_").replace("(", "").replace(")", "") + ".csv",
                  quat_rows(angles))
        cases.append(Case("wrong ok: " + name, ["average", f, "--json"], 0, reads=[f],
                          check=rva_caveated))
    unweighted = subprocess.run([rotavg, "average", csv, "--json"], capture_output=True,
                                check=True).stdout
    with open(csv) as f:
        lines = [l for l in f.read().splitlines() if l and not l.startswith("#")]
    for w in ["1e300", "1e-300", "1.7e308", "3"]:
        rows = [lines[0] + ",weight"] + [l + "," + w for l in lines[1:]]
        f = write(d, "weights-%s.csv" % w, "\n".join(rows) + "\n")
        cases.append(Case("wrong ok: equal weights %s" % w, ["average", f, "--json"], 0,
                          reads=[f], check=same_results_as(unweighted)))
    for seed in ["-1", "18446744073709551616", "99999999999999999999999", "1.5", "0x10"]:
        cases.append(Case("wrong ok: --seed " + seed,
                          ["generate", "case2", "--seed", seed, "-o", os.path.join(d, "s.csv")],
                          2, "--seed"))
    for case_name, option, value in [
        ("case1", "--theta", "1e300"), ("case1", "--theta", "nan"),
        ("case2", "--sigma", "1e300"), ("case2", "--sigma", "inf"),
        ("pendulum", "--amplitude", "1e300"), ("pendulum", "--offset", "-1e300"),
        ("pendulum", "--frequency", "inf"), ("pendulum", "--frames", "1000000000"),
    ]:
        cases.append(Case("wrong ok: generate %s %s %s" % (case_name, option, value),
                          ["generate", case_name, option, value, "-o",
                           os.path.join(d, "g.csv")], 2, option))

    # -- hangs and memory ------------------------------------------------------------------
    bomb = os.path.join(d, "bomb.npz")
    zero_bomb_npz(bomb, 10 ** 8)
    cases.append(Case("memory: .npz declaring 1e8 x 4 zeros", ["average", bomb], 2, "bomb.npz",
                      reads=[bomb], seconds=20, max_rss_mb=1500))
    cases.append(Case("memory: --expect /dev/zero", ["average", csv, "--expect", "/dev/zero"], 2,
                      "/dev/zero", reads=[csv], seconds=20))

    # -- messages ---------------------------------------------------------------------------
    big = write(d, "big-number.json", stored.decode().replace('"count": 3', '"count": 1e400', 1)
                if b'"count": 3' in stored else '{"methods": [1e400]}\n')
    cases.append(Case("message: --expect holding 1e400", ["average", csv, "--expect", big], 2,
                      big + ":", reads=[big, csv]))
    deep = write(d, "deep.json", "[" * 1000000)
    cases.append(Case("message: --expect nested a million deep", ["average", csv, "--expect", deep],
                      2, "nested more than 64 deep", reads=[deep], seconds=10))
    quoted = write(d, "quoted.csv", 'label,qw,qx,qy,qz\n"a\nb",1,0,0,0\n')
    cases.append(Case("message: a line break in a quoted label", ["average", quoted], 2,
                      "quoted.csv:2:1", reads=[quoted]))
    grouped = write(d, "grouped.csv", "g,qw,qx,qy,qz\na,1,0,0,0\nb,NA,0,0,0\n")
    cases.append(Case("message: --group-by a column the table lacks",
                      ["average", grouped, "--group-by", "site"], 2,
                      "grouped.csv:1: --group-by 'site': no such column", reads=[grouped]))
    cases.append(Case("message: an NA cell without --drop-missing",
                      ["average", grouped, "--group-by", "g"], 2,
                      "grouped.csv:3:3: malformed number 'NA'", reads=[grouped]))
    ypr = write(d, "ypr.csv", "yaw,pitch,roll\n10,20,30\n12,18,33\n")
    cases.append(Case("wrong ok: Euler columns without a sequence", ["average", ypr], 2,
                      ("ypr.csv:1:", "--format euler-"), reads=[ypr]))
    return cases


def fifo_case(rotavg, d):
    """A FIFO with no reader: the wait is said after 2 s; Ctrl-C leaves no temporary file."""
    fifo = os.path.join(d, "pipe")
    os.mkfifo(fifo)
    env = dict(os.environ, TMPDIR=d)
    proc = subprocess.Popen([rotavg, "average", os.path.join(DATASETS, "case3.csv"),
                             "--samples", fifo], stderr=subprocess.PIPE, env=env)
    os.set_blocking(proc.stderr.fileno(), False)
    said = b""
    deadline = time.monotonic() + 15
    while b"waiting for a reader" not in said and time.monotonic() < deadline:
        time.sleep(0.1)
        said += proc.stderr.read() or b""
    proc.send_signal(signal.SIGINT)
    proc.wait(timeout=10)
    problems = []
    if b"waiting for a reader on FIFO " + fifo.encode() not in said:
        problems.append("no word of the wait: %r" % said[:300])
    left = [n for n in os.listdir(d) if n.startswith("rotavg-output-")]
    if left:
        problems.append("temporary files left: %s" % left)
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rotavg")
    ap.add_argument("--keep", help="write the corpus here and keep it")
    ap.add_argument("--only", default="", help="run the cases whose name holds this")
    a = ap.parse_args()
    rotavg = os.path.abspath(a.rotavg)
    d = a.keep or tempfile.mkdtemp(prefix="rotavg-hostile-")
    os.makedirs(d, exist_ok=True)
    have = set(os.listdir(os.path.dirname(rotavg)))
    failed = 0
    ran = 0
    try:
        for case in corpus(d, rotavg):
            if a.only not in case.name:
                continue
            if case.needs and case.needs not in have:
                continue  # rotavg built without it: the case does not exist for this build
            ran += 1
            problems, elapsed = run_case(rotavg, case, d)
            status = "ok" if not problems else "FAILED"
            print("%-6s %5.2f s  %s" % (status, elapsed, case.name))
            for p in problems:
                print("         " + p)
            failed += bool(problems)
        fifo_name = "hang: a FIFO with no reader"
        if a.only in fifo_name:
            ran += 1
            problems = fifo_case(rotavg, d)
            print("%-6s          %s" % ("ok" if not problems else "FAILED", fifo_name))
            for p in problems:
                print("         " + p)
            failed += bool(problems)
    finally:
        if not a.keep:
            shutil.rmtree(d, ignore_errors=True)
    print("%d of %d hostile cases behave as promised" % (ran - failed, ran))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
